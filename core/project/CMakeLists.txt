weldcell_add_module(project
  SOURCES
    Cell.cpp CellEdits.cpp CellPerception.cpp ProjectFile.cpp CellModel.cpp GoalReach.cpp SectionGoals.cpp
    detail/JsonObjectReader.cpp detail/ProjectJsonRead.cpp detail/ProjectJsonWrite.cpp
    detail/ProjectMigration.cpp detail/TubularJointJson.cpp
  DEPENDS weldcell_kinematics weldcell_geometry weldcell_perception
  PRIVATE_LIBS nlohmann_json::nlohmann_json)
