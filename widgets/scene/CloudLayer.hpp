#pragma once
/// @file
/// @brief Point clouds in the 3D view: one VTK point actor per cloud, coloured by source (one
/// colour per cloud) or by height (a blue-to-red map over z of every cloud), with a point
/// size. Built for millions of points (flat float arrays, no per-point cells built one by one).
/// Level of detail (CloudDetail.hpp): a cloud of more than kLowDetailPoints also keeps every
/// k-th point (made once, on its own mapper, so both stay on the GPU); setLowDetail(true)
/// draws those while the camera moves, setLowDetail(false) the whole cloud again.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "perception/PointCloud.hpp"
#include "widgets/scene/CloudDetail.hpp"

class vtkRenderer;

namespace weldcell::widgets {

class CloudLayer {
 public:
  enum class ColourMode { BySource, ByHeight };

  /// @brief At most this many points of one cloud are drawn in low detail.
  static constexpr std::size_t kLowDetailPoints = widgets::kLowDetailPoints;

  explicit CloudLayer(vtkRenderer* renderer);
  ~CloudLayer();
  CloudLayer(const CloudLayer&) = delete;
  CloudLayer& operator=(const CloudLayer&) = delete;

  /// @brief Adds a cloud (points in the world frame [m]); returns its index.
  int add(const std::string& name, const perception::PointCloud& cloud);
  void remove(int index);
  void clear();
  void setVisible(int index, bool visible);
  [[nodiscard]] bool isVisible(int index) const;
  void setColourMode(ColourMode mode);
  [[nodiscard]] ColourMode colourMode() const { return mode_; }
  /// @brief Point size in pixels.
  void setPointSize(double pixels);
  [[nodiscard]] double pointSize() const { return pointSize_; }
  /// @brief Draws the subsample of every big cloud (true) or every point (false).
  void setLowDetail(bool low);
  [[nodiscard]] bool lowDetail() const { return lowDetail_; }
  /// @brief The points cloud `index`'s actor draws now (its mapper's input).
  [[nodiscard]] std::size_t drawnPointCount(int index) const;

  [[nodiscard]] int count() const;
  [[nodiscard]] const std::string& name(int index) const;
  [[nodiscard]] std::size_t pointCount(int index) const;
  [[nodiscard]] std::size_t totalPoints() const;
  /// @brief The colour of cloud `index` in BySource mode (RGB in [0, 1]).
  [[nodiscard]] Eigen::Vector3d sourceColour(int index) const;
  /// @brief [min z, max z] over every cloud (the height colour range).
  [[nodiscard]] Eigen::Vector2d heightRange() const { return range_; }

 private:
  struct Entry;  ///< one cloud: its points, mappers and actor (VTK stays in the .cpp)
  struct Vtk;    ///< the height colour map
  void apply(Entry& e) const;
  void updateRange();

  vtkRenderer* renderer_;
  std::vector<Entry> clouds_;
  std::unique_ptr<Vtk> vtk_;
  ColourMode mode_ = ColourMode::BySource;
  double pointSize_ = 2.0;
  bool lowDetail_ = false;
  Eigen::Vector2d range_{0.0, 1.0};
  int added_ = 0;
};

}  // namespace weldcell::widgets
