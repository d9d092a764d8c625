#include "planning/SvgPlot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/NiceTicks.hpp"
#include "common/SvgText.hpp"

namespace weldcell::planning {

namespace {

constexpr double kW = 460, kH = 300, kLeft = 64, kRight = 16, kTop = 34, kBottom = 46;
const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#17becf"};

/// Axis range widened to a nice tick step (common/NiceTicks).
using Axis = NiceAxis;
Axis axisOf(double lo, double hi) { return niceAxis(lo, hi); }

class Panel {
 public:
  Panel(std::ostringstream& s, double ox, double oy, const Axis& x, const Axis& y) : s_(s), ox_(ox), oy_(oy), x_(x), y_(y) {}
  double px(double v) const { return ox_ + kLeft + (v - x_.lo) / (x_.hi - x_.lo) * (kW - kLeft - kRight); }
  double py(double v) const { return oy_ + kH - kBottom - (v - y_.lo) / (y_.hi - y_.lo) * (kH - kTop - kBottom); }
  void frame(const std::string& title, const std::string& xl, const std::string& yl, bool xTicks) {
    s_ << "<text x='" << ox_ + kW / 2 << "' y='" << oy_ + 20 << "' text-anchor='middle' font-size='14'>" << svgEscape(title)
       << "</text>\n";
    s_ << "<rect x='" << px(x_.lo) << "' y='" << py(y_.hi) << "' width='" << px(x_.hi) - px(x_.lo) << "' height='"
       << py(y_.lo) - py(y_.hi) << "' fill='none' stroke='#444'/>\n";
    for (double v : y_.ticks()) {
      s_ << "<line x1='" << px(x_.lo) << "' x2='" << px(x_.hi) << "' y1='" << py(v) << "' y2='" << py(v)
         << "' stroke='#ddd'/><text x='" << px(x_.lo) - 4 << "' y='" << py(v) + 4
         << "' text-anchor='end' font-size='10'>" << formatTick(v, y_.step) << "</text>\n";
    }
    if (xTicks)
      for (double v : x_.ticks())
        s_ << "<text x='" << px(v) << "' y='" << py(y_.lo) + 14 << "' text-anchor='middle' font-size='10'>"
           << formatTick(v, x_.step) << "</text>\n";
    s_ << "<text x='" << ox_ + kW / 2 << "' y='" << oy_ + kH - 8 << "' text-anchor='middle' font-size='11'>" << svgEscape(xl)
       << "</text>\n";
    s_ << "<text transform='translate(" << ox_ + 14 << "," << oy_ + kH / 2 << ") rotate(-90)' text-anchor='middle' "
       << "font-size='11'>" << svgEscape(yl) << "</text>\n";
  }

 private:
  std::ostringstream& s_;
  double ox_, oy_;
  Axis x_, y_;
};

std::string open(std::ostringstream& s, const std::string& title, std::size_t n, int columns) {
  const int cols = std::max(1, columns);
  const auto rows = static_cast<int>((n + static_cast<std::size_t>(cols) - 1) / static_cast<std::size_t>(cols));
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << kW * cols << "' height='" << kH * rows + 30
    << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n"
    << "<text x='" << kW * cols / 2 << "' y='20' text-anchor='middle' font-size='16' font-weight='bold'>" << svgEscape(title)
    << "</text>\n";
  return {};
}

}  // namespace

std::string renderLinePanels(const std::string& title, const std::vector<LinePanel>& panels, int columns) {
  std::ostringstream s;
  open(s, title, panels.size(), columns);
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const auto& lp = panels[p];
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const auto& se : lp.series)
      for (std::size_t i = 0; i < se.x.size() && i < se.y.size(); ++i)
        x0 = std::min(x0, se.x[i]), x1 = std::max(x1, se.x[i]), y0 = std::min(y0, se.y[i]), y1 = std::max(y1, se.y[i]);
    Panel pan(s, kW * static_cast<double>(p % static_cast<std::size_t>(columns)),
              30 + kH * static_cast<double>(p / static_cast<std::size_t>(columns)), axisOf(x0, x1), axisOf(std::min(0.0, y0), y1));
    pan.frame(lp.title, lp.xLabel, lp.yLabel, true);
    for (std::size_t k = 0; k < lp.series.size(); ++k) {
      const auto& se = lp.series[k];
      const char* c = kColors[k % 7];
      s << "<polyline fill='none' stroke='" << c << "' stroke-width='1.5' points='";
      for (std::size_t i = 0; i < se.x.size() && i < se.y.size(); ++i) s << pan.px(se.x[i]) << "," << pan.py(se.y[i]) << " ";
      s << "'/>\n<text x='" << kW * static_cast<double>(p % static_cast<std::size_t>(columns)) + kW - kRight - 4
        << "' y='" << 30 + kH * static_cast<double>(p / static_cast<std::size_t>(columns)) + kTop + 14 + 13 * static_cast<double>(k)
        << "' text-anchor='end' font-size='11' fill='" << c << "'>" << svgEscape(se.name) << "</text>\n";
    }
  }
  s << "</svg>\n";
  return s.str();
}

std::string renderBoxPanels(const std::string& title, const std::vector<BoxPanel>& panels, int columns) {
  std::ostringstream s;
  open(s, title, panels.size(), columns);
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const auto& bp = panels[p];
    double y0 = std::numeric_limits<double>::infinity(), y1 = -y0;
    for (std::size_t g = 0; g < bp.boxes.size(); ++g)
      if (g < bp.present.size() && bp.present[g]) y0 = std::min(y0, bp.boxes[g][0]), y1 = std::max(y1, bp.boxes[g][4]);
    const double n = static_cast<double>(std::max<std::size_t>(bp.groups.size(), 1));
    Panel pan(s, kW * static_cast<double>(p % static_cast<std::size_t>(columns)),
              30 + kH * static_cast<double>(p / static_cast<std::size_t>(columns)), Axis{0.0, n, 1.0}, axisOf(std::min(0.0, y0), y1));
    pan.frame(bp.title, "", bp.yLabel, false);
    for (std::size_t g = 0; g < bp.groups.size(); ++g) {
      const double cx = pan.px(static_cast<double>(g) + 0.5), hw = 0.3 * (pan.px(1) - pan.px(0));
      const char* c = kColors[g % 7];
      s << "<text x='" << cx << "' y='" << pan.py(axisOf(std::min(0.0, y0), y1).lo) + 14
        << "' text-anchor='middle' font-size='10'>" << svgEscape(bp.groups[g]) << "</text>\n";
      if (g >= bp.present.size() || !bp.present[g]) {
        s << "<text x='" << cx << "' y='" << pan.py(0) - 6 << "' text-anchor='middle' font-size='10'>n/a</text>\n";
        continue;
      }
      const auto& b = bp.boxes[g];
      s << "<line x1='" << cx << "' x2='" << cx << "' y1='" << pan.py(b[0]) << "' y2='" << pan.py(b[4]) << "' stroke='" << c
        << "'/>\n<rect x='" << cx - hw << "' y='" << pan.py(b[3]) << "' width='" << 2 * hw << "' height='"
        << std::max(1.0, pan.py(b[1]) - pan.py(b[3])) << "' fill='" << c << "' fill-opacity='0.35' stroke='" << c
        << "'/>\n<line x1='" << cx - hw << "' x2='" << cx + hw << "' y1='" << pan.py(b[2]) << "' y2='" << pan.py(b[2])
        << "' stroke='" << c << "' stroke-width='2'/>\n";
    }
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace weldcell::planning
