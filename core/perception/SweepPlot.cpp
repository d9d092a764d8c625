// writeSweepSvg: a hand-written SVG (three stacked panels), no plotting dependency. A
// comparison draws one line per method on the same axes, with a legend.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/AtomicFile.hpp"
#include "common/NiceTicks.hpp"
#include "common/SvgText.hpp"
#include "common/Units.hpp"
#include "perception/Sweep.hpp"

namespace weldcell::perception {
namespace {

const char* kMethodColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b"};

std::string num(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

/// One method's values in one panel.
struct Line {
  std::string name;
  std::vector<double> xs, ys;
  std::vector<bool> ok;
  std::string colour;
};

void panel(std::ostringstream& o, double x0, double y0, double w, double h, const std::string& label,
           const std::vector<Line>& lines) {
  double xmin = 0.0, xmax = 1.0, ymax = 0.0;
  bool anyX = false;
  for (const auto& l : lines)
    for (std::size_t i = 0; i < l.xs.size(); ++i) {
      xmin = anyX ? std::min(xmin, l.xs[i]) : l.xs[i];
      xmax = anyX ? std::max(xmax, l.xs[i]) : l.xs[i];
      anyX = true;
      if (std::isfinite(l.ys[i])) ymax = std::max(ymax, l.ys[i]);
    }
  if (ymax <= 0.0) ymax = 1.0;
  const NiceAxis xa = niceAxis(xmin, xmax, 6), ya = niceAxis(0.0, ymax, 4);
  const auto px = [&](double x) { return x0 + (x - xa.lo) / (xa.hi - xa.lo) * w; };
  const auto py = [&](double y) { return y0 + h - (std::clamp(y, ya.lo, ya.hi) - ya.lo) / (ya.hi - ya.lo) * h; };
  o << "<rect x='" << x0 << "' y='" << y0 << "' width='" << w << "' height='" << h
    << "' fill='none' stroke='#444'/>\n";
  o << "<text x='" << x0 - 8 << "' y='" << y0 + h / 2 << "' text-anchor='middle' transform='rotate(-90 " << x0 - 48
    << " " << y0 + h / 2 << ")' font-size='12'>" << svgEscape(label) << "</text>\n";
  for (double yv : ya.ticks())
    o << "<line x1='" << x0 << "' x2='" << x0 + w << "' y1='" << py(yv) << "' y2='" << py(yv)
      << "' stroke='#ddd'/>\n<text class='ytick' x='" << x0 - 4 << "' y='" << py(yv) + 4
      << "' text-anchor='end' font-size='10'>" << formatTick(yv, ya.step) << "</text>\n";
  for (double xv : xa.ticks())
    o << "<text class='xtick' x='" << px(xv) << "' y='" << y0 + h + 14 << "' text-anchor='middle' font-size='10'>"
      << formatTick(xv, xa.step) << "</text>\n";
  for (const auto& l : lines) {
    o << "<polyline class='series' data-method='" << svgEscape(l.name) << "' fill='none' stroke='" << l.colour
      << "' stroke-width='1.5' points='";
    for (std::size_t i = 0; i < l.xs.size(); ++i)
      if (std::isfinite(l.ys[i])) o << px(l.xs[i]) << ',' << py(l.ys[i]) << ' ';
    o << "'/>\n";
    for (std::size_t i = 0; i < l.xs.size(); ++i) {
      const double y = std::isfinite(l.ys[i]) ? l.ys[i] : ya.hi;
      o << "<circle cx='" << px(l.xs[i]) << "' cy='" << py(y) << "' r='3' fill='" << (l.ok[i] ? l.colour : "#d00")
        << "' stroke='" << l.colour << "'><title>" << (l.name.empty() ? "" : svgEscape(l.name) + ", ") << num(l.xs[i]) << ": "
        << (std::isfinite(l.ys[i]) ? num(l.ys[i]) : "no pose") << (l.ok[i] ? "" : " (not converged)")
        << "</title></circle>\n";
    }
  }
}

}  // namespace

Status writeSweepSvg(const std::filesystem::path& path, const std::vector<SweepSeries>& series, SweepAxis axis,
                     const std::string& title) {
  const bool yaw = axis == SweepAxis::Yaw;
  std::vector<Line> te, re, fit;
  const char* singleColours[] = {"#1f77b4", "#2ca02c", "#9467bd"};  // one method: a colour per panel, as before
  for (std::size_t k = 0; k < series.size(); ++k) {
    const std::string colour = kMethodColours[k % 5];
    Line t{series[k].method, {}, {}, {}, series.size() > 1 ? colour : singleColours[0]};
    Line r{series[k].method, {}, {}, {}, series.size() > 1 ? colour : singleColours[1]};
    Line f{series[k].method, {}, {}, {}, series.size() > 1 ? colour : singleColours[2]};
    for (const auto& row : series[k].rows) {
      const double x = yaw ? units::radToDeg(row.offset) : row.offset * 1000.0;
      const bool failed = !row.error.empty();
      const bool ok = !failed && row.result.converged;
      t.xs.push_back(x), r.xs.push_back(x), f.xs.push_back(x);
      t.ys.push_back(failed ? NAN : row.translationError * 1000.0);
      r.ys.push_back(failed ? NAN : units::radToDeg(row.rotationError));
      f.ys.push_back(failed ? NAN : row.result.fitness * 1e6);
      t.ok.push_back(ok), r.ok.push_back(ok), f.ok.push_back(ok);
    }
    te.push_back(std::move(t));
    re.push_back(std::move(r));
    fit.push_back(std::move(f));
  }
  const double W = 720, H = 640, left = 90, pw = 600, ph = 150;
  std::ostringstream o;
  o << "<?xml version='1.0' encoding='UTF-8'?>\n<svg xmlns='http://www.w3.org/2000/svg' width='" << W
    << "' height='" << H << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n";
  o << "<text x='" << W / 2 << "' y='22' text-anchor='middle' font-size='15'>" << svgEscape(title) << "</text>\n";
  panel(o, left, 40, pw, ph, "translation error [mm]", te);
  panel(o, left, 40 + ph + 40, pw, ph, "rotation error [deg]", re);
  panel(o, left, 40 + 2 * (ph + 40), pw, ph, "fitness [mm²]", fit);
  if (series.size() > 1) {
    // the legend, top right inside the first panel
    for (std::size_t k = 0; k < series.size(); ++k) {
      const double ly = 40 + 14 + 15 * static_cast<double>(k);
      o << "<g class='legend'><line x1='" << left + pw - 150 << "' x2='" << left + pw - 130 << "' y1='" << ly - 4
        << "' y2='" << ly - 4 << "' stroke='" << kMethodColours[k % 5] << "' stroke-width='2'/><text x='"
        << left + pw - 124 << "' y='" << ly << "' font-size='11'>" << svgEscape(series[k].method) << "</text></g>\n";
    }
  }
  o << "<text x='" << left + pw / 2 << "' y='" << H - 8 << "' text-anchor='middle' font-size='12'>offset in "
    << toString(axis) << (yaw ? " [deg]" : " [mm]") << " (red: not converged)</text>\n</svg>\n";
  return writeFileAtomically(path, o.str());
}

Status writeSweepSvg(const std::filesystem::path& path, const std::vector<SweepRow>& rows, SweepAxis axis,
                     const std::string& title) {
  return writeSweepSvg(path, std::vector<SweepSeries>{{"", rows}}, axis, title);
}

}  // namespace weldcell::perception
