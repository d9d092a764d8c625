#include "project/Cell.hpp"

#include "perception/VirtualSensor.hpp"

#include <cmath>

namespace weldcell::project {

int Cell::goalIndex(const std::string& goalName) const {
  for (std::size_t i = 0; i < goals.size(); ++i)
    if (goals[i].name == goalName) return static_cast<int>(i);
  return -1;
}

int Cell::fixtureIndex(const std::string& fixtureName) const {
  for (std::size_t i = 0; i < fixtures.size(); ++i)
    if (fixtures[i].name == fixtureName) return static_cast<int>(i);
  return -1;
}

std::vector<CellSensor> defaultSensors(const Eigen::Vector3d& target) {
  std::vector<CellSensor> sensors(2);
  sensors[0].name = "sensor_front";
  sensors[0].T_world_sensor = perception::lookAt(target + Eigen::Vector3d(0.0, -1.5, 0.6), target);
  sensors[1].name = "sensor_side";
  sensors[1].T_world_sensor = perception::lookAt(target + Eigen::Vector3d(1.5, 0.0, 0.6), target);
  return sensors;
}

}  // namespace weldcell::project

namespace weldcell::project {

std::string sectionId(const geometry::WeldSection& section) {
  std::string name = section.name;
  for (char& c : name)
    if (c == ' ') c = '_';
  return "b" + std::to_string(section.brace) + "_" + name;
}

Result<geometry::JointGeometry> workpieceJoint(const Workpiece& workpiece) {
  if (workpiece.joint) return geometry::jointGeometry(*workpiece.joint);
  if (workpiece.foundJoint) return geometry::jointGeometry(*workpiece.foundJoint);
  return Error::invalid("workpiece '" + workpiece.name +
                        "' has no seam: a mesh workpiece needs the tubes found in it (weldcell-cli seams, the "
                        "import) or give tubular_joint parameters");
}

Result<std::vector<geometry::WeldSection>> workpieceSections(const Workpiece& workpiece) {
  // The parametric joint through its own overload: the sections exactly as before.
  if (workpiece.joint) return geometry::makeWeldSections(*workpiece.joint, workpiece.sections);
  auto joint = workpieceJoint(workpiece);
  if (!joint) return joint.error();
  return geometry::makeWeldSections(*joint, workpiece.sections);
}

}  // namespace weldcell::project
