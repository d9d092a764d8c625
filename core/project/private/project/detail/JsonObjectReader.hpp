#pragma once
/// @file
/// @brief Internal (not a public header): reads one JSON object of a project file, checks each
/// member, names the field in every error, and collects the members it did not read.
///
/// Errors are thrown as FieldError inside the project module only; ProjectFile.cpp turns them
/// into a weldcell::Error naming the file. No exception leaves the module.

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "geometry/Pose.hpp"
#include "project/UnknownFields.hpp"

namespace weldcell::project::detail {

using Json = nlohmann::ordered_json;

/// @brief A field of the project file is wrong: `field` is its path ("sensors[1].intrinsics.fx").
struct FieldError {
  std::string field;
  std::string message;
};

[[noreturn]] void fail(const std::string& field, const std::string& message);

/// @brief Human name of a JSON value's type: "a string", "an array", ...
std::string typeName(const Json& j);

class JsonObjectReader {
 public:
  /// @brief `j` must be an object, else FieldError at `path`.
  JsonObjectReader(const Json& j, std::string path);

  /// @brief Path of a member, e.g. "robot.pose" for "pose" in reader "robot".
  [[nodiscard]] std::string field(const std::string& key) const;
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] bool has(const std::string& key) const { return j_.contains(key); }
  /// @brief The member, marked as read; nullptr when absent.
  const Json* get(const std::string& key);

  std::string string(const std::string& key, const std::string& fallback = {});
  std::string requiredString(const std::string& key);
  double number(const std::string& key, double fallback);
  double requiredNumber(const std::string& key);
  long long integer(const std::string& key, long long fallback);
  bool boolean(const std::string& key, bool fallback);
  /// @brief Array of finite numbers; `count` 0 accepts any length.
  std::optional<std::vector<double>> numbers(const std::string& key, std::size_t count = 0);
  std::optional<Eigen::Vector3d> vector3(const std::string& key);
  std::vector<std::string> strings(const std::string& key);
  /// @brief A path member: "" stays empty, relative paths are resolved against `base`.
  std::filesystem::path path(const std::string& key, const std::filesystem::path& base);
  /// @brief A pose member ({"xyz", "rpy_deg"} or {"xyz", "quaternion"}); fallback when absent.
  geometry::Pose pose(const std::string& key, const geometry::Pose& fallback = geometry::Pose::Identity());

  /// @brief Reads the object member `key` with `fn` (its unknown members are kept in this
  /// reader's overlay). Returns false when absent.
  bool object(const std::string& key, const std::function<void(JsonObjectReader&)>& fn);
  /// @brief Calls fn for each element of the array member `key`, which must hold objects.
  /// With `keepOverlays`, the elements' unknown members go into this reader's overlay (as an
  /// array of overlays, merged back element by element); without, fn keeps them itself.
  void objects(const std::string& key, const std::function<void(JsonObjectReader&, std::size_t)>& fn,
               bool keepOverlays = false);

  /// @brief Unknown members of this object, and overlays of the objects read through object().
  [[nodiscard]] Json overlay() const;
  [[nodiscard]] UnknownFields unknownFields() const;

 private:
  const Json& j_;
  std::string path_;
  std::set<std::string> known_;
  Json childOverlays_ = Json::object();
};

/// @brief Writes the overlay back: members absent from `target` are added; objects present in
/// both are merged recursively, arrays element by element; known members always win.
void mergeOverlay(Json& target, const Json& overlay);
void mergeOverlay(Json& target, const UnknownFields& overlay);

/// @brief Rounds to 1e-9 so that rad/deg conversions write the same text every save.
double tidy(double v);

}  // namespace weldcell::project::detail
