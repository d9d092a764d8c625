#pragma once
/// @file
/// @brief Frame-rate measurement: orbits the camera of a Viewport about its focal point,
/// one synchronous repaint per step, and reports frames per second (the figure the issue
/// asks for: the demo cell with a 1M-point cloud under Mesa). The orbit is a left drag
/// through the view's mouse handling, as a user orbits (so what thins out while the camera
/// moves does), or a turn of the camera itself (every frame at full detail).

#include <cstddef>

#include "common/Result.hpp"
#include "perception/PointCloud.hpp"
#include "project/CellModel.hpp"

namespace weldcell::widgets {

class Viewport;

struct FpsResult {
  int frames = 0;
  double seconds = 0.0;       ///< wall time of the whole orbit
  double fps = 0.0;           ///< frames / seconds
  double meanPaintMs = 0.0;   ///< mean time inside paintGL (VTK render + blit)
};

enum class OrbitInput {
  MouseDrag,   ///< press, move, release of the left button in the view (the trackball's path)
  CameraTurn,  ///< the camera's azimuth set directly: no interaction, full detail
};

/// @brief Orbits `frames` steps of `degreesPerFrame` about the view's focal point, repainting
/// synchronously and waiting for the GPU after each frame. The widget must be shown.
FpsResult measureOrbitFps(Viewport& viewport, int frames, double degreesPerFrame = 2.0,
                          OrbitInput input = OrbitInput::MouseDrag);

/// @brief `points` points of the cell as its virtual sensors see it: noisy captures from
/// every sensor, seed after seed, until there are enough (then cut to exactly `points`).
Result<perception::PointCloud> sensorCloudOfSize(const project::CellModel& model, std::size_t points);

}  // namespace weldcell::widgets
