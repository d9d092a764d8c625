#pragma once
/// @file
/// @brief The export dialog: a planned trajectory as ABB RAPID, CSV or JSON through the core
/// writers (core/export), with a preview of the text and the dense check's verdict. A
/// trajectory that failed (or missed) the check is refused unless the user ticks the
/// override, which the writers record in the file. A weld program (PlannedPath::weld) is
/// written as a RAPID module with ArcWelding instructions (ArcLStart/ArcL/ArcLEnd, seamdata,
/// welddata, weavedata), or the program's CSV or JSON, through the same gate.

#include <QDialog>
#include <memory>

#include "common/Result.hpp"
#include "widgets/QtWidgetsFwd.hpp"
#include "widgets/planning/PlannedPath.hpp"

namespace weldcell::widgets {

class ExportDialog : public QDialog {
  Q_OBJECT

 public:
  enum class Format { Rapid, Csv, Json, WeldRapid, WeldCsv, WeldJson };

  explicit ExportDialog(std::shared_ptr<const PlannedPath> path, QWidget* parent = nullptr);

  void setFormat(Format format);
  [[nodiscard]] Format format() const;
  /// @brief Ticks or clears "export despite the failed check".
  void setOverride(bool force);
  /// @brief The text of the chosen format from the core writer, or its refusal.
  [[nodiscard]] Result<std::string> text() const;
  /// @brief Writes text() atomically to `path`; false with the reason in `error`.
  bool exportTo(const QString& path, QString* error);
  [[nodiscard]] QPlainTextEdit* preview() const { return preview_; }
  [[nodiscard]] QPushButton* saveButton() const { return save_; }
  [[nodiscard]] QLabel* verdictLabel() const { return verdict_; }

  /// @brief File-name filter and default suffix of a format.
  static QString suffix(Format format);

 private:
  void refresh();
  void saveWithDialog();

  std::shared_ptr<const PlannedPath> path_;
  exporting::TrajectoryDocument document_;
  bool weld_ = false;  ///< the path is a weld program
  QComboBox* format_;
  QLineEdit* module_;
  QLineEdit* speed_;
  QSpinBox* zone_;
  QLabel* verdict_;
  QCheckBox* override_;
  QPlainTextEdit* preview_;
  QPushButton* save_;
};

}  // namespace weldcell::widgets
