#pragma once
/// @file
/// @brief Shared by the planning-flow widget tests: the demo cell loaded once, joint vectors in
/// degrees, and render baselines (tests/data/baselines/*.png) compared with a tolerance.

#include <QColor>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QString>
#include <cmath>
#include <cstdlib>
#include <memory>

#include "common/Units.hpp"
#include "project/CellModel.hpp"

namespace weldcell::test {

inline QString demoProjectPath() { return QString(WELDCELL_SOURCE_DIR) + "/projects/tky-demo/tky-demo.wcell"; }

inline std::shared_ptr<const project::CellModel> demoCellModel() {
  static std::shared_ptr<const project::CellModel> model = [] {
    auto m = project::loadCellModel(demoProjectPath().toStdString());
    return m ? std::make_shared<const project::CellModel>(std::move(*m)) : nullptr;
  }();
  return model;
}

inline kinematics::JointVector degrees(std::initializer_list<double> d) {
  kinematics::JointVector q(static_cast<Eigen::Index>(d.size()));
  Eigen::Index i = 0;
  for (double v : d) q[i++] = units::degToRad(v);
  return q;
}

struct ImageDifference {
  double meanAbs = 0.0;        ///< mean absolute difference per channel [0, 255]
  double fractionDiffering = 0.0;  ///< pixels with a channel differing by more than 40
  bool sizeMatches = false;
};

inline ImageDifference compareImages(const QImage& a0, const QImage& b0) {
  ImageDifference d;
  const QImage a = a0.convertToFormat(QImage::Format_RGB32), b = b0.convertToFormat(QImage::Format_RGB32);
  d.sizeMatches = a.size() == b.size();
  if (!d.sizeMatches) return d;
  double sum = 0.0;
  long long differing = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
      const int dr = std::abs(qRed(p) - qRed(q)), dg = std::abs(qGreen(p) - qGreen(q)), db = std::abs(qBlue(p) - qBlue(q));
      sum += dr + dg + db;
      if (std::max({dr, dg, db}) > 40) ++differing;
    }
  const double n = static_cast<double>(a.width()) * a.height();
  d.meanAbs = sum / (3.0 * n);
  d.fractionDiffering = static_cast<double>(differing) / n;
  return d;
}

/// @brief Compares `actual` with tests/data/baselines/<name>.png. WELDCELL_UPDATE_BASELINES=1
/// writes the baseline instead. A missing baseline fails; on a mismatch the actual image is
/// saved in the temporary folder. Returns an empty string on success, else the reason.
/// @brief Pixels of `image` within `tolerance` of colour c in every channel.
inline int pixelsNear(const QImage& image, const QColor& c, int tolerance) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor p = image.pixelColor(x, y);
      n += std::abs(p.red() - c.red()) < tolerance && std::abs(p.green() - c.green()) < tolerance &&
           std::abs(p.blue() - c.blue()) < tolerance;
    }
  return n;
}

inline QString matchesBaseline(const QImage& actual, const QString& name, double maxMeanAbs = 4.0,
                               double maxFraction = 0.02) {
  const QString path = QString(WELDCELL_SOURCE_DIR) + "/tests/data/baselines/" + name + ".png";
  if (const char* u = std::getenv("WELDCELL_UPDATE_BASELINES"); u && QString(u) == "1") {
    QDir().mkpath(QFileInfo(path).absolutePath());
    return actual.save(path, "PNG") ? QString() : QString("cannot write %1").arg(path);
  }
  const QImage baseline(path);
  if (baseline.isNull()) return QString("%1 is missing (run with WELDCELL_UPDATE_BASELINES=1 to create it)").arg(path);
  const auto d = compareImages(actual, baseline);
  const QString saved = QDir::temp().filePath("actual-" + name + ".png");
  if (!d.sizeMatches) {
    actual.save(saved, "PNG");
    return QString("size %1x%2 differs from the baseline's %3x%4; actual saved to %5")
        .arg(actual.width()).arg(actual.height()).arg(baseline.width()).arg(baseline.height()).arg(saved);
  }
  if (d.meanAbs > maxMeanAbs || d.fractionDiffering > maxFraction) {
    actual.save(saved, "PNG");
    return QString("differs from %1: mean abs %2 (max %3), %4% pixels differ (max %5%); actual saved to %6")
        .arg(path).arg(d.meanAbs).arg(maxMeanAbs).arg(d.fractionDiffering * 100).arg(maxFraction * 100).arg(saved);
  }
  return {};
}

}  // namespace weldcell::test
