#include "geometry/StepReader.hpp"

#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BinTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESData_UndefinedEntity.hxx>
#include <Interface_Check.hxx>
#include <Interface_InterfaceModel.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_Printer.hxx>
#include <Poly_Triangulation.hxx>
#include <STEPControl_Reader.hxx>
#include <StepData_UndefinedEntity.hxx>
#include <StepGeom_Axis2Placement3d.hxx>
#include <StepGeom_CartesianPoint.hxx>
#include <StepGeom_Direction.hxx>
#include <StepGeom_ElementarySurface.hxx>
#include <StepGeom_Curve.hxx>
#include <StepGeom_Line.hxx>
#include <StepGeom_Pcurve.hxx>
#include <StepGeom_SurfaceCurve.hxx>
#include <StepRepr_DefinitionalRepresentation.hxx>
#include <StepGeom_Vector.hxx>
#include <StepShape_ConnectedFaceSet.hxx>
#include <StepShape_EdgeCurve.hxx>
#include <StepShape_EdgeLoop.hxx>
#include <StepShape_FaceBound.hxx>
#include <StepShape_FaceSurface.hxx>
#include <StepShape_Loop.hxx>
#include <StepShape_ManifoldSolidBrep.hxx>
#include <StepShape_OrientedEdge.hxx>
#include <StepShape_VertexPoint.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Face.hxx>
#include <UnitsMethods.hxx>
#include <gp_Cylinder.hxx>

#include <algorithm>
#include <array>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "common/Diagnostics.hpp"
#include "common/InputFile.hpp"
#include "common/IsolatedCall.hpp"
#include "geometry/detail/OcctSession.hpp"
#include "geometry/detail/StepChildAnswer.hpp"
#include "geometry/detail/StepReferences.hpp"

namespace weldcell::geometry {

namespace detail {
namespace {

std::mutex failureMutex;
std::string firstFailure;
/// Messages forwarded per read at most (a hostile file can make OCCT report thousands).
constexpr int kMessagesPerRead = 200;
std::atomic<int> messageBudget{kMessagesPerRead};

/// In a read's child process only (one thread there): where OCCT's messages and its first failure
/// are kept, for the parent. The child takes no lock another thread of the parent may have held at
/// the fork (failureMutex, the diagnostics sink's) and calls no handler of the parent's (the GUI's
/// log dock).
struct ChildMessages {
  std::string firstFailure;
  std::vector<Diagnostic> forwarded;
};
ChildMessages* childMessages = nullptr;

/// OCCT's messages to the diagnostics sink: failures as warnings, alarms and warnings as debug.
class DiagnosticsPrinter : public Message_Printer {
 protected:
  void send(const TCollection_AsciiString& text, const Message_Gravity gravity) const override {
    if (gravity < Message_Warning) return;
    std::string s(text.ToCString());
    const Severity severity = gravity == Message_Fail ? Severity::Warning : Severity::Debug;
    if (childMessages != nullptr) {
      if (gravity == Message_Fail && childMessages->firstFailure.empty()) childMessages->firstFailure = s;
      if (messageBudget.fetch_sub(1) > 0) childMessages->forwarded.push_back({severity, "occt", std::move(s)});
      return;
    }
    if (gravity == Message_Fail) {
      std::lock_guard lock(failureMutex);
      if (firstFailure.empty()) firstFailure = s;
    }
    if (messageBudget.fetch_sub(1) <= 0) return;
    diagnostics::report(severity, "occt", std::move(s));
  }
};

}  // namespace

void silenceOcct() {
  static std::once_flag once;
  std::call_once(once, [] {
    const Handle(Message_Messenger)& messenger = Message::DefaultMessenger();
    messenger->ChangePrinters().Clear();
    messenger->AddPrinter(new DiagnosticsPrinter());
  });
}

std::mutex& occtDataExchangeMutex() {
  static std::mutex m;
  return m;
}

std::string takeOcctFailure() {
  std::string s;
  if (childMessages != nullptr) {
    s.swap(childMessages->firstFailure);
    return s;
  }
  std::lock_guard lock(failureMutex);
  s.swap(firstFailure);
  return s;
}

}  // namespace detail

namespace {

enum class Format { Step, Iges };

std::string lowerExtension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

/// The ISO-10303-21 header, the end marker and the entity references, before OCCT sees the file.
Status checkStepFile(const std::filesystem::path& path, const std::string& name) {
  auto text = readFileFrom(path, 0);
  if (!text) return text.error().withContext(name);
  std::string_view h(*text);
  if (h.substr(0, 3) == "\xEF\xBB\xBF") h.remove_prefix(3);
  while (!h.empty() && isSpace(h.front())) h.remove_prefix(1);
  if (h.substr(0, 13) != "ISO-10303-21;")
    return Error::parse(name + ": not a STEP file (it does not start with ISO-10303-21;)");
  if (h.substr(0, 4096).find("HEADER;") == std::string_view::npos)
    return Error::parse(name + ": not a STEP file (no HEADER; section after ISO-10303-21;)");
  std::string_view t(*text);
  while (!t.empty() && (isSpace(t.back()) || t.back() == '\0')) t.remove_suffix(1);
  constexpr std::string_view kEnd = "END-ISO-10303-21;";
  if (t.size() < kEnd.size() || t.substr(t.size() - kEnd.size()) != kEnd)
    return Error::parse(name + ": truncated or damaged STEP file (it does not end with END-ISO-10303-21;)");
  const std::string_view exchange(h.data(), static_cast<std::size_t>(t.data() + t.size() - h.data()));
  if (const std::string broken = detail::checkStepReferences(exchange); !broken.empty())
    return Error::parse(name + ": damaged STEP file: " + broken);
  return {};
}

/// IGES: 80-column lines, the section letter in column 73: S(tart) first, T(erminate) last.
Status checkIgesFile(const std::filesystem::path& path, const std::string& name, std::uintmax_t size) {
  auto head = readFileHead(path, 160);
  if (!head) return head.error().withContext(name);
  const std::string_view h(*head);
  const auto eol = h.find_first_of("\r\n");
  const std::string_view first = h.substr(0, eol);
  if (first.size() < 73 || (first[72] != 'S' && first[72] != 's'))
    return Error::parse(name + ": not an IGES file (its first line is no start-section line, 'S' in column 73)");
  auto tail = readFileFrom(path, size > 400 ? size - 400 : 0);
  if (!tail) return tail.error().withContext(name);
  std::string_view t(*tail);
  while (!t.empty() && (isSpace(t.back()) || t.back() == '\0')) t.remove_suffix(1);
  const auto lastEol = t.find_last_of("\r\n");
  const std::string_view last = lastEol == std::string_view::npos ? t : t.substr(lastEol + 1);
  if (last.size() < 73 || (last[72] != 'T' && last[72] != 't'))
    return Error::parse(name + ": truncated or damaged IGES file (its last line is no terminate-section line)");
  return {};
}

/// Identical positions share one vertex (the faces' triangulations meet on their edges).
struct VertexWelder {
  struct Hash {
    std::size_t operator()(const std::array<std::uint64_t, 3>& k) const {
      std::size_t h = 1469598103934665603ull;
      for (auto v : k) h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull;
      return h;
    }
  };
  std::unordered_map<std::array<std::uint64_t, 3>, int, Hash> index;

  int add(TriangleMesh& mesh, const Eigen::Vector3d& p) {
    std::array<std::uint64_t, 3> key{};
    for (int i = 0; i < 3; ++i) {
      const double v = p[i] == 0.0 ? 0.0 : p[i];  // -0 and +0 are one position
      std::memcpy(&key[static_cast<std::size_t>(i)], &v, sizeof v);
    }
    const auto [it, inserted] = index.try_emplace(key, static_cast<int>(mesh.vertices.size()));
    if (inserted) mesh.vertices.push_back(p);
    return it->second;
  }
};

Eigen::Vector3d toEigen(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
Eigen::Vector3d toEigen(const gp_Dir& d) { return {d.X(), d.Y(), d.Z()}; }

/// The cylinder of a face, if it is one: axis, radius, extent along the axis, concavity.
std::optional<CylinderFace> cylinderOf(const TopoDS_Face& face, std::size_t part, bool inSolid) {
  BRepAdaptor_Surface surface(face, Standard_True);
  if (surface.GetType() != GeomAbs_Cylinder) return std::nullopt;
  const gp_Cylinder cylinder = surface.Cylinder();
  double u0 = 0, u1 = 0, v0 = 0, v1 = 0;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  if (!std::isfinite(u0) || !std::isfinite(u1) || !std::isfinite(v0) || !std::isfinite(v1)) return std::nullopt;
  CylinderFace f;
  f.axisPoint = toEigen(cylinder.Axis().Location());
  f.axis = toEigen(cylinder.Axis().Direction());
  f.radius = cylinder.Radius();
  f.part = part;
  const double um = 0.5 * (u0 + u1);
  f.from = (toEigen(surface.Value(um, v0)) - f.axisPoint).dot(f.axis);
  f.to = (toEigen(surface.Value(um, v1)) - f.axisPoint).dot(f.axis);
  if (inSolid) {
    gp_Pnt p;
    gp_Vec du, dv;
    surface.D1(um, 0.5 * (v0 + v1), p, du, dv);
    gp_Vec n = du.Crossed(dv);
    if (face.Orientation() == TopAbs_REVERSED) n.Reverse();
    const Eigen::Vector3d q = toEigen(p) - f.axisPoint;
    const Eigen::Vector3d radial = q - q.dot(f.axis) * f.axis;
    f.concave = Eigen::Vector3d(n.X(), n.Y(), n.Z()).dot(radial) < 0.0;
  }
  return f;
}

/// OCCT's translator dereferences what the file's entities reference without checking, so a
/// reference to an entity of the wrong type (left null by the parser, which records a failure)
/// crashes it (found by fuzz_step: a segmentation fault in StepShape_OrientedEdge::EdgeElement).
/// Refuse a file with such failures before the transfer; entities of types OCCT does not know are
/// skipped, not failures.
Status checkLoadedEntities(const XSControl_Reader& reader, const std::string& name) {
  const Handle(Interface_InterfaceModel) model = reader.Model();
  if (model.IsNull()) return Error::parse(name + ": OpenCASCADE read no model from it");
  if (const Handle(Interface_Check)& global = model->GlobalCheck(); !global.IsNull() && global->HasFailed())
    return Error::parse(name + ": damaged: " + global->CFail(1));
  for (int i = 1; i <= model->NbEntities(); ++i) {
    const Handle(Interface_Check)& check = model->Check(i, Standard_True);
    if (check.IsNull() || !check->HasFailed()) continue;
    const Handle(Standard_Transient)& entity = model->Value(i);
    if (entity.IsNull() || entity->IsKind(STANDARD_TYPE(StepData_UndefinedEntity)) ||
        entity->IsKind(STANDARD_TYPE(IGESData_UndefinedEntity)))
      continue;
    const Handle(TCollection_HAsciiString) label = model->StringLabel(entity);
    return Error::parse(name + ": damaged: entity " + (label.IsNull() ? std::to_string(i) : label->ToCString()) + " (" +
                        entity->DynamicType()->Name() + "): " + check->CFail(1));
  }
  return {};
}

bool isPoint3d(const Handle(StepGeom_CartesianPoint)& p) { return !p.IsNull() && p->NbCoordinates() == 3; }

/// What OCCT's STEP translator dereferences unchecked, checked: the B-rep's topology references
/// the right kinds (an oriented edge an edge curve, a vertex a 3D point, ...) and nothing it needs
/// is unset. Parsed entities of acceptable types can still be nonsense here (fuzz_step: a vertex
/// on a 2D point crashed StepToTopoDS_TranslateVertex, a pcurve of a point StepToGeom::MakeCurve2d).
Status checkBrepEntities(const Handle(Interface_InterfaceModel)& model, const std::string& name) {
  for (int i = 1; i <= model->NbEntities(); ++i) {
    const Handle(Standard_Transient)& e = model->Value(i);
    const char* bad = nullptr;
    if (auto v = Handle(StepShape_VertexPoint)::DownCast(e)) {
      if (!isPoint3d(Handle(StepGeom_CartesianPoint)::DownCast(v->VertexGeometry()))) bad = "a vertex not on a 3D point";
    } else if (auto oe = Handle(StepShape_OrientedEdge)::DownCast(e)) {
      if (!Handle(StepShape_EdgeCurve)::DownCast(oe->EdgeElement())) bad = "an oriented edge of no edge curve";
    } else if (auto ec = Handle(StepShape_EdgeCurve)::DownCast(e)) {
      if (!Handle(StepShape_VertexPoint)::DownCast(ec->EdgeStart()) ||
          !Handle(StepShape_VertexPoint)::DownCast(ec->EdgeEnd()) || ec->EdgeGeometry().IsNull())
        bad = "an edge curve without its vertices or curve";
    } else if (auto loop = Handle(StepShape_EdgeLoop)::DownCast(e)) {
      for (int k = 1; k <= loop->NbEdgeList() && bad == nullptr; ++k)
        if (loop->EdgeListValue(k).IsNull()) bad = "an edge loop with an unset edge";
    } else if (auto fb = Handle(StepShape_FaceBound)::DownCast(e)) {
      if (fb->Bound().IsNull()) bad = "a face bound without its loop";
    } else if (auto fs = Handle(StepShape_FaceSurface)::DownCast(e)) {
      if (fs->FaceGeometry().IsNull()) bad = "a face without its surface";
      for (int k = 1; k <= fs->NbBounds() && bad == nullptr; ++k)
        if (fs->BoundsValue(k).IsNull()) bad = "a face with an unset bound";
    } else if (auto cfs = Handle(StepShape_ConnectedFaceSet)::DownCast(e)) {
      for (int k = 1; k <= cfs->NbCfsFaces() && bad == nullptr; ++k)
        if (cfs->CfsFacesValue(k).IsNull()) bad = "a shell with an unset face";
    } else if (auto brep = Handle(StepShape_ManifoldSolidBrep)::DownCast(e)) {
      if (brep->Outer().IsNull()) bad = "a solid without its shell";
    } else if (auto ax = Handle(StepGeom_Axis2Placement3d)::DownCast(e)) {
      if (!isPoint3d(ax->Location())) bad = "a 3D placement not at a 3D point";
    } else if (auto line = Handle(StepGeom_Line)::DownCast(e)) {
      if (line->Pnt().IsNull() || line->Dir().IsNull() || line->Dir()->Orientation().IsNull())  // 2D in pcurves
        bad = "a line without its point or direction";
    } else if (auto pc = Handle(StepGeom_Pcurve)::DownCast(e)) {
      const Handle(StepRepr_DefinitionalRepresentation) rep = pc->ReferenceToCurve();
      if (pc->BasisSurface().IsNull() || rep.IsNull() || rep->NbItems() < 1 ||
          !Handle(StepGeom_Curve)::DownCast(rep->ItemsValue(1)))
        bad = "a curve on a surface (pcurve) without its surface or 2D curve";
    } else if (auto sc = Handle(StepGeom_SurfaceCurve)::DownCast(e)) {
      if (sc->Curve3d().IsNull()) bad = "a surface curve without its 3D curve";
    } else if (auto es = Handle(StepGeom_ElementarySurface)::DownCast(e)) {
      if (es->Position().IsNull()) bad = "a surface without its placement";
    }
    if (bad != nullptr) {
      const Handle(TCollection_HAsciiString) label = model->StringLabel(e);
      return Error::parse(name + ": damaged STEP file: entity " + (label.IsNull() ? std::to_string(i) : label->ToCString()) +
                          " is " + bad);
    }
  }
  return {};
}

struct Part {
  TopoDS_Shape shape;
  const char* kind;
  bool solid;
};

/// What OCCT's translation gives: the shape, in the session length unit.
struct Translation {
  TopoDS_Shape shape;
  double metresPerUnit = 1.0;
};

/// OCCT's parse, the entity checks and the transfer: what may hang or crash on a damaged file
/// (in the child process when the read is isolated; in-process under occtDataExchangeMutex).
Result<Translation> translate(const std::filesystem::path& path, const std::string& name, Format format) {
  std::unique_ptr<XSControl_Reader> reader;
  if (format == Format::Step)
    reader = std::make_unique<STEPControl_Reader>();
  else
    reader = std::make_unique<IGESControl_Reader>();
  // The controller exists now; shapes come out in metres whatever the file's unit.
  Interface_Static::SetCVal("xstep.cascade.unit", "M");
  (void)detail::takeOcctFailure();
  detail::messageBudget = detail::kMessagesPerRead;
  const IFSelect_ReturnStatus status = reader->ReadFile(path.string().c_str());
  if (status != IFSelect_RetDone) {
    const std::string why = detail::takeOcctFailure();
    return Error::parse(name + ": OpenCASCADE could not read it as " + (format == Format::Step ? "STEP" : "IGES") +
                        (why.empty() ? std::string() : ": " + why));
  }
  if (auto loaded = checkLoadedEntities(*reader, name); !loaded) return loaded.error();
  if (format == Format::Step)
    if (auto brep = checkBrepEntities(reader->Model(), name); !brep) return brep.error();
  const int roots = reader->TransferRoots();
  if (roots <= 0 || reader->NbShapes() <= 0) return Error::parse(name + ": no shape in it (nothing to transfer)");
  Translation out;
  out.shape = reader->OneShape();
  if (out.shape.IsNull()) return Error::parse(name + ": no shape in it (nothing transferred)");
  // The transfer converted to the session unit (set to metres above); should anything have
  // changed it since, tessellate() scales to metres.
  out.metresPerUnit = UnitsMethods::GetCasCadeLengthUnit(UnitsMethods_LengthUnit_Millimeter) / 1000.0;
  return out;
}

/// The translated shape in metres, its parts, tessellation, cylinders, tubes and joint (always
/// in this process, under occtDataExchangeMutex).
Result<StepPart> tessellate(Translation translation, const std::string& name, const StepReadOptions& options) {
  TopoDS_Shape shape = std::move(translation.shape);
  const double metresPerUnit = translation.metresPerUnit;
  if (!(metresPerUnit > 0.0) || !std::isfinite(metresPerUnit))
    return Error::failed(name + ": OpenCASCADE's session length unit is not a length");
  if (std::abs(metresPerUnit - 1.0) > 1e-12) {
    gp_Trsf toMetres;
    toMetres.SetScale(gp_Pnt(0, 0, 0), metresPerUnit);
    shape = BRepBuilderAPI_Transform(shape, toMetres, Standard_True).Shape();
  }

  std::vector<Part> parts;
  for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next()) parts.push_back({e.Current(), "solid", true});
  for (TopExp_Explorer e(shape, TopAbs_SHELL, TopAbs_SOLID); e.More(); e.Next()) parts.push_back({e.Current(), "shell", false});
  {
    TopoDS_Compound freeFaces;
    BRep_Builder builder;
    builder.MakeCompound(freeFaces);
    bool any = false;
    for (TopExp_Explorer e(shape, TopAbs_FACE, TopAbs_SHELL); e.More(); e.Next()) {
      builder.Add(freeFaces, e.Current());
      any = true;
    }
    if (any) parts.push_back({freeFaces, "group of free faces", false});
  }
  if (parts.empty()) return Error::parse(name + ": no solid, shell or face in it (only points, curves or nothing)");

  Bnd_Box box;
  BRepBndLib::Add(shape, box);
  if (box.IsVoid()) return Error::parse(name + ": its shapes have no extent");
  double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
  box.Get(x0, y0, z0, x1, y1, z1);
  for (const double v : {x0, y0, z0, x1, y1, z1})
    if (!saneNumber(v))
      return Error::parse(name + ": absurd coordinates (beyond " + std::to_string(static_cast<long long>(kAbsurdMagnitude)) +
                          " m: a unit or corruption error)");
  const double diagonal = std::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0) + (z1 - z0) * (z1 - z0));
  if (diagonal > 1e7 * options.chordTolerance)
    return Error::invalid(name + ": a part of " + std::to_string(diagonal) + " m is too large for a chord tolerance of " +
                          std::to_string(options.chordTolerance) + " m (more than 1e7 times it)");

  BRepMesh_IncrementalMesh mesher(shape, options.chordTolerance, Standard_False, options.angularTolerance, Standard_False);

  StepPart out;
  out.partCount = parts.size();
  VertexWelder welder;
  std::vector<CylinderFace> cylinders;
  std::size_t untessellated = 0;
  std::size_t triangleCount = 0;
  for (std::size_t pi = 0; pi < parts.size(); ++pi) {
    std::size_t faces = 0;
    std::size_t cylindrical = 0;
    for (TopExp_Explorer fe(parts[pi].shape, TopAbs_FACE); fe.More(); fe.Next()) {
      const TopoDS_Face& face = TopoDS::Face(fe.Current());
      ++faces;
      if (auto cyl = cylinderOf(face, pi, parts[pi].solid)) {
        cylinders.push_back(*cyl);
        ++cylindrical;
      }
      TopLoc_Location location;
      const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, location);
      if (tri.IsNull() || tri->NbTriangles() <= 0) {
        ++untessellated;
        continue;
      }
      triangleCount += static_cast<std::size_t>(tri->NbTriangles());
      if (triangleCount > options.maxTriangles)
        return Error::invalid(name + ": more than " + std::to_string(options.maxTriangles) +
                              " triangles at a chord tolerance of " + std::to_string(options.chordTolerance) + " m");
      const gp_Trsf trsf = location.Transformation();
      std::vector<int> index(static_cast<std::size_t>(tri->NbNodes()) + 1, 0);
      for (int i = 1; i <= tri->NbNodes(); ++i) {
        const Eigen::Vector3d p = toEigen(tri->Node(i).Transformed(trsf));
        if (!p.allFinite()) return Error::parse(name + ": a non-finite vertex in the tessellation");
        index[static_cast<std::size_t>(i)] = welder.add(out.mesh, p);
      }
      const bool reversed = face.Orientation() == TopAbs_REVERSED;
      for (int k = 1; k <= tri->NbTriangles(); ++k) {
        int n1 = 0, n2 = 0, n3 = 0;
        tri->Triangle(k).Get(n1, n2, n3);
        if (n1 < 1 || n2 < 1 || n3 < 1 || n1 > tri->NbNodes() || n2 > tri->NbNodes() || n3 > tri->NbNodes()) continue;
        if (reversed) std::swap(n2, n3);
        const Eigen::Vector3i t(index[static_cast<std::size_t>(n1)], index[static_cast<std::size_t>(n2)],
                                index[static_cast<std::size_t>(n3)]);
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
        out.mesh.triangles.push_back(t);
      }
    }
    if (cylindrical == 0)
      out.notes.push_back("part " + std::to_string(pi) + " (a " + parts[pi].kind + " of " + std::to_string(faces) +
                          " faces): no cylindrical face, not a tube: left out of the joint");
  }
  if (untessellated > 0)
    out.notes.push_back(std::to_string(untessellated) + " faces could not be tessellated: not in the mesh");
  if (out.mesh.triangles.empty()) return Error::failed(name + ": nothing could be tessellated (no triangle)");

  out.tubes = groupCylinderFaces(cylinders, options.tubes, &out.notes);
  out.joint = findJoint(out.tubes, TubeSource::Step, options.tubes, &out.notes);
  return out;
}

constexpr double kMaxTimeLimitSeconds = 3600.0;

std::string secondsText(double s) {
  std::array<char, 32> text{};
  const auto end = std::to_chars(text.data(), text.data() + text.size(), s, std::chars_format::general).ptr;
  return std::string(text.data(), end);
}

/// `read()` with OCCT's exceptions (and any other) as the read's error.
template <typename Read>
auto guarded(const std::string& name, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const Standard_Failure& e) {
    const char* what = e.GetMessageString();
    return Error::parse(name + ": OpenCASCADE failed on it (" + e.DynamicType()->Name() +
                        (what != nullptr && *what != '\0' ? std::string(": ") + what : std::string()) + ")");
  } catch (const std::exception& e) {
    return Error::parse(name + ": reading it failed: " + e.what());
  } catch (...) {
    return Error::parse(name + ": reading it failed (an unknown exception)");
  }
}

/// The child's job: translate, then the shape (BinTools) or the error, with OCCT's messages.
std::string translateInChild(const std::filesystem::path& path, const std::string& name, Format format) {
  detail::ChildMessages messages;
  detail::childMessages = &messages;
  detail::StepChildAnswer answer;
  answer.shape = guarded(name, [&]() -> Result<detail::ShapeBytes> {
    auto translation = translate(path, name, format);
    if (!translation) return translation.error();
    std::ostringstream brep(std::ios::binary);
    BinTools::Write(translation->shape, brep, Standard_False, Standard_False, BinTools_FormatVersion_CURRENT);
    if (!brep) return Error::failed(name + ": the translated shape could not be serialised for the reader's parent");
    return detail::ShapeBytes{translation->metresPerUnit, std::move(brep).str()};
  });
  answer.messages = std::move(messages.forwarded);
  return detail::encode(answer);
}

/// The isolated read: OCCT's translation in a child process with a time limit (common/IsolatedCall),
/// the tessellation here. A hang or a crash of OCCT's parser ends the child, not this process, and
/// what a read leaves behind stays in its child: every read starts from this process's state
/// (fuzz_step: after 77 damaged files in one process the 78th spun forever; OCCT's parser reads
/// memory there that it never initialised, so what earlier reads left in the heap matters).
Result<StepPart> readIsolated(const std::filesystem::path& path, const std::string& name, Format format,
                              const StepReadOptions& options) {
  IsolatedCallLimits limits;
  limits.seconds = options.timeLimitSeconds;
  // The binary B-rep is smaller than the STEP text that made it; a margin for IGES and small files.
  limits.maxAnswerBytes = std::max<std::size_t>(64u << 20, options.maxFileBytes > (SIZE_MAX >> 2)
                                                               ? SIZE_MAX
                                                               : 4 * options.maxFileBytes);
  std::optional<IsolatedCall> call;
  {
    // The fork copies OCCT's state while no other read is inside OCCT in this process (an
    // in-process read or another isolated read's tessellation, both under this mutex). The child
    // runs without it: two isolated reads may translate at once, each in its own process.
    std::lock_guard lock(detail::occtDataExchangeMutex());
    call.emplace([&]() -> Result<std::string> { return translateInChild(path, name, format); }, limits);
  }
  const IsolatedOutcome outcome = call->wait();
  const std::string stopped = "; the read was stopped";
  switch (outcome.ending) {
    case IsolatedEnding::Answered: break;
    case IsolatedEnding::TimedOut:
      return Error::failed(name + ": OpenCASCADE did not finish reading it within " + secondsText(limits.seconds) +
                           " s (a damaged file?)" + stopped);
    case IsolatedEnding::Crashed: {
      const char* signal = ::strsignal(outcome.signal);
      return Error::parse(name + ": OpenCASCADE crashed reading it (" +
                          (signal != nullptr ? std::string(signal) : "signal " + std::to_string(outcome.signal)) + ")" +
                          stopped);
    }
    case IsolatedEnding::AnswerTooLarge:
      return Error::unsupported(name + ": the shape OpenCASCADE read is larger than " +
                                std::to_string(limits.maxAnswerBytes) + " bytes" + stopped);
    case IsolatedEnding::NoAnswer:
      return Error::failed(name + ": OpenCASCADE's read of it " + outcome.answer.error().message);
    case IsolatedEnding::NotStarted:
      return Error{outcome.answer.error().code,
                   name + ": the read's process could not be started (" + outcome.answer.error().message + ")"};
  }
  if (!outcome.answer.ok()) return outcome.answer.error().withContext(name);
  auto answer = detail::decode(outcome.answer.value());
  if (!answer) return Error::failed(name + ": the answer of the read's process is damaged");
  for (Diagnostic& d : answer->messages) diagnostics::report(d.severity, d.source, std::move(d.message));
  if (!answer->shape) return answer->shape.error();

  std::lock_guard lock(detail::occtDataExchangeMutex());
  detail::messageBudget = std::max(0, detail::kMessagesPerRead - static_cast<int>(answer->messages.size()));
  return guarded(name, [&]() -> Result<StepPart> {
    Translation translation;
    translation.metresPerUnit = answer->shape->metresPerUnit;
    std::istringstream brep(std::move(answer->shape->brep), std::ios::binary);
    BinTools::Read(translation.shape, brep);
    if (translation.shape.IsNull())
      return Error::failed(name + ": the shape of the read's process could not be read back");
    return tessellate(std::move(translation), name, options);
  });
}

}  // namespace

const std::vector<std::string>& supportedStepExtensions() {
  static const std::vector<std::string> e{".step", ".stp", ".igs", ".iges"};
  return e;
}

bool isStepPath(const std::filesystem::path& path) {
  const auto& e = supportedStepExtensions();
  return std::find(e.begin(), e.end(), lowerExtension(path)) != e.end();
}

Result<StepPart> readStep(const std::filesystem::path& path, const StepReadOptions& options) {
  const std::string name = path.string();
  if (!(options.chordTolerance >= 1e-6 && options.chordTolerance <= 1.0))
    return Error::invalid(name + ": chordTolerance " + std::to_string(options.chordTolerance) + " m outside [1e-6, 1]");
  if (!(options.angularTolerance >= 0.01 && options.angularTolerance <= 1.0))
    return Error::invalid(name + ": angularTolerance " + std::to_string(options.angularTolerance) + " rad outside [0.01, 1]");
  if (!(options.timeLimitSeconds > 0.0 && options.timeLimitSeconds <= kMaxTimeLimitSeconds))
    return Error::invalid(name + ": timeLimitSeconds " + secondsText(options.timeLimitSeconds) + " s outside (0, " +
                          secondsText(kMaxTimeLimitSeconds) + "]");
  const std::string ext = lowerExtension(path);
  const Format format = (ext == ".igs" || ext == ".iges") ? Format::Iges : Format::Step;
  const char* kind = format == Format::Step ? "STEP" : "IGES";
  if (format == Format::Iges && !options.readIges)
    return Error::unsupported(name + ": IGES files are not read (OpenCASCADE 7.6's IGES parser crashes on damaged "
                              "files); export the part as STEP");
  auto size = checkInputFile(path, kind, options.maxFileBytes);
  if (!size) return size.error();
  if (auto ok = format == Format::Step ? checkStepFile(path, name) : checkIgesFile(path, name, *size); !ok)
    return ok.error();

  detail::silenceOcct();  // before a fork: the child inherits the printer
  if (!options.isolate) {
    std::lock_guard lock(detail::occtDataExchangeMutex());
    return guarded(name, [&]() -> Result<StepPart> {
      auto translation = translate(path, name, format);
      if (!translation) return translation.error();
      return tessellate(std::move(translation).value(), name, options);
    });
  }
  return readIsolated(path, name, format, options);
}

}  // namespace weldcell::geometry
