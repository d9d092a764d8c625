weldcell_add_gtest(weldcell_project_tests
  SOURCES ProjectFileTest.cpp MigrationTest.cpp AtomicSaveTest.cpp RecoveryTest.cpp CellModelTest.cpp CellCollisionTest.cpp
    CellModelRebuildTest.cpp CellEditsTest.cpp CellPerceptionTest.cpp PedestalTest.cpp CellComparisonTest.cpp
    WeldProcedureFileTest.cpp WeldProgramTest.cpp StopConfigurationsTest.cpp OperatorProgramFileTest.cpp OperatorProgramEditsTest.cpp
    OperatorCurveProgramTest.cpp DemoPlannersTest.cpp FoundTubesProjectTest.cpp ${PROJECT_SOURCE_DIR}/tests/core/export/RapidSyntax.cpp
  LABELS core
  LIBS weldcell_project weldcell_collision nlohmann_json::nlohmann_json)
target_include_directories(weldcell_project_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core/export)
