weldcell_add_gtest(weldcell_project_tests
  SOURCES ProjectFileTest.cpp MigrationTest.cpp AtomicSaveTest.cpp CellModelTest.cpp CellModelRebuildTest.cpp CellEditsTest.cpp CellPerceptionTest.cpp
          CellComparisonTest.cpp
  LABELS core
  LIBS weldcell_project weldcell_collision nlohmann_json::nlohmann_json)
