#pragma once
/// @file
/// @brief The weld-programming half of the main window, created in one place: the weld
/// workbench (widgets/weld/WeldWorkbench), the Program dock (the program tree), the
/// Optimisation Map dock, the weld paths and the torch in the 3D view, and their menu entries
/// (Plan Program, Ctrl+Shift+P). A planned program plays through FlowDocks' timeline.

#include <QObject>
#include <memory>

class QDockWidget;
class QMainWindow;
class QMenu;

namespace weldcell::widgets {

class CellDocument;
class FlowDocks;
class ProgramPanel;
class RotationMapPanel;
class Viewport;
class WeldPathLayer;
class WeldWorkbench;

class WeldDocks : public QObject {
  Q_OBJECT

 public:
  WeldDocks(QMainWindow* window, CellDocument* document, Viewport* viewport, FlowDocks* flow);
  ~WeldDocks() override;

  /// @brief Tabs the Program dock with `tabWith` (a right-hand dock) and the map with `mapWith`
  /// (the log, beside the plots).
  void arrange(QDockWidget* tabWith, QDockWidget* mapWith);
  /// @brief Adds Plan Program and Cancel to `planning`, the weld paths toggle to `view`.
  void addMenus(QMenu* planning, QMenu* view);

  [[nodiscard]] WeldWorkbench* workbench() const { return workbench_; }
  [[nodiscard]] ProgramPanel* program() const { return program_; }
  [[nodiscard]] RotationMapPanel* map() const { return map_; }
  [[nodiscard]] WeldPathLayer* paths() const { return paths_.get(); }
  [[nodiscard]] QDockWidget* programDock() const { return programDock_; }
  [[nodiscard]] QDockWidget* mapDock() const { return mapDock_; }

 private:
  QMainWindow* window_;
  Viewport* viewport_;
  FlowDocks* flow_;
  WeldWorkbench* workbench_;
  std::unique_ptr<WeldPathLayer> paths_;
  ProgramPanel* program_;
  RotationMapPanel* map_;
  QDockWidget* programDock_;
  QDockWidget* mapDock_;
};

}  // namespace weldcell::widgets
