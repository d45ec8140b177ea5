"""The gamerl Python package against the `game` binary: Gymnasium-style checks in the spirit of
gymnasium.utils.env_checker, trajectories equal to `game env rollout`, Keepaway's AEC protocol
and episode lengths equal to `game env rollout --policy random`, fitness and searches equal to
`game fitness` / `game evolve`, NumPy views without copies, and errors as Python exceptions.

Run by ctest as /usr/bin/python3 -m unittest test_gamerl.<Class>, with PYTHONPATH the build
folder and GAME_BINARY the `game` binary.
"""
import csv
import io
import json
import os
import re
import resource
import signal
import socket
import stat
import subprocess
import sys
import tempfile
import textwrap
import time
import unittest

import numpy as np

import gamerl

GAME = os.environ.get("GAME_BINARY", "build/game")
REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def game(*args):
    run = subprocess.run([GAME, *args], capture_output=True, text=True)
    if run.returncode != 0:
        raise AssertionError(f"game {' '.join(args)} exited {run.returncode}: {run.stderr.strip()}")
    return run.stdout


class GymnasiumStyle(unittest.TestCase):
    def test_reset_and_step_follow_gymnasiums_signatures_and_spaces(self):
        for name in ("mc2d", "mc3d"):
            env = gamerl.make(name)
            obs, info = env.reset(seed=3)
            self.assertIsInstance(info, dict)
            self.assertEqual(obs.dtype, env.observation_space.dtype)
            self.assertTrue(env.observation_space.contains(obs), name)
            self.assertEqual(env.action_space.n, 3 if name == "mc2d" else 5)
            env.action_space.seed(3)  # Gymnasium's seeding: sample() draws from the space's own generator
            for t in range(200):
                obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
                self.assertTrue(env.observation_space.contains(obs))
                self.assertIsInstance(reward, float)
                self.assertIsInstance(terminated, bool)
                self.assertIsInstance(truncated, bool)
                self.assertIsInstance(info, dict)
            env.close()

    def test_the_same_seed_gives_the_same_trajectory_and_another_seed_another(self):
        def trajectory(seed):
            env = gamerl.make("mc3d")
            obs, _ = env.reset(seed=seed)
            out = [obs]
            for a in [1, 2, 3, 4, 0] * 20:
                out.append(env.step(a)[0])
            return np.array(out)

        np.testing.assert_array_equal(trajectory(7), trajectory(7))
        self.assertFalse(np.array_equal(trajectory(7), trajectory(8)))

    def test_reset_without_a_seed_goes_on_to_new_episodes(self):
        env = gamerl.make("mc3d")
        first, _ = env.reset(seed=5)
        second, _ = env.reset()
        self.assertFalse(np.array_equal(first, second))
        again, _ = env.reset(seed=5)
        np.testing.assert_array_equal(first, again)

    def test_options_start_starts_from_a_given_state(self):
        env = gamerl.make("mc2d")
        obs, _ = env.reset(options={"start": [-0.5, 0.01]})
        np.testing.assert_array_equal(obs, [-0.5, 0.01])

    def test_bad_input_raises_value_error_with_the_clis_message(self):
        env = gamerl.make("mc3d")
        env.reset(seed=1)
        with self.assertRaisesRegex(ValueError, "action 9 out of range"):
            env.step(9)
        with self.assertRaisesRegex(ValueError, "unknown environment 'mc4d'"):
            gamerl.make("mc4d")
        with self.assertRaisesRegex(ValueError, "unknown option"):
            env.reset(options={"begin": [0, 0]})
        with self.assertRaisesRegex(ValueError, "outside"):
            env.reset(options={"start": [5.0, 0.0, 0.0, 0.0]})
        with self.assertRaisesRegex(ValueError, "non-negative integer"):
            env.reset(seed=-3)


def experiments_module(name):
    """One of experiments/*.py, imported as the scripts import each other."""
    sys.path.insert(0, os.path.join(REPO, "experiments"))
    try:
        return __import__(name)
    finally:
        sys.path.pop(0)


def python_child(code, timeout=120):
    """Runs `code` in a fresh /usr/bin/python3 (this one's PYTHONPATH), so that an abort or a hang
    fails the test instead of killing the runner; a child that outlives `timeout` is killed."""
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True, timeout=timeout)


class EnvRobustness(unittest.TestCase):
    """What an env refuses: a second thread, actions step would refuse, steps out of an episode,
    a limit it cannot keep; and autoreset's episodes go on across calls."""

    def test_two_threads_on_one_keepaway_env_get_a_runtime_error_not_an_abort(self):
        run = python_child("""
            import json, threading, gamerl
            env = gamerl.make("keepaway-3v2")
            busy, other = [], []
            def play():
                try:
                    for e in range(2000):
                        env.play_episode(lambda obs: 0, seed=e)
                except RuntimeError as e:
                    busy.append(str(e))
                except Exception as e:  # the wrapper's own Python state may trip first; not what this asserts
                    other.append(repr(e))
            threads = [threading.Thread(target=play) for _ in range(2)]
            for t in threads: t.start()
            for t in threads: t.join()
            decisions = env.play_episode(lambda obs: 0, seed=1)  # one thread at a time is fine again
            print(json.dumps({"busy": busy, "other": other, "decisions": decisions}))
        """)
        self.assertEqual(run.returncode, 0, run.stderr[-2000:])
        result = json.loads(run.stdout)
        self.assertTrue(result["busy"], result)
        self.assertIn("being stepped by another thread", result["busy"][0])
        self.assertIn("not thread-safe", result["busy"][0])
        self.assertGreater(result["decisions"], 0)

    def test_a_step_many_in_one_thread_refuses_another_threads_calls(self):
        run = python_child("""
            import json, threading, numpy as np, gamerl
            env = gamerl.make("mc3d")
            env.reset(seed=1)
            busy, done = [], threading.Event()
            def batch():
                try:
                    calls = 0
                    while calls < 5:
                        try:
                            env.step_many(np.zeros(2_000_000, dtype=np.int64), autoreset=True)
                            calls += 1
                        except RuntimeError:
                            pass  # the other thread's reset was inside the env first: the same refusal, the other way
                finally:
                    done.set()  # or the other thread would reset forever
            def meddle():
                while not done.is_set() and not busy:
                    try:
                        env.reset(seed=2)
                    except RuntimeError as e:
                        busy.append(str(e))
            threads = [threading.Thread(target=batch), threading.Thread(target=meddle)]
            for t in threads: t.start()
            for t in threads: t.join()
            print(json.dumps(busy))
        """)
        self.assertEqual(run.returncode, 0, run.stderr[-2000:])
        busy = json.loads(run.stdout)
        self.assertTrue(busy, "reset() ran while another thread was inside step_many")
        self.assertIn("another thread", busy[0])

    def test_step_many_refuses_the_actions_step_refuses_before_taking_any(self):
        env = gamerl.make("mc3d")
        fresh = gamerl.make("mc3d")
        env.reset(seed=6)
        fresh.reset(seed=6)
        for actions in (np.array([0, 2 ** 32 + 2]), np.array([1, -1]), np.array([5]), np.array([2 ** 63 - 1])):
            with self.assertRaisesRegex(ValueError, "out of range 0..4", msg=str(actions)):
                env.step_many(actions)
            with self.assertRaisesRegex(ValueError, "out of range 0..4", msg=str(actions)):
                env.step(actions[-1])
        for actions in (np.array([0.0, np.nan]), np.array([1.5]), np.array([1.0]), ["1"], np.array([2 ** 64 - 1], dtype=np.uint64)):
            with self.assertRaises((TypeError, ValueError), msg=str(actions)):
                env.step_many(actions)
        np.testing.assert_array_equal(env.step(3)[0], fresh.step(3)[0])  # nothing was taken by the refused calls
        env.step_many([])  # an empty list has no dtype to refuse

    def test_a_non_integer_action_raises_type_error(self):
        mc = gamerl.make("mc2d")
        mc.reset(seed=1)
        keepaway = gamerl.make("keepaway-3v2")
        keepaway.reset(seed=1)
        for env in (mc, keepaway):
            for action in ("1", 1.0, 1.5, float("nan"), None if env is mc else [1]):
                with self.assertRaises(TypeError, msg=f"{env.name} {action!r}"):
                    env.step(action)
            self.assertFalse((env.action_space if env is mc else env.action_space("keeper_0")).contains("1"))
        mc.step(np.int64(2))
        keepaway.step(np.int32(0))

    def test_consecutive_autoreset_calls_go_on_with_the_episode_sequence(self):
        actions = np.random.default_rng(5).integers(3, size=1000)

        def batched(parts):
            env = gamerl.make("mc2d", max_episode_steps=40)
            env.reset(seed=3)
            return np.concatenate([env.step_many(part, autoreset=True)[0] for part in np.array_split(actions, parts)])

        looped = gamerl.make("mc2d", max_episode_steps=40)  # what a loop of step and reset() gives
        looped.reset(seed=3)
        expected = []
        for a in actions:
            obs, _, terminated, truncated, _ = looped.step(int(a))
            expected.append(obs)
            if terminated or truncated:
                looped.reset()
        np.testing.assert_array_equal(batched(1), np.array(expected))
        np.testing.assert_array_equal(batched(4), np.array(expected))

    def test_stepping_before_reset_or_after_the_end_raises(self):
        env = gamerl.make("mc2d", max_episode_steps=3)
        with self.assertRaisesRegex(RuntimeError, "before reset"):
            env.step(0)
        with self.assertRaisesRegex(RuntimeError, "before reset"):
            env.step_many([0, 1])
        env.reset(seed=1)
        self.assertEqual(len(env.step_many([1, 1, 1, 1, 1])[0]), 3)
        with self.assertRaisesRegex(RuntimeError, "ended.*reset"):
            env.step(0)
        with self.assertRaisesRegex(RuntimeError, "ended.*reset"):
            env.step_many([0])
        env.reset()
        env.step(0)

        keepaway = gamerl.make("keepaway-3v2")
        with self.assertRaisesRegex(RuntimeError, "before reset"):
            keepaway.step(0)
        keepaway.play_episode(lambda obs: 0, seed=1)
        for action in (0, None):
            with self.assertRaisesRegex(RuntimeError, "ended.*reset"):
                keepaway.step(action)

    def test_a_seed_that_is_not_a_64_bit_integer_is_refused_and_the_env_goes_on_as_before(self):
        for name in ("mc3d", "keepaway-3v2"):
            env, fresh = gamerl.make(name), gamerl.make(name)
            env.reset(seed=1)
            fresh.reset(seed=1)
            for seed in (2 ** 64, -1, 1.5, 1.0, np.float64(2), True, "3"):
                with self.assertRaisesRegex((TypeError, ValueError), r"^reset: seed must be a non-negative integer below 2\^64", msg=f"{name} {seed!r}"):
                    env.reset(seed=seed)
            if name == "mc3d":  # a refused start state leaves the episode sequence alone too
                with self.assertRaisesRegex(ValueError, "outside"):
                    env.reset(options={"start": [5.0, 0.0, 0.0, 0.0]})
            started, expected = env.reset(), fresh.reset()  # episode 1 of seed 1, as if nothing had been refused
            if name == "mc3d":
                np.testing.assert_array_equal(started[0], expected[0])
            else:
                np.testing.assert_array_equal(env.observe("keeper_0"), fresh.observe("keeper_0"))
            env.reset(seed=2 ** 64 - 1)  # the largest seed is one

    def test_a_count_or_seed_that_is_not_an_integer_is_refused_naming_it_not_truncated(self):
        keepaway = gamerl.make("keepaway-3v2")
        mc = gamerl.make("mc2d")
        mc.reset(seed=1)
        for call, message in ((lambda: gamerl.make("mc2d", max_episode_steps=2.5), "make: max_episode_steps must be an integer, got 2.5"),
                              (lambda: gamerl.make("mc2d", max_episode_steps=True), "make: max_episode_steps must be an integer, got True"),
                              (lambda: keepaway.fixed_policy("random", 1.9), "fixed_policy: seed must be"),
                              (lambda: keepaway.fixed_policy("random", 2 ** 64), "fixed_policy: seed must be"),
                              (lambda: keepaway.play_episode(lambda obs: 0, seed=2.5), "reset: seed must be"),
                              (lambda: gamerl.derive_seed(1.5, gamerl.EPISODE_STREAM), "derive_seed: base must be"),
                              (lambda: gamerl.derive_seed(1, gamerl.EPISODE_STREAM, -1), "derive_seed: index must be"),
                              (lambda: gamerl.collect(gamerl.make("mc2d"), 2.7), "collect: episodes must be an integer, got 2.7"),
                              (lambda: gamerl.collect(gamerl.make("mc2d"), True), "collect: episodes must be an integer, got True"),
                              (lambda: gamerl.collect(gamerl.make("mc2d"), 1, seed=2 ** 64), "collect: seed must be"),
                              (lambda: gamerl.collect(gamerl.make("mc2d"), 1, seed=-2), "collect: seed must be"),
                              (lambda: mc.step(True), "step: an action is an integer, got True"),
                              (lambda: mc.step(2 ** 70), f"mc2d: action {2 ** 70} out of range 0..2")):
            with self.assertRaisesRegex((TypeError, ValueError), "^" + re.escape(message), msg=message):
                call()
        self.assertEqual(gamerl.derive_seed(np.uint64(2 ** 64 - 1), gamerl.EPISODE_STREAM, np.int32(3)),
                         gamerl.derive_seed(2 ** 64 - 1, gamerl.EPISODE_STREAM, 3))  # NumPy integers are integers

    def test_a_wrong_typed_argument_is_one_line_naming_it_not_pybinds_listing(self):
        for call, name in ((lambda: gamerl.make(5), "name"), (lambda: gamerl.make("keepaway-3v2", noise="yes"), "noise"),
                           (lambda: gamerl.make("keepaway-3v2", max_episode_seconds="600"), "max_episode_seconds"),
                           (lambda: gamerl.make("keepaway-3v2", pixels_per_metre=None), "pixels_per_metre"),
                           (lambda: gamerl.make("keepaway-3v2").fixed_policy(3, 1), "name"),
                           (lambda: gamerl.derive_seed("1", 2), "base"), (lambda: gamerl.load_models(5), "models path"),
                           (lambda: gamerl.Dataset.load(None), "dataset path"), (lambda: gamerl.make("mc2d").reset(seed="1"), "seed"),
                           (lambda: gamerl.collect("mc2d", 1), "env"), (lambda: gamerl.collect(gamerl.make("mc2d"), 1, task="mc2d"), "task")):
            with self.assertRaises((TypeError, ValueError), msg=name) as raised:
                call()
            message = str(raised.exception)
            self.assertNotIn("incompatible function arguments", message)
            self.assertEqual(len(message.splitlines()), 1, message)
            self.assertIn(name, message)

    def test_step_many_refuses_an_array_of_any_other_shape_than_one_dimension(self):
        env, fresh = gamerl.make("mc3d"), gamerl.make("mc3d")
        env.reset(seed=4)
        fresh.reset(seed=4)
        for actions in (np.zeros((2, 3), dtype=np.int64), np.array([[1], [2]]), [[1, 2]], np.int64(2), 3):
            with self.assertRaisesRegex(ValueError, r"step_many: actions is a one-dimensional sequence of actions, got an array of shape \[",
                                        msg=str(actions)):
                env.step_many(actions)
        with self.assertRaisesRegex(TypeError, "actions are integers, got an array of bool"):
            env.step_many(np.array([True, False]))
        with self.assertRaisesRegex(TypeError, "step_many: autoreset must be True or False"):
            env.step_many([1], autoreset="no")
        np.testing.assert_array_equal(env.step_many([1, 2])[0], fresh.step_many([1, 2])[0])  # nothing was taken

    def test_max_episode_seconds_must_be_finite_and_positive(self):
        for seconds in (float("inf"), float("nan"), 0.0, -1.0, 1e300):
            with self.assertRaisesRegex(ValueError, "max_episode_seconds", msg=str(seconds)):
                gamerl.make("keepaway-3v2", max_episode_seconds=seconds)
        env = gamerl.make("keepaway-3v2", max_episode_seconds=2.0)
        env.play_episode(lambda obs: 0, seed=1)
        self.assertLessEqual(env.seconds, 2.0)


class SameAsTheCli(unittest.TestCase):
    def test_a_trajectory_equals_game_env_rollout(self):
        actions = ["East", "North", "Neutral", "West", "South"] * 30
        rows = list(csv.DictReader(io.StringIO(game("env", "rollout", "--env", "mc3d", "--seed", "4", "--actions", ",".join(actions)))))
        env = gamerl.make("mc3d")
        obs, _ = env.reset(seed=4)
        self.assertEqual([float(rows[0][k]) for k in env.variable_names], obs.tolist())
        for row, name in zip(rows[1:], actions):
            obs, reward, terminated, truncated, _ = env.step(env.action_names.index(name))
            self.assertEqual([float(row[k]) for k in env.variable_names], obs.tolist())
            self.assertEqual(float(row["reward"]), reward)
            self.assertEqual(bool(int(row["terminated"])), terminated)

    def test_step_many_equals_a_loop_of_steps_and_stops_at_the_end_of_an_episode(self):
        actions = np.random.default_rng(2).integers(5, size=3000)
        looped = gamerl.make("mc3d")
        looped.reset(seed=9)
        expected = [looped.step(int(a))[0] for a in actions]
        batched = gamerl.make("mc3d")
        batched.reset(seed=9)
        obs, rewards, terminated, truncated = batched.step_many(actions)
        np.testing.assert_array_equal(obs, np.array(expected))
        self.assertTrue(np.all(rewards == -1.0))
        short = gamerl.make("mc2d", max_episode_steps=50)
        short.reset(seed=1)
        obs, rewards, terminated, truncated = short.step_many(np.ones(500, dtype=np.int64))
        self.assertEqual(len(obs), 50)
        self.assertTrue(truncated[-1])
        short.reset()
        obs, _, _, truncated = short.step_many(np.ones(500, dtype=np.int64), autoreset=True)
        self.assertEqual(len(obs), 500)
        self.assertEqual(int(truncated.sum()), 10)


class KeepawayAec(unittest.TestCase):
    def run_random_episodes(self, episodes, seed):
        env = gamerl.make("keepaway-3v2")
        policy = env.fixed_policy("random", gamerl.derive_seed(seed, gamerl.AGENT_STREAM))
        seconds, decisions = [], []
        for e in range(episodes):
            decisions.append(env.play_episode(policy, seed=gamerl.derive_seed(seed, gamerl.EPISODE_STREAM, e)))
            seconds.append(env.seconds)
        return seconds, decisions

    def test_random_keepers_play_the_episodes_game_env_rollout_plays(self):
        cli = json.loads(game("env", "rollout", "--env", "keepaway-3v2", "--policy", "random", "--episodes", "20", "--seed", "3"))
        seconds, decisions = self.run_random_episodes(20, 3)
        self.assertAlmostEqual(sum(seconds) / 20, cli["mean_seconds"], places=9)
        self.assertAlmostEqual(sum(decisions) / 20, cli["mean_decisions"], places=9)

    def test_the_aec_protocol_rewards_each_keeper_the_time_to_its_next_decision(self):
        env = gamerl.make("keepaway-4v3", render_mode="rgb_array")
        self.assertEqual(env.possible_agents, ["keeper_0", "keeper_1", "keeper_2", "keeper_3"])
        self.assertEqual(env.action_space("keeper_0").n, 4)
        env.reset(seed=11)
        first_decision, totals, last_cycle = {}, {a: 0.0 for a in env.possible_agents}, None
        rng = np.random.default_rng(0)
        while env.agents:
            agent = env.agent_selection
            obs, reward, terminated, truncated, info = env.last()
            totals[agent] += reward
            self.assertTrue(env.observation_space(agent).contains(obs))
            if terminated or truncated:
                self.assertIn(info["end"], ("ball_out", "taken", "time_limit"))
                env.step(None)
                continue
            first_decision.setdefault(agent, env.seconds)
            last_cycle = env.cycle
            env.step(int(rng.integers(4)))
        end = env.seconds
        self.assertGreater(end * 10, last_cycle)
        for agent, t in first_decision.items():  # rewards add up to the time from its first decision to the end
            self.assertAlmostEqual(totals[agent], end - t, places=9)
        image = env.render()
        self.assertEqual(image.shape, (400, 400, 3))
        self.assertEqual(image.dtype, np.uint8)

    def test_bad_input(self):
        with self.assertRaisesRegex(ValueError, "keepers"):
            gamerl.make("keepaway-3v3")
        env = gamerl.make("keepaway-3v2")
        env.reset(seed=1)
        with self.assertRaisesRegex(ValueError, "out of range"):
            env.step(7)
        with self.assertRaisesRegex(ValueError, "unknown keeper policy"):
            env.fixed_policy("greedy", 1)
        with self.assertRaisesRegex(ValueError, "non-negative integer"):
            env.reset(seed=1.5)


class MappingTools(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        d = cls.dir.name
        cls.source, cls.target, cls.models = f"{d}/source.pt", f"{d}/target.pt", f"{d}/models.pt"
        with open(f"{d}/grid.json", "w") as f:
            json.dump({"hidden_layers": [[6]], "activations": ["tanh"], "learning_rates": [0.01], "epochs": [3], "refit_restarts": 1}, f)
        game("data", "collect", "--env", "mc2d", "--episodes", "3", "--train", "--seed", "1", "--out", cls.source)
        game("data", "collect", "--env", "mc3d", "--episodes", "2", "--random", "--max-steps", "1000", "--seed", "1", "--out", cls.target)
        game("models", "train", "--data", cls.target, "--out", cls.models, "--grid", f"{d}/grid.json", "--folds", "0")
        cls.problem = gamerl.load_mapping_problem(cls.models, cls.source)

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def test_fitness_and_pairs_equal_game_fitness(self):
        mapping = "x,x_dot,x,x_dot|Neutral,Left,Right,Left,Right"
        cli = json.loads(game("fitness", "--models", self.models, "--source", self.source, "--mapping", mapping))
        self.assertEqual(self.problem.fitness(mapping), cli["fitness"])
        self.assertAlmostEqual(self.problem.fitness(mapping, cached=False), cli["fitness"], places=12)
        self.assertEqual(self.problem.fitness(([0, 1, 0, 1], [1, 0, 2, 0, 2])), cli["fitness"])
        self.assertEqual(self.problem.pairs(mapping), cli["pairs"])
        self.assertEqual(self.problem.report(mapping), cli)

    def test_evolve_equals_game_evolve(self):
        out = os.path.join(self.dir.name, "game.json")
        game("evolve", "--algo", "game", "--models", self.models, "--source", self.source, "--fes", "60", "--trials", "2", "--seed", "4",
             "--out", out)
        with open(out) as f:
            cli = json.load(f)
        mine = self.problem.evolve("game", {"population": 10, "crossover": "fusion"}, fes=60, trials=2, seed=4)
        for a, b in zip(mine["trials"], cli["trials"]):
            self.assertEqual((a["fitness"], a["state"], a["action"], a["fes_to_best"], a["comparisons"]),
                             (b["fitness"], b["state"], b["action"], b["fes_to_best"], b["comparisons"]))
        self.assertEqual(self.problem.evolve("rmhc", fes=30, seed=2)["algorithm"], "rmhc")

    def test_the_source_arrays_are_views_without_copies(self):
        states = self.problem.source_array("states")
        self.assertFalse(states.flags.owndata)
        self.assertEqual(states.shape[1], 2)
        self.assertEqual(states.dtype, np.float32)
        actions = self.problem.source_array("actions")
        self.assertEqual(len(actions), len(states))
        self.assertTrue(np.shares_memory(states, self.problem.source_array("states")))

    def test_bad_input_raises_with_the_clis_message(self):
        with self.assertRaisesRegex(ValueError, "state genes"):
            self.problem.fitness("x,x_dot|Neutral,Left,Right,Left,Right")
        with self.assertRaisesRegex(ValueError, "unknown algorithm 'anneal'"):
            self.problem.evolve("anneal")
        with self.assertRaisesRegex(ValueError, "unknown key 'game.pop'"):
            self.problem.evolve("game", {"pop": 4})
        with self.assertRaisesRegex(OSError, "nothing.pt"):
            gamerl.load_mapping_problem(self.models, os.path.join(self.dir.name, "nothing.pt"))
        with self.assertRaisesRegex(ValueError, "both for"):
            gamerl.load_mapping_problem(self.models, self.target)

    def test_a_nul_byte_in_a_path_raises_value_error_instead_of_cutting_the_path(self):
        with self.assertRaisesRegex(ValueError, "NUL"):
            gamerl.load_mapping_problem(self.models + "\0.bak", self.source)
        with self.assertRaisesRegex(ValueError, "NUL"):
            gamerl.load_mapping_problem(self.models, self.source + "\0")

    def test_a_fifo_or_a_device_as_a_file_is_refused_at_once(self):
        # A FIFO blocked the load for ever and /dev/zero grew to 24 GB.
        fifo = os.path.join(self.dir.name, "planted.pt")
        os.mkfifo(fifo)
        try:
            for models, source, named, kind in ((fifo, self.source, fifo, "FIFO"), (self.models, "/dev/zero", "/dev/zero", "character device")):
                with self.assertRaisesRegex(OSError, f"{named}: is a {kind}"):
                    gamerl.load_mapping_problem(models, source)
        finally:
            os.unlink(fifo)

    def test_the_source_arrays_are_read_only_so_no_write_corrupts_the_fitness(self):
        mapping = "x,x_dot,x,x_dot|Neutral,Left,Right,Left,Right"
        before = self.problem.fitness(mapping, cached=False)
        for which in ("states", "next_states", "actions", "rewards", "terminated", "durations"):
            view = self.problem.source_array(which)
            with self.assertRaises(ValueError, msg=which):
                view[0] = 0
            with self.assertRaises(ValueError, msg=which):
                view.flags.writeable = True
        self.assertEqual(self.problem.fitness(mapping, cached=False), before)

    def test_two_threads_on_one_mapping_problem_get_a_runtime_error(self):
        run = python_child(f"""
            import json, threading, gamerl
            problem = gamerl.load_mapping_problem({self.models!r}, {self.source!r})
            mapping = "x,x_dot,x,x_dot|Neutral,Left,Right,Left,Right"
            expected = problem.fitness(mapping, cached=False)
            busy, wrong = [], []
            def score():
                try:
                    for _ in range(2000):
                        if problem.fitness(mapping, cached=False) != expected:
                            wrong.append(1)
                except RuntimeError as e:
                    busy.append(str(e))
            threads = [threading.Thread(target=score) for _ in range(2)]
            for t in threads: t.start()
            for t in threads: t.join()
            print(json.dumps({{"busy": busy, "wrong": len(wrong)}}))
        """)
        self.assertEqual(run.returncode, 0, run.stderr[-2000:])
        result = json.loads(run.stdout)
        self.assertEqual(result["wrong"], 0)
        self.assertTrue(result["busy"], result)
        self.assertIn("another thread", result["busy"][0])

    def test_evolve_runs_from_several_threads_at_once_beside_fitness_calls(self):
        """What the docstring promises: evolve makes its own fitness per trial, so searches on one
        problem run side by side (and beside a fitness call) and give what each alone gives."""
        run = python_child(f"""
            import json, threading, gamerl
            problem = gamerl.load_mapping_problem({self.models!r}, {self.source!r})
            alone = [problem.evolve("game", {{"population": 6}}, fes=120, trials=2, seed=s)["trials"] for s in (1, 2)]
            together, errors = [None, None], []
            def search(k):
                try:
                    together[k] = problem.evolve("game", {{"population": 6}}, fes=120, trials=2, seed=k + 1)["trials"]
                except Exception as e:
                    errors.append(repr(e))
            threads = [threading.Thread(target=search, args=(k,)) for k in (0, 1)]
            for t in threads: t.start()
            fitness = problem.fitness("x,x_dot,x,x_dot|Neutral,Left,Right,Left,Right", cached=False)
            for t in threads: t.join()
            same = [[(a["fitness"], a["state"], a["action"]) for a in x] == [(b["fitness"], b["state"], b["action"]) for b in y]
                    for x, y in zip(alone, together)]
            print(json.dumps({{"errors": errors, "same": same, "fitness": fitness}}))
        """)
        self.assertEqual(run.returncode, 0, run.stderr[-2000:])
        result = json.loads(run.stdout)
        self.assertEqual(result["errors"], [])
        self.assertEqual(result["same"], [True, True])
        self.assertGreater(result["fitness"], 0)

    def test_a_non_finite_setting_raises_value_error_naming_it(self):
        for value in (float("nan"), float("inf")):
            with self.assertRaisesRegex(ValueError, "mutation_rate"):
                self.problem.evolve("game", {"mutation_rate": value}, fes=20)

    def test_ctrl_c_stops_evolve_with_keyboard_interrupt(self):
        # Many trials of uncached fitness: far longer than the test's patience unless Ctrl-C stops it.
        child = subprocess.Popen([sys.executable, "-c", textwrap.dedent(f"""
            import gamerl
            problem = gamerl.load_mapping_problem({self.models!r}, {self.source!r})
            print("evolving", flush=True)
            try:
                problem.evolve("game", {{"population": 10}}, fes=240, trials=100000, seed=1)
                print("finished")
            except KeyboardInterrupt:
                print("interrupted")
            print(problem.fitness("x,x_dot,x,x_dot|Neutral,Left,Right,Left,Right") > 0)  # still usable
        """)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            self.assertEqual(child.stdout.readline().strip(), "evolving")
            time.sleep(1)  # into the C++ search (a Ctrl-C before it is Python's own)
            child.send_signal(signal.SIGINT)
            out, err = child.communicate(timeout=60)
        finally:
            child.kill()
            child.communicate()
        self.assertEqual(out.split(), ["interrupted", "True"], err[-2000:])

    def test_a_dataset_loads_with_torch_weights_only(self):
        import torch  # the README's advice: no pickle code runs from a shared dataset
        data = torch.load(self.source, weights_only=True)
        self.assertEqual(json.loads(data["meta"])["env"], "mc2d")
        np.testing.assert_array_equal(data["states"].numpy(), self.problem.source_array("states"))


VIEWER = os.path.join(REPO, "tools", "keepaway_viewer.py")
HEATMAP = os.path.join(REPO, "experiments", "map_elites_heatmap.py")
# Each report script and the report it writes into its folder.
REPORTS = (("combined_report", "report.md"), ("h5_report", "report.md"), ("keepaway_experiment_report", "report.md"),
           ("keepaway_report", "report.md"), ("mountain_car_report", "report.md"), ("table1_report", "table1.md"))


def _bounded_memory():
    # A script that reads /dev/zero whole fails here with MemoryError instead of taking the machine.
    resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30))


def script(path, *args):
    """Runs one of our Python scripts with an argument list (no shell); a hang fails the test."""
    return subprocess.run([sys.executable, path, *args], capture_output=True, text=True, timeout=120, preexec_fn=_bounded_memory)


def keepaway_trace(path, env="keepaway-3v2"):
    """A small trace from `game env rollout`, its env renamed to `env`; returns its rows."""
    game("env", "rollout", "--env", "keepaway-3v2", "--policy", "random", "--episodes", "2", "--seed", "1", "--trace", path)
    with open(path) as f:
        rows = [json.loads(line) for line in f if line.strip()]
    rows[0]["env"] = env
    with open(path, "w") as f:
        f.write("".join(json.dumps(r) + "\n" for r in rows))
    return rows


class ScriptFileRules(unittest.TestCase):
    """The Python scripts keep the C++ side's file rules (experiments/script_files.py): inputs are
    regular files; outputs are regular files or new paths, never an input; writes are atomic."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name
        self.trace = self.path("trace.jsonl")
        keepaway_trace(self.trace)
        self.search = self.path("search.json")
        with open(self.search, "w") as f:
            json.dump({"algorithm": "map-elites", "trials": [{"archive": [{"descriptors": [1, 2], "fitness": 0.9}]}]}, f)
        self.socket = socket.socket(socket.AF_UNIX)
        self.socket.bind(self.path("socket"))
        os.mkfifo(self.path("fifo"))
        os.mkdir(self.path("folder"))

    def tearDown(self):
        self.socket.close()
        self.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)

    def assert_refused(self, run, script_name, path, what):
        lines = run.stderr.strip().splitlines()
        self.assertNotEqual(run.returncode, 0, run.stdout)
        self.assertEqual(len(lines), 1, run.stderr[-2000:])
        self.assertTrue(lines[0].startswith(f"{script_name}: error: {path}: "), lines[0])
        self.assertIn(what, lines[0])

    def content(self, path):
        with open(path, "rb") as f:
            return f.read()

    def test_an_output_that_is_not_a_regular_file_is_refused_and_left_alone(self):
        for name, kind, test in (("fifo", "FIFO", stat.S_ISFIFO), ("socket", "socket", stat.S_ISSOCK), ("folder", "folder", stat.S_ISDIR)):
            out = self.path(name)
            self.assert_refused(script(VIEWER, self.trace, "-o", out), "keepaway_viewer", out, kind)
            self.assert_refused(script(VIEWER, self.trace, "-o", self.path("page.html"), "--png", out), "keepaway_viewer", out, kind)
            self.assert_refused(script(HEATMAP, self.search, out), "map_elites_heatmap", out, kind)
            self.assertTrue(test(os.stat(out).st_mode), name)
        self.assertFalse(os.path.exists(self.path("page.html")))  # refused before any work
        os.symlink("fifo", self.path("to-fifo"))
        self.assert_refused(script(VIEWER, self.trace, "-o", self.path("to-fifo")), "keepaway_viewer", self.path("to-fifo"), "through the symlink")

    def test_an_output_over_an_input_or_another_output_is_refused_before_any_work(self):
        trace = self.content(self.trace)
        os.link(self.trace, self.path("hard-link"))
        os.symlink("trace.jsonl", self.path("soft-link"))
        for out in (self.trace, self.path("hard-link"), self.path("soft-link"), os.path.join(self.dir, "folder", "..", "trace.jsonl")):
            self.assert_refused(script(VIEWER, self.trace, "-o", out), "keepaway_viewer", out, "-o and TRACE name the same file")
        self.assert_refused(script(VIEWER, self.trace, "--png", self.trace), "keepaway_viewer", self.trace, "--png and TRACE")
        self.assert_refused(script(VIEWER, self.path("trace.html")), "keepaway_viewer", self.path("trace.html"), "")  # no such input
        page = self.path("page.html")
        self.assert_refused(script(VIEWER, self.trace, "-o", page, "--png", page), "keepaway_viewer", page, "-o and --png name the same file")
        self.assertFalse(os.path.exists(page))
        self.assertEqual(self.content(self.trace), trace)
        search = self.content(self.search)
        self.assert_refused(script(HEATMAP, self.search, self.search), "map_elites_heatmap", self.search, "name the same file")
        self.assertEqual(self.content(self.search), search)

    def test_a_symlinked_output_is_replaced_and_its_target_left_alone(self):
        os.symlink(os.path.join("folder", "page.html"), self.path("link.html"))
        with open(self.path("folder/page.html"), "w") as f:
            f.write("mine")
        run = script(VIEWER, self.trace, "-o", self.path("link.html"))
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertFalse(os.path.islink(self.path("link.html")))
        self.assertIn(b"<canvas", self.content(self.path("link.html")))
        self.assertEqual(self.content(self.path("folder/page.html")), b"mine")
        self.assertEqual(os.listdir(self.path("folder")), ["page.html"])
        self.assertEqual(sorted(os.listdir(self.dir)), ["fifo", "folder", "link.html", "search.json", "socket", "trace.jsonl"])

    def test_a_report_over_a_symlink_in_a_run_folder_replaces_the_link(self):
        out = self.path("run")
        os.mkdir(out)
        os.symlink(self.search, os.path.join(out, "report.md"))
        search = self.content(self.search)
        script_files = experiments_module("script_files")
        script_files.write_text(os.path.join(out, "report.md"), "# report\n")
        self.assertFalse(os.path.islink(os.path.join(out, "report.md")))
        self.assertEqual(self.content(os.path.join(out, "report.md")), b"# report\n")
        self.assertEqual(self.content(self.search), search)

    def test_an_input_that_is_not_a_regular_file_is_refused_at_once(self):
        for source, kind in ((self.path("fifo"), "FIFO"), ("/dev/zero", "character device"), (self.path("folder"), "folder")):
            self.assert_refused(script(VIEWER, source, "-o", self.path("page.html")), "keepaway_viewer", source, kind)
            self.assert_refused(script(HEATMAP, source, self.path("map.png")), "map_elites_heatmap", source, kind)
        out = self.path("run")
        os.mkdir(out)
        os.mkfifo(os.path.join(out, "summary.json"))
        for name in ("h5_report", "mountain_car_report", "keepaway_experiment_report"):
            self.assert_refused(script(os.path.join(REPO, "experiments", f"{name}.py"), out), name, os.path.join(out, "summary.json"), "FIFO")

    def test_every_report_script_refuses_a_fifo_as_its_report_before_any_work(self):
        for name, report in REPORTS:
            out = self.path(name)
            os.mkdir(out)
            os.mkfifo(os.path.join(out, report))
            self.assert_refused(script(os.path.join(REPO, "experiments", f"{name}.py"), out), name, os.path.join(out, report), "FIFO")
            self.assertEqual(os.listdir(out), [report])
            self.assertTrue(stat.S_ISFIFO(os.stat(os.path.join(out, report)).st_mode))

    # (script, the file of its run folder made malformed, its content, the field the one line names)
    MALFORMED = (("h5_report", "summary.json", {}, "field 'objectives' is missing"),
                 ("h5_report", "summary.json", {"objectives": 5}, "field 'objectives' is malformed (TypeError"),
                 ("mountain_car_report", "summary.json", {"table1": 7}, "field 'table1' is malformed (TypeError"),
                 ("keepaway_experiment_report", "summary.json", {"config": {}}, "field 'table2' is missing"),
                 ("combined_report", "mc/summary.json", {"hypotheses": [{"claim": "x"}]}, "field 'hypotheses[0].id' is missing"),
                 ("table1_report", "hand_coded.json", {"fitness": []}, "field 'trials[0].fitness' is missing"),
                 ("keepaway_report", "rollout_keepaway-3v2_random.json", {"mean_seconds": "long", "stderr_seconds": 1},
                  "field 'mean_seconds' is malformed (ValueError"))

    def test_a_malformed_run_folder_file_is_one_line_naming_the_file_and_the_field(self):
        for k, (name, relative, content, what) in enumerate(self.MALFORMED):
            out = self.path(f"run{k}")
            file = os.path.join(out, relative)
            os.makedirs(os.path.dirname(file), exist_ok=True)
            if name == "table1_report":  # its three searches, each without a field
                for algorithm in ("game", "rmhc", "master"):
                    with open(os.path.join(out, f"{algorithm}.json"), "w") as f:
                        json.dump({"trials": [{}]}, f)
            with open(file, "w") as f:
                json.dump(content, f)
            run = script(os.path.join(REPO, "experiments", f"{name}.py"), out)
            self.assertNotIn("Traceback", run.stderr, name)
            self.assert_refused(run, name, os.path.join(out, "game.json") if name == "table1_report" else file, what)
            self.assertIn("field '", run.stderr, name)

    def test_a_trace_of_only_a_header_is_refused_in_one_line(self):
        with open(self.trace) as f:
            header = f.readline()
        with open(self.path("header.jsonl"), "w") as f:
            f.write(header)
        self.assert_refused(script(VIEWER, self.path("header.jsonl"), "-o", self.path("page.html")), "keepaway_viewer", self.path("header.jsonl"),
                            "a header and no steps")
        self.assert_refused(script(VIEWER, self.trace, "-o", self.path("page.html"), "--max-episodes", "0"), "keepaway_viewer", self.trace,
                            "no cycle in the first 0 episodes")
        self.assertFalse(os.path.exists(self.path("page.html")))

    def test_a_failed_or_interrupted_write_leaves_the_old_file_and_no_temporary(self):
        script_files = experiments_module("script_files")
        out = self.path("out.txt")
        with open(out, "w") as f:
            f.write("old")

        def half(error):
            def write(f):
                f.write("half of a new")
                f.flush()
                raise error
            return write

        for error in (RuntimeError("disk on fire"), KeyboardInterrupt()):
            with self.assertRaises(type(error)):
                script_files.write_atomically(out, half(error))
            self.assertEqual(self.content(out), b"old")
            self.assertEqual(sorted(os.listdir(self.dir)), ["fifo", "folder", "out.txt", "search.json", "socket", "trace.jsonl"])
        script_files.write_text(out, "new")
        self.assertEqual(self.content(out), b"new")


class KeepawayViewerPage(unittest.TestCase):
    def test_nothing_in_a_trace_becomes_markup_or_script_in_the_page(self):
        with tempfile.TemporaryDirectory() as d:
            hostile = "</title><script>alert(1)</script>"
            rows = keepaway_trace(os.path.join(d, "t.jsonl"), env=hostile)
            rows.append({"episode": 0, "note": "</script><script>alert(2)</script> & \u2028\u2029 <!--"})
            with open(os.path.join(d, "t.jsonl"), "w") as f:
                f.write("".join(json.dumps(r) + "\n" for r in rows))
            run = script(VIEWER, os.path.join(d, "t.jsonl"), "-o", os.path.join(d, "t.html"))
            self.assertEqual(run.returncode, 0, run.stderr)
            with open(os.path.join(d, "t.html"), encoding="utf-8") as f:
                page = f.read()
        self.assertEqual(page.count("<script"), 1)
        self.assertEqual(page.count("</script"), 1)
        self.assertNotIn("<!--", page)
        self.assertNotIn("\u2028", page)
        self.assertIn("<title>Keepaway trace: &lt;/title&gt;&lt;script&gt;alert(1)&lt;/script&gt;</title>", page)
        data = page[page.index("const trace = ") + len("const trace = "):page.index(";\nconst head")]
        self.assertEqual(json.loads(data), {"header": rows[0], "rows": rows[1:]})  # the same data, read back by JSON (and JavaScript)


if __name__ == "__main__":
    unittest.main()
