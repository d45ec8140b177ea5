#!/usr/bin/env python3
"""What scale costs (issue 30; a benchmark, not a test): how each stage of a Keepaway experiment
grows with the task, measured on this machine, and the paper-size run of each task projected to
K ranks from the measured serial fraction.

  /usr/bin/python3 experiments/bench/scaling.py [--game build/game] [--out results/scaling]
      [--pairs 3v2:4v3,4v3:5v4,5v4:7v6] [--paper experiments/keepaway.json] [--threads N]
      [--ranks 1,2,4,8,16,32,64] [--resume]

For each pair SOURCE:TARGET it runs `game experiment keepaway` end to end (report included) at a
reduced size (REDUCED below: every stage runs, each on a fraction of its paper-size work) in
OUT/SOURCE-to-TARGET/, then reads the run's timings.json, search files and dataset counts. Each
stage's seconds are priced per unit of the work that drives it, and that price times the paper
config's work is the paper-size projection:

  datasets (source)  simulated source hours            (the source agent learns, then records)
  datasets (target)  target episodes
  models             D_target tuples an action (up to the grid's cap) x sum over the grid of
                     epochs x (folds + restarts) x weights
  search             trials x FEs x D_source tuples (an FE pushes D_source through the
                     networks, which the reduced grid picks from the paper grid's architectures)
  (D_source grows with the source hours, D_target with the target episodes, at the tuples per
  hour and per episode measured)
  transfer           trials x simulated hours cap (the agents are the same at both sizes)
  agents, summary, report  fixed

The projection to K ranks (each with the threads measured here) is Amdahl's: the root-only
stages (D_source, summary, report) stay, every other stage divides by K until it has fewer jobs
(target episodes, the grid's fits, trials) than threads (D_target's joining and saving on the
root, a fraction of a second, counted with its episodes). Writes OUT/scaling.json, .csv, .md and .png; an existing
pair's run folder is resumed with --resume (its finished stages are not timed again, so give a
fresh OUT for timings).
"""
import argparse
import copy
import csv
import io
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
import report_common  # noqa: E402  (matplotlib on Agg, atomic figure writes)
import script_files  # noqa: E402  (the scripts' file rules)

# Every stage at a fraction of the paper's work (a few minutes a pair on 2 cores), large enough
# that each stage's seconds are not start-up costs.
REDUCED = {
    "source_hours": 1,
    "target_episodes": 300,
    "folds": 2,
    # The paper grid's every architecture (so the search prices the networks it picks from), at
    # one activation, rate and epoch count.
    "grid": {"hidden_layers": [[20], [40], [60], [20, 20], [40, 40], [60, 60]], "activations": ["tanh"], "learning_rates": [0.01],
             "epochs": [10], "refit_restarts": 1},
    "search_trials": 4,
    "search_fes": 400,
    "searchers": {"game": {"population": 40, "crossover_rate": 0.8, "mutation_rate": 0.04, "crossover": "fusion", "tournament": 4, "elite": 2},
                  "rmhc": {}, "exact-actions": {"search": "rmhc", "fes": 133}, "map-elites": {}},
    "transfer_trials": 4,
    "threshold_window": 100,
    "max_hours": 2,
    "curve_step_hours": 0.25,
}
STAGES = ["datasets (source)", "datasets (target)", "models", "search", "agents", "transfer", "summary", "report"]
# D_target's episodes go over the ranks (one job each; the root only joins and saves them).
ROOT_ONLY = {"datasets (source)", "summary", "report"}
DEFAULT_REFIT_RESTARTS, DEFAULT_MAX_TUPLES_PER_ACTION = 3, 10000  # models/grid.h's defaults, for a grid that does not name them


def fail(message):
    print(f"scaling.py: error: {message}", file=sys.stderr)
    sys.exit(2)


def game_json(game, *args):
    done = subprocess.run([game, *args], capture_output=True, text=True)
    if done.returncode != 0:
        fail(f"{game} {' '.join(args)} exited {done.returncode}: {done.stderr.strip().splitlines()[-1:] or ''}")
    return json.loads(done.stdout)


def task_name(players, perception):
    return f"keepaway-{players}" + (f"-{perception}" if perception else "")


def network_weights(hidden, inputs):
    widths = [inputs, *hidden, 1]
    return sum((a + 1) * b for a, b in zip(widths, widths[1:]))


def grid_work(config, inputs):
    """Weight updates of the grid's cross-validation and refits, per training tuple."""
    grid = config["grid"]
    restarts = grid.get("refit_restarts", DEFAULT_REFIT_RESTARTS)
    per_setting = sum(network_weights(h, inputs) for h in grid["hidden_layers"]) * len(grid["activations"]) * len(grid["learning_rates"])
    return per_setting * sum(grid["epochs"]) * (config["folds"] + restarts)


def search_fes(config):
    """Trials x FEs over the config's searchers (a searcher's own "fes" replaces search_fes)."""
    return sum(config["search_trials"] * s.get("fes", config["search_fes"]) for s in config["searchers"].values())


def work_units(config, inputs, target_tuples_per_action, source_tuples):
    """Each stage's driving work (module docstring); the same units for the reduced and the paper
    config. The grid trains on at most max_tuples_per_action tuples of each action."""
    cap = config["grid"].get("max_tuples_per_action", DEFAULT_MAX_TUPLES_PER_ACTION)
    return {
        "datasets (source)": config["source_hours"],
        "datasets (target)": config["target_episodes"],
        "models": min(target_tuples_per_action, cap) * grid_work(config, inputs),
        "search": search_fes(config) * source_tuples,
        "agents": 1.0,
        "transfer": config["transfer_trials"] * config["max_hours"],
        "summary": 1.0,
        "report": 1.0,
    }


def parallel_jobs(config, agents, networks):
    """Jobs each stage spreads over the threads of all ranks (the grid's: networks x settings x folds)."""
    grid = config["grid"]
    settings = len(grid["hidden_layers"]) * len(grid["activations"]) * len(grid["learning_rates"]) * len(grid["epochs"])
    return {"datasets (target)": config["target_episodes"], "models": networks * settings * config["folds"],
            "search": config["search_trials"] * len(config["searchers"]), "agents": 1, "transfer": agents * config["transfer_trials"]}


def projected_seconds(stage_seconds, jobs, threads, ranks):
    """Wall seconds at `ranks` ranks of `threads` threads: root-only stages as measured, the others
    divided by the ranks until they run out of jobs."""
    total = 0.0
    for stage, seconds in stage_seconds.items():
        if stage in ROOT_ONLY:
            total += seconds
        else:
            n = jobs.get(stage, 1)
            total += seconds * math.ceil(n / (threads * ranks)) / math.ceil(n / threads)
    return total


def measure_pair(args, paper, source, target):
    folder = os.path.join(args.out, f"{source}-to-{target}")
    config = copy.deepcopy(paper)
    config.update(copy.deepcopy(REDUCED))
    perception = paper["target_env"].split("-")[-1] if paper["target_env"].count("-") >= 2 else ""
    config["source_env"], config["target_env"] = task_name(source, perception), task_name(target, perception)
    config_file = os.path.join(args.out, f"{source}-to-{target}.json")
    script_files.write_text(config_file, json.dumps(config, indent=1) + "\n")
    command = [args.game, "--threads", str(args.threads), "experiment", "keepaway", "--config", config_file, "--out", folder]
    command.append("--resume" if args.resume and os.path.exists(os.path.join(folder, "experiment.json")) else "--force")
    print(f"scaling.py: {source} -> {target}: {' '.join(command)}", file=sys.stderr, flush=True)
    if subprocess.run(command, stdout=subprocess.DEVNULL).returncode != 0:
        fail(f"the experiment {source} -> {target} failed (its run folder: {folder})")

    timings = script_files.read_json(os.path.join(folder, "timings.json"))
    info = game_json(args.game, "env", "info", "--env", config["target_env"])
    v, m = len(info["actions"]), len(info["state_variables"])
    seconds = {"datasets (source)": timings["dataset_seconds"]["source"], "datasets (target)": timings["dataset_seconds"]["target"]}
    for stage in ("models", "search", "agents", "transfer", "summary", "report"):
        seconds[stage] = timings["seconds"].get(stage, 0.0)
    fes = tuples = search_seconds = 0
    for name in config["searchers"]:
        for trial in script_files.read_json(os.path.join(folder, "search", f"{name}.json"))["trials"]:
            fes += trial["fes"]
            tuples += trial["network_tuples"]
            search_seconds += trial["seconds"]
    d_source = game_json(args.game, "data", "info", os.path.join(folder, "d_source.pt"))
    d_target = game_json(args.game, "data", "info", os.path.join(folder, "d_target.pt"))
    agents = len(os.listdir(os.path.join(folder, "transfer")))  # one folder of trials each

    # The datasets grow with the source hours and target episodes (tuples per hour and per episode
    # as measured here).
    per_action = d_target["tuples"] / v
    reduced_units = work_units(config, m, per_action, d_source["tuples"])
    paper_units = work_units(paper, m, per_action * paper["target_episodes"] / config["target_episodes"],
                             d_source["tuples"] * paper["source_hours"] / config["source_hours"])
    paper_seconds = {s: seconds[s] / reduced_units[s] * paper_units[s] if reduced_units[s] else 0.0 for s in STAGES}
    jobs = parallel_jobs(paper, agents, v * m)
    threads = timings["threads"]
    paper_total = sum(paper_seconds.values())
    return {
        "pair": f"{source} -> {target}", "source_task": config["source_env"], "target_task": config["target_env"],
        "networks": v * m, "target_actions": v, "target_variables": m, "threads": threads,
        "d_source_tuples": d_source["tuples"], "d_target_tuples": d_target["tuples"],
        # the run's own measure: the root's share, D_target's joining and saving included
        "reduced": {"seconds": seconds, "total": sum(seconds.values()), "serial_fraction": timings["serial_fraction"],
                    "fes": fes, "seconds_per_fe": search_seconds / fes if fes else None,
                    "network_tuples_per_second": tuples / search_seconds if search_seconds else None},
        "paper": {"seconds": paper_seconds, "total": paper_total,
                  "serial_fraction": sum(paper_seconds[s] for s in ROOT_ONLY) / paper_total,
                  "by_ranks": {str(k): projected_seconds(paper_seconds, jobs, threads, k) for k in args.ranks}},
        "run_folder": folder,
    }


def table_lines(rows, ranks):
    head = "| pair | networks v x m | D_source / D_target tuples | FE (ms) | " + " | ".join(STAGES) + " | total | serial fraction |"
    lines = ["Measured at the reduced size (seconds):", "", head, "|" + "---|" * (len(STAGES) + 6)]
    for r in rows:
        red = r["reduced"]
        fe = f"{1000 * red['seconds_per_fe']:.2f}" if red["seconds_per_fe"] else "-"
        lines.append(f"| {r['pair']} | {r['networks']} | {r['d_source_tuples']} / {r['d_target_tuples']} | {fe} | "
                     + " | ".join(f"{red['seconds'][s]:.1f}" for s in STAGES) + f" | {red['total']:.0f} | {red['serial_fraction']:.3f} |")
    lines += ["", "Projected to the paper-size config (hours; one process of the threads measured, then K ranks):", "",
              "| pair | " + " | ".join(STAGES) + " | serial fraction | " + " | ".join(f"K={k}" for k in ranks) + " |",
              "|" + "---|" * (len(STAGES) + 2 + len(ranks))]
    for r in rows:
        p = r["paper"]
        lines.append(f"| {r['pair']} | " + " | ".join(f"{p['seconds'][s] / 3600:.3g}" for s in STAGES) + f" | {p['serial_fraction']:.4f} | "
                     + " | ".join(f"{p['by_ranks'][str(k)] / 3600:.3g}" for k in ranks) + " |")
    return lines


def draw(rows, ranks, path):
    fig, (left, right) = report_common.plt.subplots(1, 2, figsize=(11, 4.2))
    x = [r["networks"] for r in rows]
    for stage in STAGES:
        left.plot(x, [max(r["reduced"]["seconds"][stage], 1e-3) for r in rows], marker="o", label=stage)
    left.set(xscale="log", yscale="log", xlabel="target networks v x m", ylabel="wall seconds (reduced size)",
             title="Each stage's cost against the task")
    left.set_xticks(x, [f"{r['pair']}\n{r['networks']}" for r in rows])
    left.minorticks_off()
    left.legend(fontsize=7)
    for r in rows:
        right.plot(ranks, [r["paper"]["by_ranks"][str(k)] / 3600 for k in ranks], marker="o", label=r["pair"])
    right.set(xscale="log", yscale="log", xlabel="ranks K", ylabel="projected hours (paper size)", title="The paper-size run on K ranks")
    right.legend(fontsize=8)
    report_common.save(fig, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--game", default="build/game")
    parser.add_argument("--out", default="results/scaling")
    parser.add_argument("--pairs", default="3v2:4v3,4v3:5v4,5v4:7v6")
    parser.add_argument("--paper", default=os.path.join(HERE, "..", "keepaway.json"), help="the paper-size config projected to")
    parser.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--ranks", default="1,2,4,8,16,32,64")
    parser.add_argument("--resume", action="store_true", help="resume pair folders already there instead of replacing them")
    args = parser.parse_args()
    try:
        pairs = [tuple(p.split(":")) for p in args.pairs.split(",")]
        if any(len(p) != 2 for p in pairs):
            raise ValueError
        args.ranks = [int(k) for k in args.ranks.split(",")]
        if any(k < 1 for k in args.ranks):
            raise ValueError
    except ValueError:
        fail(f"--pairs must be SOURCE:TARGET[,...] (got '{args.pairs}') and --ranks positive integers (got '{args.ranks}')")
    if not os.access(args.game, os.X_OK):
        fail(f"--game {args.game}: no such program (build it with tools/build)")
    if args.threads < 1:
        fail(f"--threads must be at least 1, got {args.threads}")
    paper = script_files.read_json(args.paper)
    os.makedirs(args.out, exist_ok=True)
    rows = [measure_pair(args, paper, s, t) for s, t in pairs]
    lines = table_lines(rows, args.ranks)
    script_files.write_text(os.path.join(args.out, "scaling.json"), json.dumps({"reduced_config": REDUCED, "rows": rows}, indent=1) + "\n")
    buffer = io.StringIO()
    writer = csv.writer(buffer)
    writer.writerow(["pair", "networks", "size", "stage", "seconds"])
    for r in rows:
        for size in ("reduced", "paper"):
            for stage in STAGES:
                writer.writerow([r["pair"], r["networks"], size, stage, f"{r[size]['seconds'][stage]:.6g}"])
    script_files.write_text(os.path.join(args.out, "scaling.csv"), buffer.getvalue())
    script_files.write_text(os.path.join(args.out, "scaling.md"), "\n".join(lines) + "\n")
    draw(rows, args.ranks, os.path.join(args.out, "scaling.png"))
    print("\n".join(lines))


if __name__ == "__main__":
    script_files.run("scaling.py", main)
