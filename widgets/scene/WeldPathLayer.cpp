#include "widgets/scene/WeldPathLayer.hpp"

#include <vtkActor.h>
#include <vtkAlgorithmOutput.h>
#include <vtkTrivialProducer.h>
#include <vtkCellArray.h>
#include <vtkLineSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <array>
#include <limits>

#include "widgets/weld/WeldJobs.hpp"

namespace weldcell::widgets {
namespace {

using Rgb = std::array<unsigned char, 3>;
constexpr Rgb kWelded{40, 170, 70};
constexpr Rgb kGap{225, 30, 30};

/// The AWS D1.1 tubular zones, one colour each (the legend of the Program dock names them).
Rgb zoneColour(geometry::AwsZone z) {
  switch (z) {
    case geometry::AwsZone::Toe: return {230, 120, 30};
    case geometry::AwsZone::Side: return {50, 130, 220};
    case geometry::AwsZone::Transition: return {160, 80, 200};
    case geometry::AwsZone::Heel: return {40, 170, 170};
  }
  return {128, 128, 128};
}

/// Lines drawn as tubes of `radius` [m]: a world-sized width that reads at any zoom (wide GL
/// lines are one pixel under some drivers).
vtkSmartPointer<vtkActor> tubeActor(vtkAlgorithmOutput* lines, double radius) {
  auto tube = vtkSmartPointer<vtkTubeFilter>::New();
  tube->SetInputConnection(lines);
  tube->SetRadius(radius);
  tube->SetNumberOfSides(10);
  tube->CappingOn();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(tube->GetOutputPort());
  mapper->SetScalarModeToUsePointData();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.35);
  actor->PickableOff();
  return actor;
}

vtkSmartPointer<vtkActor> tubeActor(vtkPolyData* poly, double radius) {
  auto producer = vtkSmartPointer<vtkTrivialProducer>::New();
  producer->SetOutput(poly);
  return tubeActor(producer->GetOutputPort(), radius);
}

/// Drawn this far up the torch axis from where the wire meets the work: the root of the groove
/// lies on both tubes' surfaces, where a line would be hidden by them.
constexpr double kLift = 0.003;  // [m]

/// Where the wire meets the work at a path point (the TCP moved by the stand-off along the torch
/// axis), lifted by kLift back up that axis.
Eigen::Vector3d seamPoint(const project::CellModel& m, const weld::WeldPathPoint& p, double standoff) {
  const Eigen::Vector3d local = p.T_part_tcp.translation() + (standoff - kLift) * p.T_part_tcp.linear().col(2);
  return m.cell.workpiece.T_world_part * local;
}

struct Lines {
  vtkSmartPointer<vtkPoints> points = vtkSmartPointer<vtkPoints>::New();
  vtkSmartPointer<vtkUnsignedCharArray> colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  vtkSmartPointer<vtkCellArray> cells = vtkSmartPointer<vtkCellArray>::New();
  Lines() {
    colours->SetNumberOfComponents(3);
    colours->SetName("colour");
  }
  void add(const std::vector<Eigen::Vector3d>& pts, const std::vector<Rgb>& rgb) {
    if (pts.size() < 2) return;
    cells->InsertNextCell(static_cast<int>(pts.size()));
    for (std::size_t i = 0; i < pts.size(); ++i) {
      cells->InsertCellPoint(points->InsertNextPoint(pts[i].data()));
      colours->InsertNextTypedTuple(rgb[i].data());
    }
  }
  void into(vtkPolyData* poly) const {
    poly->SetPoints(points);
    poly->SetLines(cells);
    poly->GetPointData()->SetScalars(colours);
    poly->Modified();
  }
};

}  // namespace

struct WeldPathLayer::Vtk {
  vtkSmartPointer<vtkPolyData> paths = vtkSmartPointer<vtkPolyData>::New();
  vtkSmartPointer<vtkPolyData> selected = vtkSmartPointer<vtkPolyData>::New();
  vtkSmartPointer<vtkActor> pathsActor, selectedActor, torchActor, tipActor;
  vtkSmartPointer<vtkLineSource> torch = vtkSmartPointer<vtkLineSource>::New();
  vtkSmartPointer<vtkSphereSource> tip = vtkSmartPointer<vtkSphereSource>::New();
  [[nodiscard]] std::array<vtkActor*, 4> actors() const {
    return {pathsActor.Get(), selectedActor.Get(), torchActor.Get(), tipActor.Get()};
  }
};

WeldPathLayer::WeldPathLayer(vtkRenderer* renderer)
    : renderer_(renderer), torchPoint_(Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN())),
      vtk_(std::make_unique<Vtk>()) {
  vtk_->pathsActor = tubeActor(vtk_->paths, 0.002);
  vtk_->selectedActor = tubeActor(vtk_->selected, 0.0035);
  vtk_->torchActor = tubeActor(vtk_->torch->GetOutputPort(), 0.003);
  vtk_->torchActor->GetMapper()->ScalarVisibilityOff();
  vtk_->torchActor->GetProperty()->SetColor(1.0, 0.85, 0.1);
  vtk_->tip->SetRadius(0.006);
  auto tipMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  tipMapper->SetInputConnection(vtk_->tip->GetOutputPort());
  vtk_->tipActor = vtkSmartPointer<vtkActor>::New();
  vtk_->tipActor->SetMapper(tipMapper);
  vtk_->tipActor->GetProperty()->SetColor(1.0, 0.85, 0.1);
  vtk_->tipActor->PickableOff();
  for (vtkActor* a : vtk_->actors()) {
    a->SetVisibility(false);
    renderer_->AddActor(a);
  }
}

WeldPathLayer::~WeldPathLayer() {
  for (vtkActor* a : vtk_->actors()) renderer_->RemoveActor(a);
}

void WeldPathLayer::setPreview(std::shared_ptr<const WeldPreview> preview) {
  preview_ = std::move(preview);
  rebuild();
}

void WeldPathLayer::setColouring(Colouring c) {
  colouring_ = c;
  rebuild();
}

void WeldPathLayer::setSelectedSection(const std::string& id) {
  selected_ = id;
  rebuild();
}

void WeldPathLayer::rebuild() {
  Lines all, sel;
  if (preview_ && preview_->model) {
    const auto& m = *preview_->model;
    for (const auto& w : preview_->welds) {
      const double standoff = m.cell.workpiece.procedureFor(w.id).standoff;
      const auto& pts = w.path.points;
      const int n = static_cast<int>(pts.size());
      // runs: each welded piece, each gap; a break between them is where the arc goes off
      struct Run {
        int first, last;
        bool welded;
      };
      std::vector<Run> runs;
      for (const auto& p : w.solution.pieces) runs.push_back({p.first, p.last, true});
      for (const auto& g : w.solution.gaps) runs.push_back({g.first, g.last, false});
      if (runs.empty() && n >= 2) runs.push_back({0, n - 1, false});
      for (const auto& r : runs) {
        std::vector<Eigen::Vector3d> xyz;
        std::vector<Rgb> rgb;
        // a one-point gap is drawn to its neighbours so that it shows
        const int a = r.first == r.last && !r.welded ? std::max(0, r.first - 1) : r.first;
        const int b = r.first == r.last && !r.welded ? std::min(n - 1, r.last + 1) : r.last;
        for (int i = a; i <= b && i < n; ++i) {
          const auto& p = pts[static_cast<std::size_t>(i)];
          xyz.push_back(seamPoint(m, p, standoff));
          rgb.push_back(!r.welded ? kGap : colouring_ == Colouring::Zone ? zoneColour(p.station.zone) : kWelded);
        }
        all.add(xyz, rgb);
        if (w.id == selected_) sel.add(xyz, rgb);
      }
    }
  }
  all.into(vtk_->paths);
  sel.into(vtk_->selected);
  setVisible(visible_);
}

void WeldPathLayer::setTorch(const std::string& id, int pass, int point) {
  torchPoint_ = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  const project::SectionWeld* w = preview_ ? preview_->find(id, pass) : nullptr;
  if (w != nullptr && point >= 0 && point < static_cast<int>(w->path.points.size())) {
    const auto& m = *preview_->model;
    const auto& p = w->path.points[static_cast<std::size_t>(point)];
    const double standoff = m.cell.workpiece.procedureFor(id).standoff;
    torchPoint_ = seamPoint(m, p, standoff);
    const Eigen::Vector3d axis = m.cell.workpiece.T_world_part.linear() * p.T_part_tcp.linear().col(2);
    const Eigen::Vector3d back = torchPoint_ - 0.12 * axis;  // the torch neck, 120 mm up its axis
    vtk_->torch->SetPoint1(torchPoint_.data());
    vtk_->torch->SetPoint2(back.data());
    vtk_->tip->SetCenter(torchPoint_.data());
  }
  setVisible(visible_);
}

void WeldPathLayer::setVisible(bool visible) {
  visible_ = visible;
  vtk_->pathsActor->SetVisibility(visible && vtk_->paths->GetNumberOfPoints() > 0);
  vtk_->selectedActor->SetVisibility(visible && vtk_->selected->GetNumberOfPoints() > 0);
  const bool torch = visible && !torchPoint_.hasNaN();
  vtk_->torchActor->SetVisibility(torch);
  vtk_->tipActor->SetVisibility(torch);
}

int WeldPathLayer::lineCount() const { return static_cast<int>(vtk_->paths->GetNumberOfLines()); }

int WeldPathLayer::pointCount() const { return static_cast<int>(vtk_->paths->GetNumberOfPoints()); }

std::array<unsigned char, 3> WeldPathLayer::pointColour(int i) const {
  Rgb c{0, 0, 0};
  auto* colours = vtkUnsignedCharArray::SafeDownCast(vtk_->paths->GetPointData()->GetScalars());
  if (colours != nullptr && i >= 0 && i < colours->GetNumberOfTuples()) colours->GetTypedTuple(i, c.data());
  return c;
}

}  // namespace weldcell::widgets
