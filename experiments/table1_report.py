"""Table I and Figure 1 from the files experiments/mountain_car_table1.sh writes.

usage: table1_report.py OUT_DIR [SECONDS]
Reads OUT/{game,rmhc,master}.json and OUT/hand_coded.json; writes OUT/table1.md and, when
matplotlib is available, OUT/figure1.png (else a note in the table says it is missing).
"""
import os
import sys
from statistics import mean

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_files import check_files, read_json, run as run_script, save_figure, write_text  # noqa: E402
import markdown_text as md  # noqa: E402

PAPER = {  # Table I of the paper: mean comparisons and FEs before the best was found
    "game": {"comparisons": 2150.2, "fes": 145.4, "fitness": 0.999949},
    "rmhc": {"comparisons": 126.6, "fes": 63.3, "fitness": 0.999949},
    "master": {"comparisons": 240, "fes": 240, "fitness": 0.999946},
}
NAMES = {"game": "GAME", "rmhc": "GAME-RMHC", "master": "MASTER", "exact-actions": "exact actions", "map-elites": "MAP-Elites"}


def display_name(algo):
    """'rmhc' -> 'GAME-RMHC'; 'rmhc@discriminative' (a searcher on another objective) -> 'GAME-RMHC on discriminative'."""
    searcher, _, objective = algo.partition("@")
    return NAMES.get(searcher, searcher) + (f" on {objective}" if objective else "")


def paper_fitness(trial):
    """A trial's fitness as the paper defines it (a search on another objective records it beside its score)."""
    return trial.get("paper_fitness", trial["fitness"])


def on_paper_fitness(runs):
    """The runs that maximised the paper's fitness (their traces and bests are in its units)."""
    return {a: r for a, r in runs.items() if r.get("objective", "fitness") == "fitness"}


def table1_lines(runs, hand_fitness):
    """Table I (Markdown lines) and the mappings found, from the searches' JSON (the paper's
    three and any others), with the network-tuple evaluations each needed to its best."""
    best = max(paper_fitness(t) for r in (on_paper_fitness(runs) or runs).values() for t in r["trials"])
    lines = ["| algorithm | trials | mean comparisons to best | mean FEs to best | mean network tuples to best | found the best "
             "| best mapping's fitness | score as the paper reports it | paper: comparisons | paper: FEs | paper: fitness |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for algo, run in runs.items():
        trials = run["trials"]
        found = sum(1 for t in trials if abs(paper_fitness(t) - best) < 1e-12)
        best_fitness = paper_fitness(max(trials, key=lambda t: t["fitness"]))  # the best by the run's own objective
        # MASTER's paper figure is the mean of its single action mappings' scores, not its mapping's fitness.
        scores = [t["mean_action_score"] for t in trials if "mean_action_score" in t]
        score = f"{max(scores):.6f}" if scores else f"{best_fitness:.6f}"
        paper = PAPER.get(algo, {"comparisons": "-", "fes": "-", "fitness": "-"})
        tuples = f"{mean(t['network_tuples_to_best'] for t in trials):.3g}" if all("network_tuples_to_best" in t for t in trials) else "-"
        lines.append(f"| {display_name(algo)} | {len(trials)} | {mean(t['comparisons_to_best'] for t in trials):.1f} "
                     f"| {mean(t['fes_to_best'] for t in trials):.1f} | {tuples} | {found}/{len(trials)} "
                     f"| {best_fitness:.6f} | {score} | {paper['comparisons']} | {paper['fes']} | {paper['fitness']} |")
    lines += [""]
    master = [t for t in runs.get("master", {}).get("trials", []) if "mean_action_score" in t]
    if master:
        lines += [f"MASTER's score as the paper reports it: {master[0]['mean_action_score']:.6f}, the mean over the single action "
                  f"mappings of its best state mapping (paper: 0.999946); its best mapping's fitness, {master[0]['fitness']:.6f}, is "
                  "that of the mapping it assembles from them (the best source action per target action).", ""]
    lines += [f"Hand-coded mapping: fitness {hand_fitness:.6f} (paper: 0.999944).", "", "## Mappings found", ""]
    seen = {}
    for algo, run in runs.items():
        for t in run["trials"]:
            seen.setdefault(t["description"], [paper_fitness(t), set()])[1].add(display_name(algo))
    for description, (fitness, algos) in sorted(seen.items(), key=lambda kv: -kv[1][0]):
        lines.append(f"- {md.code(description)}: fitness {fitness:.6f}, found by {', '.join(sorted(algos))}")
    lines += ["", "Comparisons, FEs and network tuples (tuples pushed through a network, what an FE really costs, whatever the "
              "cache holds) are counted up to the FE at which each trial found its final best, as the paper reports them; totals "
              "per trial are in the JSON files.", ""]
    return lines


def main(out, seconds=None):
    check_files(inputs=[(f"{a}.json", os.path.join(out, f"{a}.json")) for a in ("game", "rmhc", "master", "hand_coded")],
                outputs=[(name, os.path.join(out, name)) for name in ("table1.md", "figure1.png")])
    runs = {a: read_json(os.path.join(out, f"{a}.json")) for a in ("game", "rmhc", "master")}
    hand = read_json(os.path.join(out, "hand_coded.json"))
    lines = ["# Table I: Mountain Car (MC2D -> MC3D)", ""] + table1_lines(runs, hand["fitness"])

    figure = os.path.join(out, "figure1.png")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4))
        for algo in ("game", "rmhc"):
            traces = [t["trace"] for t in runs[algo]["trials"]]
            length = min(len(t) for t in traces)
            curve = [mean(t[i] for t in traces) for i in range(length)]
            ax.plot(range(1, length + 1), curve, label=display_name(algo))
        ax.axhline(hand["fitness"], color="gray", linestyle="--", label="hand-coded")
        ax.set_xlabel("fitness evaluations")
        ax.set_ylabel("best fitness (mean over trials)")
        ax.set_title("Figure 1: Mountain Car")
        ax.legend()
        fig.tight_layout()
        try:
            save_figure(fig, figure, dpi=120)
        finally:
            plt.close(fig)
        lines.append("![Figure 1](figure1.png)")
    except ImportError:
        lines.append("(figure1.png not drawn: matplotlib is missing; apt-get install python3-matplotlib and use /usr/bin/python3)")
    if seconds:
        lines += ["", f"Whole run: {seconds} s."]
    write_text(os.path.join(out, "table1.md"), "\n".join(lines) + "\n")


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit("usage: table1_report.py OUT_DIR [SECONDS]")
    run_script("table1_report", main, *sys.argv[1:])
