weldcell_add_module(weld
  SOURCES WeldProcedure.cpp WeldPath.cpp RotationMap.cpp RotationOptimiser.cpp RotationCurve.cpp CurveFollowing.cpp RotationMapReport.cpp
          CartesianTiming.cpp WeldProgram.cpp private/weld/detail/JointTable.cpp private/weld/detail/CellCheck.cpp
  DEPENDS weldcell_planning weldcell_collision weldcell_kinematics weldcell_geometry
  PRIVATE_LIBS nlohmann_json::nlohmann_json)
# Internals: "weld/detail/X.hpp" from private/, an include root of this target only.
target_include_directories(weldcell_weld PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/private)
