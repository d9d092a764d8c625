#include "geometry/WeldSection.hpp"

#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "geometry/Seam.hpp"

#include "common/Units.hpp"

namespace weldcell::geometry {
namespace {

using units::kPi;

/// Name of the place at seam parameter t of a brace whose e2 points to `side` (+1: +y).
std::string placeName(double t, double side) {
  double u = std::fmod(t, 2.0 * kPi);
  if (u < 0) u += 2.0 * kPi;
  constexpr double eps = 1e-9;
  const std::string sideName = (u < kPi) == (side > 0) ? "+y" : "-y";
  if (u < eps || u > 2.0 * kPi - eps) return "crown heel";
  if (std::abs(u - kPi) < eps) return "crown toe";
  if (std::abs(u - 0.5 * kPi) < eps || std::abs(u - 1.5 * kPi) < eps) return "saddle " + sideName;
  const bool heelSide = u < 0.5 * kPi || u > 1.5 * kPi;
  return std::string(heelSide ? "heel" : "toe") + " flank " + sideName;
}

Status checkSettings(const WeldSectionSettings& settings) {
  if (settings.sectionsPerBrace < 1 || settings.sectionsPerBrace > 360)
    return Error::invalid("sectionsPerBrace: " + std::to_string(settings.sectionsPerBrace) + " is outside 1..360");
  if (!std::isfinite(settings.standoff) || settings.standoff < 0.0)
    return Error::invalid("standoff: must be a non-negative length [m]");
  if (!std::isfinite(settings.workAngle) || std::abs(settings.workAngle) >= 0.5 * kPi)
    return Error::invalid("workAngle: must be within (-90, 90) deg");
  if (!std::isfinite(settings.travelAngle) || std::abs(settings.travelAngle) >= 0.5 * kPi)
    return Error::invalid("travelAngle: must be within (-90, 90) deg");
  return {};
}

/// The sections' t ranges on a brace: n equal parts centred on 2 pi i / n for a round brace; for
/// a rectangular one with n >= 4 its four faces (the heel face, centred on t = 0, first), each
/// cut into equal parts (n / 4 each, one more on the first n mod 4), so that no section holds a
/// corner (where the seam turns and the torch would flip within a station).
std::vector<std::pair<double, double>> sectionRanges(const BraceAxis& axis, int n) {
  std::vector<std::pair<double, double>> ranges;
  const std::vector<double> corners = seamCorners(axis);
  if (corners.empty() || n < 4) {
    const double width = 2.0 * kPi / n;
    for (int i = 0; i < n; ++i) {
      const double centre = width * i;  // as the sections were always cut (bit for bit)
      ranges.emplace_back(centre - 0.5 * width, centre + 0.5 * width);
    }
    return ranges;
  }
  const std::array<double, 5> bounds{corners[3] - 2.0 * kPi, corners[0], corners[1], corners[2], corners[3]};
  for (int f = 0; f < 4; ++f) {
    const int parts = n / 4 + (f < n % 4 ? 1 : 0);
    const double a = bounds[static_cast<std::size_t>(f)], b = bounds[static_cast<std::size_t>(f) + 1];
    for (int k = 0; k < parts; ++k) ranges.emplace_back(a + (b - a) * k / parts, k + 1 == parts ? b : a + (b - a) * (k + 1) / parts);
  }
  return ranges;
}

}  // namespace

Pose approachPose(const SeamPoint& p, const WeldSectionSettings& settings) {
  const Eigen::Vector3d b = (p.chordNormal + p.braceNormal).normalized();
  const Eigen::Vector3d z = -b;
  // The tangent is perpendicular to both normals; project anyway against rounding.
  const Eigen::Vector3d x = (p.tangent - p.tangent.dot(z) * z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  // Work angle: about x, tilting z towards the brace. The brace normal's component along y
  // decides the sign of the rotation that does so.
  const double towardsBrace = p.braceNormal.dot(y) >= 0 ? 1.0 : -1.0;
  // A rotation by +w about x moves z towards -y; we want z to move towards -n_brace.
  R = R * Eigen::AngleAxisd(towardsBrace * settings.workAngle, Eigen::Vector3d::UnitX()).toRotationMatrix();
  // Travel (push) angle: tip the torch so that its tip points ahead: z leans towards +x.
  R = R * Eigen::AngleAxisd(settings.travelAngle, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Pose T = Pose::Identity();
  T.linear() = R;
  T.translation() = p.position - settings.standoff * R.col(2);
  return T;
}

Result<std::vector<WeldSection>> makeWeldSections(const TubularJointParameters& params,
                                                  const WeldSectionSettings& settings) {
  if (auto s = checkSettings(settings); !s) return s.error();
  auto joint = jointGeometry(params);
  if (!joint) return joint.error();
  return makeWeldSections(*joint, settings);
}

Result<std::vector<WeldSection>> makeWeldSections(const JointGeometry& joint, const WeldSectionSettings& settings) {
  if (auto s = checkSettings(settings); !s) return s.error();
  const int n = settings.sectionsPerBrace;
  std::vector<WeldSection> sections;
  for (std::size_t b = 0; b < joint.braces.size(); ++b) {
    const BraceAxis& axis = joint.braces[b];
    const double side = axis.e2.y();
    std::vector<WeldSection> mine;
    std::map<std::string, int> uses;
    for (const auto& [tStart, tEnd] : sectionRanges(axis, n)) {
      WeldSection s;
      s.name = placeName(0.5 * (tStart + tEnd), side);
      ++uses[s.name];
      s.brace = static_cast<int>(b);
      s.tStart = tStart;
      s.tEnd = tEnd;
      s.start = toPartFrame(joint, outerSeamPointWithin(joint, axis, s.tStart, s.tStart, s.tEnd));
      s.end = toPartFrame(joint, outerSeamPointWithin(joint, axis, s.tEnd, s.tStart, s.tEnd));
      s.T_part_approach = approachPose(s.start, settings);
      mine.push_back(std::move(s));
    }
    std::map<std::string, int> seen;
    for (auto& s : mine)
      if (uses[s.name] > 1) s.name += " " + std::to_string(++seen[s.name]);
    sections.insert(sections.end(), mine.begin(), mine.end());
  }
  return sections;
}

}  // namespace weldcell::geometry
