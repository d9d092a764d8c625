#include "widgets/document/CellEditCommand.hpp"

#include "widgets/document/CellDocument.hpp"

namespace weldcell::widgets {

CellEditCommand::CellEditCommand(CellDocument* doc, const QString& text, std::shared_ptr<const project::CellModel> before,
                                 std::shared_ptr<const project::CellModel> after, int mergeId)
    : QUndoCommand(text), doc_(doc), before_(std::move(before)), after_(std::move(after)), mergeId_(mergeId) {}

void CellEditCommand::undo() { doc_->setModel(before_); }

void CellEditCommand::redo() { doc_->setModel(after_); }

bool CellEditCommand::mergeWith(const QUndoCommand* other) {
  if (mergeId_ < 0 || other->id() != mergeId_) return false;
  after_ = static_cast<const CellEditCommand*>(other)->after_;
  return true;
}

}  // namespace weldcell::widgets
