#include "widgets/scene/VtkConvert.hpp"

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

#include <cstdint>
#include <deque>

namespace weldcell::widgets {
namespace {

vtkSmartPointer<vtkPolyData> rotateCylinderToZ(vtkAlgorithm* source) {
  // vtkCylinderSource is along y; URDF/our shapes are along z.
  auto t = vtkSmartPointer<vtkTransform>::New();
  t->RotateX(90.0);
  auto f = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
  f->SetTransform(t);
  f->SetInputConnection(source->GetOutputPort());
  f->Update();
  return f->GetOutput();
}

}  // namespace

vtkSmartPointer<vtkPolyData> toPolyData(const geometry::TriangleMesh& mesh) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), mesh.vertices[i].data());
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->AllocateExact(static_cast<vtkIdType>(mesh.triangles.size()), static_cast<vtkIdType>(3 * mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    polys->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputData(poly);
  normals->SetFeatureAngle(30.0);
  normals->SplittingOn();
  normals->ConsistencyOff();  // our meshes are oriented already
  normals->Update();
  return normals->GetOutput();
}

vtkSmartPointer<vtkPolyData> cachedPolyData(const geometry::TriangleMesh& mesh) {
  struct Entry {
    std::uint64_t hash;
    std::size_t vertices, triangles;
    vtkSmartPointer<vtkPolyData> poly;
  };
  static std::deque<Entry> cache;  // most recent first
  constexpr std::size_t kKeep = 48;  // the robot's links, tool, workpiece and fixtures of a cell or two
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the vertex and index bytes
  const auto mix = [&h](const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  if (!mesh.vertices.empty()) mix(mesh.vertices.data(), mesh.vertices.size() * sizeof(mesh.vertices[0]));
  if (!mesh.triangles.empty()) mix(mesh.triangles.data(), mesh.triangles.size() * sizeof(mesh.triangles[0]));
  for (auto it = cache.begin(); it != cache.end(); ++it)
    if (it->hash == h && it->vertices == mesh.vertices.size() && it->triangles == mesh.triangles.size()) {
      Entry e = *it;
      cache.erase(it);
      cache.push_front(e);
      return e.poly;
    }
  cache.push_front({h, mesh.vertices.size(), mesh.triangles.size(), toPolyData(mesh)});
  if (cache.size() > kKeep) cache.pop_back();
  return cache.front().poly;
}

vtkSmartPointer<vtkPolyData> toPolyData(const kinematics::Shape& shape) {
  using Type = kinematics::Shape::Type;
  switch (shape.type) {
    case Type::Mesh:
      if (shape.mesh) return cachedPolyData(*shape.mesh);
      return vtkSmartPointer<vtkPolyData>::New();
    case Type::Box: {
      auto c = vtkSmartPointer<vtkCubeSource>::New();
      c->SetXLength(shape.size.x());
      c->SetYLength(shape.size.y());
      c->SetZLength(shape.size.z());
      c->Update();
      return c->GetOutput();
    }
    case Type::Sphere: {
      auto s = vtkSmartPointer<vtkSphereSource>::New();
      s->SetRadius(shape.radius);
      s->SetThetaResolution(24);
      s->SetPhiResolution(16);
      s->Update();
      return s->GetOutput();
    }
    case Type::Cylinder: {
      auto c = vtkSmartPointer<vtkCylinderSource>::New();
      c->SetRadius(shape.radius);
      c->SetHeight(shape.length);
      c->SetResolution(32);
      return rotateCylinderToZ(c);
    }
    case Type::Capsule: {
      auto c = vtkSmartPointer<vtkCylinderSource>::New();
      c->SetRadius(shape.radius);
      c->SetHeight(shape.length);
      c->SetResolution(32);
      c->CappingOff();
      auto append = vtkSmartPointer<vtkAppendPolyData>::New();
      append->AddInputData(rotateCylinderToZ(c));
      for (double z : {-shape.length / 2, shape.length / 2}) {
        auto s = vtkSmartPointer<vtkSphereSource>::New();
        s->SetRadius(shape.radius);
        s->SetCenter(0, 0, z);
        s->SetThetaResolution(32);
        s->SetPhiResolution(16);
        s->Update();
        append->AddInputData(s->GetOutput());
      }
      append->Update();
      return append->GetOutput();
    }
  }
  return vtkSmartPointer<vtkPolyData>::New();
}

vtkSmartPointer<vtkMatrix4x4> toVtkMatrix(const geometry::Pose& T) {
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  const Eigen::Matrix4d M = T.matrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m->SetElement(r, c, M(r, c));
  return m;
}

}  // namespace weldcell::widgets
