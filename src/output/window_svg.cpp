#include "output/window_svg.h"

#include "output/atomic_file.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace straightstrip {
namespace {

using D3 = std::array<double, 3>;
struct P2 {
  double x = 0, y = 0;
};

P2 operator+(P2 a, P2 b) { return {a.x + b.x, a.y + b.y}; }
P2 operator-(P2 a, P2 b) { return {a.x - b.x, a.y - b.y}; }
P2 operator*(double s, P2 a) { return {s * a.x, s * a.y}; }
double dot2(P2 a, P2 b) { return a.x * b.x + a.y * b.y; }
double norm2d(P2 a) { return std::hypot(a.x, a.y); }

D3 sub3(const D3& a, const D3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot3(const D3& a, const D3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm3(const D3& a) { return std::sqrt(dot3(a, a)); }
D3 cross3(const D3& a, const D3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// One unfolded face: its 3D corners and their places in the plane of the picture.
struct Chart {
  std::array<D3, 3> p;
  std::array<P2, 3> c;

  // A 3D vector tangent to the face, by its coordinates along the face's two edges from
  // corner 0 (least squares, so a point slightly off the plane still lands sensibly).
  P2 vector(const D3& v) const {
    const D3 e1 = sub3(p[1], p[0]), e2 = sub3(p[2], p[0]);
    const double a = dot3(e1, e1), b = dot3(e1, e2), d = dot3(e2, e2);
    const double r1 = dot3(v, e1), r2 = dot3(v, e2), det = a * d - b * b;
    const double u = (r1 * d - r2 * b) / det, w = (a * r2 - b * r1) / det;
    return u * (c[1] - c[0]) + w * (c[2] - c[0]);
  }
  P2 point(const D3& x) const { return c[0] + vector(sub3(x, p[0])); }
};

template <Kernel K>
D3 corner3(const Mesh<K>& mesh, int f, int i) {
  return mesh.point(mesh.face(f)[i]).to_double();
}

// Breadth-first hinge unfolding around `centre`; chart_of[f] indexes `charts` or is -1.
template <Kernel K>
void unfold(const Mesh<K>& mesh, int centre, int rings, std::vector<Chart>& charts, std::vector<int>& order,
            std::vector<int>& chart_of) {
  chart_of.assign(mesh.num_faces(), -1);
  Chart first;
  for (int i = 0; i < 3; ++i) first.p[i] = corner3(mesh, centre, i);
  const D3 e1 = sub3(first.p[1], first.p[0]), e2 = sub3(first.p[2], first.p[0]);
  const double l1 = norm3(e1);
  first.c = {P2{0, 0}, P2{l1, 0}, P2{dot3(e1, e2) / l1, norm3(cross3(e1, e2)) / l1}};
  charts.push_back(first);
  order.push_back(centre);
  chart_of[centre] = 0;
  std::deque<std::pair<int, int>> queue{{centre, 0}};
  while (!queue.empty()) {
    const auto [f, depth] = queue.front();
    queue.pop_front();
    if (depth >= rings) continue;
    for (int i = 0; i < 3; ++i) {
      const int t = mesh.twin(3 * f + i);
      if (t < 0) continue;
      const int g = Mesh<K>::face_of(t), j = t - 3 * g;
      if (chart_of[g] >= 0) continue;
      // Edge t runs from b = face(f)[(i+1)%3] to a = face(f)[i]; g lies on its left.
      const Chart& cf = charts[chart_of[f]];
      const P2 a2 = cf.c[i], b2 = cf.c[(i + 1) % 3];
      Chart cg;
      for (int k = 0; k < 3; ++k) cg.p[k] = corner3(mesh, g, k);
      const D3 u3 = sub3(cg.p[(j + 1) % 3], cg.p[j]), w3 = sub3(cg.p[(j + 2) % 3], cg.p[j]);
      const double len = norm3(u3);
      const P2 u = (1 / norm2d(a2 - b2)) * (a2 - b2), left{-u.y, u.x};
      cg.c[j] = b2;
      cg.c[(j + 1) % 3] = a2;
      cg.c[(j + 2) % 3] = b2 + (dot3(w3, u3) / len) * u + (norm3(cross3(u3, w3)) / len) * left;
      chart_of[g] = static_cast<int>(charts.size());
      charts.push_back(cg);
      order.push_back(g);
      queue.push_back({g, depth + 1});
    }
  }
}

// Sutherland–Hodgman step: keeps the part of `poly` where dot(n, x − q) ≥ 0 (up to `tol`).
std::vector<P2> clip(const std::vector<P2>& poly, P2 q, P2 n, double tol) {
  const double len = norm2d(n);
  if (len == 0 || poly.empty()) return poly;
  n = (1 / len) * n;
  std::vector<P2> out;
  for (size_t i = 0; i < poly.size(); ++i) {
    const P2 a = poly[i], b = poly[(i + 1) % poly.size()];
    const double ga = dot2(n, a - q), gb = dot2(n, b - q);
    if (ga >= -tol) out.push_back(a);
    if ((ga >= -tol) != (gb >= -tol)) {
      const P2 x = a + (ga / (ga - gb)) * (b - a);
      if (out.empty() || norm2d(x - out.back()) > tol) out.push_back(x);
    }
  }
  while (out.size() > 1 && norm2d(out.front() - out.back()) <= tol) out.pop_back();
  return out;
}

// The region of window w in the chart of its face: the triangle, right of ray 0, left of
// ray 1 and, for a linear window, in front of the source line.
template <Kernel K>
std::vector<P2> window_region(const Chart& chart, const Window<K>& w) {
  std::vector<P2> poly(chart.c.begin(), chart.c.end());
  const double tol = 1e-9 * (norm2d(chart.c[1] - chart.c[0]) + norm2d(chart.c[2] - chart.c[0]));
  const P2 b0 = chart.point(w.base[0].to_double()), d0 = chart.vector(w.dir[0].to_double());
  const P2 b1 = chart.point(w.base[1].to_double()), d1 = chart.vector(w.dir[1].to_double());
  poly = clip(poly, b0, P2{d0.y, -d0.x}, tol);  // orientation(dir0, x − base0) ≤ 0
  poly = clip(poly, b1, P2{-d1.y, d1.x}, tol);  // orientation(dir1, x − base1) ≥ 0
  if (w.kind == WindowKind::linear)
    poly = clip(poly, chart.point(w.source_point.to_double()), chart.vector(w.axis.to_double()), tol);
  return poly;
}

// Whether surface point p lies on face f (a corner, an edge or the inside of f).
template <Kernel K>
bool on_face(const Mesh<K>& mesh, const SurfacePoint<K>& p, int f) {
  switch (p.kind) {
    case PointKind::face: return p.face == f;
    case PointKind::edge:
      return Mesh<K>::face_of(p.halfedge) == f || (mesh.twin(p.halfedge) >= 0 && Mesh<K>::face_of(mesh.twin(p.halfedge)) == f);
    case PointKind::vertex: {
      const auto& v = mesh.face(f);
      return v[0] == p.vertex || v[1] == p.vertex || v[2] == p.vertex;
    }
  }
  return false;
}

template <Kernel K>
int face_holding(const Mesh<K>& mesh, const SurfacePoint<K>& p) {
  if (p.face >= 0) return p.face;
  if (p.kind == PointKind::edge) return Mesh<K>::face_of(p.halfedge);
  if (p.kind == PointKind::vertex) return Mesh<K>::face_of(mesh.vertex_halfedge(p.vertex));
  return 0;
}

// Maps picture coordinates (y up) to SVG pixels (y down).
struct Frame {
  double min_x = 0, max_y = 0, scale = 1, margin = 0, top = 0;
  double px(P2 p) const { return margin + (p.x - min_x) * scale; }
  double py(P2 p) const { return top + (max_y - p.y) * scale; }
  std::string operator()(P2 p) const {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.2f,%.2f", px(p), py(p));
    return buf;
  }
};

std::string points_attr(const Frame& frame, const std::vector<P2>& poly) {
  std::string s;
  for (const P2& p : poly) s += frame(p) + " ";
  return s;
}

std::string line(const Frame& frame, P2 a, P2 b, const std::string& style) {
  return "<polyline points=\"" + frame(a) + " " + frame(b) + "\" " + style + "/>\n";
}

}  // namespace

template <Kernel K>
void write_windows_svg(const std::string& path, const Mesh<K>& mesh, const WindowPropagation<K>& windows,
                       const Polyline<K>& source, const UpperBound<K>& bound, const WindowSvgOptions& options) {
  int centre = options.centre_face;
  if (centre < 0 && !bound.convex_corners.empty()) centre = bound.convex_corners.front().face;
  if (centre < 0 && !source.points.empty()) centre = face_holding(mesh, source.points[source.points.size() / 2]);
  if (centre < 0 || centre >= mesh.num_faces())
    throw std::runtime_error("write_windows_svg: no valid centre face for " + path);

  std::vector<Chart> charts;
  std::vector<int> order, chart_of;
  unfold(mesh, centre, std::max(0, options.rings), charts, order, chart_of);

  // Fit the unfolded faces to the width, y up, with room for the title above and the
  // legend below.
  double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x, min_y = min_x, max_y = -min_x;
  const auto extend = [&](P2 p) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x), min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  };
  for (const Chart& c : charts)
    for (const P2& p : c.c) extend(p);
  const double diameter = std::max(max_x - min_x, max_y - min_y);

  // Convex corners (drawn last): the dot, and the two lines bounding the admissible cone,
  // which may reach out of the unfolded faces.
  std::vector<P2> corner_dots, cone_lines;
  for (const ConvexCorner<K>& corner : bound.convex_corners) {
    if (corner.face < 0 || chart_of[corner.face] < 0) continue;
    const Chart& c = charts[chart_of[corner.face]];
    const P2 p = c.point(corner.point.xyz.to_double());
    corner_dots.push_back(p);
    for (const Vec3<K>& d3 : {corner.incoming, corner.outgoing}) {
      const P2 d = c.vector(d3.to_double());
      if (norm2d(d) == 0) continue;
      const P2 e = (0.06 * diameter / norm2d(d)) * d;
      cone_lines.insert(cone_lines.end(), {p - e, p + e});
      extend(p - e), extend(p + e);
    }
  }

  const double margin = 20, title_h = 56, legend_h = 70;
  Frame frame{min_x, max_y, (options.width_px - 2 * margin) / std::max(max_x - min_x, 1e-300), margin, title_h};
  const double height = title_h + (max_y - min_y) * frame.scale + legend_h;

  std::ostringstream body;
  for (int f : order)
    body << "<polygon points=\"" << points_attr(frame, {charts[chart_of[f]].c.begin(), charts[chart_of[f]].c.end()})
         << "\" fill=\"#e4e4e4\" stroke=\"#9a9a9a\" stroke-width=\"0.5\"/>\n";

  int drawn = 0, linear = 0, vertex = 0, dominated = 0;
  for (int f : order) {
    for (int id : windows.windows_in_face(f)) {
      const Window<K>& w = windows.windows()[id];
      const std::vector<P2> region = window_region(charts[chart_of[f]], w);
      if (region.size() < 3) continue;
      ++drawn;
      const bool lin = w.kind == WindowKind::linear;
      std::string fill = lin ? "#8fb8ee" : "#f6b26b", stroke = lin ? "#2f5f9e" : "#b35f00";
      if (w.dominated) {
        ++dominated;
        fill = "url(#hatch)";
      } else {
        ++(lin ? linear : vertex);
      }
      body << "<polygon points=\"" << points_attr(frame, region) << "\" fill=\"" << fill
           << "\" fill-opacity=\"0.45\" stroke=\"" << stroke
           << "\" stroke-width=\"0.8\" stroke-dasharray=\"4,3\"><title>window " << id << "</title></polygon>\n";
    }
  }

  // S: each segment in an unfolded face holding both of its ends.
  for (size_t i = 1; i < source.points.size(); ++i) {
    const SurfacePoint<K>& p = source.points[i - 1];
    const SurfacePoint<K>& q = source.points[i];
    for (int f : order) {
      if (!on_face(mesh, p, f) || !on_face(mesh, q, f)) continue;
      const Chart& c = charts[chart_of[f]];
      body << line(frame, c.point(p.xyz.to_double()), c.point(q.xyz.to_double()),
                   "stroke=\"#1a4fd6\" stroke-width=\"3\" stroke-linecap=\"round\"");
      break;
    }
  }

  // U: its pieces, in the faces that are unfolded.
  for (const auto& component : bound.components) {
    for (const UpperBoundPiece<K>& piece : component) {
      if (piece.face < 0 || chart_of[piece.face] < 0) continue;
      const Chart& c = charts[chart_of[piece.face]];
      std::string style = "stroke=\"" + std::string(piece.chord ? "#b0002a" : "#e0201b") +
                          "\" stroke-width=\"3\" stroke-linecap=\"round\"";
      if (piece.completion) style += " stroke-dasharray=\"8,5\"";
      body << line(frame, c.point(piece.a.to_double()), c.point(piece.b.to_double()), style);
    }
  }

  for (size_t i = 0; i + 1 < cone_lines.size(); i += 2)
    body << line(frame, cone_lines[i], cone_lines[i + 1], "stroke=\"#8a0000\" stroke-width=\"1\" stroke-dasharray=\"2,2\"");
  for (const P2& p : corner_dots)
    body << "<circle cx=\"" << frame.px(p) << "\" cy=\"" << frame.py(p) << "\" r=\"4.5\" fill=\"#e0201b\"/>\n";

  // Legend, one row below the drawing.
  std::ostringstream legend;
  const double ly = height - legend_h + 30;
  struct Item { std::string swatch, label; };
  const std::vector<Item> items = {
      {"<line x1=\"0\" y1=\"0\" x2=\"24\" y2=\"0\" stroke=\"#1a4fd6\" stroke-width=\"3\"/>", "source S"},
      {"<line x1=\"0\" y1=\"0\" x2=\"24\" y2=\"0\" stroke=\"#e0201b\" stroke-width=\"3\"/>", "upper bound U"},
      {"<line x1=\"0\" y1=\"0\" x2=\"24\" y2=\"0\" stroke=\"#b0002a\" stroke-width=\"3\"/>", "arc chord"},
      {"<line x1=\"0\" y1=\"0\" x2=\"24\" y2=\"0\" stroke=\"#e0201b\" stroke-width=\"3\" stroke-dasharray=\"8,5\"/>", "completion"},
      {"<line x1=\"0\" y1=\"0\" x2=\"24\" y2=\"0\" stroke=\"#8a0000\" stroke-dasharray=\"2,2\"/>"
       "<circle cx=\"12\" cy=\"0\" r=\"4.5\" fill=\"#e0201b\"/>", "convex corner, cone"},
      {"<rect x=\"0\" y=\"-7\" width=\"24\" height=\"14\" fill=\"#8fb8ee\" fill-opacity=\"0.45\" stroke=\"#2f5f9e\" stroke-dasharray=\"4,3\"/>", "linear window"},
      {"<rect x=\"0\" y=\"-7\" width=\"24\" height=\"14\" fill=\"#f6b26b\" fill-opacity=\"0.45\" stroke=\"#b35f00\" stroke-dasharray=\"4,3\"/>", "vertex window"},
      {"<rect x=\"0\" y=\"-7\" width=\"24\" height=\"14\" fill=\"url(#hatch)\" stroke=\"#777\" stroke-dasharray=\"4,3\"/>", "dominated (skipped by U)"},
  };
  for (size_t i = 0; i < items.size(); ++i) {
    const double x = margin + static_cast<double>(i % 4) * (options.width_px - 2 * margin) / 4;
    legend << "<g transform=\"translate(" << x << "," << ly + static_cast<double>(i / 4) * 24 << ")\">" << items[i].swatch
           << "<text x=\"32\" y=\"5\" font-size=\"13\">" << items[i].label << "</text></g>\n";
  }

  write_file_atomically(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << options.width_px << "\" height=\"" << height
        << "\" viewBox=\"0 0 " << options.width_px << " " << height << "\" font-family=\"sans-serif\">\n"
        << "<defs><pattern id=\"hatch\" width=\"6\" height=\"6\" patternUnits=\"userSpaceOnUse\" "
           "patternTransform=\"rotate(45)\"><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"6\" stroke=\"#999\" "
           "stroke-width=\"1\"/></pattern></defs>\n"
        << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
        << "<text x=\"" << margin << "\" y=\"22\" font-size=\"15\">Windows around face " << centre
        << " (after thesis Fig. 3.2)</text>\n"
        << "<text x=\"" << margin << "\" y=\"42\" font-size=\"13\">" << drawn << " windows drawn (" << linear
        << " linear, " << vertex << " vertex, " << dominated << " dominated) in " << charts.size()
        << " faces unfolded within " << options.rings << " rings</text>\n"
        << body.str() << legend.str() << "</svg>\n";
  });
}

template void write_windows_svg<DoubleKernel>(const std::string&, const Mesh<DoubleKernel>&,
                                              const WindowPropagation<DoubleKernel>&, const Polyline<DoubleKernel>&,
                                              const UpperBound<DoubleKernel>&, const WindowSvgOptions&);
template void write_windows_svg<ExactKernel>(const std::string&, const Mesh<ExactKernel>&,
                                             const WindowPropagation<ExactKernel>&, const Polyline<ExactKernel>&,
                                             const UpperBound<ExactKernel>&, const WindowSvgOptions&);

}  // namespace straightstrip
