"""The Mountain Car experiment's report, from the files `game experiment mountain-car` writes.

usage: mountain_car_report.py OUT_DIR
Reads OUT/summary.json, OUT/search/*.json and OUT/transfer/*/trial-*.json; writes
OUT/report.md, OUT/figure1.png (best fitness vs FEs, mean over trials) and OUT/figure3.png
(learning curves: steps per episode, moving window of 10, mean over trials; right panel
shifted by the source agent's episodes). Statistics come from summary.json (computed in C++).
"""
import glob
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from table1_report import NAMES, table1_lines  # noqa: E402  (one Table I for both drivers)


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path + ".tmp.png", dpi=110)
    os.replace(path + ".tmp.png", path)
    plt.close(fig)


def moving_average(values, window=10):
    out, total = [], 0.0
    for i, v in enumerate(values):
        total += v
        if i >= window:
            total -= values[i - window]
        out.append(total / min(i + 1, window))
    return out


def mean_curve(curves):
    length = min(len(c) for c in curves)
    return [sum(c[i] for c in curves) / len(curves) for i in range(length)]


def main(out):
    summary = json.load(open(os.path.join(out, "summary.json")))
    searches = {a: json.load(open(os.path.join(out, "search", f"{a}.json"))) for a in ("game", "rmhc", "master")}

    fig, ax = plt.subplots(figsize=(7, 4))
    for algo in ("game", "rmhc"):
        ax.plot(range(1, 1 + len(mean_curve([t["trace"] for t in searches[algo]["trials"]]))),
                mean_curve([t["trace"] for t in searches[algo]["trials"]]), label=NAMES[algo])
    ax.axhline(summary["hand_coded_fitness"], color="gray", linestyle="--", label="hand-coded")
    ax.set(xlabel="fitness evaluations", ylabel="best fitness (mean over trials)", title="Figure 1: best fitness vs FEs")
    ax.legend()
    save(fig, os.path.join(out, "figure1.png"))

    offset = summary["source_episodes_offset"]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4), sharey=True)
    for row in summary["transfer"]:
        curves = [moving_average(json.load(open(f))["steps"]) for f in sorted(glob.glob(os.path.join(out, "transfer", row["agent"], "trial-*.json")))]
        curve = mean_curve(curves)
        axes[0].plot(range(1, len(curve) + 1), curve, label=row["agent"])
        shift = 0 if row["agent"] == "no-transfer" else offset
        axes[1].plot(range(1 + shift, len(curve) + 1 + shift), curve, label=row["agent"])
    threshold = summary["config"]["threshold_steps"]
    for ax, title in zip(axes, ("Figure 3: learning curves", f"shifted by the {offset} source episodes")):
        ax.axhline(threshold, color="gray", linestyle=":", label=f"threshold {threshold:g}")
        ax.set(xlabel="target episode", title=title, yscale="log")
    axes[0].set_ylabel("steps per episode (moving avg. of 10)")
    axes[0].legend()
    save(fig, os.path.join(out, "figure3.png"))

    cfg = summary["config"]
    lines = ["# Mountain Car: MC2D -> MC3D", "",
             f"Seed {cfg['seed']}; {cfg['source_episodes']} source episodes, {cfg['target_exploration_episodes']} target exploration "
             f"episodes; {cfg['search_trials']} search trials of {cfg['search_fes']} FEs; {cfg['transfer_trials']} transfer trials per agent; "
             f"threshold: mean steps over {cfg['threshold_window']} episodes <= {cfg['threshold_steps']:g}. Target agents use the paper's "
             "settings (alpha 0.75, lambda 0.99, gamma 1, epsilon 0.01, 8 tilings), not re-tuned.", "",
             "## Table I", ""]
    lines += table1_lines(searches, summary["hand_coded_fitness"])
    lines += ["## Mappings transferred", ""]
    for row in summary["transfer"]:
        if row["mapping"]:
            found = f", found by {', '.join(NAMES[a] for a in row['found_by'])}" if row["found_by"] else ""
            lines.append(f"- **{row['agent']}**: `{row['mapping']}`, offline fitness {row['offline_fitness']:.6f}{found}")
    lines += ["", "## Time to threshold", "",
              "| agent | trials | mean steps | median steps | IQR (steps) | mean episodes | median episodes | never reached |",
              "|---|---|---|---|---|---|---|---|"]
    for row in summary["transfer"]:
        lines.append(f"| {row['agent']} | {row['trials']} | {row['mean_steps']:.0f} | {row['median_steps']:.0f} | {row['q1_steps']:.0f}-{row['q3_steps']:.0f} "
                     f"| {row['mean_episodes']:.1f} | {row['median_episodes']:.1f} | {row['never_reached']} |")
    lines += ["", "Time is counted in environment steps until the moving average first reaches the threshold (episodes saturate at "
              f"the window of {cfg['threshold_window']} once transfer makes the first episodes short); a trial that never reaches it "
              f"within {cfg['max_episodes']} episodes counts with all its steps and is listed as never reached. The tests below use steps.", "",
              "## Rank-sum tests (two-sided Wilcoxon / Mann-Whitney U)", "",
              "| hypothesis | a | b | U | p | method | median a | median b |", "|---|---|---|---|---|---|---|---|"]
    for t in summary["tests"]:
        lines.append(f"| {t['hypothesis']} | {t['a']} | {t['b']} | {t['u']:g} | {t['p']:.3g} | {t['method']} | {t['median_a']:g} | {t['median_b']:g} |")
    lines += ["", "## Hypotheses", ""]
    for h in summary["hypotheses"]:
        lines.append(f"- **{h['id']}** ({'supported' if h['supported'] else 'not supported'}): {h['claim']}. {h['evidence']}.")
    lines += ["", "![Figure 1](figure1.png)", "", "![Figure 3](figure3.png)", ""]
    with open(os.path.join(out, "report.md.tmp"), "w") as f:
        f.write("\n".join(lines))
    os.replace(os.path.join(out, "report.md.tmp"), os.path.join(out, "report.md"))


if __name__ == "__main__":
    main(sys.argv[1])
