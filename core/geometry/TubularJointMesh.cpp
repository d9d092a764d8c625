// makeTubularJointMesh: the welded T/Y/K joint as one closed, outward-oriented triangle mesh.
//
// The chord's outer surface is meshed in (x, w = R phi) coordinates, phi the angle around the
// chord from +z towards +y (point = (x, R sin phi, R cos phi); counter-clockwise in (x, w) is
// outward). A tensor grid covers it except for one box per brace around the brace's footprint;
// in each box a strip of triangles joins the box boundary to the seam (the outer intersection
// curve), merged by polar angle around the footprint's centre. Inside the brace's inner
// intersection curve, concentric rings fill the bottom of the brace bore. The seam vertices are
// shared by the chord and brace surfaces, so every edge has exactly two triangles.
#include <algorithm>
#include <cmath>
#include <string>

#include "common/Units.hpp"
#include "geometry/Seam.hpp"
#include "geometry/TubularJoint.hpp"

namespace weldcell::geometry {
namespace {

using units::kPi;
using V2 = Eigen::Vector2d;

double cross2(const V2& a, const V2& b) {
  return a.x() * b.y() - a.y() * b.x();
}
double orient(const V2& p, const V2& q, const V2& r) {
  return cross2(q - p, r - p);
}
double positiveDelta(double d) {
  d = std::fmod(d, 2.0 * kPi);
  return d < 0 ? d + 2.0 * kPi : d;
}

struct Builder {
  TriangleMesh mesh;
  int add(const Eigen::Vector3d& p) {
    mesh.vertices.push_back(p);
    return static_cast<int>(mesh.vertices.size()) - 1;
  }
  void tri(int a, int b, int c) { mesh.triangles.emplace_back(a, b, c); }
};

/// A closed loop of vertices with their (x, w) coordinates, counter-clockwise.
struct Loop {
  std::vector<int> ids;
  std::vector<V2> uv;
  void push(int id, const V2& p) {
    ids.push_back(id);
    uv.push_back(p);
  }
  [[nodiscard]] double signedArea() const {
    double a = 0;
    for (std::size_t k = 0; k < uv.size(); ++k) a += cross2(uv[k], uv[(k + 1) % uv.size()]);
    return 0.5 * a;
  }
  void makeCounterClockwise() {
    if (signedArea() < 0) {
      std::reverse(ids.begin(), ids.end());
      std::reverse(uv.begin(), uv.end());
    }
  }
  [[nodiscard]] V2 centre() const {
    Eigen::AlignedBox2d box;
    for (const auto& p : uv) box.extend(p);
    return box.center();
  }
};

/// Triangulates the ring between an inner and an outer counter-clockwise loop, both
/// star-shaped around c, merging their vertices by polar angle.
void zipper(const Loop& in, const Loop& out, const V2& c, Builder& b) {
  const std::size_t m = in.ids.size();
  const std::size_t n = out.ids.size();
  auto ang = [&c](const V2& p) { return std::atan2(p.y() - c.y(), p.x() - c.x()); };
  const double a0 = ang(in.uv[0]);
  std::size_t j0 = 0;
  double best = 1e300;
  for (std::size_t j = 0; j < n; ++j) {
    double r = positiveDelta(ang(out.uv[j]) - a0);
    if (r > kPi) r -= 2.0 * kPi;
    if (std::abs(r) < best) best = std::abs(r), j0 = j;
  }
  std::vector<double> ua(m + 1, 0.0), ub(n + 1, 0.0);
  for (std::size_t k = 1; k <= m; ++k) ua[k] = ua[k - 1] + positiveDelta(ang(in.uv[k % m]) - ang(in.uv[k - 1]));
  ub[0] = positiveDelta(ang(out.uv[j0]) - a0);
  if (ub[0] > kPi) ub[0] -= 2.0 * kPi;
  for (std::size_t k = 1; k <= n; ++k)
    ub[k] = ub[k - 1] + positiveDelta(ang(out.uv[(j0 + k) % n]) - ang(out.uv[(j0 + k - 1) % n]));
  std::size_t i = 0, j = 0;
  while (i < m || j < n) {
    const std::size_t ia = i % m, ia1 = (i + 1) % m, jb = (j0 + j) % n, jb1 = (j0 + j + 1) % n;
    bool advanceIn = j >= n || (i < m && ua[i + 1] < ub[j + 1]);
    if (i < m && j < n) {
      const bool okIn = orient(in.uv[ia], out.uv[jb], in.uv[ia1]) > 0;
      const bool okOut = orient(in.uv[ia], out.uv[jb], out.uv[jb1]) > 0;
      if (advanceIn && !okIn && okOut)
        advanceIn = false;
      else if (!advanceIn && !okOut && okIn)
        advanceIn = true;
    }
    if (advanceIn) {
      b.tri(in.ids[ia], out.ids[jb], in.ids[ia1]);
      ++i;
    } else {
      b.tri(in.ids[ia], out.ids[jb], out.ids[jb1]);
      ++j;
    }
  }
}

/// Quads between two counter-clockwise loops of equal size, `in` inside `out`.
void joinRings(const Loop& in, const Loop& out, Builder& b) {
  const std::size_t n = in.ids.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t k1 = (k + 1) % n;
    b.tri(in.ids[k], out.ids[k], out.ids[k1]);
    b.tri(in.ids[k], out.ids[k1], in.ids[k1]);
  }
}

/// Distance from c (inside the box) along unit dir to the box boundary.
double rayToBoxBoundary(const V2& c, const V2& dir, const Eigen::AlignedBox2d& box) {
  double t = 1e300;
  for (int axis = 0; axis < 2; ++axis) {
    if (dir[axis] > 1e-15) t = std::min(t, (box.max()[axis] - c[axis]) / dir[axis]);
    if (dir[axis] < -1e-15) t = std::min(t, (box.min()[axis] - c[axis]) / dir[axis]);
  }
  return t;
}

/// Sorted grid lines: the mandatory values (those closer than kSnap merged: vertices must stay
/// distinct in an STL's floats), and the optional ones not within tol of another line.
constexpr double kSnap = 1e-5;  // [m] or [rad]
std::vector<double> gridLines(std::vector<double> mandatory, const std::vector<double>& optional, double tol) {
  std::sort(mandatory.begin(), mandatory.end());
  std::vector<double> lines;
  for (double v : mandatory)
    if (lines.empty() || v - lines.back() > kSnap) lines.push_back(v);
  for (double v : optional) {
    const bool far = std::all_of(lines.begin(), lines.end(), [&](double l) { return std::abs(l - v) > tol; });
    if (far) lines.push_back(v);
  }
  std::sort(lines.begin(), lines.end());
  return lines;
}

void addRange(std::vector<double>& v, double lo, double hi, double spacing) {
  const int k = std::max(1, static_cast<int>(std::ceil((hi - lo) / spacing)));
  for (int i = 1; i < k; ++i) v.push_back(lo + (hi - lo) * i / k);
}

/// Index of the line nearest to v (a box edge, possibly merged with a neighbour's).
std::size_t indexOf(const std::vector<double>& lines, double v) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < lines.size(); ++i)
    if (std::abs(lines[i] - v) < std::abs(lines[best] - v)) best = i;
  return best;
}

struct BraceMeshData {
  BraceAxis axis;
  std::vector<SeamPoint> outer, inner;    // seams of the outer and inner cylinders, t = 2 pi k / N
  double x0 = 0, x1 = 0, p0 = 0, p1 = 0;  // box around the footprint: x [m], phi [rad]
};

/// The chord's outer surface of radius R in (x, w = R phi) coordinates.
struct ChordSurface {
  double R = 0;
  [[nodiscard]] static double phiOf(const Eigen::Vector3d& p) { return std::atan2(p.y(), p.z()); }
  [[nodiscard]] V2 uvOf(const Eigen::Vector3d& p) const { return V2(p.x(), R * phiOf(p)); }
  [[nodiscard]] Eigen::Vector3d onChord(double x, double w) const {
    return Eigen::Vector3d(x, R * std::sin(w / R), R * std::cos(w / R));
  }
};

/// Each brace's seams and the box around its footprint; h is the seam point spacing [m], the
/// target size near the seams.
struct Footprints {
  std::vector<BraceMeshData> braces;
  double h = 1e300;
};

Footprints seamsAndFootprints(const std::vector<BraceAxis>& axes, const ChordSurface& chord, int N) {
  const double R = chord.R;
  Footprints out;
  for (const BraceAxis& a : axes) {
    BraceMeshData d;
    d.axis = a;
    Eigen::AlignedBox2d box;
    for (int k = 0; k < N; ++k) {
      const double t = 2.0 * kPi * k / N;
      d.outer.push_back(seamPoint(a, a.outerRadius, R, t));
      d.inner.push_back(seamPoint(a, a.innerRadius, R, t));
      box.extend(chord.uvOf(d.outer.back().position));
    }
    d.x0 = box.min().x();
    d.x1 = box.max().x();
    d.p0 = box.min().y() / R;
    d.p1 = box.max().y() / R;
    out.h = std::min(out.h, 2.0 * kPi * a.innerRadius / N);
    out.braces.push_back(std::move(d));
  }
  return out;
}

/// The footprint boxes widened by margins: 0.3 r, at most 0.45 of the room to the chord ends
/// and to the neighbouring footprint.
std::vector<BraceMeshData> withMargins(const std::vector<BraceMeshData>& braces, double R, double halfL) {
  std::vector<BraceMeshData> boxed = braces;
  for (std::size_t i = 0; i < braces.size(); ++i) {
    const double m = 0.3 * braces[i].axis.outerRadius;
    double left = std::min(m, 0.45 * (braces[i].x0 + halfL));
    double right = std::min(m, 0.45 * (halfL - braces[i].x1));
    for (std::size_t j = 0; j < braces.size(); ++j) {
      if (j == i) continue;
      if (braces[j].x1 <= braces[i].x0) left = std::min(left, 0.45 * (braces[i].x0 - braces[j].x1));
      if (braces[j].x0 >= braces[i].x1) right = std::min(right, 0.45 * (braces[j].x0 - braces[i].x1));
    }
    boxed[i].x0 -= left;
    boxed[i].x1 += right;
    boxed[i].p0 = std::max(boxed[i].p0 - m / R, -0.95 * kPi);
    boxed[i].p1 = std::min(boxed[i].p1 + m / R, 0.95 * kPi);
  }
  return boxed;
}

/// The tensor grid over the chord's outer surface: x over the chord length, phi over [-pi, pi)
/// (periodic), refined in the boxes, whose edges lie on grid lines. Its nodes are made on
/// demand (none strictly inside a box).
class ChordGrid {
 public:
  ChordGrid(const TubularJointParameters& params, const TubularJointTessellation& tess, std::vector<BraceMeshData> boxed,
            double h)
      : R_(0.5 * params.chordOuterDiameter), boxed_(std::move(boxed)) {
    const int N = tess.segmentsAround;
    const int M = tess.segmentsAlong;
    const double halfL = 0.5 * params.chordLength;
    std::vector<double> xMandatory{-halfL, halfL}, xOptional, pMandatory{-kPi}, pOptional;
    for (int i = 1; i < M; ++i) xOptional.push_back(-halfL + params.chordLength * i / M);
    for (int j = 1; j < N; ++j) pOptional.push_back(-kPi + 2.0 * kPi * j / N);
    for (const auto& d : boxed_) {
      xMandatory.insert(xMandatory.end(), {d.x0, d.x1});
      pMandatory.insert(pMandatory.end(), {d.p0, d.p1});
      addRange(xOptional, d.x0, d.x1, h);
      addRange(pOptional, d.p0, d.p1, h / R_);
    }
    xs_ = gridLines(xMandatory, xOptional, 0.3 * h);
    ps_ = gridLines(pMandatory, pOptional, 0.3 * h / R_);
    for (auto& d : boxed_) {  // snap the box edges onto their (possibly merged) grid lines
      d.x0 = xs_[indexOf(xs_, d.x0)];
      d.x1 = xs_[indexOf(xs_, d.x1)];
      d.p0 = ps_[indexOf(ps_, d.p0)];
      d.p1 = ps_[indexOf(ps_, d.p1)];
    }
    node_.assign(xs_.size() * ps_.size(), -1);
  }

  [[nodiscard]] const std::vector<double>& xs() const { return xs_; }
  [[nodiscard]] const std::vector<double>& ps() const { return ps_; }
  [[nodiscard]] const BraceMeshData& boxOf(std::size_t brace) const { return boxed_[brace]; }

  /// The outer surface's node (i, j), phi periodic in j; made on first use.
  int outerNode(std::size_t i, std::size_t j, Builder& b) {
    const std::size_t np = ps_.size();
    j %= np;
    int& id = node_[i * np + j];
    if (id < 0) id = b.add(Eigen::Vector3d(xs_[i], R_ * std::sin(ps_[j]), R_ * std::cos(ps_[j])));
    return id;
  }

  /// Two triangles per grid cell outside the boxes.
  void meshOutsideBoxes(Builder& b) {
    const std::size_t nx = xs_.size(), np = ps_.size();
    for (std::size_t i = 0; i + 1 < nx; ++i)
      for (std::size_t j = 0; j < np; ++j) {
        const double pc = j + 1 < np ? 0.5 * (ps_[j] + ps_[j + 1]) : 0.5 * (ps_[j] + kPi);
        if (inBox(0.5 * (xs_[i] + xs_[i + 1]), pc)) continue;
        const int a = outerNode(i, j, b), c = outerNode(i + 1, j, b), e = outerNode(i + 1, j + 1, b),
                  f = outerNode(i, j + 1, b);
        b.tri(a, c, e);
        b.tri(a, e, f);
      }
  }

  /// The boundary of brace `brace`'s box, counter-clockwise in (x, w).
  Loop boxBoundary(std::size_t brace, Builder& b) {
    const BraceMeshData& box = boxed_[brace];
    const std::size_t i0 = indexOf(xs_, box.x0), i1 = indexOf(xs_, box.x1);
    const std::size_t j0 = indexOf(ps_, box.p0), j1 = indexOf(ps_, box.p1);
    Loop boundary;
    auto pushNode = [&](std::size_t i, std::size_t j) { boundary.push(outerNode(i, j, b), V2(xs_[i], R_ * ps_[j])); };
    for (std::size_t i = i0; i < i1; ++i) pushNode(i, j0);
    for (std::size_t j = j0; j < j1; ++j) pushNode(i1, j);
    for (std::size_t i = i1; i > i0; --i) pushNode(i, j1);
    for (std::size_t j = j1; j > j0; --j) pushNode(i0, j);
    return boundary;
  }

 private:
  [[nodiscard]] bool inBox(double x, double p) const {
    return std::any_of(boxed_.begin(), boxed_.end(),
                       [&](const BraceMeshData& d) { return x > d.x0 && x < d.x1 && p > d.p0 && p < d.p1; });
  }

  double R_;
  std::vector<BraceMeshData> boxed_;
  std::vector<double> xs_, ps_;
  std::vector<int> node_;
};

/// A brace's vertex rings from the seam (j = 0) to the brace end (j = M), in t order.
struct BraceRings {
  std::vector<std::vector<int>> outer, inner;
};

/// The brace's outer and inner cylinders between the seams and the brace end, and the
/// annulus of the brace end.
BraceRings meshBraceTube(const BraceMeshData& d, int N, int M, Builder& b) {
  const BraceAxis& ax = d.axis;
  BraceRings rings;
  rings.outer.resize(static_cast<std::size_t>(M) + 1);
  rings.inner.resize(rings.outer.size());
  for (int j = 0; j <= M; ++j)
    for (int k = 0; k < N; ++k) {
      const std::size_t kk = static_cast<std::size_t>(k);
      for (int side = 0; side < 2; ++side) {
        const SeamPoint& s = side == 0 ? d.outer[kk] : d.inner[kk];
        const double rho = side == 0 ? ax.outerRadius : ax.innerRadius;
        int id = 0;
        if (j == 0) {
          id = b.add(s.position);
        } else {
          const double a0 = (s.position - ax.origin).dot(ax.d);
          const double a = a0 + (ax.length - a0) * j / M;
          id = b.add(ax.origin + a * ax.d + rho * s.braceNormal);
        }
        (side == 0 ? rings.outer : rings.inner)[static_cast<std::size_t>(j)].push_back(id);
      }
    }
  for (std::size_t j = 0; j < static_cast<std::size_t>(M); ++j)
    for (std::size_t k = 0; k < static_cast<std::size_t>(N); ++k) {
      const std::size_t k1 = (k + 1) % static_cast<std::size_t>(N);
      const auto& o0 = rings.outer[j];
      const auto& o1 = rings.outer[j + 1];
      b.tri(o0[k], o0[k1], o1[k1]);
      b.tri(o0[k], o1[k1], o1[k]);
      const auto& n0 = rings.inner[j];
      const auto& n1 = rings.inner[j + 1];
      b.tri(n0[k], n1[k1], n0[k1]);
      b.tri(n0[k], n1[k], n1[k1]);
    }
  // Brace end: annulus between the inner and outer end rings (CCW about d with t).
  for (std::size_t k = 0; k < static_cast<std::size_t>(N); ++k) {
    const std::size_t k1 = (k + 1) % static_cast<std::size_t>(N);
    const auto& o = rings.outer[static_cast<std::size_t>(M)];
    const auto& n = rings.inner[static_cast<std::size_t>(M)];
    b.tri(n[k], o[k], o[k1]);
    b.tri(n[k], o[k1], n[k1]);
  }
  return rings;
}

/// A seam's vertices (ring j = 0) with their (x, w) coordinates, counter-clockwise.
Loop seamLoop(const std::vector<int>& ids, const std::vector<SeamPoint>& seam, const ChordSurface& chord) {
  Loop loop;
  for (std::size_t k = 0; k < seam.size(); ++k) loop.push(ids[k], chord.uvOf(seam[k].position));
  loop.makeCounterClockwise();
  return loop;
}

/// The chord strip between the box boundary and the seam: rings along rays from the
/// footprint's centre, spaced about h, so that no chord triangle spans far around the chord;
/// the last ring zips to the box.
void meshCollar(const Loop& seam, const Loop& boundary, const BraceMeshData& box, const ChordSurface& chord, double h,
                Builder& b) {
  const double R = chord.R;
  const V2 c0 = seam.centre();
  const Eigen::AlignedBox2d box2(V2(box.x0, R * box.p0), V2(box.x1, R * box.p1));
  std::vector<V2> dirs;
  std::vector<double> from, to;
  double widest = 0;
  for (const V2& p : seam.uv) {
    dirs.push_back((p - c0).normalized());
    from.push_back((p - c0).norm());
    to.push_back(rayToBoxBoundary(c0, dirs.back(), box2));
    widest = std::max(widest, to.back() - from.back());
  }
  const int collarRings = std::max(1, static_cast<int>(std::ceil(widest / h)));
  Loop inner = seam;
  for (int l = 1; l < collarRings; ++l) {
    Loop next;
    for (std::size_t k = 0; k < dirs.size(); ++k) {
      const V2 q = c0 + (from[k] + (to[k] - from[k]) * l / collarRings) * dirs[k];
      next.push(b.add(chord.onChord(q.x(), q.y())), q);
    }
    joinRings(inner, next, b);
    inner = std::move(next);
  }
  zipper(inner, boundary, c0, b);
}

/// The bottom of the brace bore: concentric rings inside the inner seam, then a fan.
void meshBoreBottom(Loop ring, const ChordSurface& chord, int N, Builder& b) {
  const V2 c = ring.centre();
  const std::vector<V2> base = ring.uv;
  const int rings = std::max(2, N / 8);
  for (int l = 1; l < rings; ++l) {
    Loop next;
    const double f = 1.0 - static_cast<double>(l) / rings;
    for (const V2& p : base) {
      const V2 q = c + f * (p - c);
      next.push(b.add(chord.onChord(q.x(), q.y())), q);
    }
    joinRings(next, ring, b);
    ring = std::move(next);
  }
  const int centre = b.add(chord.onChord(c.x(), c.y()));
  for (std::size_t k = 0; k < ring.ids.size(); ++k) b.tri(centre, ring.ids[k], ring.ids[(k + 1) % ring.ids.size()]);
}

/// The chord bore (inward normals) at radius Ri and the two annular end faces.
void meshChordBore(ChordGrid& grid, double Ri, Builder& b) {
  const std::vector<double>& xs = grid.xs();
  const std::vector<double>& ps = grid.ps();
  const std::size_t nx = xs.size(), np = ps.size();
  std::vector<int> bore(nx * np);
  for (std::size_t i = 0; i < nx; ++i)
    for (std::size_t j = 0; j < np; ++j)
      bore[i * np + j] = b.add(Eigen::Vector3d(xs[i], Ri * std::sin(ps[j]), Ri * std::cos(ps[j])));
  auto boreNode = [&](std::size_t i, std::size_t j) { return bore[i * np + (j % np)]; };
  auto outerNode = [&](std::size_t i, std::size_t j) { return grid.outerNode(i, j, b); };
  for (std::size_t i = 0; i + 1 < nx; ++i)
    for (std::size_t j = 0; j < np; ++j) {
      b.tri(boreNode(i, j), boreNode(i + 1, j + 1), boreNode(i + 1, j));
      b.tri(boreNode(i, j), boreNode(i, j + 1), boreNode(i + 1, j + 1));
    }
  for (std::size_t j = 0; j < np; ++j) {
    // x = -L/2: counter-clockwise seen from -x is increasing phi.
    b.tri(boreNode(0, j), outerNode(0, j), outerNode(0, j + 1));
    b.tri(boreNode(0, j), outerNode(0, j + 1), boreNode(0, j + 1));
    // x = +L/2: decreasing phi.
    const std::size_t e = nx - 1;
    b.tri(boreNode(e, j + 1), outerNode(e, j + 1), outerNode(e, j));
    b.tri(boreNode(e, j + 1), outerNode(e, j), boreNode(e, j));
  }
}

}  // namespace

Result<TriangleMesh> makeTubularJointMesh(const TubularJointParameters& params, const TubularJointTessellation& tess) {
  if (tess.segmentsAround < 12 || tess.segmentsAround > 4096)
    return Error::invalid("segmentsAround: " + std::to_string(tess.segmentsAround) + " is outside 12..4096");
  if (tess.segmentsAlong < 1 || tess.segmentsAlong > 4096)
    return Error::invalid("segmentsAlong: " + std::to_string(tess.segmentsAlong) + " is outside 1..4096");
  auto axes = resolveBraces(params);
  if (!axes) return axes.error();
  const int N = tess.segmentsAround;
  const int M = tess.segmentsAlong;
  const ChordSurface chord{0.5 * params.chordOuterDiameter};
  const Footprints feet = seamsAndFootprints(*axes, chord, N);
  ChordGrid grid(params, tess, withMargins(feet.braces, chord.R, 0.5 * params.chordLength), feet.h);

  Builder b;
  grid.meshOutsideBoxes(b);
  for (std::size_t bi = 0; bi < feet.braces.size(); ++bi) {
    const BraceMeshData& d = feet.braces[bi];
    const Loop boundary = grid.boxBoundary(bi, b);
    const BraceRings rings = meshBraceTube(d, N, M, b);
    meshCollar(seamLoop(rings.outer[0], d.outer, chord), boundary, grid.boxOf(bi), chord, feet.h, b);
    meshBoreBottom(seamLoop(rings.inner[0], d.inner, chord), chord, N, b);
  }
  meshChordBore(grid, chord.R - params.chordWallThickness, b);
  return std::move(b.mesh);
}

}  // namespace weldcell::geometry
