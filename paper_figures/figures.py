#!/usr/bin/env python3
"""The thesis' figures as PNG (thesis Figs. 1.1, 2.1, 2.2, 5.1-5.3, 5.7), one subcommand per
kind of figure, each picture from render3d.py (the one 3D renderer) or a matplotlib plot.
Called by make_figures.sh, which records every command beside its output.

  figures.py tiling MESH TILING -o PNG [--size WxH] [--elev E --azim A]
  figures.py panel -o PNG --size WxH --columns N [--elev E --azim A] MESH TILING LABEL ...
  figures.py profiles TILING -o PNG [--size WxH] [--strips N]
  figures.py timing -o PNG --bench TSV --table CSV [--size WxH]
  figures.py baseline -o PNG --size WxH --columns N MESH TILING REPORT LABEL ...
  figures.py table ROWS.tsv --md MD --csv CSV --machine TEXT
  figures.py index --manifest TSV --out DIR --elapsed S --machine TEXT --mode full|quick
"""
import argparse
import csv
import html
import json
import math
import os
import re

import numpy as np

import render3d
from render3d import new_figure, save


def size(text):
    w, h = text.lower().split("x")
    return int(w), int(h)


def tiling_numbers(doc):
    """The figures under a picture: strips, severed curves, usage (the tiling file's own)."""
    stats = doc.get("stats", {})
    return "%d strips, %d severed, usage %.1f %%" % (
        len(doc.get("strips", [])), stats.get("severed_curves", 0), 100 * doc.get("material_usage", 0))


def draw_tiling(ax, mesh, tiling, args, highlights=()):
    verts, faces = render3d.read_off(mesh)
    doc, curves = render3d.read_curves(tiling)
    render3d.draw(ax, verts, faces, curves, render3d.strip_colours(doc, curves), elev=args.elev,
                  azim=args.azim, highlights=highlights)
    return doc


def cmd_tiling(args):
    """One tiling in 3D; --bound adds a bound file's upper bound U in red and the user's point
    p as a red dot (thesis Fig. 1.1(a))."""
    w, h = size(args.size)
    fig = new_figure(w, h)
    ax = fig.add_axes([-0.2, -0.2, 1.4, 1.4], projection="3d")
    highlights = []
    if args.bound:
        bound = json.load(open(args.bound))
        highlights.append((np.array([p["xyz"] for p in bound["upper_bound"]]), "#e0201b", 1.6))
    doc = draw_tiling(ax, args.mesh, args.tiling, args, highlights)
    text = tiling_numbers(doc)
    if args.bound:
        p = np.array(doc["parameters"]["snapped_point"]["xyz"])
        ax.scatter(*p, color="#e0201b", s=60, depthshade=False, zorder=10)
        text += "; red: the point p and the upper bound U of S on side +1"
    fig.text(0.5, 0.03, text, ha="center", fontsize=13)
    save(fig, args.output)


def panel_cells(fig, n, columns, caption_height=0.09):
    """Axes rectangles of an n-picture panel, `columns` wide, a caption band under each."""
    rows = math.ceil(n / columns)
    cw, ch = 1 / columns, 1 / rows
    cells = []
    for k in range(n):
        r, c = divmod(k, columns)
        x0, y0 = c * cw, 1 - (r + 1) * ch
        # The 3D axes reach 8 % beyond their cell: mplot3d leaves a wide margin round the box.
        gx, gy = 0.08 * cw, 0.08 * (1 - caption_height) * ch
        cells.append(((x0 - gx, y0 + caption_height * ch - gy, cw + 2 * gx, (1 - caption_height) * ch + 2 * gy),
                      (x0 + cw / 2, y0 + 0.5 * caption_height * ch)))
    return cells


def cmd_panel(args):
    """Pictures side by side, each with its strips, severed curves and usage under it;
    --mark-transition marks the first severed one after unsevered ones (thesis Fig. 5.1)."""
    triples = [args.items[i:i + 3] for i in range(0, len(args.items), 3)]
    w, h = size(args.size)
    fig = new_figure(w, h)
    unsevered_seen, marked = False, False
    for (rect, text_at), (mesh, tiling, label) in zip(panel_cells(fig, len(triples), args.columns), triples):
        ax = fig.add_axes(rect, projection="3d")
        doc = draw_tiling(ax, mesh, tiling, args)
        severed = doc.get("stats", {}).get("severed_curves", 0)
        text = "%s\n%s" % (label, tiling_numbers(doc))
        colour = "black"
        if args.mark_transition and severed and unsevered_seen and not marked:
            text, colour, marked = "severing begins: " + text, "#c00000", True
        unsevered_seen = unsevered_seen or severed == 0
        fig.text(*text_at, text, ha="center", va="center", fontsize=12, color=colour,
                 fontweight="bold" if colour != "black" else "normal")
    save(fig, args.output)


def cmd_profiles(args):
    """Thesis Fig. 1.1(b): strips' widths over δ-wide material rectangles (yellow)."""
    import matplotlib.pyplot as plt
    doc = json.load(open(args.tiling))
    delta = doc["parameters"]["width"]
    strips = [s for s in doc["strips"] if s["width_profile"]]
    # Spread over the tiling: every k-th strip up to --strips of them.
    step = max(1, len(strips) // args.strips)
    chosen = strips[::step][:args.strips]
    w, h = size(args.size)
    fig = new_figure(w, h)
    ax = fig.add_axes([0.08, 0.1, 0.9, 0.82])
    gap = 0.6 * delta
    for k, s in enumerate(chosen):
        y0 = k * (delta + gap)
        prof = np.array(s["width_profile"])
        ax.add_patch(plt.Rectangle((0, y0), s["inner_length"], delta, color="#f7e26b", zorder=1))
        ax.fill_between(prof[:, 0], y0, y0 + prof[:, 1], color="#2e6fd8", zorder=2, lw=0)
        ax.text(-0.02 * s["inner_length"], y0 + delta / 2, "curve %d, side %+d" % (s["inner"], s["side"]), ha="right", va="center", fontsize=10)
    ax.set_xlim(-0.15 * max(s["inner_length"] for s in chosen), 1.02 * max(s["inner_length"] for s in chosen))
    ax.set_ylim(-gap, len(chosen) * (delta + gap))
    ax.set_aspect("auto")
    ax.set_yticks([])
    ax.set_xlabel("arclength along the inner curve (mesh units); rectangles δ = %g wide (height exaggerated)" % delta)
    ax.set_title("Width profiles of %d of %d strips (blue) over δ-wide material (yellow)" % (len(chosen), len(doc["strips"])))
    save(fig, args.output)


def read_bench_ladders(path):
    """Per mesh label: [(faces, seconds)] of the double kernel's tiled rows of tile_table.sh."""
    ladders = {}
    header = None
    for line in open(path):
        if line.startswith("#"):
            continue
        f = line.rstrip("\n").split("\t")
        if header is None:
            header = f
            continue
        row = dict(zip(header, f))
        if row.get("status") == "tiled" and row.get("kernel") == "double":
            ladders.setdefault(row["mesh"], []).append((int(row["faces"]), float(row["seconds"])))
    return ladders


def fit_exponent(points):
    xs = np.log([n for n, _ in points])
    ys = np.log([t for _, t in points])
    b, a = np.polyfit(xs, ys, 1)
    return b, a


def cmd_timing(args):
    """Thesis Fig. 5.7: seconds against faces, log-log, fitted exponents and an n^1.5 guide."""
    w, h = size(args.size)
    fig = new_figure(w, h)
    ax = fig.add_axes([0.09, 0.09, 0.62, 0.84])
    ladders = read_bench_ladders(args.bench)
    colours = iter(["C0", "C1", "C2", "C3", "C4", "C5", "C6", "C8", "C9"])
    for label, pts in ladders.items():
        pts = sorted(p for p in pts if p[1] > 0)
        if len(pts) < 3:
            continue
        b, a = fit_exponent(pts)
        c = next(colours, "C7")
        ax.loglog(*zip(*pts), "o", color=c, ms=5)
        xs = np.array([pts[0][0], pts[-1][0]])
        ax.loglog(xs, np.exp(a) * xs ** b, "-", color=c, lw=1.2, label="%s (here): n^%.2f" % (label, b))
    table = list(csv.DictReader(open(args.table)))
    ours = [(int(r["faces"]), float(r["seconds"])) for r in table if r["faces"] and float(r["seconds"]) > 0]
    if ours:
        ax.loglog(*zip(*ours), "rs", ms=7, label="Table 5.1 analogues, this run")
    thesis = [(r["mesh"], float(r["thesis_faces"]), r["thesis_seconds"]) for r in table]
    tp = [(n, 0.5 if s.startswith("<") else float(s)) for _, n, s in thesis]
    ax.loglog(*zip(*tp), "k^", ms=8, label="thesis Table 5.1 (2.6 GHz Pentium 4; '<1' drawn at 0.5)")
    # Points at the same (faces, seconds) (Skull and Hood, Hat and Taller hat) share one label.
    labels = {}
    for (name, n, _), (_, t) in zip(thesis, tp):
        labels.setdefault((n, t), []).append(name)
    for (n, t), names in labels.items():
        ax.annotate(", ".join(names), (n, t), textcoords="offset points", xytext=(5, -10), fontsize=8)
    b, a = fit_exponent(tp)
    xs = np.array([min(n for n, _ in tp), max(n for n, _ in tp)])
    ax.loglog(xs, np.exp(a) * xs ** b, "k--", lw=1, label="thesis fit: n^%.2f" % b)
    guide_x = np.array([800, 25000])
    ax.loglog(guide_x, tp[0][1] * (guide_x / 1000) ** 1.5, ":", color="grey", lw=1.5, label="n^1.5 guide")
    ax.set_xlabel("faces n")
    ax.set_ylabel("seconds (tile, double kernel here)")
    ax.set_title("Run time against faces (thesis Fig. 5.7)")
    ax.grid(True, which="both", lw=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    save(fig, args.output)


def failing_runs(report, doc):
    """Where check's width test fails: polylines of the curves' failing arclength runs, parsed
    from the report's failure lines ("curve C ...: d/δ up to R ... for arclength a..b of
    segments[k]"), with d/δ per run."""
    by_id = {c["id"]: c for c in doc["curves"]}
    runs = []
    for line in report["checks"]["width"]["failures"]:
        m = re.search(r"curve (\d+) .*?d/δ up to ([0-9.]+).*?arclength ([0-9.e+-]+)\.\.([0-9.e+-]+) of segments\[(\d+)\]", line)
        if not m:
            continue
        cid, ratio, a, b, k = int(m[1]), float(m[2]), float(m[3]), float(m[4]), int(m[5])
        pl = np.array([p["xyz"] for p in by_id[cid]["segments"][k]])
        s = np.concatenate([[0], np.cumsum(np.linalg.norm(np.diff(pl, axis=0), axis=1))])
        keep = (s >= a - 1e-9) & (s <= b + 1e-9)
        at = lambda x: [np.interp(x, s, pl[:, i]) for i in range(3)]  # noqa: E731
        piece = np.vstack([at(a)] + list(pl[keep]) + [at(b)])
        runs.append((piece, ratio))
    return runs


def cmd_baseline(args):
    """Thesis Fig. 2.1: parameter-domain lines mapped to the surface, where check's width
    test fails drawn red over them (the thesis: strips that are not straight)."""
    quads = [args.items[i:i + 4] for i in range(0, len(args.items), 4)]
    w, h = size(args.size)
    fig = new_figure(w, h)
    for (rect, text_at), (mesh, tiling, report_path, label) in zip(panel_cells(fig, len(quads), args.columns, 0.12), quads):
        ax = fig.add_axes(rect, projection="3d")
        report = json.load(open(report_path))
        doc = json.load(open(tiling))
        runs = failing_runs(report, doc)
        highlights = [(p, "#e0201b", 2.0) for p, _ in runs]
        draw_tiling(ax, mesh, tiling, args, highlights)
        width = report["checks"]["width"]["figures"]
        fig.text(*text_at, "%s\n%s; worst d/δ %.2f, %d failing runs (red)" % (
            label, tiling_numbers(doc), width["worst_ratio"], len(runs)), ha="center", va="center", fontsize=11)
    save(fig, args.output)


def cmd_table(args):
    """Table 5.1 side by side, as CSV (every column) and Markdown (for people)."""
    rows = list(csv.DictReader(open(args.rows), delimiter="\t"))
    with open(args.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    lines = ["| mesh | thesis faces | thesis s (P4 2.6 GHz) | thesis usage | analogue here | faces | s here | "
             "strips | severed | usage | worst d/δ | check |",
             "|---|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---|"]
    for r in rows:
        if not r["faces"]:
            lines.append("| %s | %s | %s | %s %% | %s: %s | – | – | – | – | – | – | not produced |" % (
                r["mesh"], r["thesis_faces"], r["thesis_seconds"], r["thesis_usage"], r["analogue"],
                r["note"].replace("|", "/")))
            continue
        lines.append("| %s | %s | %s | %s %% | %s%s | %s | %s | %s | %s | %s %% | %s | %s |" % (
            r["mesh"], r["thesis_faces"], r["thesis_seconds"], r["thesis_usage"], r["analogue"],
            " (%s)" % r["note"] if r["note"] else "", r["faces"], r["seconds"], r["strips"],
            r["severed_curves"], r["usage"], r["worst_ratio"], r["check"]))
    lines.append("")
    lines.append("Seconds here: `tile`'s wall time on %s (double kernel, δ = 0.1)." % args.machine)
    open(args.md, "w").write("\n".join(lines) + "\n")


FIGURES = [  # (key in the manifest, thesis number, files shown)
    ("table-5.1", "Table 5.1", ["table-5.1.md"]),
    ("fig-1.1a", "Figure 1.1 (a)", ["fig-1.1a.png"]),
    ("fig-1.1b", "Figure 1.1 (b)", ["fig-1.1b.png"]),
    ("fig-2.1", "Figure 2.1", ["fig-2.1.png"]),
    ("fig-2.2", "Figure 2.2", ["fig-2.2.png"]),
    ("fig-3.2", "Figure 3.2", ["fig-3.2.png"]),
    ("fig-5.1", "Figure 5.1", ["fig-5.1.png"]),
    ("fig-5.2", "Figure 5.2", ["fig-5.2.png"]),
    ("fig-5.3", "Figure 5.3", ["fig-5.3.png"]),
    ("fig-5.7", "Figure 5.7", ["fig-5.7.png"]),
]


def markdown_table_html(path):
    rows = [l.strip().strip("|").split("|") for l in open(path) if l.startswith("|")]
    notes = [l.strip() for l in open(path) if l.strip() and not l.startswith("|")]
    head, body = rows[0], rows[2:]
    cell = lambda tag, c: "<%s>%s</%s>" % (tag, html.escape(c.strip()), tag)  # noqa: E731
    out = ["<table>", "<tr>" + "".join(cell("th", c) for c in head) + "</tr>"]
    out += ["<tr>" + "".join(cell("td", c) for c in r) + "</tr>" for r in body]
    out.append("</table>")
    out += ["<p>%s</p>" % html.escape(n.replace("`", "")) for n in notes]
    return "\n".join(out)


def cmd_index(args):
    """index.html: every figure and table with its thesis number, caption and commands."""
    captions, commands = {}, {}
    for line in open(args.manifest):
        kind, key, text = line.rstrip("\n").split("\t", 2)
        text = text.replace(args.work, "$WORK") if args.work else text
        if kind == "caption":
            captions[key] = text
        else:
            commands.setdefault(key, []).append(text)
    parts = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>straightstrip: the thesis reproduced</title>",
             "<style>body{font-family:sans-serif;max-width:1300px;margin:auto;padding:1em}"
             "img{max-width:100%;border:1px solid #ccc}table{border-collapse:collapse;font-size:13px}"
             "td,th{border:1px solid #bbb;padding:3px 6px}pre{background:#f4f4f4;padding:6px;font-size:11px;"
             "white-space:pre-wrap}</style></head><body>",
             "<h1>Kahlert (2009), Table 5.1 and figures, reproduced on synthetic analogues</h1>",
             "<p>Regenerated by <code>paper_figures/make_figures.sh%s</code> in %d s wall, %d s CPU (%s mode) "
             "on %s, shared with other jobs; commit and every command's output in "
             "<a href='commands.txt'>commands.txt</a>. $WORK is the script's temporary folder.</p>" % (
                 " --quick" if args.mode == "quick" else "", args.elapsed, args.cpu, args.mode,
                 html.escape(args.machine))]
    for key, number, files in FIGURES:
        parts.append("<h2>%s</h2>" % number)
        for f in files:
            if f.endswith(".md"):
                parts.append(markdown_table_html(os.path.join(args.out, f)))
            else:
                parts.append("<img src='%s' alt='%s'>" % (f, number))
        parts.append("<p>%s</p>" % html.escape(captions.get(key, "")))
        parts.append("<pre>%s</pre>" % html.escape("\n".join(commands.get(key, []))))
    parts.append("</body></html>")
    open(os.path.join(args.out, "index.html"), "w").write("\n".join(parts))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True)

    def camera(q):
        q.add_argument("--elev", type=float, default=35)
        q.add_argument("--azim", type=float, default=-60)
        q.add_argument("-o", "--output", required=True)

    q = sub.add_parser("tiling")
    q.add_argument("mesh")
    q.add_argument("tiling")
    q.add_argument("--size", default="1200x900")
    q.add_argument("--bound", help="a bound file whose upper bound is drawn")
    camera(q)
    q = sub.add_parser("panel")
    q.add_argument("items", nargs="+", help="MESH TILING LABEL, repeated")
    q.add_argument("--size", required=True)
    q.add_argument("--columns", type=int, default=2)
    q.add_argument("--mark-transition", action="store_true")
    camera(q)
    q = sub.add_parser("profiles")
    q.add_argument("tiling")
    q.add_argument("--size", default="1200x900")
    q.add_argument("--strips", type=int, default=6)
    q.add_argument("-o", "--output", required=True)
    q = sub.add_parser("timing")
    q.add_argument("--bench", required=True)
    q.add_argument("--table", required=True)
    q.add_argument("--size", default="1200x800")
    q.add_argument("-o", "--output", required=True)
    q = sub.add_parser("baseline")
    q.add_argument("items", nargs="+", help="MESH TILING CHECK_REPORT LABEL, repeated")
    q.add_argument("--size", required=True)
    q.add_argument("--columns", type=int, default=2)
    camera(q)
    q = sub.add_parser("table")
    q.add_argument("rows")
    q.add_argument("--md", required=True)
    q.add_argument("--csv", required=True)
    q.add_argument("--machine", required=True)
    q = sub.add_parser("index")
    q.add_argument("--manifest", required=True)
    q.add_argument("--out", required=True)
    q.add_argument("--elapsed", type=int, required=True)
    q.add_argument("--cpu", type=int, required=True)
    q.add_argument("--machine", required=True)
    q.add_argument("--mode", required=True)
    q.add_argument("--work", default="")
    args = p.parse_args()
    {"tiling": cmd_tiling, "panel": cmd_panel, "profiles": cmd_profiles, "timing": cmd_timing,
     "baseline": cmd_baseline, "table": cmd_table, "index": cmd_index}[args.cmd](args)


if __name__ == "__main__":
    main()
