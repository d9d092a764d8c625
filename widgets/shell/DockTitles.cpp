#include "widgets/shell/DockTitles.hpp"

#include <QDockWidget>
#include <QMainWindow>
#include <QTabBar>
#include <QTimer>

namespace weldcell::widgets {
namespace {

constexpr const char* kFullName = "weldcellFullName";

}  // namespace

void setDockTitles(QDockWidget* dock, const QString& shortTitle, const QString& fullName) {
  dock->setWindowTitle(shortTitle);
  dock->setToolTip(fullName);
  dock->toggleViewAction()->setText(fullName);  // the View menu names the dock in full
  const bool first = !dock->property(kFullName).isValid();
  dock->setProperty(kFullName, fullName);
  if (!first) return;
  // a dock dragged into another tab group gets a new tab (and tab bar): name it again
  QObject::connect(dock, &QDockWidget::dockLocationChanged, dock, [dock] {
    QTimer::singleShot(0, dock, [dock] {
      if (auto* w = qobject_cast<QMainWindow*>(dock->parentWidget())) updateDockTabToolTips(w);
    });
  });
}

QString dockFullName(const QDockWidget* dock) {
  const QVariant v = dock->property(kFullName);
  return v.isValid() ? v.toString() : dock->windowTitle();
}

void updateDockTabToolTips(QMainWindow* window) {
  const auto docks = window->findChildren<QDockWidget*>(QString(), Qt::FindDirectChildrenOnly);
  for (QTabBar* bar : window->findChildren<QTabBar*>(QString(), Qt::FindDirectChildrenOnly))
    for (int i = 0; i < bar->count(); ++i)
      for (const QDockWidget* dock : docks)
        if (dock->windowTitle() == bar->tabText(i) && dock->property(kFullName).isValid()) bar->setTabToolTip(i, dockFullName(dock));
}

}  // namespace weldcell::widgets
