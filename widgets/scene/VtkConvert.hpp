#pragma once
/// @file
/// @brief Conversions from core values to VTK: meshes, shapes, poses.

#include <vtkMatrix4x4.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "geometry/Pose.hpp"
#include "geometry/TriangleMesh.hpp"
#include "kinematics/RobotModel.hpp"


namespace weldcell::widgets {

/// @brief A TriangleMesh as vtkPolyData with point normals (smooth shading, 30 deg feature angle).
vtkSmartPointer<vtkPolyData> toPolyData(const geometry::TriangleMesh& mesh);
/// @brief A kinematics Shape (mesh or primitive) as vtkPolyData in the shape's own frame.
vtkSmartPointer<vtkPolyData> toPolyData(const kinematics::Shape& shape);
/// @brief toPolyData of a mesh, converted once and reused while the same mesh is shown again
/// (an edit rebuilds the scene from a new model that shares or copies the meshes). Keyed by
/// the mesh's content; the few most recent meshes are kept. GUI thread only.
vtkSmartPointer<vtkPolyData> cachedPolyData(const geometry::TriangleMesh& mesh);
vtkSmartPointer<vtkMatrix4x4> toVtkMatrix(const geometry::Pose& T);

}  // namespace weldcell::widgets
