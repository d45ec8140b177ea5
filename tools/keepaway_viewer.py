#!/usr/bin/env python3
"""Turn a Keepaway trace (`game env rollout --env keepaway-... --trace trace.jsonl`) into
something to look at: a self-contained HTML page that plays the episodes on a canvas
(keepers blue, takers red, ball white, the kickable area as a ring, passes as arrows), and
optionally PNG snapshots of one episode's paths (needs python3-matplotlib).

  tools/keepaway_viewer.py trace.jsonl -o trace.html [--png paths.png --episode 0]
"""
import argparse
import html
import json
import os
import re
import sys

# The file rules every script keeps (experiments/script_files.py), found beside this checkout's tools/.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "experiments"))
from script_files import FileRuleError, check_files, open_input, run, save_figure, write_text  # noqa: E402

PAGE = r"""<!doctype html>
<html><head><meta charset="utf-8"><title>Keepaway trace: __TITLE__</title>
<style>body{font:14px sans-serif;background:#222;color:#ddd;margin:16px}canvas{background:#2e7d32;display:block;margin:8px 0}
button,select,input{font:inherit}</style></head><body>
<div><b>__TITLE__</b> &mdash; <span id="info"></span></div>
<canvas id="field" width="640" height="640"></canvas>
<div><button id="play">pause</button> episode <select id="episode"></select>
speed <select id="speed"><option>0.25</option><option>0.5</option><option selected>1</option><option>2</option><option>4</option></select>x
<input id="scrub" type="range" min="0" value="0" style="width:360px"></div>
<script>
const trace = __DATA__;
const head = trace.header, L = head.field_size, cv = document.getElementById('field'), g = cv.getContext('2d');
const s = (cv.width - 40) / L, X = x => 20 + x * s, Y = y => cv.height - 20 - y * s;
const episodes = {};
for (const row of trace.rows) {
  const e = episodes[row.episode] || (episodes[row.episode] = {cycles: [], decisions: {}, end: null});
  if (row.ball) e.cycles.push(row); else if (row.decision) e.decisions[row.cycle] = row.decision; else if (row.end) e.end = row;
}
const sel = document.getElementById('episode'), scrub = document.getElementById('scrub');
for (const k of Object.keys(episodes)) { const o = document.createElement('option'); o.value = k;
  o.textContent = k + (episodes[k].end ? ' (' + episodes[k].end.seconds + ' s, ' + episodes[k].end.end + ')' : ''); sel.appendChild(o); }
let ep = episodes[sel.value], t = 0, playing = true, lastPass = null;
sel.onchange = () => { ep = episodes[sel.value]; t = 0; lastPass = null; scrub.max = ep.cycles.length - 1; };
scrub.max = ep.cycles.length - 1; scrub.oninput = () => { t = +scrub.value; };
document.getElementById('play').onclick = e => { playing = !playing; e.target.textContent = playing ? 'pause' : 'play'; };
function disc(p, r, fill, stroke) { g.beginPath(); g.arc(X(p[0]), Y(p[1]), r * s, 0, 7); if (fill) { g.fillStyle = fill; g.fill(); }
  if (stroke) { g.strokeStyle = stroke; g.stroke(); } }
function draw() {
  const c = ep.cycles[Math.min(t, ep.cycles.length - 1)];
  g.clearRect(0, 0, cv.width, cv.height);
  g.strokeStyle = '#fff'; g.lineWidth = 2; g.strokeRect(X(0), Y(L), L * s, L * s); g.lineWidth = 1;
  for (let d = c.cycle; d >= Math.max(0, c.cycle - 12); --d) { const dec = ep.decisions[d];
    if (dec && dec.to !== null) { lastPass = [dec.keeper, dec.to, c.cycle - d]; break; } }
  c.keepers.forEach((p, i) => { disc(p, head.player_radius, '#42a5f5'); g.fillStyle = '#fff'; g.fillText('K' + i, X(p[0]) + 8, Y(p[1]) - 8); });
  c.takers.forEach((p, j) => { disc(p, head.player_radius, '#ef5350'); g.fillStyle = '#fff'; g.fillText('T' + j, X(p[0]) + 8, Y(p[1]) - 8); });
  if (c.facing) c.keepers.concat(c.takers).forEach((p, i) => { g.beginPath(); g.moveTo(X(p[0]), Y(p[1]));
    g.lineTo(X(p[0] + 0.7 * Math.cos(c.facing[i])), Y(p[1] + 0.7 * Math.sin(c.facing[i]))); g.strokeStyle = '#fff'; g.stroke(); });
  disc(c.ball, head.ball_radius * 2, '#fff'); disc(c.ball, head.kickable_distance, null, 'rgba(255,255,255,0.35)');
  const dec = ep.decisions[c.cycle];
  document.getElementById('info').textContent = 'episode ' + c.episode + '  t = ' + (c.cycle * head.cycle_seconds).toFixed(1) +
    ' s  taker cycles ' + c.taker_cycles + (dec ? '  K' + dec.keeper + ': ' + dec.action : '');
}
let last = performance.now();
function frame(now) {
  const speed = +document.getElementById('speed').value;
  if (playing && now - last >= 1000 * head.cycle_seconds / speed) { last = now; t = t + 1 >= ep.cycles.length ? 0 : t + 1; scrub.value = t; }
  draw(); requestAnimationFrame(frame);
}
requestAnimationFrame(frame);
</script></body></html>
"""


def read_trace(path):
    with open_input(path) as f:
        try:
            lines = [line for line in f if line.strip()]
        except UnicodeDecodeError as e:
            raise FileRuleError(path, f"not a text file ({e})") from None
    if not lines:
        raise FileRuleError(path, "empty file")
    try:
        header = json.loads(lines[0])
        rows = [json.loads(line) for line in lines[1:]]
    except json.JSONDecodeError as e:
        raise FileRuleError(path, f"not JSON lines ({e})") from None
    if not isinstance(header, dict) or header.get("format") != "game-keepaway-trace":
        raise FileRuleError(path, f"not a Keepaway trace (format {header.get('format') if isinstance(header, dict) else None!r})")
    if header.get("version") != 1:
        raise FileRuleError(path, f"trace version {header.get('version')} (this viewer reads 1)")
    for number, row in enumerate(rows, start=2):
        if not isinstance(row, dict):
            raise FileRuleError(path, f"line {number} is not a JSON object (a trace's steps are objects)")
    return header, rows


def cycles_of(rows):
    """The rows that are cycles of play (the field drawn at one time), not decisions or ends."""
    return [r for r in rows if "ball" in r]


# JSON inside <script> must not close it or open markup: these become \u escapes, which JSON
# and JavaScript read back as the same characters.
_SCRIPT_UNSAFE = {"<": "\\u003c", ">": "\\u003e", "&": "\\u0026", "\u2028": "\\u2028", "\u2029": "\\u2029"}


def script_json(value):
    return re.sub("[<>&\u2028\u2029]", lambda m: _SCRIPT_UNSAFE[m.group()], json.dumps(value, separators=(",", ":")))


def page(header, rows):
    """The HTML page: the title escaped as text, the trace as script-safe JSON, substituted in
    one pass (so neither can bring in the other's placeholder)."""
    values = {"TITLE": html.escape(str(header.get("env", "?"))), "DATA": script_json({"header": header, "rows": rows})}
    return re.sub("__(TITLE|DATA)__", lambda m: values[m.group(1)], PAGE)


def write_png(header, rows, path, episode, trace):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cycles = [r for r in cycles_of(rows) if r.get("episode") == episode]
    if not cycles:
        raise FileRuleError(trace, f"no cycles of episode {episode} (--episode) to draw")
    size = header["field_size"]
    fig, ax = plt.subplots(figsize=(6, 6))
    ax.set_facecolor("#2e7d32")
    ax.set_xlim(0, size)
    ax.set_ylim(0, size)
    ax.set_aspect("equal")
    for group, colour in (("keepers", "#1565c0"), ("takers", "#c62828")):
        for i in range(len(cycles[0][group])):
            xs = [c[group][i][0] for c in cycles]
            ys = [c[group][i][1] for c in cycles]
            ax.plot(xs, ys, color=colour, lw=1)
            ax.plot(xs[-1], ys[-1], "o", color=colour, ms=7)
            ax.annotate(("K" if group == "keepers" else "T") + str(i), (xs[-1], ys[-1]), color="white", xytext=(4, 4), textcoords="offset points")
    ax.plot([c["ball"][0] for c in cycles], [c["ball"][1] for c in cycles], color="white", lw=1.5)
    end = next((r for r in rows if r.get("episode") == episode and "end" in r), None)
    title = f"{header['env']} episode {episode}"
    if end:
        title += f": {end['seconds']} s, {end['end']}"
    ax.set_title(title)
    save_figure(fig, path, dpi=100)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("trace", help="JSON-lines trace from `game env rollout --trace`")
    parser.add_argument("-o", "--out", default=None, help="HTML page to write (default: the trace name with .html)")
    parser.add_argument("--png", help="also draw the paths of one episode into this PNG")
    parser.add_argument("--episode", type=int, default=0, help="episode for --png (default 0)")
    parser.add_argument("--max-episodes", type=int, default=20, help="episodes to put in the page (default 20)")
    args = parser.parse_args()
    out = args.out or os.path.splitext(args.trace)[0] + ".html"
    check_files(inputs=[("TRACE", args.trace)], outputs=[("-o", out), ("--png", args.png)])
    header, rows = read_trace(args.trace)
    if not cycles_of(rows):  # a page of no cycles would show nothing (its script fails on the first frame)
        raise FileRuleError(args.trace, "a header and no steps: the trace holds no cycle to show")
    rows = [r for r in rows if r.get("episode", 0) < args.max_episodes]
    if not cycles_of(rows):
        raise FileRuleError(args.trace, f"no cycle in the first {args.max_episodes} episodes (--max-episodes)")
    write_text(out, page(header, rows))
    print(out)
    if args.png:
        write_png(header, rows, args.png, args.episode, args.trace)
        print(args.png)


if __name__ == "__main__":
    run("keepaway_viewer", main)
