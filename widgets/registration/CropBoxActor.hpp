#pragma once
/// @file
/// @brief The registration crop box in the 3D view: its twelve edges in the work frame, and a
/// translucent fill so it reads as a volume.

#include <vtkSmartPointer.h>

#include "perception/Preprocess.hpp"

class vtkActor;
class vtkRenderer;

namespace weldcell::widgets {

class CropBoxActor {
 public:
  explicit CropBoxActor(vtkRenderer* renderer);
  ~CropBoxActor();
  CropBoxActor(const CropBoxActor&) = delete;
  CropBoxActor& operator=(const CropBoxActor&) = delete;
  void setBox(const perception::CropBox& crop);
  void setVisible(bool visible);
  [[nodiscard]] bool isVisible() const;

 private:
  vtkRenderer* renderer_;
  vtkSmartPointer<vtkActor> edges_;
  vtkSmartPointer<vtkActor> fill_;
};

}  // namespace weldcell::widgets
