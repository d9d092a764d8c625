#include "collision/RobotFingerprint.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>

namespace weldcell::collision {

namespace {

class Fnv1a {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h_ ^= p[i];
      h_ *= 1099511628211ull;
    }
  }
  void text(const std::string& s) {
    bytes(s.data(), s.size());
    bytes("\0", 1);
  }
  void integer(std::int64_t v) { bytes(&v, sizeof v); }
  /// Rounded to 1e-9 so that a value re-parsed from text hashes the same.
  void number(double v) { integer(std::isfinite(v) ? std::llround(v * 1e9) : std::int64_t{0x7ff0000000000000}); }
  void pose(const geometry::Pose& T) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) number(T.matrix()(r, c));
  }
  [[nodiscard]] std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
  }

 private:
  std::uint64_t h_ = 14695981039346656037ull;
};

}  // namespace

std::string robotCollisionFingerprint(const kinematics::RobotModel& robot) {
  Fnv1a h;
  h.text(robot.name);
  for (const auto& link : robot.links) {
    h.text(link.name);
    h.integer(static_cast<std::int64_t>(link.collisions.size()));
    for (const auto& s : link.collisions) {
      h.integer(static_cast<std::int64_t>(s.type));
      h.pose(s.T_link_shape);
      for (int i = 0; i < 3; ++i) h.number(s.size[i]);
      h.number(s.radius);
      h.number(s.length);
      if (s.mesh) {
        h.integer(static_cast<std::int64_t>(s.mesh->vertices.size()));
        for (const auto& v : s.mesh->vertices)
          for (int i = 0; i < 3; ++i) h.number(v[i]);
        for (const auto& t : s.mesh->triangles)
          for (int i = 0; i < 3; ++i) h.integer(t[i]);
      } else {
        h.text(s.meshPath.filename().string());
        for (int i = 0; i < 3; ++i) h.number(s.meshScale[i]);
      }
    }
  }
  for (const auto& j : robot.joints) {
    h.text(j.name);
    h.integer(static_cast<std::int64_t>(j.type));
    h.integer(j.parentLink);
    h.integer(j.childLink);
    h.pose(j.T_parent_joint);
    for (int i = 0; i < 3; ++i) h.number(j.axis[i]);
    h.number(j.limits.lower);
    h.number(j.limits.upper);
  }
  h.integer(robot.tipLink);
  return h.hex();
}

}  // namespace weldcell::collision
