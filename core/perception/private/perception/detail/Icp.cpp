#include "perception/detail/Icp.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace weldcell::perception::detail {

std::int64_t nearestFrom(const KdTree& tree, const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& q,
                         float maxDist2, std::int64_t hint, float& dist2, float approx) {
  if (hint < 0) return tree.nearest(q, maxDist2, dist2, approx);
  const float hint2 = (points[static_cast<std::size_t>(hint)] - q).squaredNorm();
  if (!(hint2 < maxDist2)) return tree.nearest(q, maxDist2, dist2, approx);
  const auto j = tree.nearest(q, hint2, dist2, approx);  // only points strictly closer than the hint
  if (j >= 0) return j;
  dist2 = hint2;
  return hint;
}

IcpOutcome icp(const std::vector<Eigen::Vector3f>& source, const PointCloud& target, const KdTree& tree,
               const geometry::Pose& init, const IcpOptions& o, const Progress& progress) {
  IcpOutcome out;
  out.T_target_source = init;
  const bool plane = o.pointToPlane && target.hasNormals();
  double dmax = o.maxDistance;
  // Each point's previous correspondence bounds its next search: the pose moves little between
  // iterations, so the kd-tree descent prunes nearly everything beyond the old neighbour.
  std::vector<std::int64_t> previous(source.size(), -1);
  for (int it = 0; it < o.maxIterations; ++it) {
    if (progress.cancelled()) break;
    out.iterations = it + 1;
    const Eigen::Matrix3f R = out.T_target_source.linear().cast<float>();
    const Eigen::Vector3f t = out.T_target_source.translation().cast<float>();
    const auto d2max = static_cast<float>(dmax * dmax);
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
    Eigen::Vector3d ms = Eigen::Vector3d::Zero(), mt = Eigen::Vector3d::Zero();
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> pairs;
    if (!plane) pairs.reserve(source.size());
    double sum2 = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < source.size(); ++i) {
      const Eigen::Vector3f p = R * source[i] + t;
      float d2 = 0.0f;
      const auto j = nearestFrom(tree, target.points, p, d2max, previous[i], d2, o.approximation);
      previous[i] = j;
      if (j < 0) continue;
      const Eigen::Vector3d pd = p.cast<double>();
      const Eigen::Vector3d q = target.points[static_cast<std::size_t>(j)].cast<double>();
      sum2 += d2;
      ++n;
      if (plane) {
        const Eigen::Vector3d nn = target.normals[static_cast<std::size_t>(j)].cast<double>();
        Eigen::Matrix<double, 6, 1> J;
        J << pd.cross(nn), nn;
        const double r = (pd - q).dot(nn);
        H.noalias() += J * J.transpose();
        g.noalias() += J * r;
      } else {
        pairs.emplace_back(pd, q);
        ms += pd;
        mt += q;
      }
    }
    if (n < 6) break;
    geometry::Pose dT = geometry::Pose::Identity();
    if (plane) {
      H.diagonal().array() += 1e-9 * static_cast<double>(n);
      const Eigen::Matrix<double, 6, 1> x = H.ldlt().solve(-g);
      const Eigen::Vector3d w = x.head<3>();
      const double angle = w.norm();
      if (angle > 1e-12) dT.linear() = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
      dT.translation() = x.tail<3>();
    } else {
      ms /= static_cast<double>(n);
      mt /= static_cast<double>(n);
      Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
      for (const auto& [a, b] : pairs) C.noalias() += (b - mt) * (a - ms).transpose();
      Eigen::JacobiSVD<Eigen::Matrix3d> svd(C, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
      if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) D(2, 2) = -1;
      dT.linear() = svd.matrixU() * D * svd.matrixV().transpose();
      dT.translation() = mt - dT.linear() * ms;
    }
    out.T_target_source = dT * out.T_target_source;
    const double rmse = std::sqrt(sum2 / static_cast<double>(n));
    const double previousDmax = dmax;
    dmax = std::clamp(3.0 * rmse, o.minDistance, dmax);
    const double dRot = Eigen::AngleAxisd(dT.linear()).angle();
    // Converged: the update is below epsilon and the correspondence distance has stopped
    // shrinking (at its floor, or held by the residual: a pose in another basin settles above
    // the floor and would otherwise iterate to the limit on the same correspondences).
    const bool settled = dmax <= o.minDistance * 1.0001 || dmax >= previousDmax * (1.0 - 1e-4);
    if (dT.translation().norm() < o.epsilon && dRot < o.epsilon && settled) {
      out.converged = true;
      break;
    }
  }
  if (!out.converged && out.iterations == o.maxIterations) out.converged = true;  // ran its course
  out.distance = dmax;
  return out;
}

Score score(const std::vector<Eigen::Vector3f>& source, const KdTree& tree, const geometry::Pose& T,
            double inlierDistance) {
  Score s;
  if (source.empty()) return s;
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  const auto d2max = static_cast<float>(inlierDistance * inlierDistance);
  double sum2 = 0.0;
  for (const auto& p : source) {
    float d2 = 0.0f;
    if (tree.nearest(R * p + t, d2max, d2) >= 0) {
      sum2 += d2;
      ++s.inliers;
    }
  }
  s.inlierRatio = static_cast<double>(s.inliers) / static_cast<double>(source.size());
  s.fitness = s.inliers > 0 ? sum2 / static_cast<double>(s.inliers) : 0.0;
  s.truncatedCost = (sum2 + static_cast<double>(source.size() - s.inliers) * inlierDistance * inlierDistance) /
                    static_cast<double>(source.size());
  return s;
}

}  // namespace weldcell::perception::detail
