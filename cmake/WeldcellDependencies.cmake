# Every third-party package WeldCell finds, in one place. Debian 12 packages only
# (scripts/install-deps installs them).

# Debian's PCL config finds VTK with its Qt5 module, which defines the versionless Qt::
# targets; Qt6 would then refuse to load. WeldCell names Qt6:: targets only.
set(QT_NO_CREATE_VERSIONLESS_TARGETS ON)
set(QT_NO_CREATE_VERSIONLESS_FUNCTIONS ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(Threads REQUIRED)

# Debian's VTK and PCL CMake configs need MPI's C component, found before them.
find_package(MPI REQUIRED COMPONENTS C)

find_package(tinyxml2 9 REQUIRED)  # the COLLADA reader's XML parser
if(WELDCELL_BUILD_TESTS OR WELDCELL_BUILD_BENCHMARKS)
  find_package(assimp 5.2 REQUIRED)  # the tests' and benchmarks' reference mesh reader only
endif()
find_package(urdfdom REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(ompl 1.5 REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
# Only the PCL components the core uses; never pcl_visualization (it is built for Qt5).
find_package(PCL 1.13 REQUIRED COMPONENTS common io kdtree search octree features filters
             registration sample_consensus segmentation)

# OpenCASCADE 7.6 (STEP and IGES in, core/geometry's Step*.cpp only). Its config adds
# OCC_CONVERT_SIGNALS, HAVE_TK and other definitions to the directory it is found from, i.e. to
# every target (and every ccache key): they are taken back off. Its imported targets carry no
# include directory; weldcell::occt adds it as SYSTEM (OCCT's headers are not warning-clean).
get_directory_property(_defs_before_occt COMPILE_DEFINITIONS)
# (no version in find_package: OCCT's version file accepts only the exact version, 7.6.3; the
# Visualization and ApplicationFramework components only because DataExchange's XCAF targets
# name theirs: nothing of them is linked)
find_package(OpenCASCADE REQUIRED COMPONENTS FoundationClasses ModelingData ModelingAlgorithms Visualization
             ApplicationFramework DataExchange)
if("${OpenCASCADE_MAJOR_VERSION}.${OpenCASCADE_MINOR_VERSION}" VERSION_LESS 7.6)
  message(FATAL_ERROR "OpenCASCADE 7.6 or newer needed, found ${OpenCASCADE_MAJOR_VERSION}.${OpenCASCADE_MINOR_VERSION}")
endif()
set_directory_properties(PROPERTIES COMPILE_DEFINITIONS "${_defs_before_occt}")
add_library(weldcell_occt INTERFACE)
add_library(weldcell::occt ALIAS weldcell_occt)
target_include_directories(weldcell_occt SYSTEM INTERFACE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(weldcell_occt INTERFACE TKSTEP TKIGES TKXSBase TKShHealing TKMesh TKBO TKPrim
                      TKTopAlgo TKGeomAlgo TKBRep TKGeomBase TKG3d TKG2d TKMath TKernel)

# PCL's imported targets (pcl_io, ...) carry VTK::GUISupportQt, i.e. Qt5, in their interface.
# weldcell::pcl links the PCL shared libraries themselves (whose own dependencies are Qt-free)
# with PCL's headers, FLANN and Boost, and nothing else.
add_library(weldcell_pcl INTERFACE)
add_library(weldcell::pcl ALIAS weldcell_pcl)
foreach(_c common io kdtree search octree features filters registration sample_consensus segmentation)
  find_library(WELDCELL_PCL_${_c}_LIBRARY NAMES pcl_${_c} HINTS ${PCL_LIBRARY_DIRS} REQUIRED NO_CACHE)
  target_link_libraries(weldcell_pcl INTERFACE ${WELDCELL_PCL_${_c}_LIBRARY})
endforeach()
set(_pcl_includes ${PCL_INCLUDE_DIRS})
list(FILTER _pcl_includes EXCLUDE REGEX "qt5|Qt5")
target_include_directories(weldcell_pcl SYSTEM INTERFACE ${_pcl_includes})
target_compile_definitions(weldcell_pcl INTERFACE ${PCL_DEFINITIONS})
target_link_libraries(weldcell_pcl INTERFACE FLANN::FLANN Boost::system Boost::filesystem)

if(WELDCELL_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL Svg Test LinguistTools)
  # VTK rendering modules only; never VTK::GUISupportQt (Debian builds it for Qt5).
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonTransforms FiltersSources FiltersGeneral FiltersCore
    RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType RenderingLOD
    InteractionStyle InteractionWidgets IOImage ChartsCore ViewsContext2D RenderingContextOpenGL2)
endif()

if(WELDCELL_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(WELDCELL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Git describe for --version
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE WELDCELL_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT WELDCELL_GIT_DESCRIBE)
  set(WELDCELL_GIT_DESCRIBE "unknown")
endif()
