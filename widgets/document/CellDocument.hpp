#pragma once
/// @file
/// @brief CellDocument: the open cell, its file, its undo history and the joints the view shows.
///
/// The model is immutable: every edit builds a new CellModel (reusing the loaded meshes the
/// edit did not touch, project::rebuildCellModel) and replaces the pointer, so a worker thread
/// holding a snapshot is never disturbed. Every edit is one QUndoCommand holding the models
/// before and after it; undo and redo swap pointers and load nothing.

#include <QObject>
#include <QString>
#include <memory>

#include "kinematics/RobotModel.hpp"
#include "project/CellModel.hpp"
#include "widgets/document/CellSelection.hpp"

class QUndoStack;

namespace weldcell::widgets {

class CellDocument : public QObject {
  Q_OBJECT

 public:
  explicit CellDocument(QObject* parent = nullptr);
  ~CellDocument() override;

  /// @brief The open cell; null when nothing is open. Replaced, never mutated, on every change.
  [[nodiscard]] std::shared_ptr<const project::CellModel> model() const { return model_; }
  [[nodiscard]] QUndoStack* undoStack() const { return undoStack_; }
  /// @brief The selected object; cleared on reset and when an edit removes it.
  [[nodiscard]] CellSelection* selection() const { return selection_; }
  /// @brief The project file (absolute); empty for a cell never saved.
  [[nodiscard]] QString filePath() const { return filePath_; }
  /// @brief Whether the cell differs from what was last opened or saved.
  [[nodiscard]] bool isDirty() const;

  /// @brief Shows `model` (null: closes), clears the undo history, marks it clean.
  void reset(std::shared_ptr<const project::CellModel> model, const QString& path);
  /// @brief Saves to filePath() atomically (project::saveProject). False with the reason in
  /// `error` (naming the file) when there is no path or the write fails.
  bool save(QString* error);
  /// @brief Saves atomically to `path` and makes it the document's file.
  bool saveAs(const QString& path, QString* error);

  /// @brief One undoable step that replaces the Cell, reusing loaded resources whose paths did
  /// not change (a pose edit loads no mesh). Consecutive edits with the same `mergeId >= 0`
  /// merge into one step (a drag). An edit the cell cannot take (invalid joint parameters, a
  /// mesh that does not load) changes nothing: it returns false and emits editRejected.
  bool applyCellEdit(const QString& text, project::Cell newCell, int mergeId = -1);
  /// @brief A merge id not used before: one per gesture (a drag, a spin-box session), so two
  /// gestures are two undo steps.
  [[nodiscard]] int newMergeId();

  /// @brief The joint configuration the view shows (jog, IK, trajectory preview); not undoable.
  /// Set to the model's home on reset and whenever the robot's joint count changes.
  [[nodiscard]] const kinematics::JointVector& displayedJoints() const { return displayedJoints_; }
  void setDisplayedJoints(const kinematics::JointVector& q);

 signals:
  /// @brief Another cell was opened or closed (reset).
  void modelReset();
  /// @brief The cell was edited (an edit, undo or redo).
  void modelChanged();
  void dirtyChanged(bool dirty);
  void filePathChanged(const QString& path);
  void displayedJointsChanged();
  /// @brief An edit was refused; `reason` names the field.
  void editRejected(const QString& reason);

 private:
  friend class CellEditCommand;
  void setModel(std::shared_ptr<const project::CellModel> model);  // from undo/redo
  void setFilePath(const QString& path);

  std::shared_ptr<const project::CellModel> model_;
  QUndoStack* undoStack_;
  CellSelection* selection_;
  QString filePath_;
  kinematics::JointVector displayedJoints_;
  int nextMergeId_ = 1000;
};

}  // namespace weldcell::widgets
