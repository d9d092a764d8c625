#include "geometry/SeamGeometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "common/Units.hpp"

namespace weldcell::geometry {
namespace {

// AWS D1.1/D1.1M, tubular structures (Clause 9 in the 2015/2020 editions, Section 2 Part D and
// Fig. 3.8/3.10 in the older ones): prequalified CJP groove welds in T-, Y- and K-connections,
// local areas Detail A (toe), B (side), C (transition) and D (heel) with the local dihedral
// angle Psi of each: A 180..135 deg, B 150..50 deg, C 75..30 deg, D 40..15 deg (below 30 deg the
// procedure must be qualified). Recalled values; they could not be checked against the code's
// own text here (see DESIGN.md, "Weld programs").
constexpr double kToeLowerDeg = 135.0;
constexpr double kToeUpperDeg = 180.0;
constexpr double kSideLowerDeg = 50.0;
constexpr double kSideUpperDeg = 150.0;
constexpr double kTransitionLowerDeg = 30.0;
constexpr double kTransitionUpperDeg = 75.0;
constexpr double kHeelLowerDeg = 15.0;
constexpr double kHeelUpperDeg = 40.0;

/// The zones in order of increasing Psi.
constexpr std::array<AwsZone, 4> kZonesByPsi{AwsZone::Heel, AwsZone::Transition, AwsZone::Side, AwsZone::Toe};

// 5-point Gauss-Legendre on [-1, 1].
constexpr std::array<double, 5> kGaussNodes{-0.906179845938663992797627, -0.538469310105683091036314, 0.0,
                                            0.538469310105683091036314, 0.906179845938663992797627};
constexpr std::array<double, 5> kGaussWeights{0.236926885056189087514264, 0.478628670499366468041292,
                                              0.568888888888888888888889, 0.478628670499366468041292,
                                              0.236926885056189087514264};

/// The seam as a curve in t with its speed |dP/dt| and its arc length by composite Gauss-Legendre,
/// on panels that end at the seam's corners (a rectangular brace's edges: the speed jumps there).
class SeamCurve {
 public:
  SeamCurve(const JointGeometry& joint, const BraceAxis& axis, double tStart, double tEnd)
      : joint_(joint), axis_(axis), local_(axis), tStart_(tStart), tEnd_(tEnd), roundOnRound_(roundOnRound(joint, axis)) {
    local_.origin.x() = 0.0;  // the chord's surfaces do not change along x: differences near 0 lose fewer bits
    pieces_.push_back(tStart);
    for (double c : seamCorners(axis))
      for (double turn = std::floor((tStart - c) / (2.0 * units::kPi)) * 2.0 * units::kPi; c + turn < tEnd;
           turn += 2.0 * units::kPi)
        if (c + turn > tStart + 1e-12 && c + turn < tEnd - 1e-12) pieces_.push_back(c + turn);
    std::sort(pieces_.begin() + 1, pieces_.end());
    pieces_.push_back(tEnd);
    // Panels of at most pi/32, doubled until the total changes by less than 1e-12 relative
    // (between corners the integrand is smooth: 5-point Gauss-Legendre converges with h^10);
    // 1e-10 for the central-difference speed of other sections (its own noise is ~1e-11).
    const double tolerance = roundOnRound_ ? 1e-12 : 1e-10;
    int panels = std::max(4, static_cast<int>(std::ceil((tEnd - tStart) / (units::kPi / 32.0))));
    double previous = total(panels);
    for (int round = 0; round < 12; ++round) {
      const double next = total(2 * panels);
      panels *= 2;
      const bool converged = std::abs(next - previous) <= tolerance * next;
      previous = next;
      if (converged) break;
    }
    starts_ = panelStarts(panels);
    panelWidth_ = (tEnd - tStart) / panels;
    cumulative_.assign(starts_.size(), 0.0);
    for (std::size_t k = 0; k + 1 < starts_.size(); ++k)
      cumulative_[k + 1] = cumulative_[k] + integrate(starts_[k], starts_[k + 1]);
  }

  [[nodiscard]] double length() const { return cumulative_.back(); }

  [[nodiscard]] SeamPoint point(double t) const { return outerSeamPoint(joint_, axis_, t); }

  /// The point at t with the normals and tangent seen from inside [tStart, tEnd]: at a corner
  /// that ends the range (a rectangular brace's edge: a weld section's start or end) the side's
  /// own, not the mean of the two. Round tubes have no corner: point(t).
  [[nodiscard]] SeamPoint stationPoint(double t) const { return outerSeamPointWithin(joint_, axis_, t, tStart_, tEnd_); }

  /// |dP/dt| [m/rad]: P(t) = O + a(t) d + u(t), dP/dt = a'(t) d + u'(t) (see Seam.cpp) for round
  /// tubes; a central difference otherwise (never evaluated at a corner: panels end there).
  [[nodiscard]] double speed(double t) const {
    if (!roundOnRound_) {
      // a difference over [t - h, t + h] kept inside t's piece (never across a corner)
      constexpr double h = 1e-5;  // [rad]: truncation ~h^2, rounding ~1e-16 / h, both ~1e-11 relative
      const auto next = std::upper_bound(pieces_.begin(), pieces_.end(), t);
      const double a = next == pieces_.begin() ? tStart_ : *(next - 1);
      const double b = next == pieces_.end() ? tEnd_ : *next;
      const double t1 = std::max(a, t - h), t2 = std::min(b, t + h);
      return (outerSeamPosition(joint_, local_, t2) - outerSeamPosition(joint_, local_, t1)).norm() / (t2 - t1);
    }
    const Eigen::Vector3d du = axis_.outerRadius * (-std::sin(t) * axis_.e1 + std::cos(t) * axis_.e2);
    const Eigen::Vector3d p = point(t).position;
    const Eigen::Vector2d q(p.y(), p.z());
    const double da = -q.dot(Eigen::Vector2d(du.y(), du.z())) / q.dot(Eigen::Vector2d(axis_.d.y(), axis_.d.z()));
    return (du + da * axis_.d).norm();
  }

  /// Arc length from tStart to t, t in [tStart, tEnd].
  [[nodiscard]] double arcLength(double t) const {
    const int k = panelOf(t);
    return cumulative_[static_cast<std::size_t>(k)] + integrate(panelStart(k), t);
  }

  /// The t whose arc length from tStart is s, s in [0, length()]: Newton on t inside the panel
  /// that holds s, kept in the panel by bisection.
  [[nodiscard]] double parameterAt(double s) const {
    const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
    const int panels = static_cast<int>(cumulative_.size()) - 1;
    const int k = std::clamp(static_cast<int>(it - cumulative_.begin()) - 1, 0, panels - 1);
    double lo = panelStart(k);
    double hi = panelStart(k + 1);
    const double s0 = cumulative_[static_cast<std::size_t>(k)];
    const double s1 = cumulative_[static_cast<std::size_t>(k) + 1];
    double t = lo + (hi - lo) * std::clamp((s - s0) / (s1 - s0), 0.0, 1.0);
    for (int i = 0; i < 60; ++i) {
      const double f = s0 + integrate(panelStart(k), t) - s;
      if (std::abs(f) <= 1e-13 * std::max(1.0, length())) break;
      if (f > 0) hi = t; else lo = t;
      double next = t - f / speed(t);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      t = next;
    }
    return t;
  }

 private:
  /// The panel starts and the end: `panels` panels in all, shared among the pieces between
  /// corners by their lengths (one piece: uniform, as tStart + k (tEnd - tStart) / panels).
  [[nodiscard]] std::vector<double> panelStarts(int panels) const {
    std::vector<double> starts;
    if (pieces_.size() == 2) {
      const double h = (tEnd_ - tStart_) / panels;
      for (int k = 0; k < panels; ++k) starts.push_back(tStart_ + h * k);
    } else {
      for (std::size_t p = 0; p + 1 < pieces_.size(); ++p) {
        const double a = pieces_[p], b = pieces_[p + 1];
        const int n = std::max(1, static_cast<int>(std::ceil(panels * (b - a) / (tEnd_ - tStart_))));
        for (int k = 0; k < n; ++k) starts.push_back(a + (b - a) * k / n);
      }
    }
    starts.push_back(tEnd_);
    return starts;
  }
  [[nodiscard]] double panelStart(int k) const {
    const int panels = static_cast<int>(cumulative_.size()) - 1;
    if (pieces_.size() == 2) return k >= panels ? tEnd_ : tStart_ + panelWidth_ * k;
    return starts_[static_cast<std::size_t>(std::min(k, panels))];
  }
  [[nodiscard]] int panelOf(double t) const {
    const int panels = static_cast<int>(cumulative_.size()) - 1;
    if (pieces_.size() == 2)
      return std::clamp(static_cast<int>(std::floor((t - tStart_) / panelWidth_)), 0, panels - 1);
    const auto it = std::upper_bound(starts_.begin(), starts_.end(), t);
    return std::clamp(static_cast<int>(it - starts_.begin()) - 1, 0, panels - 1);
  }
  [[nodiscard]] double integrate(double a, double b) const {
    const double half = 0.5 * (b - a);
    const double mid = 0.5 * (a + b);
    double sum = 0.0;
    for (std::size_t i = 0; i < kGaussNodes.size(); ++i) sum += kGaussWeights[i] * speed(mid + half * kGaussNodes[i]);
    return half * sum;
  }
  [[nodiscard]] double total(int panels) const {
    const std::vector<double> starts = panelStarts(panels);
    double sum = 0.0;
    for (std::size_t k = 0; k + 1 < starts.size(); ++k) sum += integrate(starts[k], starts[k + 1]);
    return sum;
  }

  const JointGeometry& joint_;
  BraceAxis axis_;
  BraceAxis local_;  ///< axis_ moved along the chord axis to x = 0, for the speed's differences
  double tStart_;
  double tEnd_;
  bool roundOnRound_;
  std::vector<double> pieces_;  ///< tStart, the corners between, tEnd
  std::vector<double> starts_;  ///< every panel's start, then tEnd
  double panelWidth_ = 0.0;
  std::vector<double> cumulative_;  ///< arc length at each panel start, and the total
};

}  // namespace

std::string_view toString(AwsZone zone) {
  switch (zone) {
    case AwsZone::Toe: return "toe";
    case AwsZone::Side: return "side";
    case AwsZone::Transition: return "transition";
    case AwsZone::Heel: return "heel";
  }
  return "side";
}

PsiRange psiRange(AwsZone zone) {
  switch (zone) {
    case AwsZone::Toe: return {units::degToRad(kToeLowerDeg), units::degToRad(kToeUpperDeg)};
    case AwsZone::Side: return {units::degToRad(kSideLowerDeg), units::degToRad(kSideUpperDeg)};
    case AwsZone::Transition: return {units::degToRad(kTransitionLowerDeg), units::degToRad(kTransitionUpperDeg)};
    case AwsZone::Heel: return {units::degToRad(kHeelLowerDeg), units::degToRad(kHeelUpperDeg)};
  }
  return {};
}

double localDihedralAngle(const SeamPoint& p) {
  return std::acos(std::clamp(-p.chordNormal.dot(p.braceNormal), -1.0, 1.0));
}

AwsZone awsZone(double psi, double t) {
  // The zones whose range holds psi, in order of increasing Psi (at most two: neighbours overlap).
  std::vector<AwsZone> holding;
  for (AwsZone zone : kZonesByPsi) {
    const PsiRange r = psiRange(zone);
    if (psi >= r.lower && psi <= r.upper) holding.push_back(zone);
  }
  if (holding.empty()) return psi < psiRange(AwsZone::Heel).lower ? AwsZone::Heel : AwsZone::Toe;
  const bool toeHalf = std::cos(t) < 0.0;
  return toeHalf ? holding.back() : holding.front();
}

Result<std::vector<SeamStation>> sampleSeamByArcLength(const TubularJointParameters& params, int brace,
                                                      double tStart, double tEnd, double spacing) {
  auto joint = jointGeometry(params);
  if (!joint) return joint.error();
  return sampleSeamByArcLength(*joint, brace, tStart, tEnd, spacing);
}

Result<std::vector<SeamStation>> sampleSeamByArcLength(const JointGeometry& joint, int brace, double tStart,
                                                      double tEnd, double spacing) {
  if (auto s = checkBraceIndex(joint, brace); !s) return s.error();
  if (!std::isfinite(tStart) || !std::isfinite(tEnd) || !(tEnd > tStart))
    return Error::invalid("seam: the end t " + std::to_string(tEnd) + " rad must lie after the start t " +
                          std::to_string(tStart) + " rad");
  if (std::abs(tStart) > 1e3 || std::abs(tEnd) > 1e3 || tEnd - tStart > 8.0 * units::kPi)
    return Error::invalid("seam: t from " + std::to_string(tStart) + " to " + std::to_string(tEnd) +
                          " rad: at most four turns, within +-1000 rad");
  if (!std::isfinite(spacing) || !(spacing > 0.0 && spacing <= 1.0))
    return Error::invalid("seam: spacing must be in (0, 1000] mm, found " +
                          std::to_string(units::mToMm(spacing)) + " mm");
  const SeamCurve curve(joint, joint.braces[static_cast<std::size_t>(brace)], tStart, tEnd);
  const double length = curve.length();
  constexpr double kMaxStations = 1e7;
  if (length / spacing > kMaxStations)
    return Error::invalid("seam: spacing " + std::to_string(units::mToMm(spacing)) + " mm gives more than 10^7 stations along " +
                          std::to_string(units::mToMm(length)) + " mm");
  auto station = [&](double t, double s) {
    SeamStation st;
    st.point = toPartFrame(joint, curve.stationPoint(t));
    st.arcLength = s;
    st.psi = localDihedralAngle(st.point);
    st.zone = awsZone(st.psi, t);
    return st;
  };
  // Stations closer than this to the end are dropped: the end station takes their place.
  constexpr double kEndTolerance = 1e-9;  // [m]
  std::vector<SeamStation> stations;
  stations.reserve(static_cast<std::size_t>(length / spacing) + 2);
  stations.push_back(station(tStart, 0.0));
  for (int k = 1;; ++k) {
    const double s = k * spacing;
    if (s >= length - kEndTolerance) break;
    stations.push_back(station(curve.parameterAt(s), s));
  }
  stations.push_back(station(tEnd, length));
  return stations;
}

}  // namespace weldcell::geometry
