#pragma once
/// @file
/// @brief The weld paths in the 3D view: each previewed section pass drawn where the wire
/// meets the work (the seam point offset by the pass, so passes show as offset paths),
/// coloured by AWS zone or by feasibility (welded green, spans no solution reaches red, a
/// break where the arc goes off), the selected section thicker, and the torch axis drawn at a
/// chosen path point.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

class vtkRenderer;

namespace weldcell::widgets {

struct WeldPreview;

class WeldPathLayer {
 public:
  enum class Colouring { Feasibility, Zone };

  explicit WeldPathLayer(vtkRenderer* renderer);
  ~WeldPathLayer();
  WeldPathLayer(const WeldPathLayer&) = delete;
  WeldPathLayer& operator=(const WeldPathLayer&) = delete;

  /// @brief Shows the preview's paths (null or empty: none).
  void setPreview(std::shared_ptr<const WeldPreview> preview);
  void setColouring(Colouring c);
  [[nodiscard]] Colouring colouring() const { return colouring_; }
  /// @brief Draws section `id` thicker ("" none).
  void setSelectedSection(const std::string& id);
  /// @brief The torch at point `point` of pass `pass` of section `id` (point < 0: hidden).
  void setTorch(const std::string& id, int pass, int point);
  void setVisible(bool visible);
  [[nodiscard]] bool visible() const { return visible_; }

  /// @brief For tests: the drawn polylines (one per welded piece or gap) and their points.
  [[nodiscard]] int lineCount() const;
  [[nodiscard]] int pointCount() const;
  /// @brief The world position [m] of the torch's seam point (NaN when hidden).
  [[nodiscard]] Eigen::Vector3d torchPoint() const { return torchPoint_; }
  /// @brief For tests: the RGB of drawn point i.
  [[nodiscard]] std::array<unsigned char, 3> pointColour(int i) const;

 private:
  void rebuild();

  vtkRenderer* renderer_;
  std::shared_ptr<const WeldPreview> preview_;
  Colouring colouring_ = Colouring::Feasibility;
  std::string selected_;
  bool visible_ = true;
  Eigen::Vector3d torchPoint_;
  struct Vtk;  ///< polylines, torch glyph and their actors (VTK stays in the .cpp)
  std::unique_ptr<Vtk> vtk_;
};

}  // namespace weldcell::widgets
