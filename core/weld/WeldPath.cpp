#include "weld/WeldPath.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/Units.hpp"

namespace weldcell::weld {
namespace {

/// The TCP must stay at least this far outside the chord's and every brace's outer cylinder.
constexpr double kMinClearance = 0.001;  // [m]

/// A value as the messages write it, rounded to 1e-3 (um, millidegrees): "12.7".
std::string number(double v) {
  if (std::isfinite(v)) v = std::round(v * 1e3) / 1e3 + 0.0;
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc{} ? std::string(buf, end) : std::string("?");
}
std::string mm(double m) { return number(units::mToMm(m)); }
std::string deg(double rad) { return number(units::radToDeg(rad)); }

/// The seam frame at a station: x the tangent, y = z x x, z = -bisector (into the groove).
Eigen::Matrix3d seamFrame(const geometry::SeamPoint& p) {
  return geometry::approachPose(p, geometry::WeldSectionSettings{.sectionsPerBrace = 1,
                                                                 .standoff = 0.0,
                                                                 .workAngle = 0.0,
                                                                 .travelAngle = 0.0})
      .linear();
}

/// Where a TCP comes closest to the part's outside: the clearance to the nearest outer cylinder
/// or rectangular prism (negative inside) and that tube's name.
struct Clearance {
  double distance = 0.0;  ///< [m] to the outer surface, negative inside
  std::string body;       ///< "the chord", "the brace", "brace 1"
};

/// Signed distance [m] of p to the rectangle |x| <= half.x, |y| <= half.y (negative inside).
double boxDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& half) {
  const Eigen::Vector2d q = p.cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

Clearance clearanceOf(const Eigen::Vector3d& tcpInPart, const geometry::JointGeometry& joint, int ownBrace) {
  const std::vector<geometry::BraceAxis>& axes = joint.braces;
  const Eigen::Vector3d tcp =
      joint.chordFrameIsPartFrame() ? tcpInPart : Eigen::Vector3d(joint.T_part_chord.inverse() * tcpInPart);
  Clearance nearest{std::numeric_limits<double>::infinity(), ""};
  // The chord: the outer cylinder about the x axis of the chord frame over its length.
  if (std::abs(tcp.x()) <= 0.5 * joint.chordLength) {
    const double d = joint.chordRectangular() ? boxDistance({tcp.y(), tcp.z()}, joint.chordHalfSides)
                                              : std::hypot(tcp.y(), tcp.z()) - joint.chordRadius;
    if (d < nearest.distance) nearest = {d, "the chord"};
  }
  // Each brace: its outer cylinder from the chord axis (below the seam it is inside the chord
  // anyway) to the brace end.
  for (std::size_t b = 0; b < axes.size(); ++b) {
    const geometry::BraceAxis& a = axes[b];
    const Eigen::Vector3d v = tcp - a.origin;
    const double along = v.dot(a.d);
    if (along < 0.0 || along > a.length) continue;
    const double d = a.rectangular() ? boxDistance({v.dot(a.e1), v.dot(a.e2)}, a.halfSides)
                                     : (v - along * a.d).norm() - a.outerRadius;
    if (d < nearest.distance)
      nearest = {d, static_cast<int>(b) == ownBrace ? std::string("the brace") : "brace " + std::to_string(b)};
  }
  return nearest;
}

}  // namespace

geometry::Pose torchPose(const geometry::SeamStation& station, const WeldProcedure& procedure, const WeldPass& pass) {
  const geometry::SeamPoint& p = station.point;
  const Eigen::Matrix3d seam = seamFrame(p);
  // The pass's offsets in the seam frame: lateral along y, normal along -z (out of the groove).
  geometry::SeamPoint shifted = p;
  shifted.position = p.position + pass.lateralOffset * seam.col(1) - pass.normalOffset * seam.col(2);
  // The torch about the offset point as geometry::approachPose puts it about a seam point: the
  // same frame, the work angle about x (positive: z towards the brace wall), then the travel
  // angle about y, the TCP the stand-off back along the tilted axis.
  return geometry::approachPose(shifted, geometry::WeldSectionSettings{
                                             .sectionsPerBrace = 1,
                                             .standoff = procedure.standoff,
                                             .workAngle = procedure.workAngleOffset + pass.workAngleOffset,
                                             .travelAngle = procedure.travelAngle});
}

Result<WeldPath> makeWeldPath(const geometry::TubularJointParameters& joint, const geometry::WeldSection& section,
                              const std::string& name, const WeldProcedure& procedure, int pass) {
  if (auto s = validate(procedure, name); !s) return s.error();
  if (pass < 0 || pass >= static_cast<int>(procedure.passes.size()))
    return Error::invalid(name + ": pass: " + std::to_string(pass) + " does not exist (the procedure has " +
                          std::to_string(procedure.passes.size()) + " passes)");
  auto geometry = geometry::jointGeometry(joint);
  if (!geometry) return geometry.error().withContext(name);
  return makeWeldPath(*geometry, section, name, procedure, pass);
}

Result<WeldPath> makeWeldPath(const geometry::JointGeometry& joint, const geometry::WeldSection& section,
                              const std::string& name, const WeldProcedure& procedure, int pass) {
  if (auto s = validate(procedure, name); !s) return s.error();
  if (pass < 0 || pass >= static_cast<int>(procedure.passes.size()))
    return Error::invalid(name + ": pass: " + std::to_string(pass) + " does not exist (the procedure has " +
                          std::to_string(procedure.passes.size()) + " passes)");
  if (section.brace < 0 || section.brace >= static_cast<int>(joint.braces.size()))
    return Error::invalid(name + ": brace: " + std::to_string(section.brace) + " does not exist (the joint has " +
                          std::to_string(joint.braces.size()) + ")");

  // The groove: the passes stay within the brace wall's thickness of the root.
  const WeldPass& weldPass = procedure.passes[static_cast<std::size_t>(pass)];
  const std::size_t b = static_cast<std::size_t>(section.brace);
  const double wall = b < joint.braceWalls.size() ? joint.braceWalls[b] : 0.0;
  const std::string field = name + ": passes[" + std::to_string(pass) + "].";
  if (!(wall > 0.0) && (weldPass.lateralOffset != 0.0 || weldPass.normalOffset != 0.0))
    return Error::invalid(field + (weldPass.lateralOffset != 0.0 ? "lateral_offset" : "normal_offset") +
                          ": the brace's wall thickness is unknown (no bore was found in the imported part), so "
                          "the groove is unknown: a pass offset must be 0");
  if (!(std::abs(weldPass.lateralOffset) <= wall) && wall > 0.0)
    return Error::invalid(field + "lateral_offset: " + mm(weldPass.lateralOffset) +
                          " mm is outside the groove (|offset| <= brace wall " + mm(wall) + " mm)");
  if (!(weldPass.normalOffset >= 0.0))
    return Error::invalid(field + "normal_offset: must not be negative (into the root) [mm], found " +
                          mm(weldPass.normalOffset));
  if (!(weldPass.normalOffset <= wall) && wall > 0.0)
    return Error::invalid(field + "normal_offset: " + mm(weldPass.normalOffset) +
                          " mm is outside the groove (offset <= brace wall " + mm(wall) + " mm)");

  auto stations = geometry::sampleSeamByArcLength(joint, section.brace, section.tStart, section.tEnd,
                                                  procedure.pathSpacing);
  if (!stations) return stations.error().withContext(name);

  WeldPath path;
  path.section = name;
  path.brace = section.brace;
  path.pass = pass;
  path.points.reserve(stations->size());
  // The stand-off: every TCP at least kMinClearance outside the part; the error names the worst.
  Clearance worst{std::numeric_limits<double>::infinity(), ""};
  double worstAt = 0.0;
  for (const geometry::SeamStation& station : *stations) {
    WeldPathPoint point{station, torchPose(station, procedure, weldPass)};
    const Clearance c = clearanceOf(point.T_part_tcp.translation(), joint, section.brace);
    if (c.distance < worst.distance) {
      worst = c;
      worstAt = station.arcLength;
    }
    path.points.push_back(std::move(point));
  }
  if (worst.distance < kMinClearance) {
    const std::string where = worst.distance < 0.0
                                  ? mm(-worst.distance) + " mm inside " + worst.body
                                  : mm(worst.distance) + " mm from " + worst.body + "'s outer surface";
    return Error::invalid(name + ": standoff: " + mm(procedure.standoff) + " mm puts the TCP " + where + " at " +
                          mm(worstAt) + " mm along the seam (work angle " +
                          deg(procedure.workAngleOffset + weldPass.workAngleOffset) + " deg, travel angle " +
                          deg(procedure.travelAngle) + " deg); it must stay at least " + mm(kMinClearance) +
                          " mm outside the chord and the braces");
  }
  return path;
}

}  // namespace weldcell::weld
