"""The H5 study's report, from the files `game experiment h5` writes.

usage: h5_report.py OUT_DIR
Reads OUT/summary.json; writes OUT/report.md (Spearman's rho of each offline score against each
benefit measure with its bootstrap 95% interval, the searched objectives' mappings against the
hand-coded one and the paper fitness's, the candidates) and OUT/scatter-OBJECTIVE.png (each
score against each benefit, one point per candidate). Statistics come from summary.json
(computed in C++).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from report_common import hypothesis_lines, plt, rank_sum_lines, save, write_text  # noqa: E402
from script_files import check_files, read_json, run  # noqa: E402
import markdown_text as md  # noqa: E402

UNITS = {"mountain-car": {"time_to_threshold": "steps to threshold", "jump_start": "mean steps, first episodes",
                          "area_under_curve": "mean steps per episode"},
         "keepaway": {"time_to_threshold": "simulated hours to threshold", "jump_start": "mean episode s, first 100",
                      "area_under_curve": "mean windowed episode s"}}
HIGHLIGHT = ("hand-coded", "searched-")


def scatter(out, summary, objective):
    rows = summary["candidates"]
    fig, axes = plt.subplots(1, len(summary["benefits"]), figsize=(4.2 * len(summary["benefits"]), 3.6))
    rho = {(c["objective"], c["benefit"]): c for c in summary["correlations"]}
    for ax, benefit in zip(axes, summary["benefits"]):
        xs = [r["scores"][objective] for r in rows]
        ys = [r["benefits"][benefit] for r in rows]
        ax.scatter(xs, ys, s=14, color="tab:blue", alpha=0.7)
        for r, x, y in zip(rows, xs, ys):
            if r["name"].startswith(HIGHLIGHT):
                ax.scatter([x], [y], s=40, color="tab:red")
                ax.annotate(r["name"], (x, y), fontsize=7, xytext=(3, 3), textcoords="offset points")
        c = rho[(objective, benefit)]
        ax.set_title(f"rho {c['rho']:.2f} [{c['low']:.2f}, {c['high']:.2f}]", fontsize=9)
        ax.set_xlabel(objective)
        ax.set_ylabel(UNITS[summary["domain"]][benefit])
    fig.suptitle(f"{summary['domain']}: {objective} against the measured benefit ({len(rows)} candidates)", fontsize=10)
    save(fig, os.path.join(out, f"scatter-{objective}.png"))


def main(out):
    check_files(inputs=[("summary.json", os.path.join(out, "summary.json"))], outputs=[("report.md", os.path.join(out, "report.md"))])
    summary = read_json(os.path.join(out, "summary.json"))
    for objective in summary["objectives"]:
        scatter(out, summary, objective)
    sign = summary["benefit_sign"]
    lines = [f"# H5 study: {summary['domain']}", "",
             f"{len(summary['candidates'])} candidate mappings, {summary['trials']} transfer trials each (common random numbers). "
             "rho is Spearman's between the score (higher is better) and the benefit oriented so that higher is better "
             f"(sign per benefit: {', '.join(f'{b} {int(s):+d}' for b, s in sign.items())}); the interval is a percentile bootstrap over candidates.",
             "", "| objective | benefit | rho | 95% interval | n | goal (rho >= 0.6 vs time, interval above 0) |", "|---|---|---|---|---|---|"]
    for c in summary["correlations"]:
        goal = ("met" if c["goal_met"] else "not met") if c["benefit"] == "time_to_threshold" else ""
        lines.append(f"| {c['objective']} | {c['benefit']} | {c['rho']:.3f} | [{c['low']:.3f}, {c['high']:.3f}] | {c['n']} | {goal} |")
    lines += ["", f"Best predictor of time to threshold: **{summary['best_objective']}** (rho {summary['best_objective_rho']:.3f}); "
              f"the paper fitness's best mapping is candidate {md.code(summary['paper_fitness_best'])}.", ""]
    lines += ["## Searched objectives", "", "| objective | candidate | best predicting |", "|---|---|---|"]
    for s in summary["searched"]:
        lines.append(f"| {s['objective']} | {s['candidate']} | {'yes' if s['best_predicting'] else ''} |")
    lines += [""] + rank_sum_lines(summary, "Rank-sum tests on time to threshold (a against b):", ".4g") + [""]
    if summary.get("rerank"):
        lines += ["## Online re-ranking (simulated on the trials)", "",
                  "Each objective's top k looked at through trial 0's first episodes; the best looking kept. Times are means over "
                  "the other trials; the looks' cost is added.", "",
                  "| objective | k | offline best | its time | re-ranked | its time | + cost | beats offline |", "|---|---|---|---|---|---|---|---|"]
        for r in summary["rerank"]:
            lines.append(f"| {r['objective']} | {r['k']} | {r['offline_best']} | {r['offline_time']:.4g} | {r['reranked']} | {r['reranked_time']:.4g} "
                         f"| {r['reranked_time_with_cost']:.4g} | {'yes' if r['beats_offline'] else 'no'} |")
        lines.append("")
    lines += hypothesis_lines(summary) + ["", "## Candidates", "",
                                          "| candidate | found by | mapping | " + " | ".join(summary["objectives"]) + " | " +
                                          " | ".join(summary["benefits"]) + " | reached |",
                                          "|" + "---|" * (4 + len(summary["objectives"]) + len(summary["benefits"]))]
    for r in summary["candidates"]:
        lines.append(f"| {md.text(r['name'])} | {md.text('+'.join(r['found_by']))} | {md.code(r['mapping'], in_table=True)} | " +
                     " | ".join(f"{r['scores'][o]:.6g}" for o in summary["objectives"]) + " | " +
                     " | ".join(f"{r['benefits'][b]:.4g}" for b in summary["benefits"]) + f" | {r['benefits']['reached']}/{len(r['times'])} |")
    lines += ["", "Figures: " + ", ".join(f"`scatter-{o}.png`" for o in summary["objectives"]), ""]
    write_text(os.path.join(out, "report.md"), lines)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: h5_report.py OUT_DIR")
    run("h5_report", main, sys.argv[1])
