#pragma once
/// @file
/// @brief Live capture from an OpenNI2 RGB-D device through PCL's grabber (no pcl_visualization).

#include <string>

#include "common/Result.hpp"
#include "perception/PointCloud.hpp"
#include "perception/Sensor.hpp"

namespace weldcell::perception {

struct LiveCaptureOptions {
  std::string deviceUri;   ///< empty: the first device ("#1")
  double timeout = 5.0;  ///< wait at most this long for a frame [s]
};

/// @brief True when this build has PCL's OpenNI2 grabber.
[[nodiscard]] bool liveCaptureAvailable();

/// @brief Grabs one frame from the device and returns it in the world frame (by
/// sensor.T_world_sensor). Errors say "not built with OpenNI2 support", "no OpenNI2 device
/// connected", or the device's own failure.
Result<PointCloud> captureLive(const SensorSpec& sensor, const LiveCaptureOptions& options = {});

}  // namespace weldcell::perception
