weldcell_add_gtest(weldcell_perception_tests
  SOURCES VirtualSensorTest.cpp CloudIOTest.cpp CloudHostileInputTest.cpp ModelCloudTest.cpp PreprocessTest.cpp
    RegistrationTest.cpp RegistrationModelTest.cpp KdTreeTest.cpp SweepTest.cpp SupportPlaneTest.cpp
  LABELS core
  LIBS weldcell_perception)
weldcell_add_gtest(weldcell_perception_slow_tests
  SOURCES RegistrationExtremesTest.cpp RealScanTest.cpp
  LABELS slow
  TIMEOUT 600
  LIBS weldcell_perception)
# KdTreeTest and RegistrationModelTest test perception's internals (perception/detail/).
target_include_directories(weldcell_perception_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/perception/private)
