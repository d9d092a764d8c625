// WeldCell's COLLADA reader, part two: the document, its unit and the scene's node tree, each
// instanced geometry placed by its node's transforms.
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <unordered_map>

#include "common/DecimalNumber.hpp"
#include "geometry/detail/ColladaGeometry.hpp"

namespace weldcell::geometry::detail {
namespace ColladaReader {

using tinyxml2::XMLElement;

/// More tags (opening, closing or empty ones) than this are refused before the document is
/// parsed: tinyxml2's DOM costs some hundred bytes per element, and a robot's mesh holds its data
/// in arrays, not elements (the ROS-Industrial meshes have 50 to 230 elements).
constexpr std::size_t kMaxElements = 2'000'000;
/// More attributes in one tag are refused before parsing: tinyxml2 checks each new attribute
/// against the tag's earlier ones (quadratic in a tag's attributes).
constexpr std::size_t kMaxAttributes = 256;
/// ... and more attributes in all (each some ten times its text in tinyxml2's DOM).
constexpr std::size_t kMaxTotalAttributes = 4'000'000;
/// Instances visited while walking the scene (nodes instanced from nodes instanced ... can
/// multiply without bound), how deep, and the child elements looked at on the way.
constexpr std::size_t kMaxNodeVisits = 1'000'000;
constexpr int kMaxNodeDepth = 64;
constexpr std::size_t kMaxWalkSteps = 20'000'000;
/// Triangles placed: at most kInstancedCopies times the geometries' plus kInstancedTrianglesFree.
constexpr std::uint64_t kInstancedCopies = 16;
constexpr std::uint64_t kInstancedTrianglesFree = 1'000'000;

/// Before tinyxml2 sees the text: no control character XML 1.0 forbids (tinyxml2 does not
/// check), at most kMaxElements tags, kMaxAttributes attributes in a tag and kMaxTotalAttributes
/// in all. Comments, CDATA sections, declarations, processing instructions and quoted attribute
/// values are skipped as tinyxml2 reads them.
/// The line of byte `offset` (1-based), for an error.
std::size_t lineOf(std::string_view b, std::size_t offset) {
  return 1 + static_cast<std::size_t>(std::count(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(std::min(offset, b.size())), '\n'));
}

Status scanMarkup(const std::string& name, std::string_view b) {
  for (std::size_t i = 0; i < b.size(); ++i) {
    const auto c = static_cast<unsigned char>(b[i]);
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') {
      static const char* hex = "0123456789abcdef";
      return Error::parse(name + ": malformed COLLADA: not well-formed XML (a control character): line " +
                          std::to_string(lineOf(b, i)) + ": byte 0x" + hex[c >> 4] + hex[c & 15] + " at offset " +
                          std::to_string(i));
    }
  }
  std::size_t tags = 0, attributes = 0;
  for (std::size_t i = b.find('<'); i < b.size(); i = b.find('<', i)) {
    if (++tags > kMaxElements)
      return Error::invalid(name + ": COLLADA with more than " + std::to_string(kMaxElements) + " XML tags, over the limit");
    // what tinyxml2 reads to its end without attributes: comments, CDATA, declarations (<!...>),
    // processing instructions, closing tags
    const std::pair<const char*, const char*> skipped[] = {
        {"<!--", "-->"}, {"<![CDATA[", "]]>"}, {"<?", "?>"}, {"<!", ">"}, {"</", ">"}};
    bool skip = false;
    for (const auto& [open, close] : skipped)
      if (b.compare(i, std::strlen(open), open) == 0) {
        const auto end = b.find(close, i + std::strlen(open));
        i = end == std::string_view::npos ? b.size() : end + std::strlen(close);  // unterminated: tinyxml2 reports it
        skip = true;
        break;
      }
    if (skip) continue;
    // an element's tag: its attributes are the '=' outside quoted values; a value is quoted
    // only where an attribute's '=' (and white space) came before, as tinyxml2 reads it
    const std::size_t start = i;
    std::size_t inTag = 0;
    bool afterEquals = false;
    for (++i; i < b.size(); ++i) {
      const char d = b[i];
      if (afterEquals && (d == '"' || d == '\'')) {
        const auto close = b.find(d, i + 1);
        if (close == std::string_view::npos) return Status::success();  // unterminated: tinyxml2 reports it
        i = close;
        afterEquals = false;
      } else if (d == '>' || d == '<') {
        break;
      } else if (d == '=') {
        afterEquals = true;
        ++attributes;
        if (++inTag > kMaxAttributes) {
          const auto nameEnd = b.find_first_of(" \t\r\n/>", start + 1);
          return Error::invalid(name + ": malformed COLLADA: line " + std::to_string(lineOf(b, start)) + ": <" +
                                printable(b.substr(start + 1, nameEnd - start - 1), 40) + "> has more than " +
                                std::to_string(kMaxAttributes) + " attributes");
        }
      } else if (d != ' ' && d != '\t' && d != '\n' && d != '\r') {
        afterEquals = false;
      }
    }
    if (attributes > kMaxTotalAttributes)
      return Error::invalid(name + ": COLLADA with more than " + std::to_string(kMaxTotalAttributes) +
                            " XML attributes, over the limit");
  }
  return Status::success();
}

bool named(const XMLElement* e, const char* tag) { return std::strcmp(e->Name(), tag) == 0; }

void collectIds(const XMLElement* e, ColladaFile& file) {
  // iterative: the DOM is at most tinyxml2's 100 levels deep, but a stack costs nothing
  std::vector<const XMLElement*> pending{e};  // depth first, children in document order
  while (!pending.empty()) {
    const XMLElement* x = pending.back();
    pending.pop_back();
    if (const char* id = x->Attribute("id")) file.ids.emplace_back(std::string_view(id), x);
    for (const XMLElement* c = x->LastChildElement(); c != nullptr; c = c->PreviousSiblingElement()) pending.push_back(c);
  }
  // sorted by id, the first in document order kept of an id repeated
  std::stable_sort(file.ids.begin(), file.ids.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  file.ids.erase(std::unique(file.ids.begin(), file.ids.end(), [](const auto& a, const auto& b) { return a.first == b.first; }),
                 file.ids.end());
}

/// The element's numbers, exactly `n` of them, each finite.
Result<std::vector<double>> exactly(const ColladaFile& file, const XMLElement* e, std::size_t n) {
  auto v = readNumbers(file, e);
  if (!v) return v.error();
  if (v->size() != n)
    return file.malformed(e, "holds " + std::to_string(v->size()) + " values, " + std::to_string(n) + " needed");
  for (const double x : *v)
    if (!std::isfinite(x)) return file.malformed(e, "holds a value that is not finite");
  return v;
}

Result<Eigen::Matrix4d> rowMajor(const ColladaFile& file, const XMLElement* e) {
  auto v = exactly(file, e, 16);
  if (!v) return v.error();
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = (*v)[static_cast<std::size_t>(4 * r + c)];
  return m;
}

/// A node's own transform: its transform elements multiplied in document order.
Result<Eigen::Matrix4d> localTransform(const ColladaFile& file, const XMLElement* node) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (const XMLElement* e = node->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    if (named(e, "matrix")) {
      auto m = rowMajor(file, e);
      if (!m) return m.error();
      M = *m;
    } else if (named(e, "translate") || named(e, "scale")) {
      auto v = exactly(file, e, 3);
      if (!v) return v.error();
      const Eigen::Vector3d d((*v)[0], (*v)[1], (*v)[2]);
      if (named(e, "translate"))
        M.topRightCorner<3, 1>() = d;
      else
        M.topLeftCorner<3, 3>() = d.asDiagonal();
    } else if (named(e, "rotate")) {
      auto v = exactly(file, e, 4);
      if (!v) return v.error();
      const Eigen::Vector3d axis((*v)[0], (*v)[1], (*v)[2]);
      const double degrees = (*v)[3];
      if (degrees != 0.0) {
        if (!(axis.norm() > 1e-12)) return file.malformed(e, "a rotation about no axis (a zero vector)");
        M.topLeftCorner<3, 3>() = Eigen::AngleAxisd(degrees * M_PI / 180.0, axis.normalized()).toRotationMatrix();
      }
    } else if (named(e, "lookat")) {  // eye, interest, up: the node looks from the eye at the interest
      auto v = exactly(file, e, 9);
      if (!v) return v.error();
      const Eigen::Vector3d eye((*v)[0], (*v)[1], (*v)[2]), at((*v)[3], (*v)[4], (*v)[5]), up((*v)[6], (*v)[7], (*v)[8]);
      const Eigen::Vector3d dir = at - eye;
      const Eigen::Vector3d right = dir.cross(up);
      if (!(dir.norm() > 1e-12) || !(right.norm() > 1e-12 * dir.norm() * up.norm()))
        return file.malformed(e, "a look-at whose eye, interest and up do not make a frame");
      const Eigen::Vector3d z = -dir.normalized(), x = right.normalized(), y = z.cross(x);
      M.topLeftCorner<3, 3>() << x, y, z;
      M.topRightCorner<3, 1>() = eye;
    } else if (named(e, "skew")) {
      return file.malformed(e, "skew transforms are not supported");
    } else {
      continue;  // instances, child nodes, <extra>: not transforms
    }
    T = T * M;
  }
  return T;
}

/// Walks the scene, adding every instanced geometry's triangles in the scene's frame.
class SceneWalk {
 public:
  SceneWalk(const ColladaFile& file, const std::map<const XMLElement*, ColladaMesh>& geometries, TriangleMesh& out)
      : file_(file), geometries_(geometries), out_(out) {}

  Status node(const XMLElement* n, const Eigen::Matrix4d& parent, int depth) {
    if (depth > kMaxNodeDepth)
      return file_.malformed(n, "nodes nested or instanced more than " + std::to_string(kMaxNodeDepth) + " deep (a cycle?)");
    if (++visits_ > kMaxNodeVisits)
      return file_.malformed(n, "the scene instances more than " + std::to_string(kMaxNodeVisits) + " nodes");
    auto local = locals_.find(n);
    if (local == locals_.end()) {  // each node's transforms are read once, however often it is instanced
      auto read = localTransform(file_, n);
      if (!read) return read.error();
      local = locals_.emplace(n, *read).first;
    }
    const Eigen::Matrix4d T = parent * local->second;
    for (const XMLElement* c = n->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
      if (++steps_ > kMaxWalkSteps)
        return file_.malformed(n, "the scene takes more than " + std::to_string(kMaxWalkSteps) +
                                      " steps to walk (nodes of many elements instanced many times)");
      Status st = Status::success();
      if (named(c, "node")) {
        st = node(c, T, depth + 1);
      } else if (named(c, "instance_node")) {
        auto target = file_.resolve(c, "url", "node");
        st = target ? node(*target, T, depth + 1) : Status(target.error());
      } else if (named(c, "instance_geometry")) {
        auto target = file_.resolve(c, "url", "geometry");
        st = target ? place(*target, T, c) : Status(target.error());
      } else if (named(c, "instance_controller")) {
        st = controller(c, T);
      }
      if (!st) return st;
    }
    return Status::success();
  }

 private:
  /// A skin is drawn in its bind shape (the joints' pose is not read), a morph as its base.
  Status controller(const XMLElement* instance, const Eigen::Matrix4d& T) {
    auto target = file_.resolve(instance, "url", "controller");
    if (!target) return target.error();
    if (const XMLElement* skin = (*target)->FirstChildElement("skin")) {
      Eigen::Matrix4d bind = Eigen::Matrix4d::Identity();
      if (const XMLElement* b = skin->FirstChildElement("bind_shape_matrix")) {
        auto m = rowMajor(file_, b);
        if (!m) return m.error();
        bind = *m;
      }
      auto geometry = file_.resolve(skin, "source", "geometry");
      if (!geometry) return geometry.error();
      return place(*geometry, T * bind, instance);
    }
    if (const XMLElement* morph = (*target)->FirstChildElement("morph")) {
      auto geometry = file_.resolve(morph, "source", "geometry");
      if (!geometry) return geometry.error();
      return place(*geometry, T, instance);
    }
    return Status::success();
  }

  Status place(const XMLElement* geometry, const Eigen::Matrix4d& T, const XMLElement* instance) {
    const auto it = geometries_.find(geometry);
    if (it == geometries_.end()) return file_.malformed(instance, "names a <geometry> outside <library_geometries>");
    const ColladaMesh& g = it->second;
    if (out_.triangles.size() + g.triangles.size() > file_.options->maxTriangles)
      return file_.malformed(instance, "the scene instances more than " + std::to_string(file_.options->maxTriangles) +
                                           " triangles, over the limit");
    // a tiny file must not instance gigabytes: at most 16 copies of what the geometries hold,
    // a million triangles more for small parts instanced often (bolts on an assembly)
    const std::uint64_t copies = kInstancedTrianglesFree + kInstancedCopies * file_.geometryTriangles;
    if (out_.triangles.size() + g.triangles.size() > copies)
      return file_.malformed(instance, "the scene instances more than " + std::to_string(copies) + " triangles (" +
                                           std::to_string(kInstancedCopies) + " times the geometries' " +
                                           std::to_string(file_.geometryTriangles) + " and " +
                                           std::to_string(kInstancedTrianglesFree) + " more)");
    const int offset = static_cast<int>(out_.vertices.size());
    for (const auto& p : g.positions) out_.vertices.emplace_back((T * p.homogeneous()).head<3>());
    for (const auto& t : g.triangles) out_.triangles.emplace_back(t.array() + offset);
    return Status::success();
  }

  const ColladaFile& file_;
  const std::map<const XMLElement*, ColladaMesh>& geometries_;
  TriangleMesh& out_;
  std::unordered_map<const XMLElement*, Eigen::Matrix4d> locals_;
  std::size_t visits_ = 0;
  std::size_t steps_ = 0;
};

/// The scene the file shows: <scene><instance_visual_scene url>, else its first visual scene.
Result<const XMLElement*> visualScene(const ColladaFile& file, const XMLElement* root) {
  if (const XMLElement* scene = root->FirstChildElement("scene"))
    if (const XMLElement* instance = scene->FirstChildElement("instance_visual_scene"))
      return file.resolve(instance, "url", "visual_scene");
  for (const XMLElement* lib = root->FirstChildElement("library_visual_scenes"); lib != nullptr;
       lib = lib->NextSiblingElement("library_visual_scenes"))
    if (const XMLElement* vs = lib->FirstChildElement("visual_scene")) return vs;
  return Error::parse(file.name + ": malformed COLLADA: no visual scene (nothing placed in it)");
}

/// Metres per unit of the file (<asset><unit meter>), 1 without one.
Result<double> metresPerUnit(const ColladaFile& file, const XMLElement* root) {
  const XMLElement* asset = root->FirstChildElement("asset");
  const XMLElement* unit = asset != nullptr ? asset->FirstChildElement("unit") : nullptr;
  const char* meter = unit != nullptr ? unit->Attribute("meter") : nullptr;
  if (meter == nullptr) return 1.0;
  double m = 0;
  if (!parseDecimal(meter, m) || !(m > 0.0) || !std::isfinite(m) || m > 1e6)
    return file.malformed(unit, std::string("meter=\"") + printable(meter) + "\" is not a length in metres");
  return m;
}

}  // namespace ColladaReader

using namespace ColladaReader;

Result<TriangleMesh> readCollada(const std::string& name, std::string_view bytes, const MeshLoadOptions& options) {
  if (auto st = scanMarkup(name, bytes); !st) return st.error();
  // no entity processing: numbers, ids and references need none, and tinyxml2 9 looks for the
  // end of a character reference to the end of its text (quadratic in a text of many "&#")
  tinyxml2::XMLDocument doc(false, tinyxml2::PRESERVE_WHITESPACE);
  if (doc.Parse(bytes.data(), bytes.size()) != tinyxml2::XML_SUCCESS)
    return Error::parse(name + ": malformed COLLADA: not well-formed XML: line " + std::to_string(doc.ErrorLineNum()) + ": " +
                        printable(doc.ErrorStr() != nullptr ? doc.ErrorStr() : doc.ErrorName(), 160));
  const XMLElement* root = doc.RootElement();
  if (root == nullptr || !named(root, "COLLADA"))
    return Error::parse(name + ": not a COLLADA file (its root element is <" +
                        (root != nullptr ? printable(root->Name(), 40) : std::string()) + ">, not <COLLADA>)");
  ColladaFile file;
  file.name = name;
  file.options = &options;
  collectIds(root, file);
  auto metres = metresPerUnit(file, root);
  if (!metres) return metres.error();
  // every geometry is read, placed or not: a damaged one is a damaged file
  std::map<const XMLElement*, ColladaMesh> geometries;
  for (const XMLElement* lib = root->FirstChildElement("library_geometries"); lib != nullptr;
       lib = lib->NextSiblingElement("library_geometries"))
    for (const XMLElement* g = lib->FirstChildElement("geometry"); g != nullptr; g = g->NextSiblingElement("geometry")) {
      auto mesh = readColladaGeometry(file, g);
      if (!mesh) return mesh.error();
      geometries.emplace(g, std::move(*mesh));
    }
  auto scene = visualScene(file, root);
  if (!scene) return scene.error();
  TriangleMesh out;
  SceneWalk walk(file, geometries, out);
  for (const XMLElement* n = (*scene)->FirstChildElement("node"); n != nullptr; n = n->NextSiblingElement("node"))
    if (auto st = walk.node(n, Eigen::Matrix4d::Identity(), 0); !st) return st.error();
  if (*metres != 1.0)
    for (auto& v : out.vertices) v *= *metres;
  return out;
}

}  // namespace weldcell::geometry::detail
