weldcell_add_module(collision
  SOURCES AllowedCollisionMatrix.cpp CollisionWorld.cpp CollisionWorldQueries.cpp RobotFingerprint.cpp
  DEPENDS weldcell_kinematics
  PRIVATE_LIBS fcl nlohmann_json::nlohmann_json)
# Internals: "collision/detail/X.hpp" from private/, an include root of this target only.
target_include_directories(weldcell_collision PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/private)
