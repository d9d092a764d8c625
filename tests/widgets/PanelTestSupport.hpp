#pragma once
/// @file
/// @brief The demo cell for the panel tests, loaded once.

#include <QString>
#include <memory>

#include "TestData.hpp"
#include "project/CellModel.hpp"

namespace weldcell::test {

inline QString demoPath() { return QString(WELDCELL_SOURCE_DIR) + "/projects/tky-demo/tky-demo.wcell"; }

/// @brief The demo cell with every mesh (shared between the tests of one executable).
inline const std::shared_ptr<const project::CellModel>& demoCell() {
  static const std::shared_ptr<const project::CellModel> model = [] {
    auto m = project::loadCellModel(std::filesystem::path(demoPath().toStdString()));
    if (!m) qFatal("%s", m.error().message.c_str());
    return std::make_shared<const project::CellModel>(std::move(m).value());
  }();
  return model;
}

}  // namespace weldcell::test
