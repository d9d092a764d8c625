#include "widgets/scene/CloudDetail.hpp"

#include <algorithm>

namespace weldcell::widgets {

perception::PointCloud everyKthPoint(const perception::PointCloud& cloud, std::size_t budget) {
  const std::size_t k = std::max<std::size_t>(1, (cloud.size() + budget - 1) / std::max<std::size_t>(1, budget));
  perception::PointCloud out;
  out.points.reserve(cloud.size() / k + 1);
  for (std::size_t i = 0; i < cloud.size(); i += k) out.points.push_back(cloud.points[i]);
  return out;
}

}  // namespace weldcell::widgets
