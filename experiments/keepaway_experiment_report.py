"""The Keepaway experiment's report, from the files `game experiment keepaway` writes.

usage: keepaway_experiment_report.py OUT_DIR
Reads OUT/summary.json and OUT/search/*.json; writes OUT/report.md, OUT/figure2.png (best
fitness vs FEs: mean over trials, the band from the worst to the best trial) and
OUT/figure4.png (episode seconds against simulated hours: each trial's mean over the threshold
window, mean over trials; right panel shifted by the source keepers' hours). Statistics come
from summary.json (computed in C++).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from report_common import hypothesis_lines, map_elites_lines, mean_curve, plt, rank_sum_lines, save, searches_of, write_text  # noqa: E402
from table1_report import display_name as name, on_paper_fitness  # noqa: E402  (the searchers' names, one list for every report)
from script_files import check_files, read_json, run  # noqa: E402
import markdown_text as md  # noqa: E402



def figure2(out, summary, searches):
    fig, ax = plt.subplots(figsize=(7, 4))
    for algo, search in on_paper_fitness(searches).items():  # another objective's traces are in its own units
        traces = [t["trace"] for t in search["trials"]]
        mean = mean_curve(traces)
        length = len(mean)
        low = [min(t[i] for t in traces) for i in range(length)]
        high = [max(t[i] for t in traces) for i in range(length)]
        xs = range(1, length + 1)
        ax.plot(xs, mean, label=name(algo))
        ax.fill_between(xs, low, high, alpha=0.2)
    ax.axhline(summary["hand_coded_fitness"], color="gray", linestyle="--", label="hand-coded")
    ax.set(xlabel="fitness evaluations", ylabel="best fitness", title="Figure 2: best fitness vs FEs (mean, range over trials)")
    ax.legend()
    save(fig, os.path.join(out, "figure2.png"))


def figure4(out, summary):
    cfg = summary["config"]
    offset = summary["source_hours_offset"]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4), sharey=True)
    for row in summary["transfer"]:
        hours, seconds = row["curve"]["hours"], row["curve"]["mean_seconds"]
        axes[0].plot(hours, seconds, label=row["agent"])
        shift = offset if row["method"] != "none" else 0
        axes[1].plot([h + shift for h in hours], seconds, label=row["agent"])
    for ax, title in zip(axes, ("Figure 4: 4v3 learning curves", f"transfer agents shifted by the {offset:g} source hours")):
        ax.axhline(cfg["threshold_seconds"], color="gray", linestyle=":", label=f"threshold {cfg['threshold_seconds']:g} s")
        ax.set(xlabel="simulated hours", title=title)
    axes[0].set_ylabel(f"episode seconds (mean of {cfg['threshold_window']} episodes)")
    axes[0].legend()
    save(fig, os.path.join(out, "figure4.png"))


def table2_lines(summary):
    lines = ["| searcher | trials | best fitness (min-max) | mean | paper (min-max) | mean FEs to best (paper) | "
             "mean comparisons to best (paper) | mean network tuples to best | found best | distinct source actions |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for row in summary["table2"]:
        p = row["paper"] or {}
        paper_range = f"{p['best_fitness_min']:.5f}-{p['best_fitness_max']:.5f}" if p else "-"
        paper_fes = f" ({p['mean_fes_to_best']:g})" if p else ""
        paper_cmp = f" ({p['mean_comparisons_to_best']:g})" if p else ""
        lines.append(f"| {name(row['algorithm'])} | {row['trials']} | {row['best_fitness_min']:.5f}-{row['best_fitness_max']:.5f} "
                     f"| {row['best_fitness_mean']:.5f} | {paper_range} | {row['mean_fes_to_best']:.1f}{paper_fes} "
                     f"| {row['mean_comparisons_to_best']:.1f}{paper_cmp} | {row['mean_network_tuples_to_best']:.3g} "
                     f"| {row['found_best']} | {row['distinct_source_actions']} |")
    paper_hand = summary["paper_hand_coded_fitness"]  # null beside any pair but the paper's 3v2 -> 4v3
    lines += ["", f"Hand-coded mapping: fitness {summary['hand_coded_fitness']:.5f}" + (f" (paper {paper_hand:.5f})" if paper_hand is not None else "") + ". "
              f"MASTER cannot run here: {summary['master_count']:.3g} single action evaluations.", ""]
    for row in summary["table2"]:
        lines.append(f"- best of {name(row['algorithm'])}: {md.code(row['best_mapping'])}")
    return lines


def network_lines(out):
    """Test 1 - MSE of each of the target's networks (action x variable), from models.report.json."""
    report = read_json(os.path.join(out, "models.report.json"))
    networks = report["networks"]
    actions = list(dict.fromkeys(n["action"] for n in networks))
    variables = list(dict.fromkeys(n["variable"] for n in networks))
    score = {(n["action"], n["variable"]): n["test_one_minus_mse"] for n in networks}
    values = [n["test_one_minus_mse"] for n in networks]
    lines = [f"{len(networks)} networks, test 1 - MSE (scaled units) on the held-out {report['test_fraction']:g} of D_target: "
             f"mean {sum(values) / len(values):.5f}, lowest {min(values):.5f}.", "",
             "| variable | " + " | ".join(actions) + " |", "|---|" + "---|" * len(actions)]
    for v in variables:
        lines.append(f"| {md.text(v)} | " + " | ".join(f"{score[(a, v)]:.5f}" for a in actions) + " |")
    lines += ["", f"Each network's setting, chosen by {report['folds']}-fold cross-validation over the grid, and its test 1 - MSE:", "",
              "| action | variable | hidden | activation | learning rate | epochs | CV MSE | test 1 - MSE |", "|---|---|---|---|---|---|---|---|"]
    for n in networks:
        chosen = n["chosen"]
        hidden = ",".join(str(int(h)) for h in chosen["hidden"])
        cv = "-" if n["cv_mse"] is None else f"{float(n['cv_mse']):.3g}"
        lines.append(f"| {md.text(n['action'])} | {md.text(n['variable'])} | ({hidden}) | {md.text(chosen['activation'])} | "
                     f"{float(chosen['learning_rate']):g} | {int(chosen['epochs'])} | {cv} | {float(n['test_one_minus_mse']):.5f} |")
    return lines


def departure_lines(cfg):
    """What this run does differently from the paper, by its config (a key absent: a run from before issue 27, shared and copied)."""
    found = []
    if cfg.get("shared_weights", True):
        found.append('shared weights (`"shared_weights": true`): all keepers read and update one set of weights, where the paper\'s '
                     'keepers are "each controlled by a separate agent"')
    if cfg.get("cmac_transfer", "copy") != "jmlr2007":
        found.append(f"CMAC transfer rule {md.code(cfg.get('cmac_transfer', 'copy'))}, not Taylor, Stone & Liu's rho_CMAC (`jmlr2007`)")
    exact = [cfg[key] for key in ("source_env", "target_env") if str(cfg.get(key, "")).endswith("-full")]
    if exact:
        found.append(f"players act on the exact state ({', '.join(md.code(e) for e in exact)}), where the framework's see the world "
                     "through the server's sensor model; this project's model of it (the envs' default perception) still keeps the ball "
                     "20-29% shorter than the published lengths (docs/results.md)")
    if cfg.get("weight_scale", 1) != 1:
        found.append(f"transferred weights multiplied by {float(cfg['weight_scale']):g} (the paper copies them)")
    return ["## Departures from the paper (by this run's config)", ""] + ([f"- {d}" for d in found] if found else ["None."])


def transfer_lines(summary):
    cfg = summary["config"]
    lines = ["| agent | method | mapping fitness | distinct source actions | trials | mean hours | median hours | IQR (hours) "
             "| never reached | jump start (s, first 100 episodes) | last window (s) |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for row in summary["transfer"]:
        fit = f"{row['offline_fitness']:.5f}" if row["offline_fitness"] is not None else "-"
        actions = row["distinct_source_actions"] if row["distinct_source_actions"] is not None else "-"
        lines.append(f"| {row['agent']} | {row['method']} | {fit} | {actions} | {row['trials']} | {row['mean_hours']:.2f} | "
                     f"{row['median_hours']:.2f} | {row['q1_hours']:.2f}-{row['q3_hours']:.2f} | {row['never_reached']} | "
                     f"{row['mean_jump_start_seconds']:.2f} | {row['mean_final_window_seconds']:.2f} |")
    lines += ["", f"Time to threshold: simulated hours of 4v3 learning until the mean episode over {cfg['threshold_window']} episodes "
              f"exceeds {cfg['threshold_seconds']:g} s; a trial that does not within {cfg['max_hours']:g} hours counts with all of them "
              "(a lower bound) and is listed as never reached. Trial k of every agent uses the same seed."]
    by_trial = [row for row in summary["transfer"] if row.get("trial_genes")]
    if by_trial:
        lines += ["", f"Beside each searcher's agent on its best mapping (the paper's), {md.code(by_trial[0]['agent'])} and the other "
                  "NAME-trials agents transfer trial k through the best mapping of search trial k mod "
                  f"{len(by_trial[0]['trial_genes'])}: a searcher judged on the mappings it finds, not on one of them "
                  "(their mapping fitness is the mean over its trials)."]
    return lines


def main(out):
    check_files(inputs=[(name, os.path.join(out, name)) for name in ("summary.json", "models.report.json")],
                outputs=[(name, os.path.join(out, name)) for name in ("report.md", "figure2.png", "figure4.png", "map_elites.png")])
    summary = read_json(os.path.join(out, "summary.json"))
    cfg = summary["config"]
    searches = searches_of(out, summary["table2"])
    figure2(out, summary, searches)
    figure4(out, summary)
    lines = [f"# Keepaway: {cfg['source_env']} -> {cfg['target_env']}", "",
             f"Seed {cfg['seed']}; D_source: the source keepers learning for {cfg['source_hours']:g} simulated hours "
             f"({summary['source_tuples']} tuples, transitions cut by **{summary['transition']}**); D_target: "
             f"{cfg['target_episodes']} random episodes ({summary['target_tuples']} tuples); {cfg['search_trials']} search trials "
             f"of {cfg['search_fes']} FEs; {cfg['transfer_trials']} transfer trials per agent, CMAC transfer "
             f"{md.code(cfg.get('cmac_transfer', 'copy'))}, weights x {cfg['weight_scale']:g}, "
             f"{'shared' if cfg.get('shared_weights', True) else 'per-keeper'} weights.",
             "", "## Table II", ""]
    lines += table2_lines(summary)
    lines += [""] + departure_lines(cfg)
    lines += ["", "## The target's transition networks", ""] + network_lines(out)
    lines += ["", "## Time to threshold", ""] + transfer_lines(summary)
    lines += [""] + rank_sum_lines(summary, "## Rank-sum tests (two-sided Wilcoxon / Mann-Whitney U, simulated hours)", ".2f")
    lines += [""] + hypothesis_lines(summary)
    lines += ["", "![Figure 2](figure2.png)", "", "![Figure 4](figure4.png)", ""]
    lines += map_elites_lines(out, searches)
    write_text(os.path.join(out, "report.md"), lines)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: keepaway_experiment_report.py OUT_DIR")
    run("keepaway_experiment_report", main, sys.argv[1])
