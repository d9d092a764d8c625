# weldcell_perception: clouds, virtual RGB-D sensor (Embree), model clouds, DoN, registration,
# sweep. PCL comes through weldcell::pcl (cmake/WeldcellDependencies.cmake), its headers in a
# few .cpp files: never ${PCL_LIBRARIES} or PCL's imported targets, which drag in Qt5.
weldcell_add_module(perception
  SOURCES
    PointCloud.cpp CloudIO.cpp VirtualSensor.cpp ModelCloud.cpp Preprocess.cpp
    Registration.cpp RegistrationModel.cpp PclIcp.cpp PclFeatureRegistration.cpp SupportPlane.cpp LiveCapture.cpp Sweep.cpp SweepPlot.cpp
    private/perception/detail/KdTree.cpp private/perception/detail/Icp.cpp private/perception/detail/GlobalSearch.cpp private/perception/detail/Coverage.cpp private/perception/detail/PcdHeader.cpp
  DEPENDS weldcell_common weldcell_geometry
  PRIVATE_LIBS
    weldcell::pcl embree TBB::tbb Threads::Threads)
# Internals: "perception/detail/X.hpp" from private/, an include root of this target only.
target_include_directories(weldcell_perception PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/private)
# PCL's SampleConsensusPrerejective instantiates Eigen's umeyama on float 3-vectors, where GCC 12
# reports -Warray-bounds inside Eigen's SSE loads (third-party code; not ours to fix).
set_source_files_properties(PclFeatureRegistration.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
