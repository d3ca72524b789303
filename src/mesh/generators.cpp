// Mesh generators: analogues of the thesis' test meshes (thesis Table 5.1: hood, hat, taller
// hat, ship hull, plane fuselage, synthetic roof; Fig. 1.2 and Fig. 5.1 / section 5.1 for the
// roof after Southern Cross Station), the analytic shapes whose oracles docs/algorithm.md §14.2 gives
// in closed form (plane, cylinder, cone, sphere cap, saddle), and the corpus of hard shapes a
// user brings (README, "Robustness": bowl, mushroom cap, terrain, L-shaped sheet, scan, refined mesh).
//
// Every shape is a structured grid of (m+1)×(k+1) vertices (the L keeps three quarters of
// it, the scan flips some of its edges), each quad split into two triangles, mapped onto the
// surface: an open topological disk with one boundary loop (the
// grid's outer ring). Grid parameter u runs with the vertex index i (0..m), v with j (0..k);
// vertex (i, j) has id j·(m+1) + i. Each shape's map is chosen so that the (u, v) frame is
// right-handed seen from outside (curved shapes) or from above (graphs over the plane), and
// the triangles are counter-clockwise in (u, v): so every face is counter-clockwise seen
// from outside / from above.
//
// Determinism: the only randomness is our own PRNG (the jittered grid); the formulas are
// our own, and sqrt is correctly rounded everywhere. sin and cos come from the C library
// (glibc's are correctly rounded in practice); another libm could change a last digit.
//
// Coordinates are exact InputNumbers. Coordinates linear in the grid index (i·width/m) are
// computed as rationals and stored exactly when they are terminating decimals (a 10×10 unit
// grid is exactly k/10), otherwise rounded to 17 significant digits. Everything else is
// computed in double, rounded to its 17-digit text and stored as the exact value of that
// text, so that the OFF written later holds exactly what is in memory.

#include "mesh/generators.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <optional>
#include <unordered_map>
#include <utility>

namespace straightstrip {
namespace {

constexpr double kPi = std::numbers::pi;

// Below 8 faces no shape keeps an interior vertex; above ten million the exact coordinates
// alone (three GMP rationals per vertex) take gigabytes, so a larger target is most likely a
// typo. The ladder the benchmarks need stops at one million.
constexpr long kMinimumFaces = 8;
constexpr long kMaximumFaces = 10'000'000;

// ------------------------------------------------------------------------------------------
// Exact coordinates

InputNumber from_decimal_text(const std::string& text) {
  std::optional<InputNumber> n = parse_decimal(text);
  if (!n) throw std::logic_error("generators: unparsable decimal " + text);  // our own text
  return *n;
}

// A double from a formula, stored as the exact value of its 17-digit text. -0 becomes +0:
// the sign of a zero carries no geometry and would only make equal meshes compare unequal.
InputNumber curved_coordinate(double d) {
  if (d == 0) d = 0;
  return from_decimal_text(round_trip_text(d));
}

bool is_terminating_decimal(const mpq_class& q) {
  mpz_class den = q.get_den();
  while (mpz_divisible_ui_p(den.get_mpz_t(), 2)) den /= 2;
  while (mpz_divisible_ui_p(den.get_mpz_t(), 5)) den /= 5;
  return den == 1;
}

// The rational rounded (half to even) to 17 significant digits, as decimal text: the same
// precision as round_trip_text, but rounded from the rational itself, not from a double.
std::string round_to_17_digits(const mpq_class& q) {
  if (q == 0) return "0";
  mpq_class a = abs(q);
  // 10^16 ≤ a·10^-e < 10^17; start from the double estimate and correct it exactly.
  long e = static_cast<long>(std::floor(std::log10(a.get_d()))) - 16;
  const mpz_class low("10000000000000000"), high("100000000000000000");
  mpq_class scaled;
  for (;;) {
    mpz_class power;
    mpz_ui_pow_ui(power.get_mpz_t(), 10, static_cast<unsigned long>(e < 0 ? -e : e));
    scaled = e < 0 ? mpq_class(a * power) : mpq_class(a / power);
    if (scaled < low) --e;
    else if (scaled >= high) ++e;
    else break;
  }
  mpz_class digits = scaled.get_num() / scaled.get_den();  // floor: scaled > 0
  const mpq_class remainder = scaled - digits;
  if (remainder > mpq_class(1, 2) || (remainder == mpq_class(1, 2) && mpz_odd_p(digits.get_mpz_t())))
    ++digits;
  std::string text = q < 0 ? "-" : "";
  text.append(digits.get_str()).append("e").append(std::to_string(e));
  return text;
}

// A coordinate known as a rational: exact when it is a terminating decimal, otherwise the
// exact value of its 17-digit rounding.
InputNumber linear_coordinate(const mpq_class& q) {
  if (is_terminating_decimal(q)) return from_decimal_text(exact_text(q));
  return from_decimal_text(round_to_17_digits(q));
}

// The decimal a user means by a double parameter: the shortest text that reads back to it
// (width 0.3 is 3/10, not the double's binary expansion), so that i·width/m stays decimal.
std::string shortest_text(double d) {
  char buffer[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, d);
    if (std::strtod(buffer, nullptr) == d) break;
  }
  return buffer;
}

mpq_class intended_decimal(double d) { return from_decimal_text(shortest_text(d)).exact; }

// ------------------------------------------------------------------------------------------
// Our own PRNG (splitmix64, Steele, Lea & Flood 2014) and our own map to [0, 1), so that a
// seed gives the same offsets with every standard library (std::*_distribution need not).

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  // The top 53 bits as a multiple of 2^-53: every value exactly representable, never 1.
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

// ------------------------------------------------------------------------------------------
// Parameters

struct ParameterSpec {
  std::string name;
  double default_value;
  std::string meaning;  // what it is and its valid range, as listed by shape_catalogue()
  double lower;
  bool lower_inclusive;
  double upper;
  bool upper_inclusive;
  bool integer = false;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

ParameterSpec positive(std::string name, double value, std::string meaning) {
  return {std::move(name), value, std::move(meaning) + " (> 0)", 0, false, kInf, false};
}

class Parameters {
 public:
  explicit Parameters(std::map<std::string, double> values) : values_(std::move(values)) {}
  double operator[](const std::string& name) const { return values_.at(name); }
  mpq_class decimal(const std::string& name) const { return intended_decimal(values_.at(name)); }

 private:
  std::map<std::string, double> values_;
};

// ------------------------------------------------------------------------------------------
// Structured grids

struct GridSize {
  int m;  // quads along u
  int k;  // quads along v
};

// Each dimension within this factor of its ideal (so the cells' aspect is within about 20 %
// of the shape's): wide enough that some m×k lands within a fraction of a percent of the
// target for targets of a thousand faces and more, narrow enough to keep cells near square.
constexpr double kDimensionSlack = 1.1;

// m×k with m/k near `aspect` (the shape's natural u:v length ratio) and 2mk as close as
// possible to `target`: the shorter dimension s ranges over the integers within
// kDimensionSlack of its ideal √(target / 2 / ratio), the longer one is target/2s rounded
// either way; the closest face count wins, then the closest aspect. Both dimensions are at
// least 2 so that every shape has an interior vertex.
GridSize size_grid(long target, double aspect) {
  const double quads = static_cast<double>(target) / 2;
  const bool u_is_longer = aspect >= 1;
  const double ratio = u_is_longer ? aspect : 1 / aspect;
  const double ideal = std::sqrt(quads / ratio);
  const long low = std::max(2L, std::min(static_cast<long>(std::floor(ideal)),
                                         static_cast<long>(std::ceil(ideal / kDimensionSlack))));
  const long high = std::max(2L, std::max(static_cast<long>(std::ceil(ideal)),
                                          static_cast<long>(std::floor(ideal * kDimensionSlack))));
  long best_short = 0, best_long = 0, best_error = std::numeric_limits<long>::max();
  double best_aspect_error = kInf;
  for (long s = low; s <= high; ++s) {
    const long floor_long = static_cast<long>(std::floor(quads / static_cast<double>(s)));
    for (long l : {floor_long, floor_long + 1}) {
      if (l < 2) continue;
      const long error = std::labs(2 * s * l - target);
      const double aspect_error = std::fabs(std::log(static_cast<double>(l) / static_cast<double>(s) / ratio));
      if (error < best_error || (error == best_error && aspect_error < best_aspect_error)) {
        best_short = s;
        best_long = l;
        best_error = error;
        best_aspect_error = aspect_error;
      }
    }
  }
  if (u_is_longer) return {static_cast<int>(best_long), static_cast<int>(best_short)};
  return {static_cast<int>(best_short), static_cast<int>(best_long)};
}

// m = k minimising |2m² − target|: for shapes whose square-to-disk map needs equal spacing.
GridSize size_square_grid(long target) {
  long m = std::max(2L, static_cast<long>(std::floor(std::sqrt(static_cast<double>(target) / 2))));
  if (std::labs(2 * (m + 1) * (m + 1) - target) < std::labs(2 * m * m - target)) ++m;
  return {static_cast<int>(m), static_cast<int>(m)};
}

// How each quad (i, j)..(i+1, j+1) is split. Which one a shape uses is said where it is built.
enum class Diagonal {
  uniform,       // always (i,j)–(i+1,j+1): every vertex on three straight lines of edges
  checkerboard,  // alternating with i + j: the 4-8 mesh, no preferred diagonal direction
  radial,        // (i,j)–(i+1,j+1) in the lower-left and upper-right quadrants, the other
                 // diagonal elsewhere: edges radiate from the centre along the square's
                 // diagonals, mirror-symmetric about both axes ("union jack")
};

bool rising_diagonal(Diagonal diagonal, int i, int j, const GridSize& size) {
  switch (diagonal) {
    case Diagonal::uniform: return true;
    case Diagonal::checkerboard: return (i + j) % 2 == 0;
    case Diagonal::radial:
      // Signs of the quad centre relative to the grid centre; a quad on a middle row or
      // column of an odd grid (product zero) takes the rising diagonal.
      return static_cast<long>(2 * i + 1 - size.m) * (2 * j + 1 - size.k) >= 0;
  }
  return true;
}

// Counter-clockwise in (u, v): with a = (i,j), b = (i+1,j), c = (i+1,j+1), d = (i,j+1) the
// rising split is abc, acd and the falling one abd, bcd.
std::vector<std::vector<int>> grid_faces(const GridSize& size, Diagonal diagonal) {
  std::vector<std::vector<int>> faces;
  faces.reserve(2 * static_cast<size_t>(size.m) * static_cast<size_t>(size.k));
  const int row = size.m + 1;
  for (int j = 0; j < size.k; ++j) {
    for (int i = 0; i < size.m; ++i) {
      const int a = j * row + i, b = a + 1, c = a + row + 1, d = a + row;
      if (rising_diagonal(diagonal, i, j, size)) {
        faces.push_back({a, b, c});
        faces.push_back({a, c, d});
      } else {
        faces.push_back({a, b, d});
        faces.push_back({b, c, d});
      }
    }
  }
  return faces;
}

using Point = std::array<InputNumber, 3>;

RawMesh assemble(const std::string& shape, const GridSize& size, Diagonal diagonal,
                 std::vector<Point> points) {
  RawMesh mesh;
  mesh.file = "generated:" + shape;
  mesh.points = std::move(points);
  mesh.faces = grid_faces(size, diagonal);
  mesh.point_line.assign(mesh.points.size(), 0);
  mesh.face_line.assign(mesh.faces.size(), 0);
  return mesh;
}

// Builds every vertex from point(i, j) with i, j the grid indices.
template <class PointAt>
std::vector<Point> grid_points(const GridSize& size, PointAt point) {
  std::vector<Point> points;
  points.reserve(static_cast<size_t>(size.m + 1) * static_cast<size_t>(size.k + 1));
  for (int j = 0; j <= size.k; ++j)
    for (int i = 0; i <= size.m; ++i) points.push_back(point(i, j));
  return points;
}

Point curved_point(double x, double y, double z) {
  return {curved_coordinate(x), curved_coordinate(y), curved_coordinate(z)};
}

// `length`·i/n for i = 0..n, as linear coordinates (exact where decimal).
std::vector<InputNumber> linear_ticks(const mpq_class& start, const mpq_class& length, int n) {
  std::vector<InputNumber> ticks;
  ticks.reserve(static_cast<size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) {
    mpq_class fraction(i, n);
    fraction.canonicalize();  // GMP's arithmetic and the decimal test need canonical input
    ticks.push_back(linear_coordinate(start + length * fraction));
  }
  return ticks;
}

// cos and sin of the angle 2π·n/d, computed only in the first octant and carried to the
// others by the square's symmetries: quarter turns come out exact ((0, 1), not
// (6.1e-17, 1)), and angles mirrored in an axis give exactly mirrored values, so that
// symmetric shapes are exactly symmetric.
std::pair<double, double> turn(long n, long d) {
  n %= d;
  if (n < 0) n += d;
  const long octant = 8 * n / d;
  const long r = 8 * n - octant * d;  // θ = π/4 · (octant + r/d), 0 ≤ r < d
  // Odd octants are measured back from their far end, so that θ and −θ, θ and π − θ use
  // the same first-octant value.
  const long within = octant % 2 == 0 ? r : d - r;  // φ = π/4 · within/d ∈ [0, π/4]
  double c, s;
  if (within == 0) {
    c = 1;
    s = 0;
  } else if (within == d) {
    c = s = std::sqrt(0.5);  // the diagonal: cos and sin equal, as they must be
  } else {
    const double phi = kPi / 4 * static_cast<double>(within) / static_cast<double>(d);
    c = std::cos(phi);
    s = std::sin(phi);
  }
  switch (octant) {
    case 0: return {c, s};
    case 1: return {s, c};
    case 2: return {-s, c};
    case 3: return {-c, s};
    case 4: return {-c, -s};
    case 5: return {-s, -c};
    case 6: return {s, -c};
    default: return {c, -s};
  }
}

// ------------------------------------------------------------------------------------------
// The shapes

// The flat grid keeps one diagonal everywhere: it is the plane oracle (docs/algorithm.md §14.2) and the
// most degenerate plane mesh — rows, columns and diagonals are straight lines of edges
// through vertices, exactly what the exact kernel's vertex events must get right.
RawMesh build_grid(const std::string& shape, long target, std::uint64_t, const Parameters& p) {
  const GridSize size = size_grid(target, p["width"] / p["height"]);
  const auto xs = linear_ticks(0, p.decimal("width"), size.m);
  const auto ys = linear_ticks(0, p.decimal("height"), size.k);
  const InputNumber zero = linear_coordinate(0);
  return assemble(shape, size, Diagonal::uniform,
                  grid_points(size, [&](int i, int j) { return Point{xs[i], ys[j], zero}; }));
}

// Same connectivity as the grid (uniform diagonal) so the two differ only by the jitter,
// which removes the grid's degeneracies. Offsets are drawn in vertex order; an offset that
// would leave an incident triangle with less than kMinimumAreaFraction of its grid area is
// halved until it does not (zero offset always passes), so the mesh stays valid for any
// jitter < 0.5 — without that, four neighbours moving a quarter spacing toward each other
// can fold a triangle over.
constexpr double kMinimumAreaFraction = 0.1;
constexpr int kJitterHalvings = 6;

// Moves every interior vertex of the (m+1)×(k+1) grid `mesh`, in vertex order, by up to
// jitter × (hx, hy) in x and y, keeping each incident triangle's (x, y) area above
// kMinimumAreaFraction of its grid area (see above). Returns the new x and y as doubles; the
// mesh's x and y coordinates are replaced by their 17-digit texts.
std::pair<std::vector<double>, std::vector<double>> jitter_interior(RawMesh& mesh, const GridSize& size, double hx,
                                                                    double hy, double jitter, SplitMix64& random) {
  const size_t n = mesh.points.size();
  std::vector<double> x(n), y(n);
  for (size_t v = 0; v < n; ++v) {
    x[v] = mesh.points[v][0].nearest;
    y[v] = mesh.points[v][1].nearest;
  }
  if (jitter == 0) return {x, y};
  // Faces around each vertex (compressed rows).
  std::vector<int> first(n + 1, 0), incident;
  for (const auto& f : mesh.faces)
    for (int v : f) ++first[static_cast<size_t>(v) + 1];
  for (size_t v = 0; v < n; ++v) first[v + 1] += first[v];
  incident.resize(static_cast<size_t>(first[n]));
  std::vector<int> fill(first.begin(), first.end() - 1);
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    for (int v : mesh.faces[f]) incident[static_cast<size_t>(fill[static_cast<size_t>(v)]++)] = static_cast<int>(f);

  const double minimum_twice_area = kMinimumAreaFraction * hx * hy;  // grid triangle: hx·hy/2
  auto acceptable = [&](int v) {
    for (int t = first[static_cast<size_t>(v)]; t < first[static_cast<size_t>(v) + 1]; ++t) {
      const auto& f = mesh.faces[static_cast<size_t>(incident[static_cast<size_t>(t)])];
      const size_t a = static_cast<size_t>(f[0]), b = static_cast<size_t>(f[1]), c = static_cast<size_t>(f[2]);
      const double twice_area = (x[b] - x[a]) * (y[c] - y[a]) - (y[b] - y[a]) * (x[c] - x[a]);
      if (twice_area < minimum_twice_area) return false;
    }
    return true;
  };

  const int row = size.m + 1;
  for (int j = 1; j < size.k; ++j) {
    for (int i = 1; i < size.m; ++i) {
      const int v = j * row + i;
      const size_t sv = static_cast<size_t>(v);
      // Both offsets are always drawn, so a halving does not shift later vertices' draws.
      double dx = jitter * hx * (2 * random.uniform01() - 1);
      double dy = jitter * hy * (2 * random.uniform01() - 1);
      const double x0 = x[sv], y0 = y[sv];
      for (int attempt = 0; attempt <= kJitterHalvings; ++attempt) {
        if (attempt == kJitterHalvings) dx = dy = 0;
        x[sv] = x0 + dx;
        y[sv] = y0 + dy;
        if (acceptable(v)) break;
        dx /= 2;
        dy /= 2;
      }
      // The stored value is the 17-digit text of x[sv], which reads back to x[sv]: the
      // area check above saw the double of what is stored, and its margin covers the
      // < 1e-16 relative difference to the exact value.
      mesh.points[sv][0] = curved_coordinate(x[sv]);
      mesh.points[sv][1] = curved_coordinate(y[sv]);
    }
  }
  return {x, y};
}

RawMesh build_jittered_grid(const std::string& shape, long target, std::uint64_t seed,
                            const Parameters& p) {
  RawMesh mesh = build_grid(shape, target, seed, p);
  const GridSize size = size_grid(target, p["width"] / p["height"]);
  SplitMix64 random(seed);
  jitter_interior(mesh, size, p["width"] / size.m, p["height"] / size.k, p["jitter"], random);
  return mesh;
}

// Shirley–Chiu concentric map of the grid square [−1,1]² to the unit disk, lifted by the
// azimuthal equidistant map (polar angle φ = r·π/2) onto the ellipsoid with semi-axes
// (R, R, c). The concentric map sends the square's rings to circles with equally spaced
// vertices, so cells stay near square; it is smooth inside each of the four sectors cut by
// the square's diagonals, which is why the grid is square (m = k, so the diagonals run
// through vertices) and split radially (edges along the diagonals: no triangle straddles a
// sector boundary, and the squashed corner quads are split through the corner, leaving no
// sliver of three nearly collinear boundary vertices). Counter-clockwise from above is
// counter-clockwise from outside, the map being orientation-preserving onto the upper half.
RawMesh build_cap(const std::string& shape, long target, double radius, double c) {
  const GridSize size = size_square_grid(target);
  const int m = size.m;
  auto point = [&](int i, int j) {
    const int a = 2 * i - m, b = 2 * j - m;  // (u, v) = (a, b)/m
    if (a == 0 && b == 0) return curved_point(0, 0, c);
    // Ring ℓ = max(|a|, |b|) (r = ℓ/m) maps to a circle; θ runs linearly along each side of
    // the square ring, π/4 per half side, counter-clockwise from the +u axis: θ = 2π·n/8ℓ.
    const long ring = std::max(std::abs(a), std::abs(b));
    long n;
    if (a == ring) n = b;                  // right side, θ ∈ [−π/4, π/4]
    else if (b == ring) n = 2 * ring - a;  // top
    else if (a == -ring) n = 4 * ring - b; // left
    else n = 6 * ring + a;                 // bottom
    const auto [cos_theta, sin_theta] = turn(n, 8 * ring);
    // On the boundary ring φ = π/2 exactly: the rim lies in z = 0 exactly.
    const bool rim = ring == m;
    const double phi = static_cast<double>(ring) / m * kPi / 2;
    const double sin_phi = rim ? 1.0 : std::sin(phi);
    const double cos_phi = rim ? 0.0 : std::cos(phi);
    return curved_point(radius * sin_phi * cos_theta, radius * sin_phi * sin_theta, c * cos_phi);
  };
  return assemble(shape, size, Diagonal::radial, grid_points(size, point));
}

RawMesh build_hat(const std::string& shape, long target, std::uint64_t, const Parameters& p) {
  return build_cap(shape, target, p["radius"], p["radius"]);
}

RawMesh build_taller_hat(const std::string& shape, long target, std::uint64_t, const Parameters& p) {
  return build_cap(shape, target, p["radius"], p["radius"] * p["height_ratio"]);
}

// Ship hull: u = t ∈ [−1, 1] round the section from one deck edge under the keel to the
// other, v = s ∈ [0, 1] from the transom stern (x = 0) to the bow (x = length); (t, s) is
// right-handed seen from the water. Sections are half-ellipses: half-breadth b(s), keel
// depth d(s) below the deck, deck (sheer) line h(s). Aft of kParallelMidbody the hull is
// prismatic; forward of it the half-breadth narrows quadratically to kBowHalfBreadth of
// the beam (a sharp entry, but never a point, so no face degenerates), the keel rises and
// the sheer rises toward the bow. Vertices are spaced evenly by arclength round each
// section: spaced by ellipse angle, the narrow bow sections would crowd them at the keel
// into slivers. Checkerboard split: no diagonal direction is preferred for strips laid at
// the user's angle (thesis Fig. 1.1 lays them lengthwise).
constexpr double kParallelMidbody = 0.4;  // fraction of the length with full sections
constexpr double kBowHalfBreadth = 0.05;  // bow half-breadth / midship half-breadth
constexpr double kForefootRise = 0.5;     // keel rise at the bow / depth
constexpr double kSheerRise = 0.1;        // deck rise at the bow / depth

// Ramanujan's approximation to half an ellipse's perimeter: the section's girth, for the
// grid's aspect (sqrt only, so the grid size is the same with every libm).
double half_ellipse_perimeter(double a, double b) {
  return kPi / 2 * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
}

// Angles a_n ∈ [0, π/2] (from the keel, a = 0, to the deck, a = π/2) of n + 1 points evenly
// spaced by arclength on the quarter ellipse (b sin a, −depth cos a), found by inverting the
// arclength of a fine polyline. The ends are exactly 0 and π/2.
std::vector<double> even_arclength_angles(double b, double depth, int n) {
  const int samples = 4 * n + 16;
  std::vector<double> arclength(static_cast<size_t>(samples) + 1, 0.0);
  double y0 = 0, z0 = -depth;
  for (int q = 1; q <= samples; ++q) {
    const double a = kPi / 2 * q / samples;
    const double y1 = b * std::sin(a), z1 = -depth * std::cos(a);
    arclength[static_cast<size_t>(q)] = arclength[static_cast<size_t>(q) - 1] + std::hypot(y1 - y0, z1 - z0);
    y0 = y1;
    z0 = z1;
  }
  std::vector<double> angles(static_cast<size_t>(n) + 1, 0.0);
  angles[static_cast<size_t>(n)] = kPi / 2;
  int q = 0;
  for (int r = 1; r < n; ++r) {
    const double wanted = arclength.back() * r / n;
    while (arclength[static_cast<size_t>(q) + 1] < wanted) ++q;
    const double lo = arclength[static_cast<size_t>(q)], hi = arclength[static_cast<size_t>(q) + 1];
    const double within = hi > lo ? (wanted - lo) / (hi - lo) : 0;
    angles[static_cast<size_t>(r)] = kPi / 2 * (q + within) / samples;
  }
  return angles;
}

RawMesh build_hull(const std::string& shape, long target, std::uint64_t, const Parameters& p) {
  const double length = p["length"], half_beam = p["beam"] / 2, depth = p["depth"];
  const GridSize size = size_grid(target, half_ellipse_perimeter(half_beam, depth) / length);
  const int m = size.m;
  const auto xs = linear_ticks(0, p.decimal("length"), size.k);
  std::vector<Point> points;
  points.reserve(static_cast<size_t>(m + 1) * static_cast<size_t>(size.k + 1));
  for (int j = 0; j <= size.k; ++j) {
    const double s = static_cast<double>(j) / size.k;
    const double fore = std::max(0.0, (s - kParallelMidbody) / (1 - kParallelMidbody));
    const double b = half_beam * (kBowHalfBreadth + (1 - kBowHalfBreadth) * (1 - fore * fore));
    const double d = depth * (1 - kForefootRise * fore * fore);
    const double h = depth * kSheerRise * fore * fore;
    // Vertex i sits at the fraction |2i − m|/m of its side's quarter ellipse (t = (2i − m)/m),
    // so the two sides are exact mirror images.
    const std::vector<double> angles = even_arclength_angles(b, h + d, m);
    for (int i = 0; i <= m; ++i) {
      const int offset = 2 * i - m;
      const int from_keel = std::abs(offset);
      double cos_a = 0, sin_a = 1;  // at the deck edge, exactly
      if (from_keel < m) {
        const double a = angles[static_cast<size_t>(from_keel)];
        cos_a = std::cos(a);
        sin_a = std::sin(a);
      }
      if (offset < 0) sin_a = -sin_a;
      points.push_back({xs[static_cast<size_t>(j)], curved_coordinate(b * sin_a),
                        curved_coordinate(h - (h + d) * cos_a)});
    }
  }
  return assemble(shape, size, Diagonal::checkerboard, std::move(points));
}

// Plane fuselage: the upper half (θ ∈ [0, π]) of a tube about the x axis, u = θ and
// v = x ∈ [0, length], right-handed seen from outside. Over the last `nose` fraction the
// radius follows a quarter cosine from R down to kNoseTipRadius·R: tangent to the tube
// where the nose starts, finite slope at the tip (so the last rings of faces stay well
// shaped), never zero. Checkerboard split, as for the hull.
constexpr double kNoseTipRadius = 0.1;

RawMesh build_fuselage(const std::string& shape, long target, std::uint64_t, const Parameters& p) {
  const double radius = p["radius"], length = p["length"], nose = p["nose"];
  const GridSize size = size_grid(target, kPi * radius / length);
  const auto xs = linear_ticks(0, p.decimal("length"), size.k);
  auto point = [&](int i, int j) {
    const double s = static_cast<double>(j) / size.k;
    double r = radius;
    if (nose > 0 && s > 1 - nose) {
      const double into_nose = std::min(1.0, (s - (1 - nose)) / nose);
      r = radius * (kNoseTipRadius + (1 - kNoseTipRadius) * std::cos(into_nose * kPi / 2));
    }
    const auto [cos_t, sin_t] = turn(i, 2 * static_cast<long>(size.m));  // θ = π·i/m
    return Point{xs[static_cast<size_t>(j)], curved_coordinate(r * cos_t), curved_coordinate(r * sin_t)};
  };
  return assemble(shape, size, Diagonal::checkerboard, grid_points(size, point));
}

// Car hood: the grid square blended with its elliptical (Fong) disk image, a superellipse-
// like rounded rectangle, scaled to width × length and crowned z = −crown·(X² + Y²/2) in
// the normalised coordinates (X, Y) = (2x/width, 2y/length): the centre is highest, the
// side edges' midpoints are `crown` lower, the front and rear edges' crown/2. The blend
// keeps the Jacobian positive (the disk map alone is singular at the corners). Radial
// split: the hood is symmetric left–right and front–back, and so is the mesh.
constexpr double kCornerRounding = 0.3;  // weight of the disk map in the blend

RawMesh build_hood(const std::string& shape, long target, std::uint64_t, const Parameters& p) {
  const double width = p["width"], length = p["length"], crown = p["crown"];
  const GridSize size = size_grid(target, width / length);
  auto point = [&](int i, int j) {
    const double u = static_cast<double>(2 * i - size.m) / size.m;
    const double v = static_cast<double>(2 * j - size.k) / size.k;
    const double X = (1 - kCornerRounding) * u + kCornerRounding * u * std::sqrt(1 - v * v / 2);
    const double Y = (1 - kCornerRounding) * v + kCornerRounding * v * std::sqrt(1 - u * u / 2);
    return curved_point(X * width / 2, Y * length / 2, -crown * (X * X + Y * Y / 2));
  };
  return assemble(shape, size, Diagonal::radial, grid_points(size, point));
}

// Cylinder patch about the z axis: u = θ ∈ [0, angle], v = z ∈ [0, height]; ∂θ × ∂z points
// away from the axis. Uniform diagonal, like the grid: the cylinder unrolls isometrically
// onto the grid of spacing (R·angle/m, height/k), so the plane's oracles carry over face for
// face, degeneracies included.
RawMesh build_cylinder(const std::string& shape, long target, std::uint64_t, const Parameters& p) {
  const double radius = p["radius"], angle = p["angle"];
  const GridSize size = size_grid(target, radius * angle / p["height"]);
  const auto zs = linear_ticks(0, p.decimal("height"), size.k);
  auto point = [&](int i, int j) {
    const double theta = angle * i / size.m;
    return Point{curved_coordinate(radius * std::cos(theta)), curved_coordinate(radius * std::sin(theta)),
                 zs[static_cast<size_t>(j)]};
  };
  return assemble(shape, size, Diagonal::uniform, grid_points(size, point));
}

// Cone patch: apex at the origin, axis +z, half-angle α; u = θ ∈ [0, angle] round the axis,
// v = slant distance ∈ [r0, r1] from the apex; ∂θ × ∂ρ points away from the axis (and
// down). Uniform diagonal, like the cylinder: it unrolls onto a planar annular sector of
// angle angle·sin α.
RawMesh build_cone(const std::string& shape, long target, std::uint64_t, const Parameters& p) {
  const double alpha = p["half_angle"], r0 = p["r0"], r1 = p["r1"], angle = p["angle"];
  const double sin_alpha = std::sin(alpha), cos_alpha = std::cos(alpha);
  const GridSize size = size_grid(target, (r0 + r1) / 2 * sin_alpha * angle / (r1 - r0));
  auto point = [&](int i, int j) {
    const double theta = angle * i / size.m;
    const double slant = r0 + (r1 - r0) * j / size.k;
    const double rho = slant * sin_alpha;
    return curved_point(rho * std::cos(theta), rho * std::sin(theta), slant * cos_alpha);
  };
  return assemble(shape, size, Diagonal::uniform, grid_points(size, point));
}

// Saddle z = c·(x² − y²) over [−1, 1]² with x, y exact grid values. Radial split: the
// surface is mirror-symmetric in x and in y, and so is the mesh.
RawMesh build_saddle(const std::string& shape, long target, std::uint64_t, const Parameters& p) {
  const double curvature = p["curvature"];
  const GridSize size = size_grid(target, 1.0);
  const auto xs = linear_ticks(-1, 2, size.m);
  const auto ys = linear_ticks(-1, 2, size.k);
  auto point = [&](int i, int j) {
    const double x = xs[static_cast<size_t>(i)].nearest, y = ys[static_cast<size_t>(j)].nearest;
    return Point{xs[static_cast<size_t>(i)], ys[static_cast<size_t>(j)], curved_coordinate(curvature * (x * x - y * y))};
  };
  return assemble(shape, size, Diagonal::radial, grid_points(size, point));
}

// Synthetic roof after Southern Cross Station (thesis Fig. 1.2, Fig. 5.1): over
// [0, width] × [0, length] (plan coordinates exact grid values), bays_x × bays_y domes
// z = undulation · sin²(π·bays_x·x/width) · sin²(π·bays_y·y/length): smooth (C∞), zero with
// zero slope along the bay lines and the boundary, height `undulation` at each bay centre;
// undulation 0 is the flat grid. The sine arguments are reduced to [0, π) in integers, so
// the bay lines are exactly flat. Checkerboard split: the thesis varies the strip
// orientation on this roof (Fig. 5.2), so no diagonal direction should be preferred.
RawMesh build_roof(const std::string& shape, long target, std::uint64_t, const Parameters& p) {
  const double undulation = p["undulation"];
  const long bays_x = std::lround(p["bays_x"]), bays_y = std::lround(p["bays_y"]);
  const GridSize size = size_grid(target, p["width"] / p["length"]);
  const auto xs = linear_ticks(0, p.decimal("width"), size.m);
  const auto ys = linear_ticks(0, p.decimal("length"), size.k);
  auto bump = [](long index, long bays, int n) {
    const double s = std::sin(kPi * static_cast<double>(index * bays % n) / n);
    return s * s;
  };
  auto point = [&](int i, int j) {
    return Point{xs[static_cast<size_t>(i)], ys[static_cast<size_t>(j)],
                 curved_coordinate(undulation * bump(i, bays_x, size.m) * bump(j, bays_y, size.k))};
  };
  return assemble(shape, size, Diagonal::checkerboard, grid_points(size, point));
}

// ------------------------------------------------------------------------------------------
// The corpus of hard shapes (README, "Robustness"): surfaces a user brings, on which the tiling must
// finish wherever the thesis' method can. Graphs over [−1, 1]² (so that the widths one
// picks are comparable across them) unless said otherwise; counter-clockwise from above.

// z(x, y) at every vertex of a grid whose x and y are exact linear ticks.
template <class Height>
std::vector<Point> graph_points(const std::vector<InputNumber>& xs, const std::vector<InputNumber>& ys,
                                Height height) {
  const GridSize size{static_cast<int>(xs.size()) - 1, static_cast<int>(ys.size()) - 1};
  return grid_points(size, [&](int i, int j) {
    const InputNumber& x = xs[static_cast<size_t>(i)];
    const InputNumber& y = ys[static_cast<size_t>(j)];
    return Point{x, y, curved_coordinate(height(x.nearest, y.nearest))};
  });
}

// The bowl z = curvature·(x² + y²) over [−1, 1]², every quad split along the same diagonal;
// the grid is square, so that 2,000 or 2,048 faces give bench/robustness.sh's 33 × 33
// vertices.
RawMesh build_paraboloid(const std::string& shape, long target, std::uint64_t, const Parameters& p) {
  const double curvature = p["curvature"];
  const GridSize size = size_square_grid(target);
  const auto xs = linear_ticks(-1, 2, size.m), ys = linear_ticks(-1, 2, size.k);
  return assemble(shape, size, Diagonal::uniform,
                  graph_points(xs, ys, [&](double x, double y) { return curvature * (x * x + y * y); }));
}

// A mushroom cap: the ellipsoid with semi-axes (radius, radius, height) from its top down to
// the polar angle rim_angle > π/2, so that the rim turns down and in below the widest circle
// (built like the hat: concentric square-to-disk map, polar angle linear in the ring).
RawMesh build_mushroom(const std::string& shape, long target, std::uint64_t, const Parameters& p) {
  const GridSize size = size_square_grid(target);
  const int m = size.m;
  const double radius = p["radius"], height = p["height"], rim = p["rim_angle"];
  auto point = [&](int i, int j) {
    const int a = 2 * i - m, b = 2 * j - m;
    if (a == 0 && b == 0) return curved_point(0, 0, height);
    const long ring = std::max(std::abs(a), std::abs(b));
    long n;
    if (a == ring) n = b;
    else if (b == ring) n = 2 * ring - a;
    else if (a == -ring) n = 4 * ring - b;
    else n = 6 * ring + a;
    const auto [cos_theta, sin_theta] = turn(n, 8 * ring);
    const double phi = static_cast<double>(ring) / m * rim;
    return curved_point(radius * std::sin(phi) * cos_theta, radius * std::sin(phi) * sin_theta,
                        height * std::cos(phi));
  };
  return assemble(shape, size, Diagonal::radial, grid_points(size, point));
}

// Several smooth peaks and pits: z = Σ ± amplitude·exp(−|(x, y) − c_n|² / s²) over [−1, 1]²,
// peaks and pits alternating, the centres c_n drawn from the seed within [−0.7, 0.7]², and
// s = spread. Checkerboard split, as for the roof.
RawMesh build_terrain(const std::string& shape, long target, std::uint64_t seed, const Parameters& p) {
  const long count = std::lround(p["peaks"]);
  const double amplitude = p["amplitude"], spread = p["spread"];
  SplitMix64 random(seed);
  std::vector<std::array<double, 3>> bumps;  // x, y, signed height
  for (long n = 0; n < count; ++n) {
    const double cx = 1.4 * random.uniform01() - 0.7, cy = 1.4 * random.uniform01() - 0.7;
    bumps.push_back({cx, cy, n % 2 == 0 ? amplitude : -amplitude});
  }
  const GridSize size = size_grid(target, 1.0);
  const auto xs = linear_ticks(-1, 2, size.m), ys = linear_ticks(-1, 2, size.k);
  auto height = [&](double x, double y) {
    double z = 0;
    for (const auto& b : bumps) z += b[2] * std::exp(-((x - b[0]) * (x - b[0]) + (y - b[1]) * (y - b[1])) / (spread * spread));
    return z;
  };
  return assemble(shape, size, Diagonal::checkerboard, graph_points(xs, ys, height));
}

// The faces of `mesh` for which keep(face) holds, with the vertices no kept face uses
// dropped and the rest renumbered in their old order.
template <class Keep>
RawMesh keep_faces(RawMesh mesh, Keep keep) {
  std::vector<std::vector<int>> faces;
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    if (keep(f)) faces.push_back(mesh.faces[f]);
  std::vector<int> renumbered(mesh.points.size(), -1);
  for (const auto& f : faces)
    for (int v : f) renumbered[static_cast<size_t>(v)] = 0;
  std::vector<Point> points;
  for (size_t v = 0; v < mesh.points.size(); ++v) {
    if (renumbered[v] < 0) continue;
    renumbered[v] = static_cast<int>(points.size());
    points.push_back(mesh.points[v]);
  }
  for (auto& f : faces)
    for (int& v : f) v = renumbered[static_cast<size_t>(v)];
  mesh.points = std::move(points);
  mesh.faces = std::move(faces);
  mesh.point_line.assign(mesh.points.size(), 0);
  mesh.face_line.assign(mesh.faces.size(), 0);
  return mesh;
}

// A gently curved L: the square [−1, 1]² without its quadrant x > 0, y > 0, so that the
// boundary turns by −π/2 (a reflex corner, interior angle 3π/2) at the origin, lifted to
// z = curvature·(x² − y²/2). The grid is 2n × 2n quads of which the L keeps 3n²: 6n² faces,
// n ≥ 1. Uniform diagonal.
RawMesh build_lshape(const std::string& shape, long target, std::uint64_t, const Parameters& p) {
  const int n = std::max(1, static_cast<int>(std::lround(std::sqrt(static_cast<double>(target) / 6))));
  const GridSize size{2 * n, 2 * n};
  const double curvature = p["curvature"];
  const auto xs = linear_ticks(-1, 2, size.m), ys = linear_ticks(-1, 2, size.k);
  RawMesh square = assemble(shape, size, Diagonal::uniform,
                            graph_points(xs, ys, [&](double x, double y) { return curvature * (x * x - y * y / 2); }));
  // grid_faces emits two faces per quad, quad (i, j) at 2(j·m + i) and the next.
  return keep_faces(std::move(square), [&](size_t f) {
    const int quad = static_cast<int>(f / 2), i = quad % size.m, j = quad / size.m;
    return i < n || j < n;
  });
}

// Flips interior edges of a triangulation that is a graph over (x, y): `attempts` times an
// edge drawn from the seed is flipped when both new triangles keep an (x, y) area of at least
// kMinimumAreaFraction of a grid triangle's (so orientation and validity are kept, and no
// sliver appears), and the new edge is not already an edge.
void flip_random_edges(RawMesh& mesh, const std::vector<double>& x, const std::vector<double>& y, double hx,
                       double hy, long attempts, SplitMix64& random) {
  std::unordered_map<std::uint64_t, int> face_of_edge;  // directed (from, to) → face
  auto key = [](int a, int b) {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32 | static_cast<std::uint32_t>(b);
  };
  auto set_face = [&](int f) {
    const auto& t = mesh.faces[static_cast<size_t>(f)];
    for (int i = 0; i < 3; ++i) face_of_edge[key(t[i], t[(i + 1) % 3])] = f;
  };
  auto unset_face = [&](int f) {
    const auto& t = mesh.faces[static_cast<size_t>(f)];
    for (int i = 0; i < 3; ++i) face_of_edge.erase(key(t[i], t[(i + 1) % 3]));
  };
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) set_face(f);
  auto twice_area = [&](int a, int b, int c) {
    const size_t sa = static_cast<size_t>(a), sb = static_cast<size_t>(b), sc = static_cast<size_t>(c);
    return (x[sb] - x[sa]) * (y[sc] - y[sa]) - (y[sb] - y[sa]) * (x[sc] - x[sa]);
  };
  const double minimum_twice_area = kMinimumAreaFraction * hx * hy;
  const auto faces = static_cast<std::uint64_t>(mesh.faces.size());
  for (long attempt = 0; attempt < attempts; ++attempt) {
    const int f = static_cast<int>(random.next() % faces);
    const int i = static_cast<int>(random.next() % 3);
    const auto t = mesh.faces[static_cast<size_t>(f)];
    const int a = t[static_cast<size_t>(i)], b = t[static_cast<size_t>((i + 1) % 3)], c = t[static_cast<size_t>((i + 2) % 3)];
    const auto across = face_of_edge.find(key(b, a));
    if (across == face_of_edge.end()) continue;  // a boundary edge
    const int g = across->second;
    const auto& u = mesh.faces[static_cast<size_t>(g)];
    int d = -1;
    for (int v : u)
      if (v != a && v != b) d = v;
    // (a, b, c) and (b, a, d) become (a, d, c) and (d, b, c): the quad a, d, b, c split the other way.
    if (face_of_edge.count(key(c, d)) || face_of_edge.count(key(d, c))) continue;
    if (twice_area(a, d, c) < minimum_twice_area || twice_area(d, b, c) < minimum_twice_area) continue;
    unset_face(f);
    unset_face(g);
    mesh.faces[static_cast<size_t>(f)] = {a, d, c};
    mesh.faces[static_cast<size_t>(g)] = {d, b, c};
    set_face(f);
    set_face(g);
  }
}

// A scan: a sculpted graph over [−1, 1]² (a dome with ripples, z = 0.4·exp(−2(x² + y²)) +
// 0.08·sin(3x)·cos(2y)) sampled at a jittered grid (up to jitter × spacing in x and y, as in
// jittered_grid), then triangulated irregularly (flips × interior-edge-count random edge
// flips), then given vertex noise in z (up to noise × spacing). Seeded and deterministic.
RawMesh build_scan(const std::string& shape, long target, std::uint64_t seed, const Parameters& p) {
  const GridSize size = size_grid(target, 1.0);
  const auto xs = linear_ticks(-1, 2, size.m), ys = linear_ticks(-1, 2, size.k);
  RawMesh mesh = assemble(shape, size, Diagonal::uniform, graph_points(xs, ys, [](double, double) { return 0.0; }));
  const double hx = 2.0 / size.m, hy = 2.0 / size.k;
  SplitMix64 random(seed);
  const auto [x, y] = jitter_interior(mesh, size, hx, hy, p["jitter"], random);
  const long interior_edges = 3L * size.m * size.k - size.m - size.k;
  flip_random_edges(mesh, x, y, hx, hy, std::lround(p["flips"] * static_cast<double>(interior_edges)), random);
  const double noise = p["noise"] * std::min(hx, hy);
  for (size_t v = 0; v < mesh.points.size(); ++v) {
    const double z = 0.4 * std::exp(-2 * (x[v] * x[v] + y[v] * y[v])) + 0.08 * std::sin(3 * x[v]) * std::cos(2 * y[v]);
    mesh.points[v][2] = curved_coordinate(z + noise * (2 * random.uniform01() - 1));
  }
  return mesh;
}

// Small triangles beside large ones, as in a locally refined FE mesh: a tensor grid over
// [−1, 1]² whose spacing is `refinement` times finer in the central band |x|, |y| ≤ band
// than outside it (cells there are refinement² smaller; cells where one band crosses the
// coarse part of the other are refinement:1 rectangles), lifted to the bump
// z = height·exp(−(x² + y²)/0.3) whose curvature is greatest where the mesh is finest.
std::vector<InputNumber> refined_ticks(int cells, double refinement, const mpq_class& band) {
  // fine : coarse cell counts as their lengths times their densities, each part at least one cell
  const double fine_share = 2 * band.get_d() * refinement / (2 * band.get_d() * refinement + 2 * (1 - band.get_d()));
  const int fine = std::clamp(static_cast<int>(std::lround(cells * fine_share)), 1, cells - 2);
  const int coarse_low = (cells - fine) / 2, coarse_high = cells - fine - coarse_low;
  std::vector<InputNumber> ticks = linear_ticks(-1, 1 - band, coarse_low);
  for (const auto& part : {linear_ticks(-band, 2 * band, fine), linear_ticks(band, 1 - band, coarse_high)})
    ticks.insert(ticks.end(), part.begin() + 1, part.end());
  return ticks;
}

RawMesh build_refined(const std::string& shape, long target, std::uint64_t, const Parameters& p) {
  const int cells = std::max(3, static_cast<int>(std::lround(std::sqrt(static_cast<double>(target) / 2))));
  const GridSize size{cells, cells};
  const auto ticks = refined_ticks(cells, p["refinement"], p.decimal("band"));
  const double height = p["height"];
  return assemble(shape, size, Diagonal::checkerboard,
                  graph_points(ticks, ticks, [&](double x, double y) { return height * std::exp(-(x * x + y * y) / 0.3); }));
}

// ------------------------------------------------------------------------------------------
// The catalogue

using Builder = RawMesh (*)(const std::string&, long, std::uint64_t, const Parameters&);

struct ShapeSpec {
  std::string name;
  std::string description;
  std::vector<ParameterSpec> parameters;
  Builder build;
};

const std::vector<ShapeSpec>& specs() {
  const double quarter_turn = kPi / 2;
  static const std::vector<ShapeSpec> all = {
      {"grid",
       "flat regular grid in z = 0 over [0,width] x [0,height], one diagonal throughout; "
       "coordinates are exact decimals where the spacing is (the plane oracle)",
       {positive("width", 1, "extent in x"), positive("height", 1, "extent in y")},
       build_grid},
      {"jittered_grid",
       "the grid with each interior vertex moved by a seeded pseudo-random offset of up to "
       "jitter x spacing in x and y (boundary vertices stay on the rectangle)",
       {positive("width", 1, "extent in x"), positive("height", 1, "extent in y"),
        {"jitter", 0.25, "largest offset as a fraction of the grid spacing (0 <= jitter < 0.5)",
         0, true, 0.5, false}},
       build_jittered_grid},
      {"hat",
       "hemisphere bounded by the great circle z = 0 (thesis Table 5.1 \"Hat\"): a square grid "
       "mapped concentrically to the disk and lifted azimuthally-equidistantly",
       {positive("radius", 1, "radius of the sphere")},
       build_hat},
      {"taller_hat",
       "upper half of the ellipsoid with semi-axes (radius, radius, height_ratio x radius), "
       "built like the hat (thesis Table 5.1 \"Taller hat\")",
       {positive("radius", 1, "equatorial radius"),
        positive("height_ratio", 2, "polar semi-axis / equatorial radius")},
       build_taller_hat},
      {"hull",
       "ship hull analogue (thesis Table 5.1 \"Ship hull\", Fig. 1.1): both sides and the keel "
       "in one piece, open at the deck, transom stern at x = 0, narrow pointed bow at x = length",
       {positive("length", 4, "length along x"), positive("beam", 1, "greatest breadth"),
        positive("depth", 0.6, "keel depth below the deck amidships")},
       build_hull},
      {"fuselage",
       "plane fuselage analogue (thesis Table 5.1): upper half of a tube about the x axis with "
       "a nose tapering to a tenth of the radius",
       {positive("radius", 0.5, "tube radius"), positive("length", 4, "length along x"),
        {"nose", 0.25, "fraction of the length that tapers (0 <= nose <= 1)", 0, true, 1, true}},
       build_fuselage},
      {"hood",
       "car hood analogue (thesis Table 5.1 \"Hood\"): z = -crown((2x/width)^2 + (2y/length)^2/2) "
       "over a rounded rectangle centred at the origin",
       {positive("width", 1.6, "extent in x (across the car)"),
        positive("length", 1.2, "extent in y (along the car)"),
        {"crown", 0.1, "drop from the centre to the side edges' midpoints (>= 0)", 0, true, kInf, false}},
       build_hood},
      {"cylinder",
       "patch of a circular cylinder about the z axis (developable: unrolls to a grid)",
       {positive("radius", 1, "cylinder radius"),
        {"angle", quarter_turn, "angle spanned round the axis, radians (0 < angle < 2 pi)",
         0, false, 2 * kPi, false},
        positive("height", 1, "extent along z")},
       build_cylinder},
      {"cone",
       "patch of a right circular cone, apex at the origin, axis +z (developable: unrolls to an "
       "annular sector)",
       {{"half_angle", 0.5, "angle between axis and surface, radians (0 < half_angle < pi/2)",
         0, false, kPi / 2, false},
        positive("r0", 0.5, "slant distance of the inner edge from the apex"),
        positive("r1", 1.5, "slant distance of the outer edge from the apex (> r0)"),
        {"angle", quarter_turn, "angle spanned round the axis, radians (0 < angle < 2 pi)",
         0, false, 2 * kPi, false}},
       build_cone},
      {"saddle",
       "z = curvature (x^2 - y^2) over [-1,1]^2 (Gaussian curvature -4 curvature^2 at the centre)",
       {{"curvature", 0.5, "coefficient of x^2 - y^2 (any finite value; 0 is flat)", -kInf, false,
         kInf, false}},
       build_saddle},
      {"roof",
       "synthetic roof after Southern Cross Station (thesis Fig. 1.2, Fig. 5.1, Table 5.1): "
       "bays_x x bays_y smooth domes of height undulation over [0,width] x [0,length]",
       {positive("width", 4, "extent in x"), positive("length", 6, "extent in y"),
        {"undulation", 0.15, "dome height (>= 0; 0 is flat)", 0, true, kInf, false},
        {"bays_x", 3, "domes along x (integer, 1..1000)", 1, true, 1000, true, true},
        {"bays_y", 4, "domes along y (integer, 1..1000)", 1, true, 1000, true, true}},
       build_roof},
      // The corpus of hard shapes (README, "Robustness").
      {"paraboloid",
       "the bowl z = curvature (x^2 + y^2) over [-1,1]^2, one diagonal throughout (2048 faces: a 33 x 33 "
       "vertex grid)",
       {positive("curvature", 1.5, "coefficient of x^2 + y^2")},
       build_paraboloid},
      {"mushroom",
       "mushroom cap: the ellipsoid with semi-axes (radius, radius, height) from its top down to the polar "
       "angle rim_angle, so that the rim turns down and in below the widest circle",
       {positive("radius", 1, "equatorial radius"), positive("height", 0.6, "polar semi-axis"),
        {"rim_angle", 2.2, "polar angle of the rim, radians (pi/2 < rim_angle < 2.8)", kPi / 2, false, 2.8, false}},
       build_mushroom},
      {"terrain",
       "several smooth peaks and pits over [-1,1]^2: z = sum of +-amplitude exp(-|(x,y) - c|^2 / spread^2), "
       "peaks and pits alternating, the centres c drawn from --seed",
       {{"peaks", 5, "peaks and pits together (integer, 1..100)", 1, true, 100, true, true},
        positive("amplitude", 0.25, "height of each peak and depth of each pit"),
        positive("spread", 0.3, "radius of each peak or pit")},
       build_terrain},
      {"lshape",
       "gently curved L: [-1,1]^2 without the quadrant x > 0, y > 0 (a reflex boundary corner at the "
       "origin), z = curvature (x^2 - y^2/2); 6n^2 faces",
       {{"curvature", 0.15, "coefficient of the lift (any finite value; 0 is flat)", -kInf, false, kInf, false}},
       build_lshape},
      {"scan",
       "a scan-like mesh: a dome with ripples over [-1,1]^2 sampled at a jittered grid, triangulated "
       "irregularly by random edge flips, with vertex noise in z; all drawn from --seed",
       {{"jitter", 0.3, "largest xy offset as a fraction of the grid spacing (0 <= jitter < 0.5)", 0, true, 0.5,
         false},
        {"flips", 0.3, "edge flips attempted per interior edge (0 <= flips <= 10)", 0, true, 10, true},
        {"noise", 0.1, "largest z offset as a fraction of the grid spacing (0 <= noise <= 1)", 0, true, 1, true}},
       build_scan},
      {"refined",
       "locally refined: a tensor grid over [-1,1]^2, refinement times finer in the band |x|, |y| <= band, "
       "on a bump z = height exp(-(x^2 + y^2)/0.3)",
       {{"refinement", 4, "fine / coarse spacing ratio (1 <= refinement <= 20)", 1, true, 20, true},
        {"band", 0.3, "half-width of the refined band (0 < band < 1)", 0, false, 1, false},
        {"height", 0.3, "height of the bump (any finite value)", -kInf, false, kInf, false}},
       build_refined},
  };
  return all;
}

// Parameter values in messages as the user would have typed them.
std::string number_text(double d) { return std::isfinite(d) ? shortest_text(d) : std::to_string(d); }

std::string shape_names() {
  std::string names;
  for (const ShapeSpec& s : specs()) names += (names.empty() ? "" : ", ") + s.name;
  return names;
}

std::string parameter_names(const ShapeSpec& shape) {
  std::string names;
  for (const ParameterSpec& q : shape.parameters) {
    names += (names.empty() ? "" : ", ") + q.name + " (default " + number_text(q.default_value) + ")";
  }
  return names;
}

bool in_range(const ParameterSpec& q, double value) {
  if (!std::isfinite(value)) return false;
  if (value < q.lower || (value == q.lower && !q.lower_inclusive)) return false;
  if (value > q.upper || (value == q.upper && !q.upper_inclusive)) return false;
  return !q.integer || value == std::floor(value);
}

}  // namespace

const std::vector<ShapeInfo>& shape_catalogue() {
  static const std::vector<ShapeInfo> catalogue = [] {
    std::vector<ShapeInfo> out;
    for (const ShapeSpec& s : specs()) {
      ShapeInfo info{s.name, s.description, {}};
      for (const ParameterSpec& q : s.parameters) info.parameters.push_back({q.name, q.default_value, q.meaning});
      out.push_back(std::move(info));
    }
    return out;
  }();
  return catalogue;
}

RawMesh generate(const std::string& shape, long target_faces, std::uint64_t seed,
                 const std::map<std::string, double>& parameters) {
  const auto& all = specs();
  const auto found = std::find_if(all.begin(), all.end(), [&](const ShapeSpec& s) { return s.name == shape; });
  if (found == all.end())
    throw InputError("unknown shape \"" + shape + "\"; the shapes are: " + shape_names());
  if (target_faces < kMinimumFaces || target_faces > kMaximumFaces)
    throw InputError("shape \"" + shape + "\": face count " + std::to_string(target_faces) +
                     " is out of range; it must be between " + std::to_string(kMinimumFaces) + " and " +
                     std::to_string(kMaximumFaces));
  std::map<std::string, double> values;
  for (const ParameterSpec& q : found->parameters) values[q.name] = q.default_value;
  for (const auto& [name, value] : parameters) {
    const auto spec = std::find_if(found->parameters.begin(), found->parameters.end(),
                                   [&](const ParameterSpec& q) { return q.name == name; });
    if (spec == found->parameters.end())
      throw InputError("shape \"" + shape + "\" has no parameter \"" + name + "\"; its parameters are: " +
                       parameter_names(*found));
    if (!in_range(*spec, value))
      throw InputError("shape \"" + shape + "\": parameter " + name + " = " + number_text(value) +
                       " is out of range: " + spec->meaning);
    values[name] = value;
  }
  if (shape == "cone" && !(values["r1"] > values["r0"]))
    throw InputError("shape \"cone\": parameter r1 = " + number_text(values["r1"]) +
                     " is out of range: it must exceed r0 = " + number_text(values["r0"]));
  return found->build(shape, target_faces, seed, Parameters(std::move(values)));
}

}  // namespace straightstrip
