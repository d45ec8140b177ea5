"""The Mountain Car experiment's report, from the files `game experiment mountain-car` writes.

usage: mountain_car_report.py OUT_DIR
Reads OUT/summary.json, OUT/search/*.json and OUT/transfer/*/trial-*.json; writes
OUT/report.md, OUT/figure1.png (best fitness vs FEs, mean over trials) and OUT/figure3.png
(learning curves: steps per episode, moving window of 10, mean over trials; right panel
shifted by the source agent's episodes). Statistics, the agents' settings and their tuning
grids come from summary.json (computed in C++).
"""
import glob
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from report_common import hypothesis_lines, map_elites_lines, mean_curve, plt, rank_sum_lines, save, searches_of, write_text  # noqa: E402
from table1_report import display_name, on_paper_fitness, table1_lines  # noqa: E402  (one Table I for both drivers)
from script_files import check_files, read_json, run  # noqa: E402
import markdown_text as md  # noqa: E402


def moving_average(values, window=10):
    out, total = [], 0.0
    for i, v in enumerate(values):
        total += v
        if i >= window:
            total -= values[i - window]
        out.append(total / min(i + 1, window))
    return out


PAPER_EPISODES = "no transfer 513.9, hand-coded 0, GAME 199.2, MASTER 200.1"


def settings_sentence(cfg):
    fixed = cfg["transfer_sarsa"]
    if cfg.get("tuning"):
        t = cfg["tuning"]
        return (f"No transfer uses the paper's settings (alpha 0.75, lambda 0.99, gamma 1, epsilon 0.01, 8 tilings); each transfer "
                f"agent takes the best of a grid (alpha {t['alpha']} x lambda {t['lambda']}"
                + (f" x epsilon {t['epsilon']}" if t["epsilon"] else "")
                + f"), each setting scored by the mean steps per episode over {t['episodes']} episodes on {t['seeds']} tuning "
                "seeds that no trial uses; no transfer runs the same grid once to show whether its settings still win here.")
    return (f"No transfer uses the paper's settings (alpha 0.75, lambda 0.99, gamma 1, epsilon 0.01, 8 tilings); transfer agents "
            f"use alpha {fixed['alpha']:g}, lambda {fixed['lambda']:g}, epsilon {fixed['epsilon']:g}, not tuned.")


def settings_lines(summary, cfg):
    """Each agent's Sarsa settings and, when tuned, its grid (mean steps per episode)."""
    lines = ["", "## Target agents' settings", "", "| agent | method | alpha | lambda | epsilon | chosen by | grid's best |",
             "|---|---|---|---|---|---|---|"]
    for row in summary["transfer"]:
        s, best = row["sarsa"], row["tuning_best"]
        how = ("the paper (kept)" if row["method"] == "none" else "tuning") if best else "config"
        best_text = f"alpha {best['alpha']:g}, lambda {best['lambda']:g}, epsilon {best['epsilon']:g}" if best else "-"
        lines.append(f"| {row['agent']} | {row['method']} | {s['alpha']:g} | {s['lambda']:g} | {s['epsilon']:g} | {how} | {best_text} |")
    if not cfg.get("tuning"):
        return lines
    t = cfg["tuning"]
    lines += ["", f"### Tuning grids: mean steps per episode over {t['episodes']} episodes and {t['seeds']} tuning seeds "
              "(lower is better; the best in bold)", ""]
    for row in summary["transfer"]:
        table = row["tuning"]
        lambdas = sorted({p["lambda"] for p in table})
        best = min(table, key=lambda p: p["mean_steps"])
        lines += [f"**{row['agent']}**", "", "| alpha | epsilon | " + " | ".join(f"lambda {l:g}" for l in lambdas) + " |",
                  "|---|---|" + "---|" * len(lambdas)]
        for alpha, epsilon in sorted({(p["alpha"], p["epsilon"]) for p in table}):
            cells = []
            for l in lambdas:
                point = next(p for p in table if p["alpha"] == alpha and p["epsilon"] == epsilon and p["lambda"] == l)
                text = f"{point['mean_steps']:.1f}"
                cells.append(f"**{text}**" if point is best else text)
            lines.append(f"| {alpha:g} | {epsilon:g} | " + " | ".join(cells) + " |")
        lines.append("")
    return lines


def curve_lines(summary):
    """Whether each agent's mean curve keeps falling: means over blocks of the threshold window."""
    lines = ["## Learning curves: do they keep falling?", "",
             "Mean steps per episode over trials, in consecutive blocks of the threshold window; a curve falls when its last "
             "block is below its first and no block is above the first.", "",
             "| agent | episodes | first block | last block | worst block (episodes) | falls |", "|---|---|---|---|---|---|"]
    for row in summary["transfer"]:
        for c in row["curve_shape"]:
            start = c["worst_block"] * c["block"]
            lines.append(f"| {row['agent']} | {c['episodes']} | {c['first']:.1f} | {c['last']:.1f} | {c['worst']:.1f} "
                         f"({start + 1}-{start + c['block']}) | {'yes' if c['falls'] else 'no'} |")
    return lines


def main(out):
    check_files(inputs=[("summary.json", os.path.join(out, "summary.json"))],
                outputs=[(name, os.path.join(out, name)) for name in ("report.md", "figure1.png", "figure3.png", "map_elites.png")])
    summary = read_json(os.path.join(out, "summary.json"))
    searches = searches_of(out, summary["table1"])

    fig, ax = plt.subplots(figsize=(7, 4))
    for algo in (a for a in on_paper_fitness(searches) if a != "master"):  # MASTER's one exhaustive pass has no curve to compare
        ax.plot(range(1, 1 + len(mean_curve([t["trace"] for t in searches[algo]["trials"]]))),
                mean_curve([t["trace"] for t in searches[algo]["trials"]]), label=display_name(algo))
    ax.axhline(summary["hand_coded_fitness"], color="gray", linestyle="--", label="hand-coded")
    ax.set(xlabel="fitness evaluations", ylabel="best fitness (mean over trials)", title="Figure 1: best fitness vs FEs")
    ax.legend()
    save(fig, os.path.join(out, "figure1.png"))

    offset = summary["source_episodes_offset"]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4), sharey=True)
    for row in summary["transfer"]:
        curves = [moving_average(read_json(f)["steps"]) for f in sorted(glob.glob(os.path.join(out, "transfer", row["agent"], "trial-*.json")))]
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
             f"threshold: mean steps over {cfg['threshold_window']} episodes <= {cfg['threshold_steps']:g}. "
             + settings_sentence(cfg), "",
             "## Table I", ""]
    lines += table1_lines(searches, summary["hand_coded_fitness"])
    lines += ["## Mappings transferred", ""]
    for row in summary["transfer"]:
        if row["mapping"]:
            found = f", found by {', '.join(display_name(a) for a in row['found_by'])}" if row["found_by"] else ""
            lines.append(f"- **{md.text(row['agent'])}** ({md.text(row['method'])}): {md.code(row['mapping'])}, offline fitness {row['offline_fitness']:.6f}{found}")
            if row["blend_weights"]:
                lines.append("  - blend weights (1/MSE of each single action mapping, normalised per target action; "
                             "rows: target actions, columns: source actions): "
                             + "; ".join(", ".join(f"{w:.3f}" for w in ws) for ws in row["blend_weights"]))
    lines += settings_lines(summary, cfg)
    lines += ["", "## Time to threshold", "",
              "| agent | trials | mean steps | median steps | IQR (steps) | mean episodes | median episodes | never reached |",
              "|---|---|---|---|---|---|---|---|"]
    for row in summary["transfer"]:
        lines.append(f"| {row['agent']} | {row['trials']} | {row['mean_steps']:.0f} | {row['median_steps']:.0f} | {row['q1_steps']:.0f}-{row['q3_steps']:.0f} "
                     f"| {row['mean_episodes']:.1f} | {row['median_episodes']:.1f} | {row['never_reached']} |")
    lines += ["", f"Paper (authors' notebook, episodes to threshold, mean of 30): {PAPER_EPISODES}. "
              "Their finding: every transfer agent beats no transfer (H3), the hand-coded mapping is first, and GAME's agent "
              "is about as fast as MASTER's.", ""]
    lines += curve_lines(summary)
    lines += ["", "Time is counted in environment steps until the moving average first reaches the threshold (episodes saturate at "
              f"the window of {cfg['threshold_window']} once transfer makes the first episodes short); a trial that never reaches it "
              f"within {cfg['max_episodes']} episodes counts with all its steps and is listed as never reached. The tests below use steps.", ""]
    lines += rank_sum_lines(summary, "## Rank-sum tests (two-sided Wilcoxon / Mann-Whitney U)", "g")
    lines += [""] + hypothesis_lines(summary)
    lines += ["", "![Figure 1](figure1.png)", "", "![Figure 3](figure3.png)", ""]
    lines += map_elites_lines(out, searches)
    write_text(os.path.join(out, "report.md"), lines)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: mountain_car_report.py OUT_DIR")
    run("mountain_car_report", main, sys.argv[1])
