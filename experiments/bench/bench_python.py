#!/usr/bin/env python3
"""The gamerl Python package's speed, one process (issue 16's figures; a benchmark, not a test):
  - MC3D steps per second from a Python loop of env.step(), and from one step_many() call;
  - Keepaway 3v2 decisions per second and simulated seconds per wall second from Python, with
    the CLI's random keepers driving the AEC loop;
  - the uncached fitness called from Python against the same call timed inside C++.

  PYTHONPATH=build /usr/bin/python3 experiments/bench/bench_python.py [--game build/game] [--work DIR]
Goals: step_many >= 1,000,000 steps/s; Keepaway >= 5000x real time; fitness overhead < 5%.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

import gamerl

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from script_files import write_text  # noqa: E402  (the scripts' file rules)


def timed(fn, min_seconds=1.0):
    """(calls, seconds) for as many calls of fn as fit in min_seconds."""
    calls, start = 0, time.perf_counter()
    while True:
        fn()
        calls += 1
        took = time.perf_counter() - start
        if took >= min_seconds:
            return calls, took


def mountain_car():
    env = gamerl.make("mc3d")
    env.reset(seed=1)
    actions = np.random.default_rng(1).integers(5, size=1_000_000)
    start = time.perf_counter()
    for a in actions[:200_000].tolist():
        _, _, terminated, truncated, _ = env.step(a)
        if terminated or truncated:
            env.reset()
    loop = 200_000 / (time.perf_counter() - start)
    env.reset(seed=1)
    start = time.perf_counter()
    obs, _, _, _ = env.step_many(actions, autoreset=True)
    batched = len(obs) / (time.perf_counter() - start)
    return {"mc3d_steps_per_second_loop": loop, "mc3d_steps_per_second_step_many": batched}


def keepaway(episodes=2000):
    env = gamerl.make("keepaway-3v2")
    policy = env.fixed_policy("random", gamerl.derive_seed(1, gamerl.AGENT_STREAM))
    decisions, simulated = 0, 0.0
    start = time.perf_counter()
    for e in range(episodes):
        decisions += env.play_episode(policy, seed=gamerl.derive_seed(1, gamerl.EPISODE_STREAM, e))
        simulated += env.seconds
    wall = time.perf_counter() - start
    return {"keepaway_3v2_decisions_per_second": decisions / wall, "keepaway_3v2_x_real_time": simulated / wall}


def fitness(game, work):
    source, target, models, grid = (os.path.join(work, f) for f in ("source.pt", "target.pt", "models.pt", "grid.json"))
    if not os.path.exists(models):
        # 20 networks 4-20-1, as the paper's MC3D bank
        write_text(grid, json.dumps({"hidden_layers": [[20]], "activations": ["tanh"], "learning_rates": [0.01], "epochs": [10], "refit_restarts": 1}))
        for args in (["data", "collect", "--env", "mc2d", "--episodes", "100", "--train", "--seed", "1", "--out", source],
                     ["data", "collect", "--env", "mc3d", "--episodes", "50", "--random", "--seed", "1", "--out", target],
                     ["models", "train", "--data", target, "--out", models, "--grid", grid, "--folds", "0"]):
            subprocess.run([game, *args], check=True, capture_output=True)
    problem = gamerl.load_mapping_problem(models, source)
    mapping = "x,x_dot,x,x_dot|Neutral,Left,Right,Left,Right"
    inside = min(problem._problem.seconds_per_fitness(mapping, 20) for _ in range(3))
    calls, took = timed(lambda: problem.fitness(mapping, cached=False))
    outside = took / calls
    return {"source_tuples": int(len(problem.source_array("actions"))), "fitness_ms_from_cpp": 1e3 * inside,
            "fitness_ms_from_python": 1e3 * outside, "python_overhead_percent": 100 * (outside / inside - 1)}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--game", default="build/game")
    parser.add_argument("--work", default=None, help="folder for the fitness files (default: a temporary one)")
    args = parser.parse_args()
    results = {}
    results.update(mountain_car())
    results.update(keepaway())
    with tempfile.TemporaryDirectory() as tmp:
        work = args.work or tmp
        os.makedirs(work, exist_ok=True)
        results.update(fitness(args.game, work))
    print(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
