weldcell_add_gtest(weldcell_planning_tests
  SOURCES TcpCostTest.cpp TimeParameterizationTest.cpp TrajectoryCheckTest.cpp MotionPlannerTest.cpp
          PlanSequenceTest.cpp ComparisonStudyTest.cpp CheckSpansTest.cpp
  LABELS core
  LIBS weldcell_planning)
target_include_directories(weldcell_planning_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core/collision)
