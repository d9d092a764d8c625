// weldcell-cli register: find the workpiece in scene clouds (crop, DoN, global guess, ICP).
#include <nlohmann/json.hpp>

#include "CliOptions.hpp"
#include "Command.hpp"
#include "PerceptionCell.hpp"
#include "common/Units.hpp"
#include "perception/CloudIO.hpp"
#include "project/CellPerception.hpp"
#include "project/ProjectFile.hpp"
#include "project/WorkpiecePose.hpp"

namespace weldcell::cli {
namespace register_command {  // file-local (named: the CLI is a unity build)

struct Options {
  std::string project, model, crop, init, method = "global-icp", don, save, upright;
  double maxTiltDeg = -1.0;  ///< default: the cell's (project::kCellMaxTilt) with PROJECT, 30 deg with --model
  std::vector<std::string> scenes;
  int maxIterations = 40;
  double maxDistance = 0.05;
  double voxel = 0.004;
  double modelVoxel = 0.003;
  double margin = 0.3;
  std::string supportPlane = "auto";
  double minInliers = perception::RegistrationSettings{}.minInlierRatio;
  double minCoverage = perception::RegistrationSettings{}.minCoverage;
  bool json = false;
};

int run(const Options& o, const Context& ctx) {
  if (o.project.empty() == o.model.empty())
    return ctx.fail(Error::invalid("register: give either PROJECT or --model MESH_OR_CLOUD"));
  if (!o.save.empty() && o.project.empty()) return ctx.fail(Error::invalid("register: --save needs a PROJECT"));
  perception::RegistrationSettings s;
  auto method = parseRegistrationMethod(o.method, "--method");
  if (!method) return ctx.fail(method.error());
  s.method = *method;
  s.maxIterations = o.maxIterations;
  s.maxCorrespondenceDistance = o.maxDistance;
  s.voxel = o.voxel;
  if (!o.don.empty()) {
    auto d = parseDon(o.don);
    if (!d) return ctx.fail(d.error());
    s.don = *d;
  }
  if (!o.init.empty()) {
    auto T = parsePose6(o.init, "--init");
    if (!T) return ctx.fail(T.error());
    s.initialGuess = *T;
  }
  perception::ModelCloudSettings ms;
  ms.voxel = o.modelVoxel;
  perception::PointCloud model;
  std::optional<PerceptionCell> pc;
  if (!o.project.empty()) {
    auto loaded = loadPerceptionCell(o.project);
    if (!loaded) return ctx.fail(loaded.error());
    pc = std::move(*loaded);
    auto m = perception::makeModelCloud(pc->workpiece, ms);
    if (!m) return ctx.fail(m.error().withContext(o.project));
    model = std::move(*m);
    s.uprightRotation = pc->cell.workpiece.T_world_part.linear();
    s.crop = defaultCrop(*pc, o.margin);
    s.supportPlane = project::benchSupportPlane(pc->cell);
  } else {
    auto m = loadModel(o.model, ms);
    if (!m) return ctx.fail(m.error());
    model = std::move(*m);
  }
  if (!o.upright.empty()) {
    if (pc)
      return ctx.fail(
          Error::invalid("register: --upright is for --model; a PROJECT's part rests as the virtual one"));
    auto v = parseNumberList(o.upright, "--upright", 3);
    if (!v) return ctx.fail(v.error());
    s.uprightRotation =
        geometry::poseFromXyzRpy(Eigen::Vector3d::Zero(),
                                 {units::degToRad((*v)[0]), units::degToRad((*v)[1]), units::degToRad((*v)[2])})
            .linear();
  }
  // The part rests (in its cell, or on the support plane under it with the model's z or
  // --upright up: the global search looks for it so): tilted beyond --max-tilt is not found.
  const double maxTiltDeg =
      o.maxTiltDeg < 0.0 ? units::radToDeg(pc ? project::kCellMaxTilt : perception::kRestingMaxTilt) : o.maxTiltDeg;
  if (!(maxTiltDeg > 0.0 && maxTiltDeg <= 180.0))
    return ctx.fail(Error::invalid("--max-tilt: " + std::to_string(maxTiltDeg) + " is not in (0, 180] deg"));
  s.maxTilt = maxTiltDeg >= 180.0 ? units::kPi : units::degToRad(maxTiltDeg);
  if (!o.crop.empty()) {
    auto box = parseCrop(o.crop);
    if (!box) return ctx.fail(box.error());
    s.crop = perception::CropBox{*box, pc ? pc->cell.T_world_work : geometry::Pose::Identity()};
  }
  if (o.supportPlane == "off") {
    s.supportPlane.enabled = false;
  } else if (o.supportPlane == "find") {
    s.supportPlane.known.reset();
  } else if (o.supportPlane != "auto") {
    return ctx.fail(Error::invalid("--support-plane: expected auto, find or off, got '" + o.supportPlane + "'"));
  }
  if (!(o.minInliers >= 0.0 && o.minInliers <= 1.0))
    return ctx.fail(Error::invalid("--min-inliers: " + std::to_string(o.minInliers) + " is not in [0, 1]"));
  if (!(o.minCoverage >= 0.0 && o.minCoverage <= 1.0))
    return ctx.fail(Error::invalid("--min-coverage: " + std::to_string(o.minCoverage) + " is not in [0, 1]"));
  s.minInlierRatio = o.minInliers;
  s.minCoverage = o.minCoverage;
  std::vector<perception::PointCloud> scenes;
  for (const auto& f : o.scenes) {
    auto c = perception::loadCloud(f, "world");
    if (!c) return ctx.fail(c.error());
    scenes.push_back(std::move(*c));
  }
  auto r = perception::registerModel(model, scenes, s);
  if (!r) return ctx.fail(r.error());
  if (pc && !o.save.empty()) {
    if (!r->converged) return ctx.fail(Error::failed("register: not converged, project not saved: " + r->message));
    project::Cell cell = pc->cell;
    project::setWorkpiecePose(cell, r->T_scene_model);  // the seam goals move with the part
    if (auto st = project::saveProject(cell, o.save); !st) return ctx.fail(st.error());
  }
  nlohmann::json j = poseJson(r->T_scene_model);
  j["converged"] = r->converged;
  j["fitness"] = r->fitness;
  j["rmse"] = r->rmse;
  j["inlier_ratio"] = r->inlierRatio;
  j["iterations"] = r->iterations;
  j["time_s"] = r->time;
  j["scene_points"] = r->scenePoints;
  j["coverage"] = r->coverage;
  j["tilt_deg"] = units::radToDeg(r->tilt);
  j["support_plane_points"] = r->supportPlanePoints;
  j["support_plane"] = r->supportPlane ? nlohmann::json{{"normal", {r->supportPlane->normal.x(), r->supportPlane->normal.y(), r->supportPlane->normal.z()}},
                                                        {"offset", r->supportPlane->offset}}
                                       : nlohmann::json(nullptr);
  j["support_plane_note"] = r->supportPlaneNote;
  j["method"] = perception::toString(s.method);
  j["message"] = r->message;
  if (!o.save.empty()) j["saved"] = o.save;
  if (o.json) {
    ctx.out << j.dump(2) << '\n';
  } else {
    const auto& t = j["translation"];
    const auto& rpy = j["rpy_deg"];
    ctx.out << (r->converged ? "converged" : "NOT converged") << ": " << r->message << '\n'
            << "  T_world_part translation [m]: " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n'
            << "  roll pitch yaw [deg]: " << rpy[0] << ' ' << rpy[1] << ' ' << rpy[2] << '\n'
            << "  fitness " << r->fitness * 1e6 << " mm^2, rmse " << r->rmse * 1000 << " mm, inliers "
            << r->inlierRatio * 100 << " %, coverage " << r->coverage * 100 << " %, tilt "
            << units::radToDeg(r->tilt) << " deg, " << r->iterations << " iterations, " << r->time << " s\n"
            << "  support plane: " << (r->supportPlaneNote.empty() ? std::string("none") : r->supportPlaneNote) << '\n';
  }
  if (!r->converged) {
    ctx.err << "weldcell-cli: error: registration did not converge: " << r->message << '\n';
    return kExitUserError;
  }
  return kExitOk;
}

std::function<int(const Context&)> setup(CLI::App& sub) {
  auto opt = std::make_shared<Options>();
  sub.add_option("PROJECT", opt->project, "Project file (.wcell): the model is its workpiece");
  sub.add_option("--model", opt->model, "Model: a mesh (made into a model cloud) or a cloud (.pcd/.ply), part frame");
  sub.add_option("--scene", opt->scenes, "Scene cloud in the world frame (repeat for several sensors)")->required();
  sub.add_option("--crop", opt->crop, "Crop box in the work frame: xmin,xmax,ymin,ymax,zmin,zmax [m]");
  sub.add_option("--init", opt->init, "Initial T_world_part x,y,z,roll,pitch,yaw [m, deg]; without it the global stage runs");
  sub.add_option("--upright", opt->upright,
                 "With --model: roll,pitch,yaw [deg] that set the model as it rests in the scene (the global search "
                 "turns it about the scene's vertical only); default 0,0,0, the model's z up. Not with PROJECT: its "
                 "part rests as the virtual one does");
  sub.add_option("--max-tilt", opt->maxTiltDeg,
                     "Poses tilted further from upright are not converged [deg] (default 30; 180: any)");
  sub.add_option("--method", opt->method, "icp (PCL point-to-point) | icp-plane | global-icp");
  sub.add_option("--don", opt->don,
                 "Difference of Normals r1,r2,threshold [m, m, -], or off. Default 0.012,0.05,0.1: the paper's "
                 "0.005 small scale is noise-dominated at Kinect noise and pixel spacing");
  sub.add_option("--max-iterations", opt->maxIterations, "ICP iterations");
  sub.add_option("--max-distance", opt->maxDistance, "ICP max correspondence distance [m]");
  sub.add_option("--voxel", opt->voxel, "Scene voxel leaf [m]");
  sub.add_option("--model-voxel", opt->modelVoxel, "Voxel leaf of a model cloud made from a mesh [m]");
  sub.add_option("--crop-margin", opt->margin, "With PROJECT and no --crop: margin around the workpiece [m]");
  sub.add_option("--support-plane", opt->supportPlane,
                 "The plane under the part, removed before the search: auto (a PROJECT's workbench top; without one "
                 "found by RANSAC when it is the largest, at the bottom and wider than the part), find (RANSAC even "
                 "with a PROJECT), off");
  sub.add_option("--min-inliers", opt->minInliers,
                 "Converged only when this fraction of the cropped, plane-free scene lies within 10 mm of the model");
  sub.add_option("--min-coverage", opt->minCoverage,
                 "Converged only when this fraction of the model's top surface has a scene point within 15 mm");
  sub.add_option("--save", opt->save, "With PROJECT: write the project with the found T_world_part here");
  sub.add_flag("--json", opt->json, "Print the result as JSON");
  return [opt](const Context& ctx) { return run(*opt, ctx); };
}

const Registrar registrar{{"register", "Locate the workpiece in scene clouds: crop, DoN, global guess, ICP", setup}};

}  // namespace register_command
}  // namespace weldcell::cli
