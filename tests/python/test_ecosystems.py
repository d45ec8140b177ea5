"""gamerl's envs against the ecosystems' own checkers, unmodified: Gymnasium 1.3.0's check_env,
wrappers and vector envs, PettingZoo 1.26.1's api_test, seed_test, render_test and its parallel
tests; pickling and copying; and the same envs on gamerl's own bases where neither is importable.

Gymnasium and PettingZoo are used where installed, else from ../shared/realclients beside the
repository (their released sources); the tests that need them skip, naming both places, where
neither is there. Run by ctest as /usr/bin/python3 -m unittest test_ecosystems.<Class>."""
import contextlib
import copy
import io
import json
import os
import pickle
import subprocess
import sys
import textwrap
import unittest
import warnings

import numpy as np

from real_clients import NO_GYMNASIUM, NO_PETTINGZOO, gymnasium, pettingzoo  # before gamerl: its bases are whichever import

if gymnasium is not None:
    from gymnasium.utils.env_checker import check_env
if pettingzoo is not None:
    from pettingzoo.test import api_test, parallel_api_test, render_test, seed_test
    from pettingzoo.test.seed_test import parallel_seed_test

import gamerl  # noqa: E402

KEEPAWAY = ("keepaway-3v2", "keepaway-4v3")


@contextlib.contextmanager
def no_warnings(test):
    """Fails `test` on any warning raised inside (Gymnasium's logger warns through `warnings`)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        yield
    test.assertEqual([str(w.message) for w in caught], [])


def mc_trajectory(env, seed, steps, action_seed):
    """Observations, rewards and ends of `steps` random steps (resetting at each end)."""
    env.action_space.seed(action_seed)
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for _ in range(steps):
        obs, reward, terminated, truncated, _ = env.step(env.action_space.sample())
        out.append(np.append(obs, [reward, terminated, truncated]))
        if terminated or truncated:
            out.append(env.reset()[0])
    return out


def aec_transcript(env, seed, decisions=None):
    """Everything the AEC protocol shows over one episode of seeded random decisions: each step's
    agent, last(), and the keys and values of rewards, terminations, truncations, infos."""
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    out = []
    for agent in env.agent_iter():
        obs, reward, terminated, truncated, info = env.last()
        out.append([agent, obs.tolist(), reward, terminated, truncated, info])
        env.step(None if terminated or truncated else int(rng.integers(env.action_space(agent).n)))
        out.append([dict(env.rewards), dict(env.terminations), dict(env.truncations), {a: dict(i) for a, i in env.infos.items()}])
    return out


@unittest.skipIf(gymnasium is None, NO_GYMNASIUM)
class GymnasiumChecker(unittest.TestCase):
    def test_check_env_passes_on_mc2d_and_mc3d_without_a_warning(self):
        for name in ("mc2d", "mc3d"):
            env = gamerl.make(name)
            self.assertIsInstance(env, gymnasium.Env)
            self.assertIsInstance(env.observation_space, gymnasium.spaces.Box)
            self.assertIsInstance(env.action_space, gymnasium.spaces.Discrete)
            with no_warnings(self):
                check_env(env)
                check_env(gymnasium.make(gamerl.GYMNASIUM_IDS[name]).unwrapped)
        # The generic MDP env, what make gives an MDP family without a class of its own: the
        # checker passes it, warning only that an env made outside gymnasium.make has no spec
        # to remake its render modes from.
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            check_env(gamerl.MdpEnv("mc3d"))
        self.assertEqual([w for w in caught if "not having a spec" not in str(w.message)], [])

    def test_gymnasium_make_gives_the_env_gamerl_make_gives(self):
        made = gymnasium.make("gamerl/MountainCar3D-v0", max_episode_steps=300)
        self.assertEqual(made.spec.max_episode_steps, 300)
        ours = gymnasium.wrappers.TimeLimit(gamerl.make("mc3d"), 300)
        for a, b in zip(mc_trajectory(made, 5, 700, 1), mc_trajectory(ours, 5, 700, 1)):
            np.testing.assert_array_equal(a, b)
        self.assertEqual(gamerl.make("mc3d").spec.id, "gamerl/MountainCar3D-v0")

    def test_reset_seeds_gymnasiums_np_random_and_the_episode_as_the_cli(self):
        env = gamerl.make("mc2d")
        obs, _ = env.reset(seed=7)
        self.assertEqual(env.np_random_seed, 7)
        expected, _ = gymnasium.utils.seeding.np_random(7)
        self.assertEqual(env.np_random.bit_generator.state, expected.bit_generator.state)
        again = gamerl.make("mc2d")
        np.testing.assert_array_equal(again.reset(seed=7)[0], obs)

    def test_the_wrappers_run_1000_random_steps_and_see_the_envs_episodes(self):
        raw = gamerl.make("mc3d")
        counted = gymnasium.wrappers.RecordEpisodeStatistics(gymnasium.wrappers.TimeLimit(gamerl.make("mc3d"), 90))
        normalised = gymnasium.wrappers.FlattenObservation(gymnasium.wrappers.NormalizeObservation(gamerl.make("mc3d")))
        counted.action_space.seed(3)
        seen = [raw.reset(seed=2)[0]]
        np.testing.assert_array_equal(counted.reset(seed=2)[0], seen[0])
        normalised.reset(seed=2)
        lengths, steps = [], 0
        for _ in range(1000):
            action = counted.action_space.sample()
            obs, _, terminated, truncated, info = counted.step(action)
            expected = raw.step(action)[0]
            np.testing.assert_array_equal(obs, expected)
            scaled = normalised.step(action)[0]
            self.assertEqual(scaled.shape, (4,))
            self.assertTrue(np.all(np.isfinite(scaled)))
            seen.append(expected)
            steps += 1
            if terminated or truncated:
                self.assertTrue(truncated)
                lengths.append(info["episode"]["l"])
                seen.append(raw.reset()[0])
                np.testing.assert_array_equal(counted.reset()[0], seen[-1])
                normalised.reset()
        self.assertEqual(lengths, [90] * 11)  # random MC3D never reaches the goal in 90 steps
        running_mean = normalised.env.obs_rms.mean  # NormalizeObservation saw the env's own observations
        np.testing.assert_allclose(running_mean, np.mean(np.array(seen)[:1001], axis=0)[:4], atol=5e-3)

    def test_sync_and_async_vector_envs_run_1000_random_steps_alike(self):
        def run(vector):
            envs = vector([lambda limit=limit: gymnasium.wrappers.TimeLimit(gamerl.make("mc3d"), limit) for limit in (120, 120, 70)])
            envs.action_space.seed(4)
            obs, _ = envs.reset(seed=11)
            out, ends = [obs], 0
            for _ in range(1000):
                obs, rewards, terminated, truncated, _ = envs.step(envs.action_space.sample())
                out.append(obs)
                ends += int(np.sum(terminated | truncated))
            envs.close()
            return np.array(out), ends

        sync, sync_ends = run(gymnasium.vector.SyncVectorEnv)
        asynchronous, async_ends = run(gymnasium.vector.AsyncVectorEnv)
        np.testing.assert_array_equal(sync, asynchronous)
        self.assertEqual(sync_ends, async_ends)
        self.assertEqual(sync_ends, 8 + 8 + 14)  # episodes of 120 and 70 steps, each followed by its autoreset step
        alone = gamerl.make("mc3d")
        alone.reset(seed=11)
        np.testing.assert_array_equal(sync[0, 0], alone.reset(seed=11)[0])


@unittest.skipIf(pettingzoo is None, NO_PETTINGZOO)
class PettingZooChecker(unittest.TestCase):
    def test_api_seed_and_render_tests_pass_on_3v2_and_4v3_without_a_warning(self):
        for name in KEEPAWAY:
            env = gamerl.make(name)
            self.assertIsInstance(env, pettingzoo.AECEnv)
            with no_warnings(self), contextlib.redirect_stdout(io.StringIO()) as printed:
                api_test(env, num_cycles=1000)
                seed_test(lambda: gamerl.make(name))
                render_test(lambda render_mode=None: gamerl.make(name, render_mode=render_mode))
            self.assertIn("Passed API test", printed.getvalue())
            self.assertRegex(printed.getvalue(), rf"{name}  \d+\.\d s  keeper_\d decides\n[.0-9T*o]{{25}}\n")  # human mode printed the field

    def test_the_generic_smdp_env_of_any_family_passes_them_and_plays_as_the_familys_own(self):
        # gamerl.SmdpEnv is what make gives an SMDP family without a class of its own; run on a
        # Keepaway task it must pass PettingZoo's tests and play the same episodes as KeepawayEnv
        # (its rewards in base steps where Keepaway's are in seconds).
        with no_warnings(self), contextlib.redirect_stdout(io.StringIO()) as printed:
            api_test(gamerl.SmdpEnv("keepaway-3v2"), num_cycles=1000)
            seed_test(lambda: gamerl.SmdpEnv("keepaway-3v2"))
            parallel_api_test(gamerl.smdp_env.as_parallel(gamerl.SmdpEnv("keepaway-3v2")), num_cycles=300)
        self.assertIn("Passed API test", printed.getvalue())
        generic, own = gamerl.SmdpEnv("keepaway-3v2"), gamerl.make("keepaway-3v2")
        self.assertEqual(generic.possible_agents, ["decider_0", "decider_1", "decider_2"])
        self.assertEqual(generic.fixed_policies(), ["handcoded", "random", "hold"])
        for seed in (1, 2):
            a, b = aec_transcript(generic, seed), aec_transcript(own, seed)
            self.assertEqual(len(a), len(b))
            for x, y in zip(a[::2], b[::2]):  # each agent's last(): the same observation and ends, the reward x 10
                self.assertEqual(x[0].split("_")[1], y[0].split("_")[1])
                self.assertEqual((x[1], x[3], x[4]), (y[1], y[3], y[4]))
                self.assertAlmostEqual(x[2], 10 * y[2], places=9)
        with self.assertRaisesRegex(ValueError, "render_mode must be None or one of"):
            gamerl.SmdpEnv("keepaway-3v2", render_mode="ansi")

    def test_the_turn_based_parallel_form_passes_the_parallel_tests(self):
        for name in KEEPAWAY:
            with no_warnings(self), contextlib.redirect_stdout(io.StringIO()):
                parallel_api_test(gamerl.parallel_env(name), num_cycles=1000)
                parallel_seed_test(lambda: gamerl.parallel_env(name))
        with self.assertRaisesRegex(AssertionError, "is_parallelizable"):  # every keeper acting each cycle is not Keepaway
            pettingzoo.utils.aec_to_parallel(gamerl.make("keepaway-3v2"))

    def test_a_dead_step_removes_the_agent_and_zeroes_the_rewards(self):
        env = gamerl.make("keepaway-3v2")
        env.play_episode(lambda obs: 0, seed=4)  # to the end: every keeper stepped with None
        env.reset(seed=4)
        while not (env.terminations[env.agent_selection] or env.truncations[env.agent_selection]):
            env.step(1)
        self.assertTrue(any(env.rewards.values()))
        first = env.agent_selection
        env.step(None)
        for entries in (env.rewards, env.terminations, env.truncations, env.infos, env._cumulative_rewards):
            self.assertEqual(sorted(entries), sorted(env.agents))
        self.assertNotIn(first, env.agents)
        self.assertEqual(set(env.rewards.values()), {0})
        with self.assertRaisesRegex(ValueError, "only valid action is None"):
            env.step(0)

    def test_at_the_end_each_keeper_observes_the_final_field_from_its_own_view(self):
        # "full" perception: the expected variables are worked out from the true positions below
        # (with the default perception each keeper's view is its own world model).
        env = gamerl.make("keepaway-4v3-full")
        env.reset(seed=9)
        stale = {}
        while not env.terminations[env.agent_selection] and not env.truncations[env.agent_selection]:
            stale[env.agent_selection] = env.last()[0]
            env.step(2)
        positions, _ = env._task.snapshot()
        centre = np.array([env._task.field_size / 2] * 2)
        keepers = positions[:4]
        for k, agent in enumerate(env.possible_agents):
            final = env.observe(agent)
            self.assertTrue(env.observation_space(agent).contains(final))
            self.assertAlmostEqual(final[0], np.linalg.norm(keepers[k] - centre), places=9)  # dist(K1, C) is its own
            nearest = min(np.linalg.norm(keepers[k] - keepers[j]) for j in range(4) if j != k)
            self.assertAlmostEqual(final[1], nearest, places=9)  # dist(K1, K2): its nearest teammate
            if agent in stale:
                self.assertFalse(np.array_equal(final, stale[agent]), agent)
        for agent in env.possible_agents:  # what the protocol's dead steps show
            obs = env.last()[0]
            np.testing.assert_array_equal(obs, env.observe(env.agent_selection))
            env.step(None)
        self.assertEqual(env.agents, [])


class Pickling(unittest.TestCase):
    """Copies by constructor arguments and state go on as the original does (either base)."""

    def test_a_mountain_car_copied_mid_episode_goes_on_as_the_original(self):
        for copier in (lambda e: pickle.loads(pickle.dumps(e)), copy.deepcopy):
            env = gamerl.make("mc2d", max_episode_steps=60)
            env.reset(seed=3)
            env.step_many(np.random.default_rng(1).integers(3, size=100), autoreset=True)  # into the second episode
            for a in (0, 2, 1, 2):
                env.step(a)
            twin = copier(env)
            self.assertEqual(twin._arguments, {"name": "mc2d", "max_episode_steps": 60})
            actions = np.random.default_rng(2).integers(3, size=200)
            np.testing.assert_array_equal(env.step_many(actions, autoreset=True)[0], twin.step_many(actions, autoreset=True)[0])
            np.testing.assert_array_equal(env.reset()[0], twin.reset()[0])  # the seed sequence goes on alike
            self.assertEqual(env.np_random.bit_generator.state, twin.np_random.bit_generator.state)
            self.assertEqual(env.spec, twin.spec)

    def test_an_ended_episode_copies_as_ended_and_a_fresh_env_as_fresh(self):
        env = gamerl.make("mc2d", max_episode_steps=5)
        fresh = pickle.loads(pickle.dumps(env))
        with self.assertRaisesRegex(RuntimeError, "before reset"):
            fresh.step(0)
        env.reset(seed=1)
        env.step_many([1] * 5)
        ended = copy.deepcopy(env)
        with self.assertRaisesRegex(RuntimeError, "ended"):
            ended.step(0)
        env.reset(options={"start": [-0.3, 0.02]})  # an episode from a given state copies from it
        env.step(2)
        np.testing.assert_array_equal(copy.deepcopy(env).step(0)[0], env.step(0)[0])

    def test_a_keepaway_env_copied_mid_episode_goes_on_as_the_original(self):
        for copier in (lambda e: pickle.loads(pickle.dumps(e)), copy.deepcopy):
            env = gamerl.make("keepaway-4v3", max_episode_seconds=60.0)
            env.play_episode(lambda obs: 1, seed=6)
            env.reset()
            for _ in range(3):
                env.step(2)
            twin = copier(env)
            self.assertEqual(aec_transcript_from_here(env), aec_transcript_from_here(twin))
            env.reset()
            twin.reset()
            self.assertEqual(env.cycle, twin.cycle)
            np.testing.assert_array_equal(env.observe(env.agent_selection), twin.observe(twin.agent_selection))

    @unittest.skipIf(gymnasium is None, NO_GYMNASIUM)
    def test_a_wrapped_env_from_gymnasium_make_pickles(self):
        env = gymnasium.make("gamerl/MountainCar3D-v0", max_episode_steps=50)
        env.reset(seed=2)
        env.step(3)
        twin = pickle.loads(pickle.dumps(env))
        for a in [1, 2, 3, 4] * 10:
            self.assertEqual([np.asarray(x).tolist() for x in env.step(a)[:4]], [np.asarray(x).tolist() for x in twin.step(a)[:4]])


def aec_transcript_from_here(env):
    rng = np.random.default_rng(0)
    out = []
    for agent in env.agent_iter():
        obs, reward, terminated, truncated, _ = env.last()
        out.append([agent, obs.tolist(), reward, terminated, truncated, sorted(env.rewards.items())])
        env.step(None if terminated or truncated else int(rng.integers(4)))
    return out


class OwnBases(unittest.TestCase):
    """Where neither Gymnasium nor PettingZoo imports, the same classes stand on gamerl's own
    bases and behave the same: compared with this process's run (on whichever bases it has)."""

    CHILD = """
        import json, sys
        sys.modules["gymnasium"] = None  # import gymnasium / pettingzoo raise ImportError
        sys.modules["pettingzoo"] = None
        import numpy as np, gamerl
        from gamerl import own_aec, own_env, spaces
        sys.path.insert(0, {tests!r})
        from test_ecosystems import aec_transcript, mc_trajectory
        mc, keepaway = gamerl.make("mc3d"), gamerl.make("keepaway-4v3")
        assert isinstance(mc, own_env.Env) and isinstance(keepaway, own_aec.AECEnv), (type(mc).__mro__, type(keepaway).__mro__)
        assert isinstance(mc.action_space, spaces.Discrete) and isinstance(keepaway.observation_space("keeper_0"), spaces.Box)
        mc.reset(seed=5)
        print(json.dumps({{"mc": [o.tolist() for o in mc_trajectory(gamerl.make("mc3d"), 5, 300, 2)],
                          "keepaway": aec_transcript(keepaway, 8),
                          "np_random": mc.np_random.bit_generator.state["state"]["state"],
                          "sample": int(mc.action_space.sample())}}))
    """

    def test_the_envs_on_gamerls_own_bases_behave_as_on_gymnasium_and_pettingzoo(self):
        run = subprocess.run([sys.executable, "-c", textwrap.dedent(self.CHILD.format(tests=os.path.dirname(os.path.abspath(__file__))))],
                             capture_output=True, text=True, timeout=120)
        self.assertEqual(run.returncode, 0, run.stderr[-3000:])
        child = json.loads(run.stdout)
        self.assertEqual(child["mc"], [o.tolist() for o in mc_trajectory(gamerl.make("mc3d"), 5, 300, 2)])
        self.assertEqual(child["keepaway"], aec_transcript(gamerl.make("keepaway-4v3"), 8))
        mc = gamerl.make("mc3d")
        mc.reset(seed=5)
        self.assertEqual(child["np_random"], mc.np_random.bit_generator.state["state"]["state"])  # Gymnasium's seeding, either way
        self.assertIn(child["sample"], range(5))


if __name__ == "__main__":
    unittest.main()
