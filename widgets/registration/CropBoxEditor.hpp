#pragma once
/// @file
/// @brief The registration crop box (a group of the registration panel), edited two ways that stay in step: six spin boxes (the
/// box's extent in the work frame [mm]) and, in the 3D view, the box with its handles (drag a
/// face sphere to move that face, the centre cube to move the box). The box is the panel's
/// state, not the cell's: an edit is not an undo step. It is drawn while the registration
/// panel is shown and "Show crop box" is ticked.

#include <QGroupBox>
#include <memory>

#include "perception/Preprocess.hpp"

class QCheckBox;
class QDoubleSpinBox;

namespace weldcell::widgets {

class CellDocument;
class CropBoxActor;
class CropBoxHandle;
class Viewport;

class CropBoxEditor : public QGroupBox {
  Q_OBJECT

 public:
  /// `viewport` may be null (no 3D view).
  CropBoxEditor(CellDocument* doc, Viewport* viewport, QWidget* parent = nullptr);
  ~CropBoxEditor() override;

  /// @brief The crop box: the spin boxes' extent in the cell's work frame.
  [[nodiscard]] perception::CropBox crop() const;
  /// @brief Sets the extent (work frame [m], rounded to the spin boxes' millimetres).
  void setBox(const Eigen::AlignedBox3d& box_work);
  /// @brief The default crop: 350 mm around the virtual workpiece, above the bench.
  void reset();
  /// @brief Ticks or clears "Show crop box".
  void setShown(bool shown);
  /// @brief Whether the owner is on screen: the box and handles are drawn only then.
  void setViewActive(bool active);
  /// @brief The 3D handle (null without a viewport).
  [[nodiscard]] CropBoxHandle* handle() const { return handle_.get(); }
  [[nodiscard]] bool isDrawn() const;

 signals:
  /// @brief The box changed (spin box, 3D drag or reset).
  void changed();

 private:
  void update3d();

  CellDocument* doc_;
  Viewport* viewport_;
  std::unique_ptr<CropBoxActor> actor_;
  std::unique_ptr<CropBoxHandle> handle_;
  QCheckBox* show_ = nullptr;
  QDoubleSpinBox* extent_[6] = {};  ///< min x, max x, min y, max y, min z, max z [mm]
  bool viewActive_ = false;
};

}  // namespace weldcell::widgets
