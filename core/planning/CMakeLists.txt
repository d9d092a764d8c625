weldcell_add_module(planning
  SOURCES PlanningTypes.cpp Trajectory.cpp TcpCost.cpp TimeParameterization.cpp TrajectoryCheck.cpp
          OmplAdapters.cpp DeterministicPrmStar.cpp MotionPlanner.cpp PlanSequence.cpp ComparisonStudy.cpp ComparisonReport.cpp SvgPlot.cpp TransitionBenchmark.cpp
          CheckSpans.cpp
  DEPENDS weldcell_collision
  PRIVATE_LIBS ${OMPL_LIBRARIES})
target_include_directories(weldcell_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
