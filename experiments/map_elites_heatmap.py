#!/usr/bin/python3
"""Heat map of a MAP-Elites archive: elite fitness over the two descriptors.

usage: map_elites_heatmap.py SEARCH.json OUT.png [--trial N]

SEARCH.json is a searcher's JSON (`game evolve --algo map-elites --out ...`): every trial's
"archive" lists cells {descriptors: [distinct source actions, distinct source variables],
fitness, names}. With --trial N (0-based) the map shows that trial's archive; without it, each
cell shows the best elite over all trials and how many trials filled it. Empty cells are
blank. Needs matplotlib (Debian: python3-matplotlib; run with /usr/bin/python3).
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.patheffects as patheffects  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_files import check_files, read_json, run as run_script, save_figure  # noqa: E402


def cells_of(run, trial):
    """{(actions, variables): (best fitness, trials that filled the cell)}."""
    trials = run["trials"] if trial is None else [run["trials"][trial]]
    cells = {}
    for t in trials:
        for cell in t.get("archive", []):
            key = tuple(cell["descriptors"][:2])
            best, count = cells.get(key, (None, 0))
            f = cell["fitness"]
            cells[key] = (f if best is None or f > best else best, count + 1)
    return cells, len(trials)


def draw_heatmap(run, out_png, trial=None, origin="the search"):
    """Draws the archive of `run` (one trial's, or the best over trials) into out_png; returns
    the number of cells filled. Raises ValueError when the run holds no archive."""
    cells, n_trials = cells_of(run, trial)
    if not cells:
        raise ValueError(f"{origin}: no archive in its trials (is it a map-elites run?)")
    actions = range(1, max(k[0] for k in cells) + 1)
    variables = range(1, max(k[1] for k in cells) + 1)
    grid = [[cells[(a, v)][0] if (a, v) in cells else float("nan") for v in variables] for a in actions]

    column = 1.3 if len(variables) <= 6 else 0.85
    fig, ax = plt.subplots(figsize=(2.4 + column * len(variables), 1.4 + 0.9 * len(actions)))
    image = ax.imshow(grid, origin="lower", cmap="viridis", aspect="auto",
                      extent=(0.5, len(variables) + 0.5, 0.5, len(actions) + 0.5))
    for (a, v), (best, count) in cells.items():
        label = f"{best:.7f}" if trial is not None else f"{best:.7f}\n{count}/{n_trials}"
        ax.text(v, a, label, ha="center", va="center", fontsize=8 if column > 1 else 6, color="white",
                path_effects=[patheffects.withStroke(linewidth=2, foreground="black")])
    ax.set_xticks(list(variables))
    ax.set_yticks(list(actions))
    ax.set_xlabel("distinct source variables in the state genes")
    ax.set_ylabel("distinct source actions in the action genes")
    which = f"trial {trial}" if trial is not None else f"best over {n_trials} trials"
    ax.set_title(f"{run.get('algorithm', '?')} archive, {run.get('source_task', '?')} -> {run.get('target_task', '?')}\n"
                 f"{run.get('fes', '?')} FEs, {which}", fontsize=9)
    fig.colorbar(image, ax=ax, label="elite fitness")
    fig.tight_layout()
    try:
        save_figure(fig, out_png, dpi=120)
    finally:
        plt.close(fig)
    return len(cells)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("search_json")
    parser.add_argument("out_png")
    parser.add_argument("--trial", type=int, default=None, help="one trial's archive (0-based); default: the best over trials")
    args = parser.parse_args(argv)
    check_files(inputs=[("SEARCH.json", args.search_json)], outputs=[("OUT.png", args.out_png)])
    search = read_json(args.search_json)
    try:
        cells = draw_heatmap(search, args.out_png, args.trial, args.search_json)
    except ValueError as e:
        sys.exit(f"map_elites_heatmap: error: {e}")
    print(f"wrote {args.out_png}: {cells} cells")


if __name__ == "__main__":
    run_script("map_elites_heatmap", main, sys.argv[1:])
