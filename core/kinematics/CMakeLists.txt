weldcell_add_module(kinematics
  SOURCES RobotModel.cpp ForwardKinematics.cpp Jacobian.cpp UrdfLoader.cpp RobotDescription.cpp
          OpwKinematics.cpp DlsSolver.cpp LinkFrames.cpp InverseKinematics.cpp Tool.cpp private/kinematics/detail/UrdfJointGraph.cpp
          ArmConfiguration.cpp
  DEPENDS weldcell_geometry
  PRIVATE_LIBS ${urdfdom_LIBRARIES} tinyxml console_bridge::console_bridge nlohmann_json::nlohmann_json)
target_include_directories(weldcell_kinematics SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
# Internals: "kinematics/detail/X.hpp" from private/, an include root of this target only.
target_include_directories(weldcell_kinematics PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/private)
