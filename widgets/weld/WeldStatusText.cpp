#include "widgets/weld/WeldStatusText.hpp"

#include <QCoreApplication>

namespace weldcell::widgets {
namespace {

/// The translation context of the weld verdicts.
class WeldStatusText {
  Q_DECLARE_TR_FUNCTIONS(WeldStatusText)

 public:
  static QString of(const std::string& message) {
    if (message == "welded whole") return tr("welded whole");
    if (message == "follows the operator's rotation curve") return tr("follows the operator's rotation curve");
    return QString::fromStdString(message);
  }
};

}  // namespace

QString weldSolutionText(const std::string& message) { return WeldStatusText::of(message); }

}  // namespace weldcell::widgets
