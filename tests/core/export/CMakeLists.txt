weldcell_add_gtest(weldcell_export_tests
  SOURCES ExportGoldenTest.cpp JsonTrajectoryTest.cpp ExportGateTest.cpp SequenceDocumentTest.cpp
  LABELS core
  LIBS weldcell_export)
target_include_directories(weldcell_export_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core/collision)
