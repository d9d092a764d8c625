#pragma once
/// @file
/// @brief CellSelection: the one selected object, shared by the scene tree, the 3D view, the
/// properties dock and the goals panel. Not undoable.

#include <QObject>

#include "widgets/document/ObjectRef.hpp"

namespace weldcell::widgets {

class CellSelection : public QObject {
  Q_OBJECT

 public:
  using QObject::QObject;
  [[nodiscard]] const ObjectRef& current() const { return current_; }
  void setCurrent(const ObjectRef& ref) {
    if (ref == current_) return;
    current_ = ref;
    emit changed(current_);
  }
  /// @brief The selected goal's index, or -1.
  [[nodiscard]] int goal() const { return current_.kind == ObjectRef::Kind::Goal ? current_.index : -1; }

 signals:
  void changed(const weldcell::widgets::ObjectRef& ref);

 private:
  ObjectRef current_;
};

}  // namespace weldcell::widgets
