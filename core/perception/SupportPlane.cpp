// PCL's RANSAC plane segmentation, behind SupportPlane.hpp's std + Eigen interface.
#include "perception/SupportPlane.hpp"

#include <pcl/ModelCoefficients.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace weldcell::perception {
namespace {

constexpr std::size_t kMinPlanePoints = 50;
constexpr double kExtentQuantile = 0.02;  ///< the plane's extent from its 2nd to 98th percentile

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

/// The in-plane extent (the diagonal of its 2nd..98th percentile box along the principal axes
/// of the inliers) [m].
double inPlaneExtent(const PointCloud& cloud, const std::vector<int>& inliers, const Plane& plane) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i : inliers) mean += cloud.points[static_cast<std::size_t>(i)].cast<double>();
  mean /= static_cast<double>(inliers.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i : inliers) {
    Eigen::Vector3d d = cloud.points[static_cast<std::size_t>(i)].cast<double>() - mean;
    d -= plane.normal.dot(d) * plane.normal;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d u = eig.eigenvectors().col(2), v = eig.eigenvectors().col(1);
  std::vector<double> us, vs;
  us.reserve(inliers.size());
  vs.reserve(inliers.size());
  for (int i : inliers) {
    const Eigen::Vector3d d = cloud.points[static_cast<std::size_t>(i)].cast<double>() - mean;
    us.push_back(u.dot(d));
    vs.push_back(v.dot(d));
  }
  const double wu = quantile(us, 1.0 - kExtentQuantile) - quantile(us, kExtentQuantile);
  const double wv = quantile(vs, 1.0 - kExtentQuantile) - quantile(vs, kExtentQuantile);
  return std::hypot(wu, wv);
}

std::string mm(double m) {
  std::ostringstream s;
  s.precision(3);
  s << m * 1000.0 << " mm";
  return s.str();
}

}  // namespace

SupportPlaneResult findSupportPlane(const PointCloud& cloud, double partExtent, const SupportPlaneSettings& s) {
  SupportPlaneResult out;
  if (!s.enabled) return out;
  if (s.known) {
    const double n = s.known->normal.norm();
    if (!(n > 0.0)) {
      out.note = "the support plane given has no normal: nothing removed";
      return out;
    }
    out.plane = Plane{s.known->normal / n, s.known->offset / n};
    out.note = "the support plane given";
    return out;
  }
  if (cloud.size() < kMinPlanePoints) {
    out.note = "too few points to look for a support plane";
    return out;
  }
  auto pc = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pc->resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) (*pc)[i].getVector3fMap() = cloud.points[i];
  pcl::SACSegmentation<pcl::PointXYZ> seg;  // not random: PCL's fixed seed
  seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setAxis(Eigen::Vector3f::UnitZ());
  seg.setEpsAngle(s.maxAngle);
  seg.setDistanceThreshold(s.distance);
  seg.setMaxIterations(s.maxIterations);
  seg.setOptimizeCoefficients(true);
  seg.setInputCloud(pc);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coeff;
  seg.segment(inliers, coeff);
  if (inliers.indices.size() < kMinPlanePoints || coeff.values.size() != 4) {
    out.note = "no horizontal plane found";
    return out;
  }
  Plane plane;
  plane.normal = Eigen::Vector3d(coeff.values[0], coeff.values[1], coeff.values[2]);
  const double n = plane.normal.norm();
  if (!(n > 0.0)) {
    out.note = "no horizontal plane found";
    return out;
  }
  plane.normal /= n;
  plane.offset = -static_cast<double>(coeff.values[3]) / n;
  if (plane.normal.z() < 0.0) {
    plane.normal = -plane.normal;
    plane.offset = -plane.offset;
  }
  out.planePoints = inliers.indices.size();
  // At the bottom: the points off the plane lie above it.
  std::size_t off = 0, below = 0;
  for (const auto& p : cloud.points) {
    const double d = plane.signedDistance(p.cast<double>());
    if (std::abs(d) <= s.margin) continue;
    ++off;
    if (d < 0.0) ++below;
  }
  const double belowFraction = off == 0 ? 0.0 : static_cast<double>(below) / static_cast<double>(off);
  const double extent = inPlaneExtent(cloud, inliers.indices, plane);
  std::ostringstream m;
  m.precision(3);
  m << "the largest horizontal plane (" << inliers.indices.size() << " of " << cloud.size() << " points, "
    << mm(extent) << " wide, " << 100.0 * belowFraction << "% of the other points below it)";
  if (belowFraction > s.maxBelowFraction) {
    m << " is not at the bottom (at most " << 100.0 * s.maxBelowFraction << "% below): kept";
  } else if (!(extent > partExtent)) {
    m << " is not wider than the part (" << mm(partExtent) << "): kept";
  } else {
    m << " removed as the support";
    out.plane = plane;
  }
  out.note = m.str();
  return out;
}

PointCloud removeSupportPlane(const PointCloud& cloud, const Plane& plane, double margin) {
  std::vector<std::size_t> keep;
  keep.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (plane.signedDistance(cloud.points[i].cast<double>()) > margin) keep.push_back(i);
  return cloud.select(keep);
}

}  // namespace weldcell::perception
