#include "perception/RegistrationModel.hpp"

#include <Eigen/Eigenvalues>
#include <string>

#include "perception/Preprocess.hpp"
#include "perception/detail/PreparedModel.hpp"

namespace weldcell::perception {

Result<RegistrationModel> RegistrationModel::prepare(const PointCloud& model, double coarseVoxel, double normalRadius) {
  if (model.empty()) return Error::invalid("registration: the model cloud is empty");
  if (!(coarseVoxel > 0.0) || !(normalRadius > 0.0))
    return Error::invalid("registration: the model's coarse voxel and normal radius must be positive (got " +
                          std::to_string(coarseVoxel) + " m and " + std::to_string(normalRadius) + " m)");
  auto d = std::make_shared<detail::PreparedModel>();
  d->cloud = model;
  d->cloud.removeNonFinite();
  if (d->cloud.empty()) return Error::invalid("registration: the model cloud has no finite point");
  if (!d->cloud.hasNormals()) d->cloud.normals = estimateNormals(d->cloud.points, d->cloud.points, normalRadius);
  d->tree = detail::KdTree(d->cloud.points);
  d->coarseVoxel = coarseVoxel;
  d->coarse = voxelGrid(d->cloud, coarseVoxel);
  if (!d->coarse.hasNormals()) d->coarse.normals = estimateNormals(d->coarse.points, d->coarse.points, 3.0 * coarseVoxel);
  d->coarseTree = detail::KdTree(d->coarse.points);
  d->coarseCentroid = d->coarse.centroid();
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& p : d->coarse.points) {
    const Eigen::Vector3d q = p.cast<double>() - d->coarseCentroid;
    C.noalias() += q * q.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(C);
  d->longAxis = es.eigenvectors().col(2);
  return RegistrationModel(std::move(d));
}

const PointCloud& RegistrationModel::cloud() const { return data_->cloud; }

double RegistrationModel::coarseVoxel() const { return data_->coarseVoxel; }

}  // namespace weldcell::perception
