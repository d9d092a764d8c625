#include "geometry/StepSeam.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAlgoAPI_Section.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <gp_Ax3.hxx>
#include <gp_Cylinder.hxx>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "geometry/StepTubes.hpp"
#include "geometry/detail/OcctSession.hpp"

namespace weldcell::geometry {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

gp_Pnt toGp(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }
gp_Dir toGpDir(const Eigen::Vector3d& d) { return {d.x(), d.y(), d.z()}; }
Eigen::Vector3d toEigen(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }

/// x wrapped into (-pi, pi].
double wrap(double x) {
  x = std::remainder(x, kTwoPi);
  return x <= -std::numbers::pi ? x + kTwoPi : x;
}

/// A face on an exact cylinder: axis through `origin` along `dir`, u = 0 along `xDir`,
/// v in [v0, v1] along the axis.
TopoDS_Face cylinderFace(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, const Eigen::Vector3d& xDir,
                         double radius, double v0, double v1) {
  const gp_Ax3 frame(toGp(origin), toGpDir(dir), toGpDir(xDir));
  Handle(Geom_CylindricalSurface) surface = new Geom_CylindricalSurface(frame, radius);
  return BRepBuilderAPI_MakeFace(surface, 0.0, kTwoPi, v0, v1, 1e-9).Face();
}

/// One sampled section edge: its curve, parameters and the angle around the brace at each.
struct SampledEdge {
  Handle(BRepAdaptor_Curve) curve;
  std::vector<double> u;
  std::vector<double> angle;
};

struct Frame {
  Eigen::Vector3d origin, d, e1, e2;
  [[nodiscard]] double angleOf(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d q = p - origin;
    return std::atan2(q.dot(e2), q.dot(e1));
  }
};

/// The point of the section at angle t around the brace: the sample pair bracketing t on one
/// edge, refined by bisection on the edge's parameter. Of several hits the farthest along d.
std::optional<Eigen::Vector3d> pointAtAngle(std::vector<SampledEdge>& edges, const Frame& frame, double t) {
  std::optional<Eigen::Vector3d> best;
  double bestAlong = -1e300;
  for (auto& e : edges) {
    for (std::size_t i = 0; i + 1 < e.u.size(); ++i) {
      const double step = wrap(e.angle[i + 1] - e.angle[i]);
      const double off = wrap(t - e.angle[i]);
      const bool inside = step >= 0 ? (off >= 0 && off <= step) : (off <= 0 && off >= step);
      if (!inside || std::abs(step) > std::numbers::pi / 2) continue;
      double lo = e.u[i];
      double hi = e.u[i + 1];
      const double sign = step >= 0 ? 1.0 : -1.0;
      for (int it = 0; it < 80; ++it) {
        const double mid = 0.5 * (lo + hi);
        const double f = sign * wrap(frame.angleOf(toEigen(e.curve->Value(mid))) - t);
        if (f < 0)
          lo = mid;
        else
          hi = mid;
      }
      const Eigen::Vector3d p = toEigen(e.curve->Value(0.5 * (lo + hi)));
      const double along = (p - frame.origin).dot(frame.d);
      if (along > bestAlong) {
        bestAlong = along;
        best = p;
      }
    }
  }
  return best;
}

Result<std::vector<SeamPoint>> sectionSeam(const FoundJoint& joint, std::size_t brace, int count) {
  const std::string name = "brace " + std::to_string(brace);
  auto axis = braceAxis(joint, brace);
  if (!axis) return axis.error();
  const FoundTube& chord = joint.chord;
  const FoundTube& b = joint.braces[brace];
  const Eigen::Vector3d c = chord.axis.normalized();
  if (!(chord.radius > 0.0) || !(b.radius > 0.0) || !(b.radius < chord.radius) || !(chord.halfLength > 0.0) ||
      !(axis->length > 0.0))
    return Error::invalid(name + ": needs a brace radius below the chord's and positive lengths");

  // The chord over its length; the brace from the point of its axis nearest the chord axis on.
  const Eigen::Vector3d chordX = (axis->e1 - axis->e1.dot(c) * c).norm() > 1e-6
                                     ? Eigen::Vector3d((axis->e1 - axis->e1.dot(c) * c).normalized())
                                     : Eigen::Vector3d((axis->e2 - axis->e2.dot(c) * c).normalized());
  const TopoDS_Face chordFace =
      cylinderFace(chord.axisPoint - chord.halfLength * c, c, chordX, chord.radius, 0.0, 2.0 * chord.halfLength);
  const TopoDS_Face braceFace = cylinderFace(axis->origin, axis->d, axis->e1, b.radius, 0.0, axis->length);

  BRepAlgoAPI_Section section(chordFace, braceFace, Standard_False);
  section.Approximation(Standard_True);
  section.Build();
  if (!section.IsDone() || section.HasErrors())
    return Error::failed(name + ": OpenCASCADE's section of the brace and chord cylinders failed");

  const Frame frame{axis->origin, axis->d, axis->e1, axis->e2};
  std::vector<SampledEdge> edges;
  for (TopExp_Explorer ex(section.Shape(), TopAbs_EDGE); ex.More(); ex.Next()) {
    SampledEdge e{new BRepAdaptor_Curve(TopoDS::Edge(ex.Current())), {}, {}};
    const double u0 = e.curve->FirstParameter();
    const double u1 = e.curve->LastParameter();
    if (!std::isfinite(u0) || !std::isfinite(u1) || !(u1 > u0)) continue;
    constexpr int kSamples = 512;
    for (int i = 0; i <= kSamples; ++i) {
      const double u = u0 + (u1 - u0) * i / kSamples;
      e.u.push_back(u);
      e.angle.push_back(frame.angleOf(toEigen(e.curve->Value(u))));
    }
    edges.push_back(std::move(e));
  }
  if (edges.empty()) return Error::failed(name + ": its cylinder does not meet the chord's (empty section)");

  std::vector<SeamPoint> seam;
  seam.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    const double t = kTwoPi * k / count;
    const auto p = pointAtAngle(edges, frame, wrap(t));
    if (!p)
      return Error::failed(name + ": the section with the chord is not one closed curve around the brace (nothing at t = " +
                           std::to_string(t) + " rad)");
    SeamPoint s;
    s.t = t;
    s.position = *p;
    const Eigen::Vector3d qc = *p - chord.axisPoint;
    s.chordNormal = (qc - qc.dot(c) * c).normalized();
    const Eigen::Vector3d qb = *p - axis->origin;
    s.braceNormal = (qb - qb.dot(axis->d) * axis->d).normalized();
    Eigen::Vector3d tangent = s.chordNormal.cross(s.braceNormal);
    if (tangent.norm() < 1e-12) return Error::failed(name + ": the cylinders touch at t = " + std::to_string(t) + " rad");
    tangent.normalize();
    if (tangent.dot(axis->d.cross(s.braceNormal)) < 0) tangent = -tangent;
    s.tangent = tangent;
    seam.push_back(s);
  }
  return seam;
}

}  // namespace

Result<std::vector<SeamPoint>> stepSeam(const FoundJoint& joint, std::size_t brace, int count) {
  if (count < 3 || count > 100000)
    return Error::invalid("seam points: " + std::to_string(count) + " asked, need 3 to 100000");
  if (brace >= joint.braces.size())
    return Error::invalid("brace " + std::to_string(brace) + ": out of range (the joint has " +
                          std::to_string(joint.braces.size()) + " braces)");
  detail::silenceOcct();
  try {
    return sectionSeam(joint, brace, count);
  } catch (const Standard_Failure& e) {
    const char* what = e.GetMessageString();
    return Error::failed("brace " + std::to_string(brace) + ": OpenCASCADE failed on the section (" +
                         e.DynamicType()->Name() + (what != nullptr && *what != '\0' ? std::string(": ") + what : "") + ")");
  } catch (const std::exception& e) {
    return Error::failed("brace " + std::to_string(brace) + ": the section failed: " + e.what());
  } catch (...) {
    return Error::failed("brace " + std::to_string(brace) + ": the section failed (an unknown exception)");
  }
}

Result<std::vector<Eigen::Vector3d>> stepSeamPoints(const FoundJoint& joint, std::size_t brace, int count) {
  auto seam = stepSeam(joint, brace, count);
  if (!seam) return seam.error();
  std::vector<Eigen::Vector3d> points;
  points.reserve(seam->size());
  for (const auto& s : *seam) points.push_back(s.position);
  return points;
}

}  // namespace weldcell::geometry
