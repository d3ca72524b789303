"""The one 3D renderer of the figures (thesis Figs. 1.1, 2.1, 2.2, 5.1-5.3): a mesh shaded,
its strips coloured and its curves drawn, from a fixed camera, with matplotlib's mplot3d
(Agg backend, no display needed).

Faces and curve segments go into one Poly3DCollection, so that mplot3d's depth sort hides
the curves behind nearer parts of the surface; each curve is moved towards the camera by
about one face size so that it sorts in front of the face it lies on.
"""
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

# Strip colours, alternating so that neighbours differ (light, so that curves read on them).
STRIP_COLOURS = ["#f4d58d", "#9cc9e8", "#b8e0a8", "#f2b5a7", "#d3c0ea", "#f7e3b0"]
MESH_COLOUR = "#d9d9d9"
CURVE_COLOUR = "#1a3c8f"
SOURCE_COLOUR = "#1565ff"


def read_off(path):
    tokens = []
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                tokens.extend(line.split())
    if not tokens or not tokens[0].endswith("OFF"):
        raise SystemExit(f"render3d: {path}: not an OFF file")
    nv, nf = int(tokens[1]), int(tokens[2])
    pos = 4
    verts = np.array([[rational(t) for t in tokens[pos + 3 * i:pos + 3 * i + 3]] for i in range(nv)])
    pos += 3 * nv
    faces = []
    for _ in range(nf):
        n = int(tokens[pos])
        corners = [int(t) for t in tokens[pos + 1:pos + 1 + n]]
        faces.extend([corners[0], corners[k], corners[k + 1]] for k in range(1, n - 1))
        pos += 1 + n
    return verts, np.array(faces, dtype=int)


def rational(text):
    if "/" in text:
        p, q = text.split("/")
        return float(p) / float(q)
    return float(text)


def read_curves(path):
    """Curves of a tiling (or curve) file: [(id, parent, [polyline xyz arrays])]."""
    doc = json.load(open(path))
    curves = []
    for c in doc.get("curves", []):
        polylines = [np.array([p["xyz"] for p in seg]) for seg in c["segments"] if len(seg) > 1]
        curves.append((c["id"], c.get("parent"), polylines))
    return doc, curves


def view_vector(elev, azim):
    e, a = np.radians(elev), np.radians(azim)
    return np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])


def shade(colours, normals, light):
    """Lambert shading, two-sided (either face of an open surface may be seen)."""
    lambert = np.abs(normals @ light)
    rgb = np.array([matplotlib.colors.to_rgb(c) for c in colours])
    return np.clip(rgb * (0.45 + 0.55 * lambert)[:, None], 0, 1)


def strip_of_points(centroids, doc, curves):
    """Index into doc['strips'] per (face centroid) point: the strip bounded by the two curves
    nearest to it (a picture's approximation: a face cut by a curve gets one side's colour)."""
    strips = doc.get("strips", [])
    if not strips or not curves:
        return None
    points, owner = [], []
    for cid, _, polylines in curves:
        for pl in polylines:
            # Midpoints as well as points, so that long straight runs are sampled.
            dense = np.vstack([pl, 0.5 * (pl[1:] + pl[:-1])])
            points.append(dense)
            owner.extend([cid] * len(dense))
    points, owner = np.vstack(points), np.array(owner)
    by_pair = {}
    outward = {}
    for k, s in enumerate(strips):
        if s.get("outer") is not None:
            by_pair[frozenset((s["inner"], s["outer"]))] = k
        outward.setdefault(s["inner"], k)
    result = np.zeros(len(centroids), dtype=int)
    ids = np.unique(owner)
    for start in range(0, len(centroids), 512):
        c = centroids[start:start + 512]
        d = np.sqrt(((c[:, None, :] - points[None, :, :]) ** 2).sum(axis=2))
        # Nearest point of each curve, then the two nearest curves.
        per_curve = np.stack([d[:, owner == i].min(axis=1) for i in ids], axis=1)
        order = np.argsort(per_curve, axis=1)
        for row, (a, b) in enumerate(order[:, :2] if len(ids) > 1 else np.repeat(order, 2, axis=1)):
            pair = frozenset((ids[a], ids[b]))
            result[start + row] = by_pair.get(pair, outward.get(ids[a], 0))
    return result


def draw(ax, verts, faces, curves=(), face_colours=None, elev=30, azim=-60, highlights=(),
         curve_width=0.8, zoom=1.0):
    """Draws the mesh and curves on a 3D axis. `highlights`: [(polyline xyz, colour, width)]
    drawn like curves (e.g. where a width check fails)."""
    tri = verts[faces]
    while len(tri) < 4000:  # smaller faces: smoother strip borders and a finer depth sort
        tri = subdivide(tri)
    if callable(face_colours):
        colours = face_colours(tri.mean(axis=1))
    else:
        colours = face_colours if face_colours is not None else [MESH_COLOUR] * len(tri)
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normals /= np.maximum(np.linalg.norm(normals, axis=1), 1e-300)[:, None]
    view = view_vector(elev, azim)
    light = view + np.array([0.3, -0.2, 0.6])
    light /= np.linalg.norm(light)
    rgb = shade(colours, normals, light)
    edge = np.sqrt(((tri[:, 1] - tri[:, 0]) ** 2).sum(axis=1)).mean()
    lift = 3.0 * edge * view
    polys = list(tri)
    face_rgba = [tuple(c) + (1.0,) for c in rgb]
    edge_rgba = list(face_rgba)  # edges in the face's colour close the seams between faces
    # Curve widths in units of 1/1000 of the bounding box's diagonal.
    unit = 1e-3 * np.linalg.norm(verts.max(axis=0) - verts.min(axis=0))
    for cid, parent, polylines in curves:
        colour = SOURCE_COLOUR if parent is None else CURVE_COLOUR
        width = 2.0 * curve_width if parent is None else curve_width
        for pl in polylines:
            add_ribbon(pl + lift, colour, width * unit, view, polys, face_rgba, edge_rgba)
    for pl, colour, width in highlights:
        add_ribbon(np.asarray(pl) + 1.3 * lift, colour, width * unit, view, polys, face_rgba, edge_rgba)
    coll = Poly3DCollection(polys, facecolors=face_rgba, edgecolors=edge_rgba, linewidths=0.3)
    ax.add_collection3d(coll)
    lo, hi = verts.min(axis=0), verts.max(axis=0)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_zlim(lo[2], hi[2])
    # Equal scale on the three axes (the surface's true shape), the box filling the axes.
    ax.set_box_aspect(np.maximum(hi - lo, 1e-3 * (hi - lo).max()), zoom=zoom)
    ax.view_init(elev=elev, azim=azim)
    ax.set_axis_off()
    ax.set_facecolor("none")  # panels' axes overlap their neighbours a little


def subdivide(tri):
    """Each triangle into four at its edge midpoints."""
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    ab, bc, ca = (a + b) / 2, (b + c) / 2, (c + a) / 2
    parts = [np.stack(p, axis=1) for p in ((a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca))]
    return np.concatenate(parts)


def add_ribbon(pl, colour, half_width, view, polys, face_rgba, edge_rgba):
    """A curve as thin quads across the view direction: filled polygons sort with the faces,
    whereas mplot3d does not reorder line widths with its depth sort."""
    rgba = matplotlib.colors.to_rgba(colour)
    for a, b in zip(pl[:-1], pl[1:]):
        across = np.cross(b - a, view)
        n = np.linalg.norm(across)
        if n == 0:
            continue
        across *= half_width / n
        polys.append(np.array([a - across, b - across, b + across, a + across]))
        face_rgba.append(rgba)
        edge_rgba.append(rgba)


def strip_colours(doc, curves):
    """For draw(): the faces coloured by strip, computed on the faces as drawn."""
    def colours(centroids):
        strip = strip_of_points(centroids, doc, curves)
        if strip is None:
            return [MESH_COLOUR] * len(centroids)
        return [STRIP_COLOURS[s % len(STRIP_COLOURS)] for s in strip]
    return colours


def new_figure(width_px, height_px, dpi=100):
    """A figure of exactly width_px x height_px pixels when saved at `dpi` (never 'tight')."""
    return plt.figure(figsize=(width_px / dpi, height_px / dpi), dpi=dpi)


def save(fig, path, dpi=100, colours=128):
    """PNG with a palette of `colours` (shaded pictures are many near-equal colours; a palette
    keeps each file a few hundred KB)."""
    import io

    from PIL import Image
    buf = io.BytesIO()
    fig.savefig(buf, dpi=dpi, format="png")
    plt.close(fig)
    buf.seek(0)
    Image.open(buf).convert("RGB").quantize(colors=colours).save(path, optimize=True)
