#pragma once
/// @file
/// @brief FieldForm: rows of spin boxes bound to values of the cell. Each change is one undo
/// step through CellDocument::applyCellEdit; holding an arrow or turning the wheel on one
/// box merges into one step until the box loses focus or Enter is pressed. The boxes follow
/// the document (undo, edits elsewhere) without emitting edits.

#include <QString>
#include <QStringList>
#include <QWidget>
#include <functional>
#include <vector>

#include "geometry/Pose.hpp"
#include "project/Cell.hpp"

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;

namespace weldcell::widgets {

class CellDocument;

class FieldForm : public QWidget {
  Q_OBJECT

 public:
  using Getter = std::function<double(const project::Cell&)>;
  using Setter = std::function<void(project::Cell&, double)>;
  using ChoiceGetter = std::function<int(const project::Cell&)>;
  using ChoiceSetter = std::function<void(project::Cell&, int)>;
  using PoseGetter = std::function<geometry::Pose(const project::Cell&)>;
  using PoseSetter = std::function<void(project::Cell&, const geometry::Pose&)>;

  explicit FieldForm(CellDocument* doc, QWidget* parent = nullptr);

  void clear();
  void addHeading(const QString& title);
  void addText(const QString& label, const QString& text);
  /// @brief A value shown as `scale * get(cell)` in `unit`; the box edits it back.
  QDoubleSpinBox* addField(const QString& label, const QString& unit, double min, double max, int decimals, double scale,
                           Getter get, Setter set, const QString& undoText);
  /// @brief One of `items`, as index get(cell); choosing one is one undo step.
  QComboBox* addChoice(const QString& label, const QStringList& items, ChoiceGetter get, ChoiceSetter set,
                       const QString& undoText);
  /// @brief A row holding `widget` (buttons, a note); the form owns it.
  void addWidget(const QString& label, QWidget* widget);
  /// @brief x, y, z [mm] and roll, pitch, yaw [deg] (URDF convention) of a pose.
  void addPose(const QString& undoText, PoseGetter get, PoseSetter set);
  /// @brief Shows the document's current values.
  void refresh();
  [[nodiscard]] QDoubleSpinBox* field(const QString& label) const;

 private:
  struct Field {
    QString label;
    QDoubleSpinBox* box = nullptr;
    double scale = 1.0;
    Getter get;
  };
  struct Choice {
    QComboBox* box = nullptr;
    ChoiceGetter get;
  };
  CellDocument* doc_;
  QFormLayout* layout_;
  std::vector<Field> fields_;
  std::vector<Choice> choices_;
};

}  // namespace weldcell::widgets
