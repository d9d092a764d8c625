#include "kinematics/RobotDescription.hpp"

#include <fstream>

#include <nlohmann/json.hpp>

#include "common/InputFile.hpp"
#include <sstream>

namespace weldcell::kinematics {

std::filesystem::path descriptionPathFor(const std::filesystem::path& urdfPath) {
  return urdfPath.parent_path() / (urdfPath.stem().string() + ".robot.json");
}

namespace {

Result<double> number(const nlohmann::json& j, const std::string& key, const std::string& where) {
  if (!j.contains(key)) return Error::parse("field '" + where + key + "' is missing");
  if (!j[key].is_number()) return Error::parse("field '" + where + key + "' is not a number");
  return j[key].get<double>();
}

}  // namespace

static Result<RobotDescription> loadUnguarded(const std::filesystem::path& path) {
  const std::string file = path.string();
  auto text = readInputFile(path, "robot description", 16u << 20);
  if (!text) return text.error();
  nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded()) return Error::parse(file + ": malformed JSON (truncated or corrupt?)");
  if (!j.is_object() || j.value("format", "") != "weldcell-robot")
    return Error::parse(file + ": field 'format' must be \"weldcell-robot\"");
  if (j.value("version", 0) != 1)
    return Error::unsupported(file + ": version " + j.value("version", nlohmann::json(0)).dump() +
                              " is not supported (this build reads version 1)");
  RobotDescription d;
  d.name = j.value("name", "");
  if (j.contains("joints")) {
    if (!j["joints"].is_object()) return Error::parse(file + ": field 'joints' must be an object");
    for (const auto& [name, value] : j["joints"].items()) {
      if (!value.contains("acceleration")) continue;
      auto a = number(value, "acceleration", "joints." + name + ".");
      if (!a) return a.error().withContext(file);
      if (!(*a > 0)) return Error::parse(file + ": field 'joints." + name + ".acceleration' must be positive");
      d.accelerations[name] = *a;
    }
  }
  if (j.contains("opw")) {
    const auto& o = j["opw"];
    OpwParameters p;
    double* fields[] = {&p.a1, &p.a2, &p.b, &p.c1, &p.c2, &p.c3, &p.c4};
    const char* names[] = {"a1", "a2", "b", "c1", "c2", "c3", "c4"};
    for (std::size_t i = 0; i < 7; ++i) {
      auto v = number(o, names[i], "opw.");
      if (!v) return v.error().withContext(file);
      *fields[i] = *v;
    }
    if (o.contains("offsets")) {
      if (!o["offsets"].is_array() || o["offsets"].size() != 6)
        return Error::parse(file + ": field 'opw.offsets' must hold 6 numbers [rad]");
      for (std::size_t i = 0; i < 6; ++i) p.offsets[i] = o["offsets"][i].get<double>();
    }
    if (o.contains("sign_corrections")) {
      if (!o["sign_corrections"].is_array() || o["sign_corrections"].size() != 6)
        return Error::parse(file + ": field 'opw.sign_corrections' must hold 6 values of +1 or -1");
      for (std::size_t i = 0; i < 6; ++i) p.signCorrections[i] = o["sign_corrections"][i].get<int>() < 0 ? -1 : 1;
    }
    d.opw = p;
  }
  return d;
}

Result<RobotDescription> loadRobotDescription(const std::filesystem::path& path) {
  try {
    return loadUnguarded(path);
  } catch (const nlohmann::json::exception& e) {  // a member of the wrong type read through value()
    return Error::parse(path.string() + ": " + e.what());
  }
}

}  // namespace weldcell::kinematics
