weldcell_add_module(geometry
  SOURCES Pose.cpp TriangleMesh.cpp MeshIO.cpp private/geometry/detail/MeshContentChecks.cpp private/geometry/detail/ObjChecks.cpp private/geometry/detail/ColladaChecks.cpp TubularJoint.cpp TubularJointMesh.cpp Seam.cpp WeldSection.cpp
          SeamGeometry.cpp JointGeometry.cpp SurfaceSampling.cpp TubeFit.cpp private/geometry/detail/CylinderLeastSquares.cpp
          JointFromTubes.cpp JointSeams.cpp
  DEPENDS weldcell_common
  PRIVATE_LIBS assimp::assimp)
# Internals: "geometry/detail/X.hpp" from private/, an include root of this target only.
target_include_directories(weldcell_geometry PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/private)
