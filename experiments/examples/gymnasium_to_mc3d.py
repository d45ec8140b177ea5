#!/usr/bin/env python3
"""GAME on a task no one here wrote: Gymnasium's own MountainCar-v0 as the source, gamerl's
Mountain Car 3D as the target. The source's transitions are collected from the Gymnasium env
(random actions; its variables' bounds from its observation space), the target's from
gamerl.make("mc3d"), the target's transition networks trained (the grid search of `game models
train`, on a smaller grid), and GAME searches the intertask mapping; the best one is printed by
name beside the hand-coded one (x -> x, y -> x, West -> Left, ...), with both fitnesses.

  PYTHONPATH=build /usr/bin/python3 experiments/examples/gymnasium_to_mc3d.py [--threads 2] [--seed 1]
  (needs gymnasium: pip install gymnasium; in the development setup, ../shared/realclients on PYTHONPATH)
"""
import argparse
import sys
import time

import gamerl

# The networks' grid: 16 of the authors' 180 settings, so the example runs in well under a minute.
GRID = {"hidden_layers": [[10], [20]], "activations": ["tanh", "relu"], "learning_rates": [0.01, 0.1], "epochs": [10, 30]}
HAND_CODED = {"state": {"x": "x", "x_dot": "x_dot", "y": "x", "y_dot": "x_dot"},
              "action": {"Neutral": "Neutral", "West": "Left", "East": "Right", "South": "Left", "North": "Right"}}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--source-episodes", type=int, default=100, help="MountainCar-v0 episodes (200 steps each)")
    parser.add_argument("--target-episodes", type=int, default=50, help="mc3d episodes (up to 5000 steps each), the paper's D_target")
    parser.add_argument("--threads", type=int, default=2, help="training threads (0 = all cores)")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    try:
        import gymnasium
    except ImportError:
        sys.exit("gymnasium_to_mc3d: error: needs gymnasium (pip install gymnasium)")

    started = time.perf_counter()
    env = gymnasium.make("MountainCar-v0")
    space = env.observation_space
    source_task = gamerl.Task(states=list(zip(["x", "x_dot"], space.low.tolist(), space.high.tolist())), actions=["Left", "Neutral", "Right"],
                              name="MountainCar-v0")
    source = gamerl.collect(env, args.source_episodes, seed=args.seed, task=source_task)
    target = gamerl.collect(gamerl.make("mc3d"), args.target_episodes, seed=args.seed)
    collected = time.perf_counter()
    print(f"source: Gymnasium's MountainCar-v0, {source.episodes} random episodes, {len(source)} tuples, bounds {space}")
    print(f"target: gamerl's mc3d, {target.episodes} random episodes, {len(target)} tuples ({collected - started:.1f} s)")

    models = gamerl.train_models(target, grid=GRID, threads=args.threads, seed=args.seed, progress=False)
    trained = time.perf_counter()
    settings = len(GRID["hidden_layers"]) * len(GRID["activations"]) * len(GRID["learning_rates"]) * len(GRID["epochs"])
    print(f"networks: {len(models.report['networks'])} trained by 5-fold grid search over {settings} settings ({trained - collected:.1f} s)")

    problem = gamerl.MappingProblem(models, source)
    result = problem.evolve("game", {"population": 10}, fes=240, trials=10, seed=args.seed)  # the paper's Mountain Car settings
    best = result["best"]
    hand_coded = ",".join(HAND_CODED["state"][v] for v in ("x", "x_dot", "y", "y_dot")) + "|" + ",".join(
        HAND_CODED["action"][a] for a in target.task.actions)
    print(f"GAME: {len(result['trials'])} trials of 240 FEs ({time.perf_counter() - trained:.1f} s); best from trial {best['trial']}\n")

    rows = [(v, best["names"]["state"][v], HAND_CODED["state"][v]) for v in target.task.variable_names]
    rows += [(a, best["names"]["action"][a], HAND_CODED["action"][a]) for a in target.task.actions]
    print(f"{'target':10} {'GAME best':12} {'hand-coded':12}")
    for name, found, hand in rows:
        print(f"{name:10} {found:12} {hand:12}{'' if found == hand else '  <- differs'}")
    print(f"{'fitness':10} {best['fitness']:<12.7f} {problem.fitness(hand_coded):<12.7f}")
    print(f"\n{time.perf_counter() - started:.1f} s in all")


if __name__ == "__main__":
    main()
