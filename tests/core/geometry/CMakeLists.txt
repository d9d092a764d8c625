weldcell_add_gtest(weldcell_geometry_tests
  SOURCES TubularJointTest.cpp TubularJointMeshTest.cpp SeamTest.cpp WeldSectionTest.cpp MeshIOTest.cpp
    MeshHostileInputTest.cpp SeamGeometryTest.cpp JointGeometryTest.cpp JointSeamsTest.cpp JointFromTubesTest.cpp
  LABELS core
  LIBS weldcell_geometry)
