"""GAME on any pair of tasks from Python, against the `game` binary: datasets from arrays equal
to `game data collect`'s and `game data import`'s; datasets from Gymnasium envs
(gamerl.collect); gamerl.train_models equal to `game models train`; mapping problems of objects
equal to those of files; the mapping found from Gymnasium's own MountainCar-v0; and bad input
refused with the CLI's messages, by Python and by `game data import` alike.

Run by ctest as /usr/bin/python3 -m unittest test_user_tasks.<Class>, with PYTHONPATH the build
folder and GAME_BINARY the `game` binary."""
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import textwrap
import time
import unittest

import numpy as np

from real_clients import NO_GYMNASIUM, gymnasium  # before gamerl: its bases are whichever import

import gamerl  # noqa: E402
from test_gamerl import GAME, game  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
MC3D = gamerl.Task(states=[("x", -1.2, 0.6), ("x_dot", -0.07, 0.07), ("y", -1.2, 0.6), ("y_dot", -0.07, 0.07)],
                   actions=["Neutral", "West", "East", "South", "North"], name="mc3d")
HAND_CODED = "x,x_dot,x,x_dot|Neutral,Left,Right,Left,Right"
SMALL_GRID = {"hidden_layers": [[6]], "activations": ["tanh"], "learning_rates": [0.01, 0.1], "epochs": [3, 6], "refit_restarts": 1}


def cli_error(*args):
    """The one line `game ARGS` prints on stderr when it refuses (exit status 2)."""
    run = subprocess.run([GAME, *args], capture_output=True, text=True)
    lines = run.stderr.strip().splitlines()
    if run.returncode != 2 or len(lines) != 1 or not lines[0].startswith("game: error: "):
        raise AssertionError(f"game {' '.join(args)}: exit {run.returncode}, stderr {run.stderr!r}")
    return lines[0][len("game: error: "):]


def saved(path, **arrays):
    np.savez(path, **arrays)
    return path


def mountain_car_task(space):
    """Gymnasium's MountainCar-v0 as a task: named variables, the bounds of its space."""
    return gamerl.Task(states=list(zip(["x", "x_dot"], space.low.tolist(), space.high.tolist())), actions=["Left", "Neutral", "Right"],
                       name="MountainCar-v0")


class Workspace(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name
        cls.target = cls.path("target.pt")
        game("data", "collect", "--env", "mc3d", "--episodes", "3", "--random", "--max-steps", "400", "--seed", "2", "--out", cls.target)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    @classmethod
    def path(cls, name):
        return os.path.join(cls.dir, name)


class DatasetsFromArrays(Workspace):
    def test_a_dataset_from_arrays_equals_the_one_game_data_collect_wrote(self):
        import torch
        cli = gamerl.Dataset.load(self.target)
        self.assertEqual(cli.task, MC3D)
        mine = gamerl.Dataset.from_arrays(MC3D, cli.states, cli.actions, cli.next_states, cli.rewards, cli.terminated)
        self.assertEqual(len(mine), 1200)
        for which in ("states", "actions", "next_states", "rewards", "terminated", "durations"):
            np.testing.assert_array_equal(mine.array(which), cli.array(which), err_msg=which)
            self.assertEqual(mine.array(which).dtype, cli.array(which).dtype, which)
        mine.save(self.path("mine.pt"))
        mine_path = self.path("mine.pt")
        written, collected = torch.load(mine_path, weights_only=True), torch.load(self.target, weights_only=True)
        for key in ("states", "actions", "next_states", "rewards", "terminated", "durations"):
            self.assertTrue(torch.equal(written[key], collected[key]), key)
        self.assertEqual(json.loads(written["meta"])["collection"], "arrays")
        # float64 arrays, as a user's own code makes them, round to the same float32 values
        doubled = gamerl.Dataset.from_arrays(MC3D, cli.states.astype(np.float64), cli.actions.astype(np.int32), cli.next_states.astype(np.float64))
        np.testing.assert_array_equal(doubled.states, cli.states)
        self.assertEqual(float(np.abs(doubled.rewards).max()), 0.0)  # rewards default to 0, terminated to False
        self.assertFalse(doubled.terminated.any())

    def test_game_data_import_writes_the_file_from_arrays_writes(self):
        cli = gamerl.Dataset.load(self.target)
        arrays = saved(self.path("arrays.npz"), states=cli.states, actions=cli.actions, next_states=cli.next_states, rewards=cli.rewards,
                       terminated=cli.terminated)
        with open(self.path("task.json"), "w") as f:
            json.dump(MC3D.to_json(), f)
        summary = json.loads(game("data", "import", "--task", self.path("task.json"), "--arrays", arrays, "--out", self.path("imported.pt")))
        self.assertEqual((summary["tuples"], summary["env"], summary["collection"]), (1200, "mc3d", "arrays"))
        gamerl.Dataset.from_arrays(MC3D, cli.states, cli.actions, cli.next_states, cli.rewards, cli.terminated).save(self.path("python.pt"))
        with open(self.path("imported.pt"), "rb") as a, open(self.path("python.pt"), "rb") as b:
            self.assertEqual(a.read(), b.read())

    def test_a_users_own_task_round_trips_through_its_file(self):
        task = gamerl.Task(states=[("level", 0, 10), ("rate", -1, 1)], actions=["fill", "drain"], name="tank")
        rng = np.random.default_rng(0)
        states = rng.uniform([0, -1], [10, 1], size=(50, 2))
        data = gamerl.Dataset.from_arrays(task, states, rng.integers(2, size=50), np.clip(states + 0.1, [0, -1], [10, 1]), rng.normal(size=50),
                                          rng.random(50) < 0.1)
        data.save(self.path("tank.pt"))
        back = gamerl.Dataset.load(self.path("tank.pt"))
        self.assertEqual(back.task, task)
        np.testing.assert_array_equal(back.states, data.states)
        np.testing.assert_array_equal(back.terminated, data.terminated)
        info = json.loads(game("data", "info", self.path("tank.pt")))
        self.assertEqual(info["task"], task.to_json())


class CollectFromGymnasium(Workspace):
    """gamerl.collect on gamerl's own envs (Gymnasium's API, with or without Gymnasium) and on
    Gymnasium's envs (where it imports)."""

    def test_collect_records_the_episodes_a_loop_of_seeded_random_actions_plays(self):
        data = gamerl.collect(gamerl.make("mc3d", max_episode_steps=150), 3, seed=4)
        self.assertEqual((len(data), data.episodes, data.collection, data.task), (450, 3, "random", MC3D))
        env = gamerl.make("mc3d", max_episode_steps=150)
        space = type(env.action_space)(5)  # Gymnasium's Discrete, or gamerl's own without Gymnasium
        space.seed(4)
        rows = []
        for episode in range(3):
            obs, _ = env.reset(seed=4 if episode == 0 else None)
            for _ in range(150):
                action = space.sample()
                next_obs, reward, terminated, truncated, _ = env.step(action)
                rows.append((obs, action, next_obs, reward, terminated))
                obs = next_obs
        np.testing.assert_array_equal(data.states, np.array([r[0] for r in rows], dtype=np.float32))
        np.testing.assert_array_equal(data.actions, [r[1] for r in rows])
        np.testing.assert_array_equal(data.next_states, np.array([r[2] for r in rows], dtype=np.float32))
        np.testing.assert_array_equal(data.rewards, [r[3] for r in rows])

    @unittest.skipIf(gymnasium is None, NO_GYMNASIUM)
    def test_gymnasiums_own_mountain_car_gives_its_bounds_and_a_policy_decides(self):
        env = gymnasium.make("MountainCar-v0")
        data = gamerl.collect(env, 2, policy=lambda obs: 2 if obs[1] >= 0 else 0, seed=1)
        self.assertEqual(data.task.name, "MountainCar-v0")
        self.assertEqual(data.task.variable_names, ["s0", "s1"])
        np.testing.assert_array_equal(data.task.low, env.observation_space.low.astype(np.float64))
        self.assertEqual(set(data.actions.tolist()), {0, 2})
        self.assertEqual(data.collection, "policy")
        named = gamerl.collect(env, 1, seed=1, task=mountain_car_task(env.observation_space))
        self.assertEqual(named.task.variable_names, ["x", "x_dot"])

    @unittest.skipIf(gymnasium is None, NO_GYMNASIUM)
    def test_a_policy_outside_the_action_space_and_an_unbounded_space_are_refused(self):
        env = gymnasium.make("MountainCar-v0")
        for action in (3, -1, 1.5, "1"):
            with self.assertRaisesRegex(ValueError, r"collect: the policy returned .* outside the action space Discrete\(3\)", msg=repr(action)):
                gamerl.collect(env, 1, policy=lambda obs: action)
        cartpole = gymnasium.make("CartPole-v1")
        with self.assertRaisesRegex(ValueError, r"variable 's1' has bounds \[-inf, inf\].*pass task=gamerl.Task"):
            gamerl.collect(cartpole, 1)
        task = gamerl.Task(states=[("x", -4.8, 4.8), ("v", -50, 50), ("theta", -0.42, 0.42), ("omega", -50, 50)], actions=["push_left", "push_right"],
                           name="CartPole-v1")
        self.assertGreater(len(gamerl.collect(cartpole, 2, seed=3, task=task)), 10)
        with self.assertRaisesRegex(ValueError, "outside the task's bounds"):
            gamerl.collect(cartpole, 1, seed=3, task=gamerl.Task(task.states[:1] + [("v", -0.01, 0.01)] + task.states[2:], task.actions, "tight"))
        with self.assertRaisesRegex(ValueError, "episodes must be >= 1"):
            gamerl.collect(env, 0)


class TrainAndSearch(Workspace):
    def test_train_models_equals_game_models_train_on_the_same_data_and_seed(self):
        with open(self.path("grid.json"), "w") as f:
            json.dump(SMALL_GRID, f)
        game("--threads", "2", "--seed", "5", "models", "train", "--data", self.target, "--out", self.path("cli.pt"), "--grid", self.path("grid.json"),
             "--folds", "2")
        mine = gamerl.train_models(gamerl.Dataset.load(self.target), grid=SMALL_GRID, folds=2, threads=2, seed=5, progress=False)
        cli = gamerl.load_models(self.path("cli.pt"))
        inputs = np.random.default_rng(1).random((300, 4), dtype=np.float32)
        np.testing.assert_array_equal(mine.predict(inputs), cli.predict(inputs))
        self.assertEqual(mine.predict(inputs).shape, (5, 300, 4))
        self.assertEqual([n["chosen"] for n in mine.report["networks"]], [n["chosen"] for n in cli.report["networks"]])
        other = gamerl.train_models(self.target, grid=SMALL_GRID, folds=2, threads=1, seed=6, progress=False)
        self.assertFalse(np.array_equal(other.predict(inputs), cli.predict(inputs)))  # the seed matters

    def test_a_saved_bundle_is_the_clis_format_that_plain_torch_reads(self):
        import torch
        bundle = gamerl.train_models(self.target, grid={**SMALL_GRID, "learning_rates": [0.01], "epochs": [3]}, folds=0, threads=1, progress=False)
        bundle.save(self.path("saved.pt"))
        np.testing.assert_array_equal(gamerl.load_models(self.path("saved.pt")).predict(np.full((2, 4), 0.5)), bundle.predict(np.full((2, 4), 0.5)))
        data = gamerl.Dataset.load(self.target)
        inputs = np.random.default_rng(2).random((64, 4), dtype=np.float32)
        expected = {"inputs": torch.from_numpy(inputs), "predictions": torch.from_numpy(bundle.predict(inputs)),
                    **{k: torch.from_numpy(np.array(data.array(k))) for k in ("states", "actions", "next_states", "rewards", "terminated")}}
        torch.save(expected, self.path("expected.pt"))
        run = subprocess.run([sys.executable, os.path.join(HERE, "check_interop.py"), self.path("saved.pt"), self.target, self.path("expected.pt")],
                             capture_output=True, text=True)
        self.assertEqual(run.returncode, 0, run.stdout + run.stderr)  # torch.jit.load + forward give the predictions

    def test_a_problem_of_objects_is_the_problem_of_the_files(self):
        source = self.path("source.pt")
        game("data", "collect", "--env", "mc2d", "--episodes", "2", "--train", "--seed", "1", "--out", source)
        models = gamerl.train_models(self.target, grid={**SMALL_GRID, "learning_rates": [0.01], "epochs": [3]}, folds=0, threads=1, progress=False)
        models.save(self.path("models.pt"))
        objects = gamerl.MappingProblem(models, gamerl.Dataset.load(source))
        files = gamerl.MappingProblem(self.path("models.pt"), source)
        cli = json.loads(game("fitness", "--models", self.path("models.pt"), "--source", source, "--mapping", HAND_CODED))
        self.assertEqual(objects.fitness(HAND_CODED), cli["fitness"])
        self.assertEqual(files.fitness(HAND_CODED), cli["fitness"])
        result = objects.evolve("game", {"population": 10}, fes=60, trials=3, seed=2)
        best = result["best"]
        self.assertEqual(best["fitness"], max(t["fitness"] for t in result["trials"]))
        self.assertEqual(objects.fitness((best["state"], best["action"])), best["fitness"])
        self.assertEqual(best["names"]["state"], {t: ["x", "x_dot"][g] for t, g in zip(["x", "x_dot", "y", "y_dot"], best["state"])})
        self.assertEqual(best["names"]["action"], {t: ["Left", "Neutral", "Right"][g] for t, g in zip(MC3D.actions, best["action"])})
        def timeless(trials):
            return [{k: v for k, v in t.items() if k != "seconds"} for t in trials]

        self.assertEqual(timeless(files.evolve("game", {"population": 10}, fes=60, trials=3, seed=2)["trials"]), timeless(result["trials"]))

    @unittest.skipIf(gymnasium is None, NO_GYMNASIUM)
    def test_the_mapping_found_from_gymnasiums_mountain_car_has_the_hand_coded_state_genes(self):
        env = gymnasium.make("MountainCar-v0")
        source = gamerl.collect(env, 30, seed=1, task=mountain_car_task(env.observation_space))
        target = gamerl.collect(gamerl.make("mc3d", max_episode_steps=1000), 6, seed=1)
        models = gamerl.train_models(target, grid={"hidden_layers": [[10]], "activations": ["tanh"], "learning_rates": [0.01], "epochs": [20]},
                                     folds=0, threads=2, seed=1, progress=False)
        problem = gamerl.MappingProblem(models, source)
        best = problem.evolve("game", {"population": 10}, fes=240, trials=3, seed=1)["best"]
        self.assertEqual(best["state"], [0, 1, 0, 1])  # x -> x, x_dot -> x_dot, y -> x, y_dot -> x_dot
        self.assertEqual(best["names"]["state"], {"x": "x", "x_dot": "x_dot", "y": "x", "y_dot": "x_dot"})
        self.assertGreaterEqual(best["fitness"], problem.fitness(HAND_CODED))


    @unittest.skipIf(gymnasium is None, NO_GYMNASIUM)
    def test_the_worked_example_prints_the_mapping_found_beside_the_hand_coded_one(self):
        example = os.path.join(HERE, "..", "..", "experiments", "examples", "gymnasium_to_mc3d.py")
        path = os.pathsep.join(p for p in (os.environ.get("PYTHONPATH"), os.path.dirname(gymnasium.__path__[0])) if p)
        run = subprocess.run([sys.executable, example, "--source-episodes", "5", "--target-episodes", "2", "--threads", "1"], capture_output=True,
                             text=True, timeout=300, env={**os.environ, "PYTHONPATH": path})
        self.assertEqual(run.returncode, 0, run.stderr[-3000:])
        table = {line.split()[0]: line.split()[1:] for line in run.stdout.splitlines() if line.split()}
        self.assertEqual(table["target"], ["GAME", "best", "hand-coded"])
        self.assertEqual(table["y"][1], "x")
        self.assertEqual(table["West"][1], "Left")
        found, hand = (float(x) for x in table["fitness"])
        self.assertGreaterEqual(found, hand)


class Interrupts(Workspace):
    def test_training_shows_the_clis_progress_and_stops_at_ctrl_c(self):
        code = textwrap.dedent(f"""
            import gamerl
            data = gamerl.Dataset.load({self.target!r})
            gamerl.train_models(data, grid={{**{SMALL_GRID!r}, "learning_rates": [0.01], "epochs": [3]}}, folds=0, threads=1)
            print("trained", flush=True)
            try:
                gamerl.train_models(data, grid={{"epochs": [2000]}}, threads=1, progress=False)  # minutes, unless stopped
                print("finished")
            except KeyboardInterrupt:
                print("interrupted")
        """)
        child = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            self.assertEqual(child.stdout.readline().strip(), "trained")
            time.sleep(1)
            child.send_signal(signal.SIGINT)
            out, err = child.communicate(timeout=60)
        finally:
            child.kill()
            child.communicate()
        self.assertEqual(out.split(), ["interrupted"], err[-2000:])
        self.assertIn("[models train mc3d] 20 networks trained", err)


class BadInput(Workspace):
    """Python refuses what `game data import` refuses, with its message (origins aside)."""

    CASES = {
        "states of another width": dict(states=np.zeros((4, 3)), next_states=np.zeros((4, 3))),
        "integer states": dict(states=np.zeros((4, 4), dtype=np.int32)),
        "a NaN": dict(next_states=np.array([[-0.5, 0, -0.5, 0]] * 3 + [[np.nan, 0, -0.5, 0]])),
        "a state outside the bounds": dict(states=np.array([[-0.5, 0, -0.5, 0]] * 3 + [[-0.5, 0.2, -0.5, 0]])),
        "an action out of range": dict(actions=np.array([0, 1, 5, 2])),
        "float actions": dict(actions=np.array([0.0, 1.0, 2.0, 3.0])),
        "too few actions": dict(actions=np.array([0, 1, 2])),
        "integer terminated": dict(terminated=np.array([0, 0, 0, 1])),
        "an infinite reward": dict(rewards=np.array([-1.0, np.inf, -1.0, -1.0])),
        "rewards of another length": dict(rewards=np.zeros(5)),
        "no rows": dict(states=np.zeros((0, 4)), next_states=np.zeros((0, 4)), actions=np.zeros(0, dtype=np.int64)),
    }

    def arrays(self, **changes):
        good = dict(states=np.array([[-0.5, 0, -0.5, 0]] * 4), actions=np.array([0, 1, 2, 3]), next_states=np.array([[-0.5, 0.01, -0.5, 0]] * 4),
                    rewards=np.full(4, -1.0), terminated=np.zeros(4, dtype=bool))
        return {**good, **changes}

    def test_bad_arrays_raise_value_error_with_the_message_game_data_import_gives(self):
        with open(self.path("mc3d.json"), "w") as f:
            json.dump(MC3D.to_json(), f)
        gamerl.Dataset.from_arrays(MC3D, **self.arrays())  # the good ones pass
        for case, changes in self.CASES.items():
            arrays = self.arrays(**changes)
            with self.assertRaises(ValueError, msg=case) as raised:
                gamerl.Dataset.from_arrays(MC3D, **arrays)
            python = str(raised.exception)
            self.assertTrue(python.startswith("Dataset.from_arrays: "), python)
            npz = saved(self.path(f"{case.replace(' ', '_')}.npz"), **arrays)
            self.assertEqual(cli_error("data", "import", "--task", self.path("mc3d.json"), "--arrays", npz, "--out", self.path("x.pt")),
                             npz + python[len("Dataset.from_arrays"):], case)
        self.assertFalse(os.path.exists(self.path("x.pt")))

    def test_a_task_whose_bounds_do_not_hold_is_refused_as_the_cli_refuses_its_file(self):
        for states, names in (([("x", 1.0, 0.0)], "bounds [1, 0]"), ([("x", 0.0, float("nan"))], "bounds [0, nan]"),
                              ([("x", 0, 1), ("x", 0, 2)], "two state variables are named 'x'")):
            with self.assertRaisesRegex(ValueError, re.escape(names)) as raised:
                gamerl.Task(states=states, actions=["a"], name="mine")
            with open(self.path("task.json"), "w") as f:
                f.write(json.dumps({"name": "mine", "state_variables": [{"name": n, "low": lo, "high": hi} for n, lo, hi in states],
                                    "actions": ["a"]}).replace("NaN", "1e999"))
            if "nan" not in names:  # JSON has no NaN: a file cannot say it
                message = cli_error("data", "import", "--task", self.path("task.json"), "--arrays", self.path("none.npz"), "--out", self.path("x.pt"))
                self.assertEqual(message, f"{self.path('task.json')}: {raised.exception}")
        with self.assertRaisesRegex(ValueError, "it names task 'mc3d' but is not that task"):
            gamerl.Task(states=[("x", -1, 1)], actions=["a"], name="mc3d")

    def test_bad_settings_raise_value_error_with_the_clis_message(self):
        data = gamerl.Dataset.load(self.target)
        with self.assertRaisesRegex(ValueError, r"^--threads must be in \[0, 1024\] \(0 = all cores\), got -1$"):
            gamerl.train_models(data, grid=SMALL_GRID, threads=-1)
        with self.assertRaisesRegex(ValueError, "learning_rates.*nan"):
            gamerl.train_models(data, grid={"learning_rates": [float("nan")]})
        with self.assertRaisesRegex(ValueError, "unknown key"):
            gamerl.train_models(data, grid={"hidden": [[4]]})
        with self.assertRaisesRegex(ValueError, "needs cross-validation"):
            gamerl.train_models(data, grid=SMALL_GRID, folds=0)
        models = gamerl.train_models(data, grid={**SMALL_GRID, "learning_rates": [0.01], "epochs": [2]}, folds=0, threads=1, progress=False)
        with self.assertRaisesRegex(ValueError, "both for 'mc3d'"):
            gamerl.MappingProblem(models, data)
        with self.assertRaisesRegex(ValueError, r"predict: states have shape \[3, 2\], expected \[B, 4\]"):
            models.predict(np.zeros((3, 2)))


    def test_a_count_or_seed_that_is_not_an_integer_is_refused_naming_it_before_any_work(self):
        data = gamerl.Dataset.load(self.target)
        for arguments, message in ((dict(threads=1.9), "train_models: threads must be an integer, got 1.9 (float)"),
                                   (dict(threads=2 ** 40), "train_models: threads must be <= 2147483647, got 1099511627776"),
                                   (dict(folds=2.7), "train_models: folds must be an integer, got 2.7"),
                                   (dict(folds=True), "train_models: folds must be an integer, got True"),
                                   (dict(seed=2 ** 64), "train_models: seed must be a non-negative integer below 2^64"),
                                   (dict(seed=-1), "train_models: seed must be a non-negative integer below 2^64"),
                                   (dict(seed=3.0), "train_models: seed must be a non-negative integer below 2^64"),
                                   (dict(progress="no"), "train_models: progress must be True or False")):
            with self.assertRaisesRegex((TypeError, ValueError), "^" + re.escape(message), msg=str(arguments)):
                gamerl.train_models(data, grid=SMALL_GRID, **arguments)
        models = gamerl.train_models(data, grid={**SMALL_GRID, "learning_rates": [0.01], "epochs": [2]}, folds=0, threads=1, progress=False)
        source = gamerl.collect(gamerl.make("mc2d", max_episode_steps=100), 2, seed=1)
        problem = gamerl.MappingProblem(models, source)
        for arguments, message in ((dict(fes=2.7), "evolve: fes must be an integer, got 2.7"),
                                   (dict(trials=True), "evolve: trials must be an integer, got True"),
                                   (dict(trials=2 ** 31), "evolve: trials must be <= 2147483647, got 2147483648"),
                                   (dict(seed=2 ** 64), "evolve: seed must be a non-negative integer below 2^64"),
                                   (dict(algorithm=5), "evolve: algorithm must be a str, got 5"),
                                   (dict(settings=[1]), "evolve: settings is a dict")):
            with self.assertRaisesRegex((TypeError, ValueError), "^" + re.escape(message), msg=str(arguments)):
                problem.evolve(**arguments)
        with self.assertRaisesRegex(TypeError, "^fitness: cached must be True or False"):
            problem.fitness(HAND_CODED, cached="yes")

    def test_a_search_whose_records_exceed_the_memory_is_refused_before_it_starts(self):
        data = gamerl.Dataset.load(self.target)
        models = gamerl.train_models(data, grid={**SMALL_GRID, "learning_rates": [0.01], "epochs": [2]}, folds=0, threads=1, progress=False)
        problem = gamerl.MappingProblem(models, gamerl.collect(gamerl.make("mc2d", max_episode_steps=100), 2, seed=1))
        with self.assertRaisesRegex(ValueError, r"^evolve: about \S+ GiB \(1000 trials' records with a trace value per FE, "
                                                r"4611686018427387904 FEs each\), more than this machine's .*; lower fes or trials$"):
            problem.evolve(fes=2 ** 62, trials=1000)
        message = cli_error("evolve", "--models", self.target, "--source", self.target, "--fes", str(2 ** 62), "--trials", "1000")
        self.assertTrue(message.startswith("evolve: about "), message)  # the CLI's refusal, in its words
        self.assertTrue(message.endswith("; lower --fes or --trials"), message)
        self.assertEqual(len(problem.evolve(fes=20, trials=1)["trials"]), 1)  # a search that fits runs


class DataImportFiles(Workspace):
    """`game data import` reads .npz files strictly and as data: each bad file one line, exit 2."""

    def test_every_malformed_archive_or_array_is_one_line_naming_it(self):
        with open(self.path("mc3d.json"), "w") as f:
            json.dump(MC3D.to_json(), f)
        good = dict(states=np.array([[-0.5, 0, -0.5, 0]] * 2), actions=np.array([0, 1]), next_states=np.array([[-0.5, 0, -0.5, 0]] * 2))
        np.savez_compressed(self.path("compressed.npz"), **good)
        saved(self.path("object.npz"), **{**good, "states": np.array([[{"x": 1}] * 4] * 2, dtype=object)})
        saved(self.path("fortran.npz"), **{**good, "states": np.asfortranarray(good["states"])})
        saved(self.path("unknown.npz"), **good, weights=np.zeros(2))
        saved(self.path("missing.npz"), states=good["states"], actions=good["actions"])
        saved(self.path("big.npz"), **{**good, "states": good["states"].astype(">f8")})
        with open(self.path("not.npz"), "w") as f:
            f.write("states,actions\n")
        truncated = self.path("truncated.npz")
        with open(saved(self.path("whole.npz"), **good), "rb") as f, open(truncated, "wb") as out:
            out.write(f.read()[:-40])
        expected = {"compressed.npz": "states.npy: a compressed entry (numpy.savez_compressed); write the arrays with numpy.savez",
                    "object.npz": "states.npy: dtype '|O' is refused: an object array is a pickle, and files are data, never unpickled",
                    "fortran.npz": "states.npy: the array is in Fortran order",
                    "unknown.npz": "unknown array 'weights' (known: states, actions, next_states, rewards, terminated)",
                    "missing.npz": "no array 'next_states'", "big.npz": "'states' has dtype '>f8', expected '<f4' or '<f8'",
                    "not.npz": "not a well-formed NumPy .npz archive", "truncated.npz": "not a well-formed NumPy .npz archive"}
        for name, what in expected.items():
            message = cli_error("data", "import", "--task", self.path("mc3d.json"), "--arrays", self.path(name), "--out", self.path("x.pt"))
            self.assertTrue(message.startswith(f"{self.path(name)}: {what}"), message)
        self.assertFalse(os.path.exists(self.path("x.pt")))
        cli_error("data", "import", "--task", self.path("mc3d.json"), "--arrays", self.path("whole.npz"), "--out", self.path("whole.npz"))


if __name__ == "__main__":
    unittest.main()
