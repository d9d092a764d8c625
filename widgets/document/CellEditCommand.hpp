#pragma once
/// @file
/// @brief The undo command of every cell edit: the models before and after it.

#include <QUndoCommand>
#include <memory>

#include "project/CellModel.hpp"

namespace weldcell::widgets {

class CellDocument;

class CellEditCommand : public QUndoCommand {
 public:
  CellEditCommand(CellDocument* doc, const QString& text, std::shared_ptr<const project::CellModel> before,
                  std::shared_ptr<const project::CellModel> after, int mergeId);
  void undo() override;
  void redo() override;
  [[nodiscard]] int id() const override { return mergeId_; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  CellDocument* doc_;
  std::shared_ptr<const project::CellModel> before_;
  std::shared_ptr<const project::CellModel> after_;
  int mergeId_;
};

}  // namespace weldcell::widgets
