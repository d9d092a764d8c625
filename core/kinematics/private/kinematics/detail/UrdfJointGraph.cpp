#include "kinematics/detail/UrdfJointGraph.hpp"

#include <tinyxml.h>

#include <map>
#include <set>

namespace weldcell::kinematics::detail {

Status checkUrdfJointGraph(const std::string& text, const std::string& source) {
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error()) return Status::success();
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) return Status::success();
  std::map<std::string, std::string> parentOf;  // child link -> parent link
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j != nullptr; j = j->NextSiblingElement("joint")) {
    const TiXmlElement* p = j->FirstChildElement("parent");
    const TiXmlElement* c = j->FirstChildElement("child");
    const char* parent = p != nullptr ? p->Attribute("link") : nullptr;
    const char* child = c != nullptr ? c->Attribute("link") : nullptr;
    if (parent == nullptr || child == nullptr) continue;  // urdfdom names the joint
    const char* name = j->Attribute("name");
    if (std::string(parent) == child)
      return Error::parse(source + ": malformed URDF: joint '" + (name ? name : "?") + "' connects link '" + child +
                          "' to itself");
    if (!parentOf.emplace(child, parent).second)
      return Error::parse(source + ": malformed URDF: link '" + child + "' is the child of two joints");
  }
  for (const auto& [start, parent] : parentOf) {
    std::set<std::string> seen{start};
    for (auto it = parentOf.find(parent); it != parentOf.end(); it = parentOf.find(it->second))
      if (!seen.insert(it->first).second)
        return Error::parse(source + ": malformed URDF: the joints form a loop through link '" + it->first + "'");
  }
  return Status::success();
}

}  // namespace weldcell::kinematics::detail
