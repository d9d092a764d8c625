# weldcell_perception: clouds, virtual RGB-D sensor (Embree), model clouds, DoN, registration,
# sweep. PCL comes through weldcell::pcl (cmake/WeldcellDependencies.cmake), its headers in a
# few .cpp files: never ${PCL_LIBRARIES} or PCL's imported targets, which drag in Qt5.
weldcell_add_module(perception
  SOURCES
    PointCloud.cpp CloudIO.cpp VirtualSensor.cpp ModelCloud.cpp Preprocess.cpp
    Registration.cpp RegistrationModel.cpp PclIcp.cpp LiveCapture.cpp Sweep.cpp SweepPlot.cpp
    detail/KdTree.cpp detail/Icp.cpp detail/GlobalSearch.cpp detail/PcdHeader.cpp
  DEPENDS weldcell_common weldcell_geometry
  PRIVATE_LIBS
    weldcell::pcl embree TBB::tbb Threads::Threads)
