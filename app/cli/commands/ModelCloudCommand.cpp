// weldcell-cli model-cloud: the paper's model cloud of the workpiece (or any mesh) from CAD.
#include <nlohmann/json.hpp>

#include "Command.hpp"
#include "PerceptionCell.hpp"
#include "geometry/MeshIO.hpp"
#include "perception/CloudIO.hpp"

namespace weldcell::cli {
namespace model_cloud_command {  // file-local (named: the CLI is a unity build)

struct Options {
  std::string project, mesh, out;
  int views = 60;
  double voxel = 0.003;
  bool json = false;
};

int run(const Options& o, const Context& ctx) {
  if (o.project.empty() == o.mesh.empty()) return ctx.fail(Error::invalid("model-cloud: give either PROJECT or --mesh MESH"));
  geometry::TriangleMesh mesh;
  std::string source;
  if (!o.project.empty()) {
    auto pc = loadPerceptionCell(o.project);
    if (!pc) return ctx.fail(pc.error());
    mesh = std::move(pc->workpiece);
    source = o.project;
  } else {
    auto m = geometry::loadMesh(o.mesh);
    if (!m) return ctx.fail(m.error());
    mesh = std::move(*m);
    source = o.mesh;
  }
  perception::ModelCloudSettings s;
  s.views = o.views;
  s.voxel = o.voxel;
  auto cloud = perception::makeModelCloud(mesh, s);
  if (!cloud) return ctx.fail(cloud.error().withContext(source));
  if (auto st = perception::saveCloud(o.out, *cloud); !st) return ctx.fail(st.error());
  if (o.json) {
    ctx.out << nlohmann::json{{"source", source}, {"out", o.out}, {"points", cloud->size()}, {"views", o.views},
                              {"voxel", o.voxel}}.dump(2)
            << '\n';
  } else {
    ctx.out << "model cloud of " << source << ": " << cloud->size() << " points (" << o.views << " views, voxel "
            << o.voxel * 1000.0 << " mm) -> " << o.out << '\n';
  }
  return kExitOk;
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto opt = std::make_shared<Options>();
  sub.add_option("PROJECT", opt->project, "Project file (.wcell): the workpiece's mesh");
  sub.add_option("--mesh", opt->mesh, "Mesh file (STL, OBJ, PLY, DAE) instead of a project");
  sub.add_option("--out", opt->out, "Cloud to write (.pcd or .ply)")->required();
  sub.add_option("--views", opt->views, "Virtual cameras: 60 = truncated icosahedron vertices (paper)");
  sub.add_option("--voxel", opt->voxel, "Voxel leaf of the merged cloud [m]");
  sub.add_flag("--json", opt->json, "Print the summary as JSON");
  return [opt](const Context& ctx) { return run(*opt, ctx); };
}

const Registrar registrar{{"model-cloud", "Sample the workpiece's CAD mesh into a model cloud (virtual cameras on a truncated icosahedron)", setup}};

}  // namespace model_cloud_command
}  // namespace weldcell::cli
