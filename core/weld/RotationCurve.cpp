#include "weld/RotationCurve.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/Units.hpp"

namespace weldcell::weld {

double RotationCurve::at(double arcLength) const {
  if (arcLength <= points.front().arcLength) return points.front().rotation;
  if (arcLength >= points.back().arcLength) return points.back().rotation;
  const auto hi = std::upper_bound(points.begin(), points.end(), arcLength,
                                   [](double s, const CurvePoint& p) { return s < p.arcLength; });
  const auto lo = hi - 1;
  const double f = (arcLength - lo->arcLength) / (hi->arcLength - lo->arcLength);
  return lo->rotation + f * (hi->rotation - lo->rotation);
}

Status validate(const RotationCurve& curve, std::string_view context) {
  const std::string c(context);
  if (curve.points.empty()) return Error::invalid(c + ": needs at least one point");
  for (std::size_t i = 0; i < curve.points.size(); ++i) {
    const CurvePoint& p = curve.points[i];
    const std::string at = c + ": point " + std::to_string(i) + ": ";
    if (!std::isfinite(p.arcLength)) return Error::invalid(at + "arc length: must be a finite number");
    if (p.arcLength < 0.0) return Error::invalid(at + "arc length: must not be negative");
    if (i > 0 && !(p.arcLength > curve.points[i - 1].arcLength))
      return Error::invalid(at + "arc length: must be greater than the previous point's (" +
                            units::fixedText(units::mToMm(curve.points[i - 1].arcLength), 3) + " mm)");
    if (!std::isfinite(p.rotation)) return Error::invalid(at + "rotation: must be a finite number");
    if (std::abs(p.rotation) > 2.0 * units::kPi + 1e-12) return Error::invalid(at + "rotation: must be in [-360, 360] deg");
  }
  return Status::success();
}

}  // namespace weldcell::weld
