#pragma once
/// @file
/// @brief AllowedCollisionMatrix: the pairs of bodies (robot links, "tool", environment
/// objects) that are never tested against each other, with the reason why.

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/Result.hpp"

namespace weldcell::collision {

/// @brief Symmetric set of allowed (skipped) pairs, keyed by body names.
///
/// Names are link names of the robot, "tool" for the torch, or environment object names.
/// Stored with the robot: toJson()/fromJson() round-trip exactly.
class AllowedCollisionMatrix {
 public:
  enum class Reason {
    Adjacent,  ///< connected by a joint
    Never,     ///< never in contact over the sampled configurations
    Always,    ///< in contact in every sampled configuration (overlapping by design)
    User,      ///< set explicitly (e.g. robot base standing on the floor)
  };

  void allow(const std::string& a, const std::string& b, Reason reason = Reason::User);
  void disallow(const std::string& a, const std::string& b);
  [[nodiscard]] bool isAllowed(const std::string& a, const std::string& b) const;
  /// @brief The reason a pair is allowed, or nullptr when it is checked.
  [[nodiscard]] const Reason* reason(const std::string& a, const std::string& b) const;
  [[nodiscard]] std::size_t size() const { return entries_.size(); }
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> pairs() const;

  /// @brief Sampling provenance (0 samples when written by hand).
  int samples = 0;
  std::uint64_t seed = 0;
  /// @brief The robot it was computed for: its name and robotCollisionFingerprint() (empty:
  /// unknown, e.g. an older file; such a matrix is not trusted for a stored robot matrix).
  std::string robot;
  std::string robotFingerprint;

  /// @brief JSON text {"format":"weldcell-acm","version":1,"robot","robot_fingerprint","samples",
  /// "seed","pairs":[[a,b,reason]...]}.
  [[nodiscard]] std::string toJson() const;
  static Result<AllowedCollisionMatrix> fromJson(const std::string& text);

  bool operator==(const AllowedCollisionMatrix& o) const { return entries_ == o.entries_; }

 private:
  static std::pair<std::string, std::string> key(const std::string& a, const std::string& b) {
    return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
  }
  std::map<std::pair<std::string, std::string>, Reason> entries_;
};

[[nodiscard]] const char* toString(AllowedCollisionMatrix::Reason r);

}  // namespace weldcell::collision
