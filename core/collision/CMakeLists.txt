weldcell_add_module(collision
  SOURCES AllowedCollisionMatrix.cpp CollisionWorld.cpp CollisionWorldQueries.cpp RobotFingerprint.cpp
  DEPENDS weldcell_kinematics
  PRIVATE_LIBS fcl nlohmann_json::nlohmann_json)
