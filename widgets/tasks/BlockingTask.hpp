#pragma once
/// @file
/// @brief Runs a long operation on a worker thread while the GUI keeps painting, behind a
/// window-modal progress dialog with Cancel (shown only when it takes longer than a moment).
///
/// For operations the user waits for before going on (opening a project). Work the user may
/// continue beside (registration, planning) uses a panel's own progress bar instead.

#include <QString>
#include <functional>
#include <memory>
#include <optional>

#include "common/Progress.hpp"

class QWidget;

namespace weldcell::widgets {

/// @brief Runs `work(progress)` on a worker thread; returns when it finished. `parent` null
/// or `quiet`: no dialog (tests, --screenshot). The progress's cancel token is set by Cancel.
void runBlockingTask(QWidget* parent, const QString& title, bool quiet, const std::function<void(const Progress&)>& work);

/// @brief runBlockingTask for a function with a result.
template <typename T>
T runBlocking(QWidget* parent, const QString& title, bool quiet, const std::function<T(const Progress&)>& work) {
  std::optional<T> result;
  runBlockingTask(parent, title, quiet, [&](const Progress& p) { result.emplace(work(p)); });
  return std::move(*result);
}

}  // namespace weldcell::widgets
