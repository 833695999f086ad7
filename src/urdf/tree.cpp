// Whole-tree checks: links exist, one parent each, no cycle, one root; mimic targets.
#include <algorithm>
#include <unordered_map>

#include "reader.hpp"

namespace casadyn::urdf::detail {
namespace {

constexpr int kNone = -1;
constexpr std::size_t kMaxNamesInMessage = 10;

std::string quote(const std::string& name) { return "'" + name + "'"; }

std::string joint_element(const Joint& joint) { return "joint " + quote(joint.name); }

// A mimic relates two joint values; floating and planar joints have several. Fixed joints
// may carry a mimic (Talos' reduced model freezes mimicking gripper joints): it is moot.
bool can_mimic(JointType type) { return type != JointType::floating && type != JointType::planar; }

// The links reached from the roots by following joints, breadth first (no recursion: chains
// of many thousand links are real).
std::vector<bool> reached_from(const std::vector<int>& roots,
                               const std::vector<std::vector<int>>& children) {
  std::vector<bool> reached(children.size(), false);
  std::vector<int> queue(roots);
  for (int root : roots) reached[root] = true;
  for (std::size_t i = 0; i < queue.size(); ++i) {
    for (int child : children[queue[i]]) {
      if (!reached[child]) {
        reached[child] = true;
        queue.push_back(child);
      }
    }
  }
  return queue.size() == children.size() ? std::vector<bool>() : reached;
}

// Every link not reached from a root has a parent joint, so walking up from one ends in a
// cycle. Fails naming its joints in parent-to-child order, starting from the first in the file.
[[noreturn]] void fail_cycle(const Robot& robot, int start, const std::vector<int>& parent_joint,
                             const std::unordered_map<std::string, int>& link_index) {
  std::vector<int> position(robot.links.size(), kNone);
  std::vector<int> path;
  int link = start;
  while (position[link] == kNone) {
    position[link] = static_cast<int>(path.size());
    path.push_back(link);
    link = link_index.at(robot.joints[parent_joint[link]].parent);
  }
  std::vector<int> cycle;  // joints, child to parent
  for (std::size_t i = position[link]; i < path.size(); ++i) cycle.push_back(parent_joint[path[i]]);
  std::reverse(cycle.begin(), cycle.end());
  std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
  std::string names;
  for (std::size_t i = 0; i < cycle.size() && i < kMaxNamesInMessage; ++i) {
    names += quote(robot.joints[cycle[i]].name) + " -> ";
  }
  names += cycle.size() > kMaxNamesInMessage ? "... -> " : "";
  names += quote(robot.joints[cycle.front()].name);
  const Joint& first = robot.joints[cycle.front()];
  fail(robot.file, first.line, joint_element(first),
       joint_element(first) + ": joints form a cycle: " + names);
}

void check_mimics(Robot& robot) {
  std::unordered_map<std::string, std::size_t> joint_index;
  for (std::size_t i = 0; i < robot.joints.size(); ++i)
    joint_index.emplace(robot.joints[i].name, i);
  for (const Joint& joint : robot.joints) {
    if (!joint.mimic) continue;
    const Mimic& mimic = *joint.mimic;
    const std::string where = joint_element(joint) + " <mimic>: ";
    if (mimic.joint == joint.name) fail(robot.file, mimic.line, "<mimic>", where + "mimics itself");
    const auto it = joint_index.find(mimic.joint);
    if (it == joint_index.end()) {
      fail(robot.file, mimic.line, "<mimic>",
           where + "mimicked joint " + quote(mimic.joint) + " does not exist");
    }
    const Joint& target = robot.joints[it->second];
    if (!can_mimic(joint.type) || !can_mimic(target.type)) {
      fail(robot.file, mimic.line, "<mimic>",
           where + "a " + to_string(joint.type) + " joint cannot mimic a " +
               to_string(target.type) +
               " joint (floating and planar joints cannot mimic or be mimicked)");
    }
    robot.warnings.push_back(Diagnostic{robot.file, mimic.line, "<mimic>",
                                        "joint " + quote(joint.name) + " mimics " +
                                            quote(mimic.joint) +
                                            ": mimic is recorded but the joints stay independent"});
  }
}

}  // namespace

void check_tree(Robot& robot) {
  const int n = static_cast<int>(robot.links.size());
  std::unordered_map<std::string, int> link_index;
  link_index.reserve(robot.links.size());
  for (int i = 0; i < n; ++i) link_index.emplace(robot.links[i].name, i);

  std::vector<int> parent_joint(n, kNone);
  std::vector<std::vector<int>> children(n);
  for (std::size_t j = 0; j < robot.joints.size(); ++j) {
    const Joint& joint = robot.joints[j];
    const auto parent = link_index.find(joint.parent);
    const auto child = link_index.find(joint.child);
    const std::string where = joint_element(joint) + ": ";
    if (parent == link_index.end()) {
      fail(robot.file, joint.line, joint_element(joint),
           where + "parent link " + quote(joint.parent) + " does not exist");
    }
    if (child == link_index.end()) {
      fail(robot.file, joint.line, joint_element(joint),
           where + "child link " + quote(joint.child) + " does not exist");
    }
    if (parent->second == child->second) {
      fail(robot.file, joint.line, joint_element(joint),
           where + "parent and child are the same link " + quote(joint.parent));
    }
    int& existing = parent_joint[child->second];
    if (existing != kNone) {
      const Joint& first = robot.joints[existing];
      fail(robot.file, joint.line, joint_element(joint),
           where + "link " + quote(joint.child) +
               " is the child of two joints: " + quote(first.name) + " (line " +
               std::to_string(first.line) + ") and " + quote(joint.name));
    }
    existing = static_cast<int>(j);
    children[parent->second].push_back(child->second);
  }

  std::vector<int> roots;
  for (int i = 0; i < n; ++i) {
    if (parent_joint[i] == kNone) roots.push_back(i);
  }
  if (roots.size() > 1) {
    std::string names;
    for (std::size_t i = 0; i < roots.size() && i < kMaxNamesInMessage; ++i) {
      names += (i ? ", " : "") + quote(robot.links[roots[i]].name);
    }
    if (roots.size() > kMaxNamesInMessage) {
      names += " and " + std::to_string(roots.size() - kMaxNamesInMessage) + " more";
    }
    const Link& second = robot.links[roots[1]];
    fail(robot.file, second.line, "link " + quote(second.name),
         "link " + quote(second.name) + ": is a second root; " + std::to_string(roots.size()) +
             " links are no joint's child (" + names + "), a URDF tree has exactly one");
  }
  const std::vector<bool> reached = reached_from(roots, children);
  if (!reached.empty()) {
    const int start =
        static_cast<int>(std::find(reached.begin(), reached.end(), false) - reached.begin());
    fail_cycle(robot, start, parent_joint, link_index);
  }
  robot.root = robot.links[roots.front()].name;

  check_mimics(robot);
  std::stable_sort(robot.warnings.begin(), robot.warnings.end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return a.line < b.line; });
}

}  // namespace casadyn::urdf::detail
