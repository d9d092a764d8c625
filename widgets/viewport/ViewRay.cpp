#include "widgets/viewport/ViewRay.hpp"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <cmath>

#include "common/Units.hpp"

namespace weldcell::widgets {

ViewRay viewRayAt(vtkRenderer* renderer, int x, int y) {
  double p[2][4];
  for (int k = 0; k < 2; ++k) {
    renderer->SetDisplayPoint(x, y, k);
    renderer->DisplayToWorld();
    renderer->GetWorldPoint(p[k]);
    for (int c = 0; c < 3; ++c) p[k][c] /= p[k][3];
  }
  const Eigen::Vector3d a(p[0][0], p[0][1], p[0][2]);
  const Eigen::Vector3d b(p[1][0], p[1][1], p[1][2]);
  return {a, (b - a).normalized()};
}

Eigen::Vector3d worldToDisplay(vtkRenderer* renderer, const Eigen::Vector3d& p) {
  renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
  renderer->WorldToDisplay();
  const double* d = renderer->GetDisplayPoint();
  return {d[0], d[1], d[2]};
}

double halfViewHeightAt(vtkRenderer* renderer, const Eigen::Vector3d& p) {
  vtkCamera* camera = renderer->GetActiveCamera();
  if (camera->GetParallelProjection()) return camera->GetParallelScale();
  const double* eye = camera->GetPosition();
  const double distance = (Eigen::Vector3d(eye[0], eye[1], eye[2]) - p).norm();
  return distance * std::tan(0.5 * units::degToRad(camera->GetViewAngle()));
}

double lineParameterNearest(const ViewRay& ray, const Eigen::Vector3d& o, const Eigen::Vector3d& axis, double fallback) {
  const Eigen::Vector3d w = o - ray.origin;
  const double b = axis.dot(ray.direction);
  const double denom = 1.0 - b * b;
  if (denom < 1e-9) return fallback;  // looking along the line
  return (b * ray.direction.dot(w) - axis.dot(w)) / denom;
}

}  // namespace weldcell::widgets
