// writeSweepSvg: a hand-written SVG (three stacked panels), no plotting dependency.
#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "common/AtomicFile.hpp"
#include "perception/Sweep.hpp"

namespace weldcell::perception {
namespace {

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

void panel(std::ostringstream& o, double x0, double y0, double w, double h, const std::string& label,
           const std::vector<double>& xs, const std::vector<double>& ys, const std::vector<bool>& ok,
           const std::string& colour) {
  const double xmin = xs.empty() ? 0.0 : *std::min_element(xs.begin(), xs.end());
  double xmax = xs.empty() ? 1.0 : *std::max_element(xs.begin(), xs.end());
  if (xmax - xmin < 1e-12) xmax = xmin + 1.0;
  double ymax = 0.0;
  for (double y : ys)
    if (std::isfinite(y)) ymax = std::max(ymax, y);
  if (ymax <= 0.0) ymax = 1.0;
  ymax *= 1.1;
  const auto px = [&](double x) { return x0 + (x - xmin) / (xmax - xmin) * w; };
  const auto py = [&](double y) { return y0 + h - std::clamp(y, 0.0, ymax) / ymax * h; };
  o << "<rect x='" << x0 << "' y='" << y0 << "' width='" << w << "' height='" << h
    << "' fill='none' stroke='#444'/>\n";
  o << "<text x='" << x0 - 8 << "' y='" << y0 + h / 2 << "' text-anchor='middle' transform='rotate(-90 " << x0 - 48
    << " " << y0 + h / 2 << ")' font-size='12'>" << esc(label) << "</text>\n";
  for (int t = 0; t <= 4; ++t) {
    const double yv = ymax * t / 4.0, xv = xmin + (xmax - xmin) * t / 4.0;
    o << "<line x1='" << x0 << "' x2='" << x0 + w << "' y1='" << py(yv) << "' y2='" << py(yv)
      << "' stroke='#ddd'/>\n<text x='" << x0 - 4 << "' y='" << py(yv) + 4
      << "' text-anchor='end' font-size='10'>" << num(yv) << "</text>\n";
    o << "<text x='" << px(xv) << "' y='" << y0 + h + 14 << "' text-anchor='middle' font-size='10'>" << num(xv)
      << "</text>\n";
  }
  o << "<polyline fill='none' stroke='" << colour << "' stroke-width='1.5' points='";
  for (std::size_t i = 0; i < xs.size(); ++i)
    if (std::isfinite(ys[i])) o << px(xs[i]) << ',' << py(ys[i]) << ' ';
  o << "'/>\n";
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double y = std::isfinite(ys[i]) ? ys[i] : ymax;
    o << "<circle cx='" << px(xs[i]) << "' cy='" << py(y) << "' r='3' fill='" << (ok[i] ? colour : "#d00")
      << "'><title>" << num(xs[i]) << ": " << (std::isfinite(ys[i]) ? num(ys[i]) : "no pose")
      << (ok[i] ? "" : " (not converged)") << "</title></circle>\n";
  }
}

}  // namespace

Status writeSweepSvg(const std::filesystem::path& path, const std::vector<SweepRow>& rows, SweepAxis axis,
                     const std::string& title) {
  const bool yaw = axis == SweepAxis::Yaw;
  std::vector<double> xs, te, re, fit;
  std::vector<bool> ok;
  for (const auto& r : rows) {
    xs.push_back(yaw ? r.offset * 180.0 / M_PI : r.offset * 1000.0);
    const bool failed = !r.error.empty();
    te.push_back(failed ? NAN : r.translationError * 1000.0);
    re.push_back(failed ? NAN : r.rotationError * 180.0 / M_PI);
    fit.push_back(failed ? NAN : r.result.fitness * 1e6);
    ok.push_back(!failed && r.result.converged);
  }
  const double W = 720, H = 640, left = 90, pw = 600, ph = 150;
  std::ostringstream o;
  o << "<?xml version='1.0' encoding='UTF-8'?>\n<svg xmlns='http://www.w3.org/2000/svg' width='" << W
    << "' height='" << H << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n";
  o << "<text x='" << W / 2 << "' y='22' text-anchor='middle' font-size='15'>" << esc(title) << "</text>\n";
  panel(o, left, 40, pw, ph, "translation error [mm]", xs, te, ok, "#1f77b4");
  panel(o, left, 40 + ph + 40, pw, ph, "rotation error [deg]", xs, re, ok, "#2ca02c");
  panel(o, left, 40 + 2 * (ph + 40), pw, ph, "fitness [mm²]", xs, fit, ok, "#9467bd");
  o << "<text x='" << left + pw / 2 << "' y='" << H - 8 << "' text-anchor='middle' font-size='12'>offset in "
    << toString(axis) << (yaw ? " [deg]" : " [mm]") << " (red: not converged)</text>\n</svg>\n";
  return writeFileAtomically(path, o.str());
}

}  // namespace weldcell::perception
