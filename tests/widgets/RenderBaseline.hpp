#pragma once
/// @file
/// @brief Render baselines: a screenshot compared with tests/data/baselines/<name>.png with a
/// tolerance (mean absolute channel difference and the fraction of pixels differing by more
/// than 40 in a channel). WELDCELL_UPDATE_BASELINES=1 writes the baseline instead; a missing
/// baseline fails. On a mismatch the actual image is saved next to the temporary folder.

#include <QDir>
#include <QImage>
#include <QString>
#include <cmath>
#include <cstdlib>

namespace weldcell::test {

struct ImageDifference {
  double meanAbs = 0.0;        ///< mean |a - b| over the RGB channels of every pixel
  double fractionOff = 0.0;    ///< pixels with a channel off by more than 40
};

inline ImageDifference compareImages(const QImage& a, const QImage& b) {
  const QImage x = a.convertToFormat(QImage::Format_RGB32);
  const QImage y = b.convertToFormat(QImage::Format_RGB32);
  ImageDifference d;
  double sum = 0.0;
  long long off = 0;
  for (int r = 0; r < x.height(); ++r) {
    const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(r));
    const auto* q = reinterpret_cast<const QRgb*>(y.constScanLine(r));
    for (int c = 0; c < x.width(); ++c) {
      const int dr = std::abs(qRed(p[c]) - qRed(q[c]));
      const int dg = std::abs(qGreen(p[c]) - qGreen(q[c]));
      const int db = std::abs(qBlue(p[c]) - qBlue(q[c]));
      sum += dr + dg + db;
      off += (dr > 40 || dg > 40 || db > 40) ? 1 : 0;
    }
  }
  const double n = static_cast<double>(x.width()) * x.height();
  d.meanAbs = sum / (3.0 * n);
  d.fractionOff = static_cast<double>(off) / n;
  return d;
}

/// @brief Empty when `actual` matches the baseline, else why not.
inline QString baselineMismatch(const QImage& actual, const QString& name, double maxMeanAbs = 3.0, double maxFractionOff = 0.01) {
  const QString path = QString(WELDCELL_SOURCE_DIR) + "/tests/data/baselines/" + name + ".png";
  if (const char* u = std::getenv("WELDCELL_UPDATE_BASELINES"); u && QString(u) == "1") {
    QDir().mkpath(QString(WELDCELL_SOURCE_DIR) + "/tests/data/baselines");
    return actual.save(path, "PNG") ? QString() : QString("cannot write %1").arg(path);
  }
  const QImage baseline(path);
  if (baseline.isNull()) return QString("%1 is missing (run with WELDCELL_UPDATE_BASELINES=1 to create it)").arg(path);
  const QString saved = QDir::temp().filePath("weldcell-actual-" + name + ".png");
  if (baseline.size() != actual.size()) {
    actual.save(saved, "PNG");
    return QString("size %1x%2 differs from the baseline's %3x%4; actual saved to %5")
        .arg(actual.width()).arg(actual.height()).arg(baseline.width()).arg(baseline.height()).arg(saved);
  }
  const ImageDifference d = compareImages(actual, baseline);
  if (d.meanAbs <= maxMeanAbs && d.fractionOff <= maxFractionOff) return {};
  actual.save(saved, "PNG");
  return QString("%1: mean difference %2 (max %3), %4 % of pixels off (max %5 %); actual saved to %6")
      .arg(name).arg(d.meanAbs, 0, 'f', 2).arg(maxMeanAbs).arg(d.fractionOff * 100, 0, 'f', 2).arg(maxFractionOff * 100).arg(saved);
}

}  // namespace weldcell::test
