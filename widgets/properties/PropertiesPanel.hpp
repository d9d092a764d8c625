#pragma once
/// @file
/// @brief The properties dock's panel: the selected object's values edited in place — poses
/// in mm and degrees, the tubular joint's parameters and weld-section settings, sensor
/// intrinsics, fixture and workbench sizes. Every edit is one undo step; the view follows.

#include <QWidget>

#include "widgets/document/ObjectRef.hpp"

class QLabel;
class QScrollArea;

namespace weldcell::widgets {

class CellDocument;
class FieldForm;

class PropertiesPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PropertiesPanel(CellDocument* doc, QWidget* parent = nullptr);
  [[nodiscard]] FieldForm* form() const { return form_; }
  /// @brief What the form shows ("Workpiece", "Goal b0_crown_heel", ...).
  [[nodiscard]] QString title() const;

 private:
  void rebuild();
  void onModelChanged();
  /// Identifies the form's layout: rebuilt when it changes (another object, brace count).
  [[nodiscard]] QString structureKey() const;
  void buildWorkpiece();
  void buildFixture(int i);
  void buildSensor(int i);
  void buildSection(int i);

  CellDocument* doc_;
  QLabel* title_;
  QScrollArea* scroll_;
  FieldForm* form_;
  QString shownKey_;
};

}  // namespace weldcell::widgets
