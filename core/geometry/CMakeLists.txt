weldcell_add_module(geometry
  SOURCES Pose.cpp TriangleMesh.cpp MeshIO.cpp private/geometry/detail/StlReader.cpp private/geometry/detail/PlyMeshReader.cpp
          private/geometry/detail/ObjReader.cpp private/geometry/detail/PolygonTriangulation.cpp
          private/geometry/detail/ColladaGeometry.cpp private/geometry/detail/ColladaReader.cpp TubularJoint.cpp TubularJointMesh.cpp Seam.cpp WeldSection.cpp
          SeamGeometry.cpp StepTubes.cpp StepReader.cpp StepSeam.cpp
          private/geometry/detail/StepReferences.cpp
          JointGeometry.cpp SurfaceSampling.cpp TubeFit.cpp private/geometry/detail/CylinderLeastSquares.cpp
          RectangularTubeFit.cpp JointFromTubes.cpp JointSeams.cpp
  DEPENDS weldcell_common
  PRIVATE_LIBS tinyxml2::tinyxml2 weldcell::occt)
# Internals: "geometry/detail/X.hpp" from private/, an include root of this target only.
target_include_directories(weldcell_geometry PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/private)
