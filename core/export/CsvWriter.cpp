#include "export/CsvWriter.hpp"

#include <sstream>

#include "common/Units.hpp"
#include "export/ExportFormat.hpp"

namespace weldcell::exporting {

namespace {
using detail::fixed;
}  // namespace

Result<std::string> writeCsv(TrajectoryDocument doc, bool force) {
  const auto& pts = doc.trajectory.points;
  if (pts.empty()) return Error::invalid("CSV: the trajectory has no points");
  if (doc.tcp.size() != pts.size()) return Error::invalid("CSV: TCP poses missing for some points");
  if (auto st = exportAllowed(doc, force); !st) return st.error();
  std::ostringstream s;
  s << "# weldcell trajectory, robot '" << doc.robotName << "', " << pts.size() << " points, duration "
    << fixed(doc.trajectory.duration(), 3) << " s\n";
  s << "# dense check: " << (doc.check.performed ? doc.check.summary : std::string("not run")) << "\n";
  if (doc.checkOverridden) s << "# " << overrideNote(doc) << "\n";
  s << "t_s";
  for (const auto& n : doc.trajectory.jointNames) s << "," << n << "_deg";
  s << ",x_mm,y_mm,z_mm,qw,qx,qy,qz\n";
  for (std::size_t k = 0; k < pts.size(); ++k) {
    s << fixed(pts[k].t, 4);
    for (Eigen::Index j = 0; j < pts[k].q.size(); ++j) s << "," << fixed(units::radToDeg(pts[k].q[j]), 4);
    const auto& c = doc.tcp[k];
    for (int i = 0; i < 3; ++i) s << "," << fixed(units::mToMm(c[static_cast<std::size_t>(i)]), 3);
    for (int i = 3; i < 7; ++i) s << "," << fixed(c[static_cast<std::size_t>(i)], 6);
    s << "\n";
  }
  return s.str();
}

}  // namespace weldcell::exporting
