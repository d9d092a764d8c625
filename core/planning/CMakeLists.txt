weldcell_add_module(planning
  SOURCES PlanningTypes.cpp Trajectory.cpp TcpCost.cpp TimeParameterization.cpp TrajectoryCheck.cpp
          OmplAdapters.cpp DeterministicPrmStar.cpp MotionPlanner.cpp PlanSequence.cpp ComparisonStudy.cpp ComparisonReport.cpp SvgPlot.cpp TransitionBenchmark.cpp
          CheckSpans.cpp
  DEPENDS weldcell_collision
  PRIVATE_LIBS ${OMPL_LIBRARIES})
target_include_directories(weldcell_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
# Internals: "planning/detail/X.hpp" from private/, an include root of this target only.
target_include_directories(weldcell_planning PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/private)
