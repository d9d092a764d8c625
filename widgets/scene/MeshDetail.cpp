#include "widgets/scene/MeshDetail.hpp"

#include <vtkActor.h>
#include <vtkCleanPolyData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkQuadricDecimation.h>

#include <deque>
#include <utility>

namespace weldcell::widgets {

vtkSmartPointer<vtkPolyData> lowDetailMesh(vtkPolyData* full) {
  if (full == nullptr) return nullptr;
  const auto triangles = static_cast<std::size_t>(full->GetNumberOfPolys());
  if (triangles <= kLowDetailTriangles) return nullptr;
  // most recent first; the full meshes are cachedPolyData's, so their identity is stable
  static std::deque<std::pair<vtkSmartPointer<vtkPolyData>, vtkSmartPointer<vtkPolyData>>> cache;
  constexpr std::size_t kKeep = 8;
  for (auto it = cache.begin(); it != cache.end(); ++it)
    if (it->first.Get() == full && it->first->GetMTime() <= it->second->GetMTime()) {
      auto hit = *it;
      cache.erase(it);
      cache.push_front(hit);
      return hit.second;
    }
  auto merge = vtkSmartPointer<vtkCleanPolyData>::New();  // rejoin the normals' split seams
  merge->SetInputData(full);
  merge->PointMergingOn();
  auto decimate = vtkSmartPointer<vtkQuadricDecimation>::New();
  decimate->SetInputConnection(merge->GetOutputPort());
  decimate->SetTargetReduction(1.0 - 0.5 * static_cast<double>(kLowDetailTriangles) / static_cast<double>(triangles));
  decimate->VolumePreservationOn();
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();  // smooth shading as the full mesh
  normals->SetInputConnection(decimate->GetOutputPort());
  normals->SetFeatureAngle(30.0);
  normals->ConsistencyOff();
  normals->Update();
  vtkSmartPointer<vtkPolyData> low = normals->GetOutput();
  cache.push_front({full, low});
  if (cache.size() > kKeep) cache.pop_back();
  return low;
}

struct MeshDetailSwitch::Entry {
  vtkSmartPointer<vtkActor> actor;
  vtkSmartPointer<vtkMapper> full, low;
};

MeshDetailSwitch::MeshDetailSwitch() = default;
MeshDetailSwitch::~MeshDetailSwitch() = default;

std::size_t MeshDetailSwitch::trackedCount() const { return entries_.size(); }

bool MeshDetailSwitch::track(vtkActor* actor) {
  auto* full = actor != nullptr ? vtkPolyDataMapper::SafeDownCast(actor->GetMapper()) : nullptr;
  if (full == nullptr) return false;
  vtkSmartPointer<vtkPolyData> low = lowDetailMesh(vtkPolyData::SafeDownCast(full->GetInput()));
  if (!low) return false;
  auto lowMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  lowMapper->SetInputData(low);
  entries_.push_back({actor, full, lowMapper});
  if (low_) actor->SetMapper(lowMapper);
  return true;
}

void MeshDetailSwitch::setLowDetail(bool low) {
  low_ = low;
  for (auto& e : entries_) e.actor->SetMapper(low ? e.low : e.full);
}

void MeshDetailSwitch::clear() {
  for (auto& e : entries_) e.actor->SetMapper(e.full);
  entries_.clear();
}

}  // namespace weldcell::widgets
