#include "StepTestFiles.hpp"

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRep_Builder.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Controller.hxx>
#include <STEPControl_Writer.hxx>
#include <Standard_Failure.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shape.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Trsf.hxx>

#include "geometry/detail/OcctSession.hpp"

namespace weldcell::test::step_files {
namespace {

gp_Pnt toGp(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }
gp_Dir toGpDir(const Eigen::Vector3d& d) { return {d.x(), d.y(), d.z()}; }

TopoDS_Shape cylinder(const Eigen::Vector3d& base, const Eigen::Vector3d& axis, double r, double length) {
  return BRepPrimAPI_MakeCylinder(gp_Ax2(toGp(base), toGpDir(axis)), r, length).Shape();
}

/// The tube as a solid: its cylinder less its bore (a little longer, so no face is shared).
TopoDS_Shape tubeSolid(const Tube& t, const Eigen::Vector3d& base, const Eigen::Vector3d& axis) {
  TopoDS_Shape s = cylinder(base, axis, t.radius, t.length);
  if (t.boreRadius > 0) {
    const double e = 0.01 * t.length;
    s = BRepAlgoAPI_Cut(s, cylinder(base - e * axis, axis, t.boreRadius, t.length + 2 * e)).Shape();
  }
  return s;
}

TopoDS_Shape fused(const JointFile& file) {
  const Tube& chord = file.tubes.front();
  TopoDS_Shape joint = tubeSolid(chord, chord.base, chord.axis);
  const TopoDS_Shape chordOuter = cylinder(chord.base, chord.axis, chord.radius, chord.length);
  for (std::size_t i = 1; i < file.tubes.size(); ++i) {
    const Tube& b = file.tubes[i];
    const TopoDS_Shape brace = BRepAlgoAPI_Cut(tubeSolid(b, b.base, b.axis), chordOuter).Shape();
    joint = BRepAlgoAPI_Fuse(joint, brace).Shape();
  }
  return joint;
}

TopoDS_Shape box(const JointFile& file) {
  const Tube& chord = file.tubes.front();
  const Eigen::Vector3d corner = chord.base + Eigen::Vector3d(0.0, 3.0 * chord.radius, -chord.radius);
  return BRepPrimAPI_MakeBox(toGp(corner), 0.3, 0.2, 0.1).Shape();
}

TopoDS_Shape shapeOf(const JointFile& file) {
  BRep_Builder builder;
  TopoDS_Compound all;
  builder.MakeCompound(all);
  if (file.layout == Layout::Fused) {
    builder.Add(all, fused(file));
  } else if (file.layout == Layout::Compound) {
    for (const Tube& t : file.tubes) builder.Add(all, tubeSolid(t, t.base, t.axis));
  } else {
    // One shape per distinct tube size, placed by a location for every instance.
    std::vector<std::pair<const Tube*, TopoDS_Shape>> prototypes;
    for (const Tube& t : file.tubes) {
      const TopoDS_Shape* proto = nullptr;
      for (const auto& [pt, shape] : prototypes)
        if (pt->radius == t.radius && pt->length == t.length && pt->boreRadius == t.boreRadius) proto = &shape;
      if (proto == nullptr) {
        prototypes.emplace_back(&t, tubeSolid(t, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()));
        proto = &prototypes.back().second;
      }
      gp_Trsf place;
      place.SetDisplacement(gp_Ax3(gp::XOY()), gp_Ax3(toGp(t.base), toGpDir(t.axis)));
      builder.Add(all, proto->Located(TopLoc_Location(place)));
    }
  }
  if (file.box) builder.Add(all, box(file));
  return all;
}

}  // namespace

std::vector<Tube> jointTubes(const geometry::TubularJointParameters& params, bool bores) {
  std::vector<Tube> tubes;
  const double R = 0.5 * params.chordOuterDiameter;
  tubes.push_back({Eigen::Vector3d(-0.5 * params.chordLength, 0, 0), Eigen::Vector3d::UnitX(), R, params.chordLength,
                   bores ? R - params.chordWallThickness : 0.0});
  const auto braces = geometry::resolveBraces(params);
  if (!braces) return tubes;
  for (const auto& b : *braces)
    tubes.push_back({b.origin, b.d, b.outerRadius, b.length, bores ? b.innerRadius : 0.0});
  return tubes;
}

std::string write(const std::filesystem::path& path, const JointFile& file) {
  if (file.tubes.empty()) return "no tube";
  geometry::detail::silenceOcct();
  std::lock_guard lock(geometry::detail::occtDataExchangeMutex());
  try {
    const TopoDS_Shape shape = shapeOf(file);
    if (file.iges) {
      IGESControl_Controller::Init();
      // OCCT 7.6's IGES writer takes the shape in millimetres whatever xstep.cascade.unit says
      // (found by this test: a metre shape came out 1000 times too small).
      gp_Trsf toMillimetres;
      toMillimetres.SetScale(gp_Pnt(0, 0, 0), 1000.0);
      const TopoDS_Shape mm = BRepBuilderAPI_Transform(shape, toMillimetres, Standard_True).Shape();
      IGESControl_Writer writer(file.unit.c_str(), 1);
      if (!writer.AddShape(mm)) return "IGES: AddShape failed";
      writer.ComputeModel();
      return writer.Write(path.string().c_str()) ? "" : "IGES: Write failed";
    }
    STEPControl_Controller::Init();
    Interface_Static::SetCVal("xstep.cascade.unit", "M");
    Interface_Static::SetCVal("write.step.unit", file.unit.c_str());
    Interface_Static::SetCVal("write.step.schema", file.schema.c_str());
    Interface_Static::SetIVal("write.step.assembly", file.layout == Layout::Assembly ? 1 : 0);
    STEPControl_Writer writer;
    if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone) return "STEP: Transfer failed";
    return writer.Write(path.string().c_str()) == IFSelect_RetDone ? "" : "STEP: Write failed";
  } catch (const Standard_Failure& e) {
    return std::string("OCCT: ") + e.GetMessageString();
  }
}

}  // namespace weldcell::test::step_files
