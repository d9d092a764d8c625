weldcell_add_gtest(weldcell_fuzz_regression_tests
  SOURCES FuzzRegressionTest.cpp
  LABELS core
  LIBS weldcell_project weldcell_export)
target_include_directories(weldcell_fuzz_regression_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
