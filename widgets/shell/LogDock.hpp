#pragma once
/// @file
/// @brief The log dock: collects the core's diagnostics (any thread) and shows them.

#include <QDockWidget>

class QPlainTextEdit;

namespace weldcell::widgets {

class LogDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit LogDock(QWidget* parent = nullptr);
  ~LogDock() override;

  /// @brief Appends a line; safe to call from the GUI thread only (diagnostics are queued). A
  /// message equal to the last one replaces it, counted ("(x2)"): the GUI builds a collision
  /// world for goals and another for each planning run, and each says where its matrix came from.
  void append(const QString& severity, const QString& source, const QString& message);
  [[nodiscard]] QString text() const;

 signals:
  /// @brief A warning or error arrived (the main window shows it in the status bar).
  void problemReported(const QString& message);

 private:
  QPlainTextEdit* view_;
  QString last_;    // severity, source and message of the last line
  int repeats_ = 0;  // how often the last line came
};

}  // namespace weldcell::widgets
