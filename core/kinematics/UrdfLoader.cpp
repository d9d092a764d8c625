#include "kinematics/UrdfLoader.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <string_view>

#include "common/Diagnostics.hpp"
#include "common/InputFile.hpp"
#include "geometry/MeshIO.hpp"
#include "kinematics/OpwKinematics.hpp"
#include "kinematics/RobotDescription.hpp"
#include "kinematics/detail/UrdfJointGraph.hpp"

namespace weldcell::kinematics {
namespace fs = std::filesystem;

namespace {

/// Collects urdfdom's console_bridge messages instead of letting them reach stderr.
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
  }
  std::vector<std::string> messages;
};

std::mutex& parseMutex() {
  static std::mutex m;
  return m;
}

Pose toPose(const urdf::Pose& p) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return T;
}

/// Origins with NaN, Inf or absurd values are refused (urdfdom accepts what strtod accepts).
Status sanePose(const urdf::Pose& p, const std::string& what) {
  const double v[] = {p.position.x, p.position.y, p.position.z, p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w};
  for (double x : v)
    if (!saneNumber(x)) return Error::parse(what + " has a value that is not finite or absurd (" + std::to_string(x) + ")");
  return Status::success();
}

/// Rough element nesting depth: TinyXML parses recursively, so very deep files would exhaust the stack.
std::size_t nestingDepth(const std::string& text) {
  std::size_t depth = 0, worst = 0;
  for (std::size_t i = 0; i + 1 < text.size(); ++i) {
    if (text[i] != '<') continue;
    const char c = text[i + 1];
    if (c == '/') {
      if (depth > 0) --depth;
    } else if (c != '!' && c != '?') {
      const auto close = text.find('>', i);
      if (close == std::string::npos) break;
      if (text[close - 1] != '/') worst = std::max(worst, ++depth);
      i = close;
    }
  }
  return worst;
}

std::string join(const std::vector<std::string>& items, const std::string& sep = ", ") {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : sep) + i;
  return s;
}

struct Depth {
  int movable = 0;
  int joints = 0;
  auto operator<=>(const Depth&) const = default;
};

void collectLeaves(const urdf::LinkConstSharedPtr& link, Depth d, std::vector<std::pair<Depth, std::string>>& leaves) {
  if (link->child_links.empty()) {
    leaves.emplace_back(d, link->name);
    return;
  }
  for (const auto& child : link->child_links) {
    Depth cd = d;
    cd.joints++;
    const int t = child->parent_joint ? child->parent_joint->type : urdf::Joint::FIXED;
    if (t != urdf::Joint::FIXED) cd.movable++;
    collectLeaves(child, cd, leaves);
  }
}

class Loader {
 public:
  Loader(const UrdfLoadOptions& options, std::string source, fs::path dir)
      : opt_(options), source_(std::move(source)), dir_(std::move(dir)) {}

  Result<RobotModel> load(const urdf::ModelInterface& urdf) {
    RobotModel m;
    m.name = urdf.getName();
    auto root = urdf.getRoot();
    if (!root) return fail(Error::parse("the URDF has no root link"));
    const std::string baseName = opt_.baseLink.empty() ? root->name : opt_.baseLink;
    auto base = urdf.getLink(baseName);
    if (!base) return fail(Error::notFound("base link '" + baseName + "' not found (links: " + linkNames(urdf) + ")"));

    std::string tipName = opt_.tipLink;
    if (tipName.empty()) {
      std::vector<std::pair<Depth, std::string>> leaves;
      collectLeaves(base, {}, leaves);
      std::sort(leaves.begin(), leaves.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
      if (leaves.size() > 1 && leaves[0].first == leaves[1].first)
        return fail(Error::invalid("the tip link is ambiguous: leaves '" + leaves[0].second + "' and '" +
                                   leaves[1].second + "' end chains of equal length; name the tip link"));
      tipName = leaves[0].second;
    }
    auto tip = urdf.getLink(tipName);
    if (!tip) return fail(Error::notFound("tip link '" + tipName + "' not found (links: " + linkNames(urdf) + ")"));

    // walk up from the tip to the base
    std::vector<urdf::LinkConstSharedPtr> chain{tip};
    while (chain.back()->name != baseName) {
      auto parent = chain.back()->getParent();
      if (!parent)
        return fail(Error::notFound("no chain from base link '" + baseName + "' to tip link '" + tipName + "': '" +
                                    tipName + "' is not below '" + baseName + "'"));
      chain.push_back(parent);
    }
    std::reverse(chain.begin(), chain.end());

    std::map<std::string, int> index;
    for (const auto& l : chain) {
      index[l->name] = static_cast<int>(m.links.size());
      m.links.push_back(Link{l->name, {}, {}});
    }
    for (std::size_t k = 1; k < chain.size(); ++k) {
      auto j = convertJoint(*chain[k]->parent_joint, static_cast<int>(k) - 1, static_cast<int>(k));
      if (!j) return fail(j.error());
      if (j->movable()) m.activeJoints.push_back(static_cast<int>(m.joints.size()));
      m.joints.push_back(std::move(*j));
    }
    m.tipLink = static_cast<int>(chain.size()) - 1;

    // extras: links rigidly attached (fixed joints) to chain links, breadth first
    for (std::size_t i = 0; i < m.links.size(); ++i) {
      auto l = urdf.getLink(m.links[i].name);
      for (const auto& cj : l->child_joints) {
        if (index.count(cj->child_link_name)) continue;
        if (cj->type != urdf::Joint::FIXED) {
          diagnostics::info("urdf", source_ + ": link '" + cj->child_link_name + "' (joint '" + cj->name +
                                        "') is off the chain and not fixed: left out");
          continue;
        }
        auto j = convertJoint(*cj, static_cast<int>(i), static_cast<int>(m.links.size()));
        if (!j) return fail(j.error());
        index[cj->child_link_name] = static_cast<int>(m.links.size());
        m.links.push_back(Link{cj->child_link_name, {}, {}});
        m.joints.push_back(std::move(*j));
      }
    }

    for (auto& link : m.links) {
      auto ul = urdf.getLink(link.name);
      for (const auto& v : ul->visual_array) {
        if (!v || !v->geometry) continue;
        if (auto st = sanePose(v->origin, "link '" + link.name + "' visual origin"); !st) return fail(st.error());
        auto s = convertShape(*v->geometry, toPose(v->origin), link.name, "visual");
        if (!s) return fail(s.error());
        if (v->material) s->rgba = {v->material->color.r, v->material->color.g, v->material->color.b, v->material->color.a};
        link.visuals.push_back(std::move(*s));
      }
      for (const auto& c : ul->collision_array) {
        if (!c || !c->geometry) continue;
        if (auto st = sanePose(c->origin, "link '" + link.name + "' collision origin"); !st) return fail(st.error());
        auto s = convertShape(*c->geometry, toPose(c->origin), link.name, "collision");
        if (!s) return fail(s.error());
        link.collisions.push_back(std::move(*s));
      }
    }
    return m;
  }

 private:
  Error fail(const Error& e) const { return e.withContext(source_); }

  static std::string linkNames(const urdf::ModelInterface& urdf) {
    std::vector<urdf::LinkSharedPtr> links;
    urdf.getLinks(links);
    std::vector<std::string> names;
    for (const auto& l : links) names.push_back(l->name);
    std::sort(names.begin(), names.end());
    return join(names);
  }

  Result<Joint> convertJoint(const urdf::Joint& uj, int parent, int child) const {
    Joint j;
    j.name = uj.name;
    j.parentLink = parent;
    j.childLink = child;
    if (auto st = sanePose(uj.parent_to_joint_origin_transform, "joint '" + uj.name + "' origin"); !st) return st.error();
    j.T_parent_joint = toPose(uj.parent_to_joint_origin_transform);
    if (uj.mimic)
      return Error::unsupported("joint '" + uj.name + "' mimics joint '" + uj.mimic->joint_name +
                                "': mimic joints are not supported in the chain");
    switch (uj.type) {
      case urdf::Joint::REVOLUTE: j.type = Joint::Type::Revolute; break;
      case urdf::Joint::CONTINUOUS: j.type = Joint::Type::Continuous; break;
      case urdf::Joint::PRISMATIC: j.type = Joint::Type::Prismatic; break;
      case urdf::Joint::FIXED: j.type = Joint::Type::Fixed; return j;
      case urdf::Joint::FLOATING: return Error::unsupported("joint '" + uj.name + "' is floating: not a serial-chain joint");
      case urdf::Joint::PLANAR: return Error::unsupported("joint '" + uj.name + "' is planar: not a serial-chain joint");
      default: return Error::unsupported("joint '" + uj.name + "' has an unknown type");
    }
    const Eigen::Vector3d axis(uj.axis.x, uj.axis.y, uj.axis.z);
    if (!(axis.norm() > 1e-12) || !axis.allFinite()) return Error::parse("joint '" + uj.name + "' has a zero axis");
    j.axis = axis.normalized();
    if (uj.limits) {
      const auto& l = *uj.limits;
      const std::initializer_list<std::pair<const char*, double>> values{
          {"lower", l.lower}, {"upper", l.upper}, {"velocity", l.velocity}, {"effort", l.effort}};
      for (const auto& [what, v] : values)
        if (!saneNumber(v, 1e6))
          return Error::parse("joint '" + uj.name + "' limit " + what + " = " + std::to_string(v) +
                              " is not finite or absurd (limit 1e6)");
      if (j.type != Joint::Type::Continuous) {
        j.limits.lower = uj.limits->lower;
        j.limits.upper = uj.limits->upper;
        if (!(j.limits.lower <= j.limits.upper))
          return Error::parse("joint '" + uj.name + "' has lower limit above upper limit");
      }
      if (uj.limits->velocity > 0) j.limits.velocity = uj.limits->velocity;
      j.limits.effort = uj.limits->effort;
    }
    j.limits.acceleration = j.limits.velocity / kDefaultAccelerationTime;
    return j;
  }

  Result<Shape> convertShape(const urdf::Geometry& g, const Pose& origin, const std::string& link,
                             const std::string& what) {
    Shape s;
    s.T_link_shape = origin;
    const std::string shapeWhere = "link '" + link + "' " + what;
    auto size = [&shapeWhere](double v, const char* name) -> Status {
      if (!(v >= 0.0) || !saneNumber(v, 1e4))
        return Error::parse(shapeWhere + " " + name + " = " + std::to_string(v) + " is not finite, negative or absurd (limit 1e4 m)");
      return Status::success();
    };
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(g);
        s.type = Shape::Type::Box;
        s.size = {b.dim.x, b.dim.y, b.dim.z};
        for (double v : {b.dim.x, b.dim.y, b.dim.z})
          if (auto st = size(v, "box size"); !st) return st.error();
        return s;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        s.type = Shape::Type::Cylinder;
        s.radius = c.radius;
        s.length = c.length;
        if (auto st = size(c.radius, "cylinder radius"); !st) return st.error();
        if (auto st = size(c.length, "cylinder length"); !st) return st.error();
        return s;
      }
      case urdf::Geometry::SPHERE: {
        s.type = Shape::Type::Sphere;
        s.radius = static_cast<const urdf::Sphere&>(g).radius;
        if (auto st = size(s.radius, "sphere radius"); !st) return st.error();
        return s;
      }
      case urdf::Geometry::MESH: break;
    }
    const auto& mesh = static_cast<const urdf::Mesh&>(g);
    s.type = Shape::Type::Mesh;
    s.meshScale = {mesh.scale.x, mesh.scale.y, mesh.scale.z};
    for (double v : {mesh.scale.x, mesh.scale.y, mesh.scale.z})
      if (!saneNumber(v, 1e6) || v == 0.0)
        return Error::parse(shapeWhere + " mesh scale " + std::to_string(v) + " is zero, not finite or absurd");
    const std::string where = "link '" + link + "' " + what + " mesh '" + mesh.filename + "'";
    auto path = resolveMeshUri(mesh.filename, dir_, opt_);
    if (!path) {
      if (!opt_.loadMeshes) {
        diagnostics::warning("urdf", source_ + ": " + where + ": " + path.error().message);
        return s;
      }
      return Error{path.error().code, where + ": " + path.error().message};
    }
    s.meshPath = *path;
    if (!opt_.loadMeshes) return s;
    const std::string key = s.meshPath.string() + "|" + std::to_string(s.meshScale.x()) + "," +
                            std::to_string(s.meshScale.y()) + "," + std::to_string(s.meshScale.z());
    if (auto it = cache_.find(key); it != cache_.end()) {
      s.mesh = it->second;
      return s;
    }
    geometry::MeshLoadOptions mo;
    mo.scale = s.meshScale;
    auto loaded = geometry::loadMesh(s.meshPath, mo);
    if (!loaded) return Error{loaded.error().code, where + ": " + loaded.error().message};
    s.mesh = std::make_shared<const geometry::TriangleMesh>(std::move(*loaded));
    cache_[key] = s.mesh;
    return s;
  }

  const UrdfLoadOptions& opt_;
  std::string source_;
  fs::path dir_;
  std::map<std::string, std::shared_ptr<const geometry::TriangleMesh>> cache_;
};

void applyDescription(RobotModel& m, const fs::path& urdfPath) {
  const fs::path p = descriptionPathFor(urdfPath);
  std::error_code ec;
  if (!fs::exists(p, ec)) return;
  auto d = loadRobotDescription(p);
  if (!d) {
    diagnostics::warning("urdf", d.error().message + " (description ignored)");
    return;
  }
  for (auto& j : m.joints)
    if (auto it = d->accelerations.find(j.name); it != d->accelerations.end()) j.limits.acceleration = it->second;
  if (d->opw && !m.opw && m.dof() == 6) {  // not detected from the geometry: take the documented ones
    auto fitted = fitOpwFrames(m, *d->opw);
    if (fitted) m.opw = *fitted;
    else diagnostics::warning("urdf", p.string() + ": " + fitted.error().message);
  }
  if (d->opw && m.opw) {
    const auto& a = *d->opw;
    const auto& b = *m.opw;
    const double diff = std::max({std::abs(a.a1 - b.a1), std::abs(a.a2 - b.a2), std::abs(a.b - b.b), std::abs(a.c1 - b.c1),
                                  std::abs(a.c2 - b.c2), std::abs(a.c3 - b.c3), std::abs(a.c4 - b.c4)});
    if (diff > 1e-6)
      diagnostics::warning("urdf", p.string() + ": the documented OPW parameters differ from the URDF's by " +
                                       std::to_string(diff) + " m; the URDF's are used");
  }
}

/// The offset of the first byte that does not belong to a well-formed UTF-8 sequence, or npos.
/// tinyxml 2.6 skips a multibyte sequence by its lead byte's length, past the end of the text
/// when the file ends inside one (a heap read overflow, found by fuzz_urdf).
std::size_t firstInvalidUtf8(std::string_view t) {
  for (std::size_t i = 0; i < t.size();) {
    const auto c = static_cast<unsigned char>(t[i]);
    const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (n == 0 || (n == 2 && c < 0xC2) || (n == 4 && c > 0xF4) || i + n > t.size()) return i;
    for (std::size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(t[i + k]) >> 6) != 0x2) return i;
    i += n;
  }
  return std::string_view::npos;
}

Result<RobotModel> loadText(const std::string& text, const UrdfLoadOptions& options, const fs::path& dir,
                            const std::string& source) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) return Error::parse(source + ": empty URDF (no XML)");
  if (text.find('\0') != std::string::npos) return Error::parse(source + ": not a URDF (binary data)");
  if (const auto bad = firstInvalidUtf8(text); bad != std::string_view::npos)
    return Error::parse(source + ": not a URDF in UTF-8: byte " + std::to_string(bad) + " starts no UTF-8 character (save it as UTF-8)");
  if (const auto d = nestingDepth(text); d > 200)
    return Error::parse(source + ": malformed URDF: elements nested " + std::to_string(d) + " deep (limit 200)");
  if (auto graph = detail::checkUrdfJointGraph(text, source); !graph) return graph.error();
  urdf::ModelInterfaceSharedPtr urdf;
  std::vector<std::string> messages;
  {
    std::lock_guard lock(parseMutex());
    CaptureHandler capture;
    console_bridge::useOutputHandler(&capture);
    try {
      urdf = urdf::parseURDF(text);
    } catch (const std::exception& e) {
      capture.messages.push_back(e.what());
      urdf.reset();
    } catch (...) {
      capture.messages.push_back("urdfdom failed");
      urdf.reset();
    }
    console_bridge::restorePreviousOutputHandler();
    messages = std::move(capture.messages);
  }
  if (!urdf) {
    std::string detail = messages.empty() ? "urdfdom could not parse it" : join(messages, "; ");
    return Error::parse(source + ": malformed URDF: " + detail);
  }
  Loader loader(options, source, dir);
  auto model = loader.load(*urdf);
  if (!model) return model;
  if (options.detectOpw && model->dof() == 6) {
    auto opw = detectOpwParameters(*model);
    if (opw) model->opw = *opw;
    else diagnostics::debug("urdf", source + ": " + opw.error().message + " (IK falls back to DLS)");
  }
  return model;
}

std::vector<fs::path> envPackagePaths() {
  std::vector<fs::path> out;
  const char* env = std::getenv("ROS_PACKAGE_PATH");
  if (!env) return out;
  std::stringstream ss(env);
  std::string item;
  while (std::getline(ss, item, ':'))
    if (!item.empty()) out.emplace_back(item);
  return out;
}

}  // namespace

Result<fs::path> resolveMeshUri(const std::string& uri, const fs::path& urdfDir, const UrdfLoadOptions& options) {
  std::error_code ec;
  auto existing = [&ec](const fs::path& p) { return fs::is_regular_file(p, ec); };
  const std::string pkg = "package://";
  const std::string file = "file://";
  if (uri.rfind(pkg, 0) == 0) {
    const std::string rest = uri.substr(pkg.size());
    const auto slash = rest.find('/');
    if (slash == std::string::npos || slash == 0) return Error::parse("malformed package URI (package://NAME/path)");
    const std::string name = rest.substr(0, slash);
    const fs::path relative = rest.substr(slash + 1);
    std::vector<fs::path> searched;
    auto dirs = options.packagePaths;
    if (options.useRosPackagePathEnv)
      for (auto& p : envPackagePaths()) dirs.push_back(p);
    for (const auto& d : dirs) {
      const fs::path candidate = d / name / relative;
      if (existing(candidate)) return fs::weakly_canonical(candidate, ec);
      searched.push_back(d);
    }
    for (fs::path d = fs::absolute(urdfDir.empty() ? fs::path(".") : urdfDir, ec); !d.empty(); d = d.parent_path()) {
      if (d.filename() == name && existing(d / relative)) return fs::weakly_canonical(d / relative, ec);
      if (existing(d / name / relative)) return fs::weakly_canonical(d / name / relative, ec);
      if (d == d.parent_path()) break;
    }
    std::vector<std::string> s;
    for (const auto& d : searched) s.push_back(d.string());
    return Error::notFound("package '" + name + "' file '" + relative.string() + "' not found in the package paths [" +
                           join(s) + "] nor in the URDF's folder tree; add --package-path DIR (DIR holding " + name +
                           "/)");
  }
  fs::path p = uri.rfind(file, 0) == 0 ? fs::path(uri.substr(file.size())) : fs::path(uri);
  if (p.is_relative()) p = urdfDir / p;
  if (!existing(p)) return Error::notFound("mesh file '" + p.string() + "' not found");
  return fs::weakly_canonical(p, ec);
}

Result<RobotModel> loadUrdf(const fs::path& path, const UrdfLoadOptions& options) {
  const std::string source = path.string();
  std::error_code ec;
  auto text = readInputFile(path, "URDF", 64u << 20);
  if (!text) return text.error();
  auto model = loadText(*text, options, fs::absolute(path, ec).parent_path(), source);
  if (!model) return model;
  model->sourcePath = fs::absolute(path, ec);
  if (options.readDescription) applyDescription(*model, path);
  return model;
}

Result<RobotModel> loadUrdfFromString(const std::string& urdfText, const UrdfLoadOptions& options, const fs::path& baseDir,
                                      const std::string& sourceName) {
  std::error_code ec;
  return loadText(urdfText, options, baseDir.empty() ? fs::current_path(ec) : baseDir, sourceName);
}

}  // namespace weldcell::kinematics
