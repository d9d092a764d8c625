weldcell_add_gtest(weldcell_geometry_tests
  SOURCES TubularJointTest.cpp TubularJointMeshTest.cpp SeamTest.cpp WeldSectionTest.cpp MeshIOTest.cpp
    MeshHostileInputTest.cpp MeshReadersTest.cpp SeamGeometryTest.cpp
  LABELS core
  LIBS weldcell_geometry)
# MeshReadersTest compares geometry's own readers with assimp (geometry/detail/MeshReaders.hpp).
target_include_directories(weldcell_geometry_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/geometry/private)
