#include "perception/LiveCapture.hpp"

#include <pcl/pcl_config.h>
#include <pcl/point_types.h>

#include <cmath>

#include <chrono>
#include <condition_variable>
#include <mutex>

#if defined(HAVE_OPENNI2)
#include <pcl/io/openni2/openni2_device_manager.h>
#include <pcl/io/openni2_grabber.h>
#endif

namespace weldcell::perception {

#if defined(HAVE_OPENNI2)
bool liveCaptureAvailable() { return true; }

Result<PointCloud> captureLive(const SensorSpec& sensor, const LiveCaptureOptions& options) {
  try {
    auto manager = pcl::io::openni2::OpenNI2DeviceManager::getInstance();
    if (!manager || manager->getNumOfConnectedDevices() == 0)
      return Error::notFound("live capture (" + sensor.name + "): no OpenNI2 device connected");
    pcl::io::OpenNI2Grabber grabber(options.deviceUri);
    std::mutex m;
    std::condition_variable cv;
    PointCloud cloud;
    bool got = false;
    std::function<void(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr&)> cb =
        [&](const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& c) {
          std::lock_guard<std::mutex> lock(m);
          if (got) return;
          cloud.sourceWidth = c->width;
          cloud.sourceHeight = c->height;
          for (const auto& p : *c)
            if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) cloud.points.emplace_back(p.x, p.y, p.z);
          got = true;
          cv.notify_all();
        };
    grabber.registerCallback(cb);
    grabber.start();
    {
      std::unique_lock<std::mutex> lock(m);
      cv.wait_for(lock, std::chrono::duration<double>(options.timeout), [&] { return got; });
    }
    grabber.stop();
    if (!got) return Error::failed("live capture (" + sensor.name + "): no frame from the OpenNI2 device within the timeout");
    if (cloud.empty()) return Error::failed("live capture (" + sensor.name + "): the frame has no valid depth");
    cloud.frame = sensor.name;
    cloud.transform(sensor.T_world_sensor, "world");
    return cloud;
  } catch (const std::exception& e) {
    return Error::failed("live capture (" + sensor.name + "): OpenNI2: " + e.what());
  }
}
#else
bool liveCaptureAvailable() { return false; }

Result<PointCloud> captureLive(const SensorSpec& sensor, const LiveCaptureOptions&) {
  return Error::unsupported("live capture (" + sensor.name + "): this build has no OpenNI2 support");
}
#endif

}  // namespace weldcell::perception
