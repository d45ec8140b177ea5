"""What both domains' report scripts share: atomic writes of figures and text (by the file rules
of script_files.py), mean curves, the searches of a run folder and the report's common tables."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import script_files  # noqa: E402


def save(fig, path):
    fig.tight_layout()
    try:
        script_files.save_figure(fig, path, dpi=110)
    finally:
        plt.close(fig)


def write_text(path, lines):
    script_files.write_text(path, "\n".join(lines))


def mean_curve(curves):
    length = min(len(c) for c in curves)
    return [sum(c[i] for c in curves) / len(curves) for i in range(length)]


def searches_of(out, table):
    """Every searcher's JSON of a run folder, in the order of the summary's search table (the
    registry's order; the config's "searchers" object has none)."""
    return {row["algorithm"]: script_files.read_json(os.path.join(out, "search", f"{row['algorithm']}.json")) for row in table}


def map_elites_lines(out, searches):
    """Draws OUT/map_elites.png from the map-elites search (when it ran); returns its report lines."""
    if "map-elites" not in searches:
        return []
    from map_elites_heatmap import draw_heatmap
    cells = draw_heatmap(searches["map-elites"], os.path.join(out, "map_elites.png"), origin=os.path.join(out, "search", "map-elites.json"))
    return ["## MAP-Elites archive", "",
            f"Elite fitness over the two descriptors (distinct source actions in the action genes, distinct source variables in the "
            f"state genes), best over trials, with the number of trials that filled each cell: {cells} cells filled.", "",
            "![MAP-Elites archive](map_elites.png)", ""]


def rank_sum_lines(summary, title, median_format):
    """The summary's rank-sum tests as a table under `title`, medians written with `median_format`."""
    lines = [title, "", "| hypothesis | claim | a | b | U | p | method | median a | median b |", "|---|---|---|---|---|---|---|---|---|"]
    for t in summary["tests"]:
        lines.append(f"| {t['hypothesis']} | {t.get('claim', '')} | {t['a']} | {t['b']} | {t['u']:g} | {t['p']:.3g} | {t['method']} "
                     f"| {t['median_a']:{median_format}} | {t['median_b']:{median_format}} |")
    return lines


def hypothesis_lines(summary):
    """H1-H5 as the summary decided them, one line each."""
    lines = ["## Hypotheses", ""]
    for h in summary["hypotheses"]:
        lines.append(f"- **{h['id']}** ({'supported' if h['supported'] else 'not supported'}): {h['claim']}. {h['evidence']}.")
    return lines
