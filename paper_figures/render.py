#!/usr/bin/env python3
"""Renders a mesh (OFF) and the curves of straightstrip JSON files as an SVG picture.

A thin, dependency-free figure script: every figure comes from a script, never by hand.
The mesh is drawn in an axonometric view with Lambert shading so that undulation reads at a
glance; curves are drawn on top, the initial source (parent null) thicker. Upper bounds
(`upper_bound` in bound files) are drawn dashed.

  render.py MESH.off FILE.json [FILE.json ...] -o FIGURE.svg [--view top|axo] [--width 900]
"""
import argparse
import json
import math
import sys


def read_off(path):
    with open(path) as f:
        tokens = []
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                tokens.extend(line.split())
    if not tokens or not tokens[0].endswith("OFF"):
        sys.exit(f"render.py: {path}: not an OFF file")
    pos = 1
    nv, nf = int(tokens[pos]), int(tokens[pos + 1])
    pos += 3
    verts = []
    for _ in range(nv):
        verts.append(tuple(float(eval_rational(t)) for t in tokens[pos:pos + 3]))
        pos += 3
    faces = []
    for _ in range(nf):
        n = int(tokens[pos])
        faces.append(tuple(int(t) for t in tokens[pos + 1:pos + 1 + n]))
        pos += 1 + n
    return verts, faces


def eval_rational(text):
    if "/" in text:
        p, q = text.split("/")
        return float(p) / float(q)
    return float(text)


def project_fn(view, verts):
    xs = [v[0] for v in verts]
    ys = [v[1] for v in verts]
    zs = [v[2] for v in verts]
    cx, cy, cz = (min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2, (min(zs) + max(zs)) / 2
    if view == "top":
        return lambda p: (p[0] - cx, -(p[1] - cy)), (0.0, 0.0, 1.0)
    yaw, pitch = math.radians(-35), math.radians(35)

    def proj(p):
        x, y, z = p[0] - cx, p[1] - cy, p[2] - cz
        x1 = x * math.cos(yaw) - y * math.sin(yaw)
        y1 = x * math.sin(yaw) + y * math.cos(yaw)
        return (x1, -(y1 * math.sin(pitch) + z * math.cos(pitch)))

    eye = (math.sin(yaw) * math.cos(pitch), math.cos(yaw) * math.cos(pitch) * -1, math.sin(pitch))
    return proj, eye


def depth_fn(view):
    if view == "top":
        return lambda p: p[2]
    yaw, pitch = math.radians(-35), math.radians(35)
    return lambda p: -(p[0] * math.sin(yaw) + p[1] * math.cos(yaw)) * math.cos(pitch) + p[2] * math.sin(pitch)


def curves_of(doc):
    out = []
    for c in doc.get("curves", []):
        for seg in c.get("segments", []):
            out.append(([tuple(p["xyz"]) for p in seg], c.get("parent") is None, False))
    if "upper_bound" in doc:
        out.append(([tuple(p["xyz"]) for p in doc["upper_bound"]], False, True))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("mesh")
    ap.add_argument("curves", nargs="*")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--view", choices=["top", "axo"], default="axo")
    ap.add_argument("--width", type=int, default=900)
    args = ap.parse_args()

    verts, faces = read_off(args.mesh)
    proj, light = project_fn(args.view, verts)
    depth = depth_fn(args.view)
    pts2 = [proj(v) for v in verts]
    xs = [p[0] for p in pts2]
    ys = [p[1] for p in pts2]
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    scale = (args.width - 40) / max(x1 - x0, 1e-12)
    height = int((y1 - y0) * scale + 40)

    def to_px(p):
        q = proj(p)
        return ((q[0] - x0) * scale + 20, (q[1] - y0) * scale + 20)

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{args.width}" height="{height}" '
           f'viewBox="0 0 {args.width} {height}">', '<rect width="100%" height="100%" fill="white"/>']
    order = sorted(range(len(faces)), key=lambda f: sum(depth(verts[i]) for i in faces[f]) / len(faces[f]))
    lx, ly, lz = (0.3, 0.4, 0.87)
    for f in order:
        a, b, c = (verts[i] for i in faces[f][:3])
        u = (b[0] - a[0], b[1] - a[1], b[2] - a[2])
        v = (c[0] - a[0], c[1] - a[1], c[2] - a[2])
        n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        nn = math.sqrt(sum(t * t for t in n)) or 1
        shade = abs(n[0] * lx + n[1] * ly + n[2] * lz) / nn
        g = int(150 + 95 * shade)
        poly = " ".join(f"{x:.1f},{y:.1f}" for x, y in (to_px(verts[i]) for i in faces[f]))
        out.append(f'<polygon points="{poly}" fill="rgb({g},{g},{min(255, g + 8)})" stroke="rgb(120,120,130)" '
                   f'stroke-width="0.15"/>')
    colours = ["#c0392b", "#2471a3", "#1e8449", "#af601a", "#7d3c98"]
    for k, path in enumerate(args.curves):
        with open(path) as f:
            doc = json.load(f)
        for line, is_source, dashed in curves_of(doc):
            if len(line) < 2:
                continue
            pts = " ".join(f"{x:.2f},{y:.2f}" for x, y in (to_px(p) for p in line))
            width = 2.4 if is_source else 1.4
            dash = ' stroke-dasharray="5,3"' if dashed else ""
            out.append(f'<polyline points="{pts}" fill="none" stroke="{colours[k % len(colours)]}" '
                       f'stroke-width="{width}"{dash} stroke-linejoin="round"/>')
    out.append("</svg>")
    with open(args.output, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
