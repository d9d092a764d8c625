// The only file that instantiates PCL's registration templates.
#include "perception/PclIcp.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>

namespace weldcell::perception {
namespace {
pcl::PointCloud<pcl::PointXYZ>::Ptr toPcl(const std::vector<Eigen::Vector3f>& pts) {
  auto c = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  c->resize(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) (*c)[i].getVector3fMap() = pts[i];
  return c;
}

/// PCL's ICP with the iteration count it ran (Registration::nr_iterations_ has no getter).
class CountingIcp : public pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> {
 public:
  [[nodiscard]] int iterations() const { return nr_iterations_; }
};
}  // namespace

PclIcpOutcome pclIcp(const std::vector<Eigen::Vector3f>& source, const std::vector<Eigen::Vector3f>& target,
                     const geometry::Pose& init, const PclIcpOptions& o) {
  PclIcpOutcome out;
  out.T_target_source = init;
  if (source.empty() || target.empty()) return out;
  CountingIcp icp;
  icp.setInputSource(toPcl(source));
  icp.setInputTarget(toPcl(target));
  if (!o.pclDefaults) {
    icp.setMaximumIterations(o.maxIterations);
    icp.setMaxCorrespondenceDistance(o.maxCorrespondenceDistance);
    icp.setTransformationEpsilon(o.transformationEpsilon);
    icp.setEuclideanFitnessEpsilon(o.euclideanFitnessEpsilon);
  }
  pcl::PointCloud<pcl::PointXYZ> aligned;
  icp.align(aligned, init.matrix().cast<float>());
  out.converged = icp.hasConverged();
  geometry::Pose T = geometry::Pose::Identity();
  const Eigen::Matrix4d M = icp.getFinalTransformation().cast<double>();
  // Re-orthonormalise the float rotation.
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M.topLeftCorner<3, 3>(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  T.linear() = svd.matrixU() * svd.matrixV().transpose();
  T.translation() = M.topRightCorner<3, 1>();
  out.T_target_source = T;
  out.pclFitness = icp.getFitnessScore();
  out.iterations = icp.iterations();
  return out;
}

}  // namespace weldcell::perception
