#include "widgets/shell/Appearance.hpp"

#include <QApplication>
#include <QPalette>
#include <QSettings>
#include <QStyle>
#include <QStyleFactory>

namespace weldcell::widgets {

void applyDarkPalette(bool dark) {
  static const QPalette light = QApplication::palette();
  static const QString lightStyle = QApplication::style() ? QApplication::style()->name() : QString();
  if (!dark) {
    if (!lightStyle.isEmpty()) QApplication::setStyle(QStyleFactory::create(lightStyle));
    QApplication::setPalette(light);
    return;
  }
  QApplication::setStyle(QStyleFactory::create(QStringLiteral("Fusion")));
  QPalette p;
  const QColor window(45, 47, 51), base(30, 32, 35), text(220, 222, 226), disabled(120, 122, 126);
  p.setColor(QPalette::Window, window);
  p.setColor(QPalette::WindowText, text);
  p.setColor(QPalette::Base, base);
  p.setColor(QPalette::AlternateBase, window);
  p.setColor(QPalette::ToolTipBase, QColor(60, 62, 66));
  p.setColor(QPalette::ToolTipText, text);
  p.setColor(QPalette::PlaceholderText, disabled);
  p.setColor(QPalette::Text, text);
  p.setColor(QPalette::Button, window);
  p.setColor(QPalette::ButtonText, text);
  p.setColor(QPalette::BrightText, QColor(255, 80, 80));
  p.setColor(QPalette::Link, QColor(90, 160, 255));
  p.setColor(QPalette::Highlight, QColor(60, 130, 220));
  p.setColor(QPalette::HighlightedText, Qt::white);
  p.setColor(QPalette::Mid, QColor(80, 82, 86));
  p.setColor(QPalette::Dark, QColor(25, 26, 28));
  for (auto role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText})
    p.setColor(QPalette::Disabled, role, disabled);
  QApplication::setPalette(p);
}

bool darkPaletteSetting() { return QSettings().value("appearance/dark", false).toBool(); }

void setDarkPaletteSetting(bool dark) {
  QSettings().setValue("appearance/dark", dark);
  applyDarkPalette(dark);
}

}  // namespace weldcell::widgets
