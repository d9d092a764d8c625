#include "widgets/document/CellDocument.hpp"

#include <QFileInfo>
#include <QUndoStack>

#include "project/ProjectFile.hpp"
#include "widgets/document/CellEditCommand.hpp"

namespace weldcell::widgets {

CellDocument::CellDocument(QObject* parent) : QObject(parent), undoStack_(new QUndoStack(this)), selection_(new CellSelection(this)) {
  undoStack_->setUndoLimit(200);
  connect(undoStack_, &QUndoStack::cleanChanged, this, [this](bool clean) { emit dirtyChanged(!clean); });
}

CellDocument::~CellDocument() = default;

bool CellDocument::isDirty() const { return !undoStack_->isClean(); }

void CellDocument::reset(std::shared_ptr<const project::CellModel> model, const QString& path) {
  const bool wasDirty = isDirty();
  model_ = std::move(model);
  undoStack_->clear();  // leaves the stack clean
  displayedJoints_ = model_ ? model_->home : kinematics::JointVector();
  setFilePath(path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath());
  selection_->setCurrent({});
  emit modelReset();
  emit displayedJointsChanged();
  if (wasDirty) emit dirtyChanged(false);
}

bool CellDocument::save(QString* error) {
  if (filePath_.isEmpty()) {
    if (error) *error = tr("The cell has no file yet: use Save As.");
    return false;
  }
  return saveAs(filePath_, error);
}

bool CellDocument::saveAs(const QString& path, QString* error) {
  if (!model_) {
    if (error) *error = tr("No cell is open.");
    return false;
  }
  const QString absolute = QFileInfo(path).absoluteFilePath();
  const Status s = project::saveProject(model_->cell, std::filesystem::path(absolute.toStdString()));
  if (!s) {
    if (error) *error = QString::fromStdString(s.error().message);
    return false;
  }
  setFilePath(absolute);
  undoStack_->setClean();
  return true;
}

bool CellDocument::applyCellEdit(const QString& text, project::Cell newCell, int mergeId) {
  if (!model_) {
    emit editRejected(tr("%1: no cell is open").arg(text));
    return false;
  }
  auto rebuilt = project::rebuildCellModel(*model_, newCell);
  if (!rebuilt) {
    emit editRejected(QString::fromStdString(rebuilt.error().message));
    return false;
  }
  auto after = std::make_shared<const project::CellModel>(std::move(rebuilt).value());
  undoStack_->push(new CellEditCommand(this, text, model_, std::move(after), mergeId));
  return true;
}

int CellDocument::newMergeId() { return nextMergeId_++; }

void CellDocument::setDisplayedJoints(const kinematics::JointVector& q) {
  if (q.size() == displayedJoints_.size() && q == displayedJoints_) return;
  displayedJoints_ = q;
  emit displayedJointsChanged();
}

void CellDocument::setModel(std::shared_ptr<const project::CellModel> model) {
  model_ = std::move(model);
  if (model_ && !selection_->current().validIn(model_->cell)) selection_->setCurrent({});
  emit modelChanged();
  if (model_ && displayedJoints_.size() != model_->home.size()) setDisplayedJoints(model_->home);
}

void CellDocument::setFilePath(const QString& path) {
  if (path == filePath_) return;
  filePath_ = path;
  emit filePathChanged(filePath_);
}

}  // namespace weldcell::widgets
