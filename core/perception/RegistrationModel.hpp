#pragma once
/// @file
/// @brief A model cloud made ready for registration once: its finite points with normals, their
/// kd-tree, and the coarse copy (with its tree) the global search runs on. Registering many
/// captures against one workpiece — the sweep, the GUI, a re-capture after moving the part —
/// prepares the model once instead of on every call.

#include <memory>

#include "common/Result.hpp"
#include "perception/PointCloud.hpp"

namespace weldcell::perception {
namespace detail {
struct PreparedModel;
struct RegistrationModelAccess;
}  // namespace detail

class RegistrationModel {
 public:
  /// @brief Prepares `model` (part frame). Normals are estimated within `normalRadius` [m] when
  /// the cloud has none; the coarse copy is voxel-filtered at `coarseVoxel` [m]. Errors: an
  /// empty model, one without a finite point, a non-positive voxel or radius.
  static Result<RegistrationModel> prepare(const PointCloud& model, double coarseVoxel, double normalRadius);

  [[nodiscard]] const PointCloud& cloud() const;  ///< the finite points, with normals
  [[nodiscard]] double coarseVoxel() const;

 private:
  friend struct detail::RegistrationModelAccess;  // detail::prepared(), for the registration
  explicit RegistrationModel(std::shared_ptr<const detail::PreparedModel> data) : data_(std::move(data)) {}
  std::shared_ptr<const detail::PreparedModel> data_;
};

}  // namespace weldcell::perception
