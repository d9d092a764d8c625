#pragma once
/// @file
/// @brief ObjectRef: which object of the cell is meant (selected, picked, edited).

#include <algorithm>
#include <string>

#include "project/Cell.hpp"

namespace weldcell::widgets {

struct ObjectRef {
  enum class Kind { None, Robot, Workbench, Workpiece, Fixture, Sensor, Goal, Section };
  Kind kind = Kind::None;
  int index = -1;  ///< Fixture, Sensor, Goal: index into the cell's list; Section: into CellModel::sections; else -1

  [[nodiscard]] bool isNone() const { return kind == Kind::None; }
  bool operator==(const ObjectRef&) const = default;

  /// @brief Whether the object exists in `cell` (None always does).
  [[nodiscard]] bool validIn(const project::Cell& cell) const {
    const auto in = [this](std::size_t n) { return index >= 0 && static_cast<std::size_t>(index) < n; };
    switch (kind) {
      case Kind::Fixture: return in(cell.fixtures.size());
      case Kind::Sensor: return in(cell.sensors.size());
      case Kind::Goal: return in(cell.goals.size());
      case Kind::Section: {  // the weld sections of a workpiece with seams: braces x sections per brace
        const auto& w = cell.workpiece;
        const std::size_t braces = w.joint ? w.joint->braces.size() : w.foundJoint ? w.foundJoint->braces.size() : 0;
        return in(braces * static_cast<std::size_t>(std::max(0, w.sections.sectionsPerBrace)));
      }
      default: return true;
    }
  }
};

}  // namespace weldcell::widgets
