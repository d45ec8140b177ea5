"""One report for both domains: RESULTS/report.md from RESULTS/mc/report.md and
RESULTS/keepaway/report.md (whichever exist), with a table of H1-H5 in both domains first.

usage: combined_report.py RESULTS
"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from report_common import write_text  # noqa: E402
from script_files import check_files, open_input, read_json, run  # noqa: E402

DOMAINS = (("mc", "Mountain Car"), ("keepaway", "Keepaway"))


def main(results):
    check_files(inputs=[(f"{folder}/{name}", os.path.join(results, folder, name)) for folder, _ in DOMAINS for name in ("summary.json", "report.md")],
                outputs=[("report.md", os.path.join(results, "report.md"))])
    present = [(folder, title) for folder, title in DOMAINS if os.path.exists(os.path.join(results, folder, "summary.json"))]
    if not present:
        sys.exit(f"combined_report: no summary.json under {results}/mc or {results}/keepaway")
    summaries = {folder: read_json(os.path.join(results, folder, "summary.json")) for folder, _ in present}
    lines = ["# GAME: both domains of the paper", "",
             "Each section below is its domain's own report (also in " + ", ".join(f"`{f}/report.md`" for f, _ in present) + ").", "",
             "## Hypotheses in both domains", "", "| hypothesis | " + " | ".join(t for _, t in present) + " |",
             "|---|" + "---|" * len(present)]
    ids = [h["id"] for h in summaries[present[0][0]]["hypotheses"]]
    for hid in ids:
        cells = []
        for folder, _ in present:
            h = next((x for x in summaries[folder]["hypotheses"] if x["id"] == hid), None)
            cells.append("-" if h is None else ("supported" if h["supported"] else "not supported"))
        lines.append(f"| {hid} | " + " | ".join(cells) + " |")
    for folder, _ in present:
        with open_input(os.path.join(results, folder, "report.md")) as f:
            text = f.read()
        # Headings one level down; figures relative to RESULTS.
        text = re.sub(r"^(#+) ", lambda m: "#" + m.group(1) + " ", text, flags=re.M)
        text = re.sub(r"\]\((figure\d\.png)\)", rf"]({folder}/\1)", text)
        lines += ["", text]
    write_text(os.path.join(results, "report.md"), lines)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: combined_report.py RESULTS")
    run("combined_report", main, sys.argv[1])
