// PCL's FPFH + SampleConsensusPrerejective + ICP: the benchmark's feature-based baseline. The
// only file that instantiates PCL's feature and prerejective templates.
#include "perception/PclFeatureRegistration.hpp"

#include <pcl/features/fpfh_omp.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/sample_consensus_prerejective.h>

#include <chrono>
#include <cstdlib>

namespace weldcell::perception {
namespace {

using PointN = pcl::PointNormal;
using Cloud = pcl::PointCloud<PointN>;
using Features = pcl::PointCloud<pcl::FPFHSignature33>;

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Cloud::Ptr downsampled(const std::vector<Eigen::Vector3f>& pts, double leaf) {
  auto c = pcl::make_shared<Cloud>();
  c->resize(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) (*c)[i].getVector3fMap() = pts[i];
  auto out = pcl::make_shared<Cloud>();
  pcl::VoxelGrid<PointN> grid;
  const auto l = static_cast<float>(leaf);
  grid.setLeafSize(l, l, l);
  grid.setInputCloud(c);
  grid.filter(*out);
  return out;
}

/// Normals (into the cloud) and FPFH features of `c`.
Features::Ptr features(const Cloud::Ptr& c, const PclFeatureRegistrationOptions& o) {
  pcl::NormalEstimationOMP<PointN, PointN> ne;
  ne.setRadiusSearch(o.normalRadius);
  ne.setInputCloud(c);
  ne.compute(*c);
  // FPFH is undefined at points without a normal: PCL leaves them NaN and they match nothing.
  auto f = pcl::make_shared<Features>();
  pcl::FPFHEstimationOMP<PointN, PointN, pcl::FPFHSignature33> fe;
  fe.setRadiusSearch(o.featureRadius);
  fe.setInputCloud(c);
  fe.setInputNormals(c);
  fe.compute(*f);
  return f;
}

geometry::Pose toPose(const Eigen::Matrix4f& m) {
  const Eigen::Matrix4d M = m.cast<double>();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M.topLeftCorner<3, 3>(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  geometry::Pose T = geometry::Pose::Identity();
  T.linear() = svd.matrixU() * svd.matrixV().transpose();
  T.translation() = M.topRightCorner<3, 1>();
  return T;
}

}  // namespace

PclFeatureRegistrationOutcome pclFeatureRegistration(const std::vector<Eigen::Vector3f>& source,
                                                     const std::vector<Eigen::Vector3f>& target,
                                                     const PclFeatureRegistrationOptions& o) {
  PclFeatureRegistrationOutcome out;
  if (source.empty() || target.empty()) return out;
  auto t0 = std::chrono::steady_clock::now();
  const Cloud::Ptr src = downsampled(source, o.voxel), tgt = downsampled(target, o.voxel);
  const Features::Ptr fs = features(src, o), ft = features(tgt, o);
  out.featureSeconds = since(t0);

  t0 = std::chrono::steady_clock::now();
  std::srand(static_cast<unsigned>(o.seed));
  pcl::SampleConsensusPrerejective<PointN, PointN, pcl::FPFHSignature33> sac;
  sac.setInputSource(src);
  sac.setSourceFeatures(fs);
  sac.setInputTarget(tgt);
  sac.setTargetFeatures(ft);
  sac.setMaximumIterations(o.maxIterations);
  sac.setNumberOfSamples(o.samples);
  sac.setCorrespondenceRandomness(o.correspondenceRandomness);
  sac.setSimilarityThreshold(static_cast<float>(o.similarityThreshold));
  sac.setMaxCorrespondenceDistance(o.maxCorrespondenceDistance);
  sac.setInlierFraction(static_cast<float>(o.inlierFraction));
  Cloud aligned;
  sac.align(aligned);
  out.ransacSeconds = since(t0);
  out.converged = sac.hasConverged();
  out.inlierFraction = src->empty() ? 0.0 : static_cast<double>(sac.getInliers().size()) / static_cast<double>(src->size());
  const Eigen::Matrix4f guess = sac.getFinalTransformation();

  t0 = std::chrono::steady_clock::now();
  pcl::IterativeClosestPoint<PointN, PointN> icp;
  icp.setInputSource(src);
  icp.setInputTarget(tgt);
  icp.setMaximumIterations(o.icpIterations);
  icp.setMaxCorrespondenceDistance(o.icpMaxCorrespondenceDistance);
  icp.setTransformationEpsilon(1e-10);
  icp.align(aligned, guess);
  out.icpSeconds = since(t0);
  out.T_target_source = toPose(icp.getFinalTransformation());
  return out;
}

}  // namespace weldcell::perception
