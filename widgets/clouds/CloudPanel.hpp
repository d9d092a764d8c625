#pragma once
/// @file
/// @brief The clouds panel: load PCD/PLY clouds (core/perception CloudIO) or capture from the
/// cell's virtual sensors (off the GUI thread), list them with visibility, colour by source
/// or by height, point size.

#include <QWidget>
#include <string>

#include "perception/PointCloud.hpp"
#include "widgets/QtWidgetsFwd.hpp"

namespace weldcell::widgets {

class BackgroundTask;
class CellDocument;
class CloudLayer;

class CloudPanel : public QWidget {
  Q_OBJECT

 public:
  CloudPanel(CellDocument* document, CloudLayer* layer, QWidget* parent = nullptr);

  /// @brief Loads a .pcd or .ply cloud; false with the reason (naming the file) in `error`.
  bool loadFile(const QString& path, QString* error);
  /// @brief Adds a cloud (world frame) to the view and the list.
  void addCloud(const std::string& name, const perception::PointCloud& cloud);
  /// @brief Colour by height (true) or by source.
  void setColourByHeight(bool byHeight);
  /// @brief Points in every cloud.
  [[nodiscard]] std::size_t totalPoints() const;
  /// @brief Captures from every sensor of the cell in the background.
  bool capture();
  /// @brief Asks for a file and loads it (errors in the panel and through problem()).
  void loadWithDialog();
  [[nodiscard]] BackgroundTask* task() const { return task_; }
  [[nodiscard]] QListWidget* list() const { return list_; }
  [[nodiscard]] CloudLayer* layer() const { return layer_; }

 signals:
  /// @brief The clouds or their look changed: the view should repaint.
  void changed();
  void problem(const QString& message);

 private:
  void rebuildList();

  CellDocument* document_;
  CloudLayer* layer_;
  BackgroundTask* task_;
  QListWidget* list_;
  QPushButton* capture_;
  QPushButton* remove_;
  QComboBox* colour_;
  QDoubleSpinBox* size_;
  QLabel* status_;
  int captures_ = 0;
};

}  // namespace weldcell::widgets
