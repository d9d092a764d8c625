weldcell_add_gtest(weldcell_geometry_tests
  SOURCES TubularJointTest.cpp TubularJointMeshTest.cpp SeamTest.cpp WeldSectionTest.cpp MeshIOTest.cpp
    MeshHostileInputTest.cpp MeshReadersTest.cpp ColladaReaderTest.cpp MeshReaderLimitsTest.cpp SeamGeometryTest.cpp StepTubesTest.cpp StepReferencesTest.cpp StepReaderTest.cpp
    JointGeometryTest.cpp JointSeamsTest.cpp JointFromTubesTest.cpp RectangularSectionsTest.cpp StepTestFiles.cpp
    StepReaderIsolationTest.cpp
  LABELS core
  LIBS weldcell_geometry weldcell::occt weldcell_assimp_reference)
# The test files' STEP writer is the binary's one OpenCASCADE file: compiled on its own, not in a
# unity batch (OCCT's headers are slow), and it shares the reader's OCCT session (geometry's detail).
set_source_files_properties(StepTestFiles.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# MeshReadersTest reads geometry's own readers (geometry/detail/MeshReaders.hpp), compared with assimp.
target_include_directories(weldcell_geometry_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/geometry/private)
