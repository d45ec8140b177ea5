#!/usr/bin/env python3
"""Report of experiments/keepaway_figures.sh: a Markdown table of episode seconds per policy
and task, and learning curves (mean episode seconds over 0.5 simulated hours, against
simulated hours) for keepers with their own and with shared weights, beside random and
hand-coded keepers.

  experiments/keepaway_report.py results/keepaway     -> report.md, learning_curve.png
"""
import csv
import glob
import json
import os
import sys

PUBLISHED_3V2_20X20 = {"random": 5.5, "hold": 4.8, "handcoded": 9.6}  # Stone et al., recalled (ANCHORS)


def load(path):
    with open(path) as f:
        return json.load(f)


def binned_curve(path, width=0.5):
    bins = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            b = int(float(row["sim_hours"]) / width)
            bins.setdefault(b, []).append(float(row["seconds"]))
    xs = sorted(bins)[:-1]  # the last bin is cut off by the end of training
    return [(b + 1) * width for b in xs], [sum(bins[b]) / len(bins[b]) for b in xs]


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    lines = ["# Keepaway on Box2D", "", "## Episode seconds of the fixed policies (1000 episodes, seed 1)", "",
             "| task | random | always hold | hand-coded | speed (x real time, hand-coded) |", "|---|---|---|---|---|"]
    fixed = {}
    for env in ("keepaway-3v2", "keepaway-3v2-20x20", "keepaway-4v3"):
        row = []
        for policy in ("random", "hold", "handcoded"):
            path = os.path.join(out, f"rollout_{env}_{policy}.json")
            if not os.path.exists(path):
                row.append("-")
                continue
            r = load(path)
            fixed[(env, policy)] = r["mean_seconds"]
            row.append(f"{r['mean_seconds']:.2f} ± {r['stderr_seconds']:.3f} (median {r['median_seconds']:.1f})")
        speed = fixed and load(os.path.join(out, f"rollout_{env}_handcoded.json"))["sim_seconds_per_wall_second"]
        lines.append(f"| {env} | " + " | ".join(row) + f" | {speed:.0f} |")
    lines += ["", "Published 3v2 on 20 x 20 m (recalled, ANCHORS): random about 5.5 s, always hold 4.8 s, hand-coded 9.6 s.", ""]

    lines += ["## Learned keepers, 3v2 on 25 x 25 m", "",
              "| weights | seed | sim hours | episodes | mean of last 100 while learning (s) | greedy, 1000 episodes (s) |",
              "|---|---|---|---|---|---|"]
    curves = {}
    for weights in ("shared", "independent"):
        for path in sorted(glob.glob(os.path.join(out, f"train_{weights}_*.json"))):
            seed = path.rsplit("_", 1)[1].split(".")[0]
            t = load(path)
            g = load(os.path.join(out, f"rollout_keepaway-3v2_learned_{weights}_{seed}.json"))
            lines.append(f"| {weights} | {seed} | {t['sim_hours']:.1f} | {t['episodes']} | {t['mean_seconds_last_100']:.2f} | "
                         f"{g['mean_seconds']:.2f} ± {g['stderr_seconds']:.2f} |")
            curves.setdefault(weights, []).append(binned_curve(os.path.join(out, f"curve_{weights}_{seed}.csv")))
    lines.append("")

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        plt = None
    if plt and curves:
        fig, ax = plt.subplots(figsize=(7, 4.5))
        colours = {"shared": "#1565c0", "independent": "#ef6c00"}
        for weights, runs in curves.items():
            for i, (xs, ys) in enumerate(runs):
                ax.plot(xs, ys, color=colours[weights], alpha=0.8, lw=1.2, label=f"Sarsa, {weights} weights" if i == 0 else None)
        for policy, style in (("handcoded", "--"), ("random", ":")):
            if ("keepaway-3v2", policy) in fixed:
                ax.axhline(fixed[("keepaway-3v2", policy)], color="black", ls=style, lw=1, label=f"{policy} keepers")
        ax.set_xlabel("simulated hours of training")
        ax.set_ylabel("mean episode length (s), 0.5 h bins")
        ax.set_title("3v2 Keepaway, 25 x 25 m: Sarsa keepers learning (one curve per seed)")
        ax.legend(loc="upper left")
        ax.grid(alpha=0.3)
        fig.tight_layout()
        tmp = os.path.join(out, ".learning_curve.png.tmp")
        fig.savefig(tmp, dpi=110, format="png")
        os.replace(tmp, os.path.join(out, "learning_curve.png"))
        lines += ["![learning curve](learning_curve.png)", ""]

    tmp = os.path.join(out, ".report.md.tmp")
    with open(tmp, "w") as f:
        f.write("\n".join(lines))
    os.replace(tmp, os.path.join(out, "report.md"))
    print(os.path.join(out, "report.md"))


if __name__ == "__main__":
    main()
