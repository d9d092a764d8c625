weldcell_add_gtest(weldcell_common_tests
  SOURCES ResultTest.cpp DiagnosticsTest.cpp AtomicFileTest.cpp NiceTicksTest.cpp DataPathsTest.cpp DecimalNumberTest.cpp IsolatedCallTest.cpp
  LABELS core
  LIBS weldcell_common)
