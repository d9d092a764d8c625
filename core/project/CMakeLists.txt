weldcell_add_module(project
  SOURCES
    Cell.cpp CellEdits.cpp CellPerception.cpp ProjectFile.cpp Recovery.cpp CellModel.cpp CellCollision.cpp GoalReach.cpp
    SectionGoals.cpp
    private/project/detail/JsonObjectReader.cpp private/project/detail/ProjectJsonRead.cpp private/project/detail/ProjectJsonWrite.cpp
    private/project/detail/ProjectMigration.cpp private/project/detail/TubularJointJson.cpp private/project/detail/FoundTubesJson.cpp private/project/detail/WeldProcedureJson.cpp
    WeldProgramPlanner.cpp WeldJob.cpp private/project/detail/TorchAxisLine.cpp StopConfigurations.cpp
  DEPENDS weldcell_export weldcell_weld weldcell_planning weldcell_collision weldcell_kinematics weldcell_geometry weldcell_perception
  PRIVATE_LIBS nlohmann_json::nlohmann_json)
# Internals: "project/detail/X.hpp" from private/, an include root of this target only.
target_include_directories(weldcell_project PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/private)
