#pragma once
/// @file
/// @brief The weld workbench's state and jobs, shared by the program tree, the optimisation
/// map, the properties dock and the 3D view: the weld preview of the open cell (redone off the
/// GUI thread after every edit), the section and pass being programmed, the operator's
/// rotation-curve edits (followed on the map live, refused with the reason, committed as undo
/// steps) and the whole program's planning with progress and Cancel.

#include <QObject>
#include <QString>
#include <memory>
#include <optional>
#include <string>

#include "common/Result.hpp"
#include "weld/CurveFollowing.hpp"
#include "widgets/document/ObjectRef.hpp"

class QTimer;

namespace weldcell::project {
struct SectionWeld;
}

namespace weldcell::widgets {

class BackgroundTask;
class CellDocument;
struct PlannedPath;
struct WeldPreview;

class WeldWorkbench : public QObject {
  Q_OBJECT

 public:
  explicit WeldWorkbench(CellDocument* document, QObject* parent = nullptr);
  ~WeldWorkbench() override;

  [[nodiscard]] CellDocument* document() const { return document_; }
  /// @brief The latest finished preview (of the current cell or, while one runs, the one before).
  [[nodiscard]] std::shared_ptr<const WeldPreview> preview() const { return preview_; }
  /// @brief Whether the preview shown is of the current cell (no edit since).
  [[nodiscard]] bool previewCurrent() const;
  [[nodiscard]] bool previewRunning() const;
  /// @brief Blocks until the preview of the current cell is there (tests). False on timeout.
  bool waitForPreview(int timeoutMs);

  /// @brief The section being programmed ("" none) and its pass.
  [[nodiscard]] const std::string& section() const { return section_; }
  [[nodiscard]] int pass() const { return pass_; }
  void setSection(const std::string& id, int pass = 0);
  /// @brief The preview's weld of the current section and pass, or null.
  [[nodiscard]] const project::SectionWeld* currentWeld() const;
  /// @brief The index of section `id` in the model's sections, or -1.
  [[nodiscard]] int sectionIndex(const std::string& id) const;

  /// @brief Follows `curve` on the current weld's map: the joint path, or why it is refused.
  [[nodiscard]] Result<weld::WeldSolution> follow(const weld::RotationCurve& curve);
  /// @brief Follows `curve` and, when it is accepted, stores it for the current section (one
  /// undo step). False, with the reason in statusMessage, when refused.
  bool commitCurve(const weld::RotationCurve& curve);
  /// @brief Removes the operator's curve of the current section: the optimiser's again (one undo step).
  void optimise();

  /// @brief Plans the whole weld program (off the GUI thread); false while one runs.
  bool planProgram();
  void cancelProgram();
  [[nodiscard]] bool programRunning() const;
  [[nodiscard]] BackgroundTask* programTask() const { return programTask_; }
  [[nodiscard]] std::shared_ptr<const PlannedPath> program() const { return program_; }

 signals:
  void previewChanged();
  void previewStarted();
  void sectionChanged();
  void programStarted();
  void programProgressed(double fraction, const QString& stage);
  void programPlanned(std::shared_ptr<const weldcell::widgets::PlannedPath> path);
  void statusMessage(const QString& text);

 private:
  void schedulePreview();
  void startPreview();
  void onSelection(const ObjectRef& ref);

  CellDocument* document_;
  BackgroundTask* previewTask_;
  BackgroundTask* programTask_;
  QTimer* debounce_;
  std::shared_ptr<const WeldPreview> preview_;
  std::shared_ptr<const PlannedPath> program_;
  std::string section_;
  int pass_ = 0;
  bool rerun_ = false;
  /// The current weld's map, mutable for followRotationCurve (a full map: nothing to check).
  std::unique_ptr<weld::RotationMap> map_;
};

}  // namespace weldcell::widgets
