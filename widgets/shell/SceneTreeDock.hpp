#pragma once
/// @file
/// @brief The scene dock: every object of the cell in a tree, with visibility check boxes.

#include <QDockWidget>
#include <memory>

#include "project/CellModel.hpp"
#include "widgets/document/ObjectRef.hpp"

class QTreeWidget;
class QTreeWidgetItem;

namespace weldcell::widgets {

class SceneTreeDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit SceneTreeDock(QWidget* parent = nullptr);
  void setModel(const std::shared_ptr<const project::CellModel>& model);
  [[nodiscard]] QTreeWidget* tree() const { return tree_; }
  /// @brief Selects the object's row (None: clears the selection) without emitting objectSelected.
  void setCurrentObject(const ObjectRef& ref);
  /// @brief The row of an object, or null.
  [[nodiscard]] QTreeWidgetItem* itemOf(const ObjectRef& ref) const;

 signals:
  /// @brief A group ("robot", "fixtures", ...) was shown or hidden.
  void groupVisibilityChanged(const QString& group, bool visible);
  /// @brief The user selected an object's row.
  void objectSelected(const weldcell::widgets::ObjectRef& ref);

 private:
  QTreeWidget* tree_;
};

}  // namespace weldcell::widgets
