#include "weld/RotationMapReport.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/Units.hpp"

namespace weldcell::weld {
namespace {

const char* colour(CellState s) {
  switch (s) {
    case CellState::Reachable: return "#4caf50";
    case CellState::Singular: return "#ffb300";
    case CellState::Colliding: return "#e53935";
    case CellState::OutOfLimits: return "#8e24aa";
    case CellState::Unreachable: return "#9e9e9e";
  }
  return "#9e9e9e";
}

double round3(double v) { return std::round(v * 1e3) / 1e3; }

}  // namespace

std::string rotationMapCsv(const WeldPath& path, const RotationMap& map, const WeldSolution& solution) {
  const auto chosen = solution.columns(map.pointCount);
  std::ostringstream o;
  o << "point,s_mm,psi_deg,zone,rotation_deg,state,solutions,chosen\n";
  for (int i = 0; i < map.pointCount; ++i) {
    const auto& st = path.points[static_cast<std::size_t>(i)].station;
    for (int j = 0; j < map.rotationCount(); ++j) {
      const MapCell& c = map.at(i, j);
      o << i << ',' << round3(st.arcLength * 1e3) << ',' << round3(units::radToDeg(st.psi)) << ',' << toString(st.zone) << ','
        << round3(units::radToDeg(map.rotations[static_cast<std::size_t>(j)])) << ',' << toString(c.state) << ','
        << c.solutions.size() << ',' << (chosen[static_cast<std::size_t>(i)] == j ? 1 : 0) << '\n';
    }
  }
  return o.str();
}

std::string rotationMapJson(const WeldPath& path, const RotationMap& map, const WeldSolution& solution) {
  nlohmann::ordered_json j;
  j["section"] = path.section;
  j["pass"] = path.pass;
  nlohmann::ordered_json rot = nlohmann::ordered_json::array();
  for (double r : map.rotations) rot.push_back(round3(units::radToDeg(r)));
  j["rotations_deg"] = rot;
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (int i = 0; i < map.pointCount; ++i) {
    const auto& st = path.points[static_cast<std::size_t>(i)].station;
    nlohmann::ordered_json states = nlohmann::ordered_json::array();
    for (int c = 0; c < map.rotationCount(); ++c) states.push_back(std::string(toString(map.at(i, c).state)));
    points.push_back({{"s_mm", round3(st.arcLength * 1e3)},
                      {"psi_deg", round3(units::radToDeg(st.psi))},
                      {"zone", std::string(geometry::toString(st.zone))},
                      {"states", states}});
  }
  j["points"] = points;
  nlohmann::ordered_json pieces = nlohmann::ordered_json::array();
  for (const auto& p : solution.pieces) {
    nlohmann::ordered_json r = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < p.rotationIndex.size(); ++k) r.push_back(round3(units::radToDeg(pieceRotation(map, p, k))));
    pieces.push_back({{"first", p.first}, {"last", p.last}, {"configuration", p.configuration.describe()},
                      {"cfx", p.configuration.cfx()}, {"rotation_deg", r}});
  }
  j["chosen"] = pieces;
  nlohmann::ordered_json gaps = nlohmann::ordered_json::array();
  for (const auto& g : solution.gaps)
    gaps.push_back({{"first", g.first}, {"last", g.last}, {"s_from_mm", round3(g.sFrom * 1e3)},
                    {"s_to_mm", round3(g.sTo * 1e3)}, {"reason", g.reason}});
  j["gaps"] = gaps;
  j["message"] = solution.message;
  return j.dump(2) + "\n";
}

std::string rotationMapSvg(const WeldPath& path, const RotationMap& map, const WeldSolution& solution) {
  const int n = map.pointCount, R = map.rotationCount();
  const double left = 70, top = 40, width = 720, height = 360;
  const double cw = n > 0 ? width / n : width, ch = R > 0 ? height / R : height;
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << left + width + 150 << "\" height=\"" << top + height + 60
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<text x=\"" << left << "\" y=\"20\" font-size=\"14\">Optimisation map: " << path.section << ", pass " << path.pass + 1
    << " — " << solution.message << "</text>\n";
  // Cells: rotation grows upwards.
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < R; ++j)
      o << "<rect x=\"" << left + i * cw << "\" y=\"" << top + (R - 1 - j) * ch << "\" width=\"" << cw + 0.05 << "\" height=\""
        << ch + 0.05 << "\" fill=\"" << colour(map.at(i, j).state) << "\"/>\n";
  // The chosen rotation.
  for (const auto& p : solution.pieces) {
    o << "<polyline fill=\"none\" stroke=\"black\" stroke-width=\"2\" points=\"";
    for (int i = p.first; i <= p.last; ++i)
      o << left + (i + 0.5) * cw << ',' << top + (R - 1 - p.rotationIndex[static_cast<std::size_t>(i - p.first)] + 0.5) * ch << ' ';
    o << "\"/>\n";
  }
  // Axes: seam position (mm) across, rotation (deg) up.
  const double L = path.length() * 1e3;
  const double stepMm = L > 200 ? 50 : L > 80 ? 20 : 10;
  for (double s = 0; s <= L + 1e-9; s += stepMm) {
    const double x = left + (L > 0 ? s / L : 0) * width;
    o << "<line x1=\"" << x << "\" y1=\"" << top + height << "\" x2=\"" << x << "\" y2=\"" << top + height + 5
      << "\" stroke=\"black\"/><text x=\"" << x << "\" y=\"" << top + height + 18 << "\" text-anchor=\"middle\">"
      << static_cast<int>(s) << "</text>\n";
  }
  o << "<text x=\"" << left + width / 2 << "\" y=\"" << top + height + 36 << "\" text-anchor=\"middle\">seam position [mm]</text>\n";
  if (R > 0) {
    const double r0 = units::radToDeg(map.rotations.front()), r1 = units::radToDeg(map.rotations.back());
    for (double r = std::ceil(r0 / 90) * 90; r <= r1 + 1e-9; r += 90) {
      const double y = top + height - ((r - r0) / std::max(r1 - r0, 1e-9)) * (height - ch) - 0.5 * ch;
      o << "<line x1=\"" << left - 5 << "\" y1=\"" << y << "\" x2=\"" << left << "\" y2=\"" << y
        << "\" stroke=\"black\"/><text x=\"" << left - 8 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">" << static_cast<int>(r)
        << "</text>\n";
    }
  }
  o << "<text transform=\"translate(18," << top + height / 2 << ") rotate(-90)\" text-anchor=\"middle\">rotation about the torch axis [deg]</text>\n";
  const CellState states[] = {CellState::Reachable, CellState::Singular, CellState::Colliding, CellState::OutOfLimits,
                              CellState::Unreachable};
  for (int k = 0; k < 5; ++k)
    o << "<rect x=\"" << left + width + 15 << "\" y=\"" << top + 20 * k << "\" width=\"12\" height=\"12\" fill=\"" << colour(states[k])
      << "\"/><text x=\"" << left + width + 32 << "\" y=\"" << top + 20 * k + 11 << "\">" << toString(states[k]) << "</text>\n";
  o << "<line x1=\"" << left + width + 15 << "\" y1=\"" << top + 106 << "\" x2=\"" << left + width + 27 << "\" y2=\"" << top + 106
    << "\" stroke=\"black\" stroke-width=\"2\"/><text x=\"" << left + width + 32 << "\" y=\"" << top + 110 << "\">chosen</text>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace weldcell::weld
