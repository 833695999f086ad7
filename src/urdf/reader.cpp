// Reads <link> and <joint> elements into the plain description, checking each element.
#include "reader.hpp"

#include <tinyxml2.h>

#include <cmath>
#include <unordered_map>

#include "numbers.hpp"

namespace casadyn::urdf::detail {
namespace {

using tinyxml2::XMLElement;

std::string quote(const std::string& name) { return "'" + name + "'"; }

// Reads the children of <robot>. `owner_` names the link or joint being read ("joint
// 'elbow'"), so that every message says where it is.
class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}

  Robot read(const tinyxml2::XMLDocument& document);

 private:
  // Fails at element `e`: at the owner itself the element is the owner ("joint 'elbow'"),
  // at a child of it the tag ("<inertia>"), and the message starts with both.
  [[noreturn]] void fail_at(const XMLElement* e, const std::string& what) const;
  void warn_at(const XMLElement* e, const std::string& what);
  std::string element_of(const XMLElement* e) const;
  std::string context_of(const XMLElement* e) const;

  // The single child `tag` of `e`, null if absent; two of them are an error.
  const XMLElement* single_child(const XMLElement* e, const char* tag) const;
  const char* required_attribute(const XMLElement* e, const char* name) const;
  std::string required_name(const XMLElement* e) const;
  double number(const XMLElement* e, const char* name) const;
  std::optional<double> optional_number(const XMLElement* e, const char* name) const;
  Vec3 vec3(const XMLElement* e, const char* name, const Vec3& fallback) const;
  Origin origin(const XMLElement* parent) const;

  Link read_link(const XMLElement* e);
  Inertial read_inertial(const XMLElement* e);
  Joint read_joint(const XMLElement* e);
  std::string read_link_reference(const XMLElement* joint, const char* tag) const;
  JointType read_type(const XMLElement* e) const;
  void read_axis(const XMLElement* e, Joint& joint) const;
  void read_limit(const XMLElement* e, Joint& joint);
  Mimic read_mimic(const XMLElement* e) const;

  const std::string& file_;
  // Starts reading a <link> or <joint>: its name, which then names it in messages.
  std::string enter(const XMLElement* e, const char* kind) {
    owner_element_ = e;
    owner_.clear();
    std::string name = required_name(e);
    owner_ = std::string(kind) + " " + quote(name);
    return name;
  }
  const XMLElement* owner_element_ = nullptr;
  std::string owner_;
  std::vector<Diagnostic> warnings_;
};

std::string Reader::element_of(const XMLElement* e) const {
  if (e == owner_element_ && !owner_.empty()) return owner_;
  return std::string("<") + e->Name() + ">";
}

// The owner and the tags down to `e`: "link 'arm' <inertial> <mass>".
std::string Reader::context_of(const XMLElement* e) const {
  if (owner_.empty()) return element_of(e);
  std::string tags;
  for (const tinyxml2::XMLNode* node = e; node != nullptr && node != owner_element_;
       node = node->Parent()) {
    tags = std::string(" <") + node->Value() + ">" + tags;
  }
  return owner_ + tags;
}

void Reader::fail_at(const XMLElement* e, const std::string& what) const {
  fail(file_, e->GetLineNum(), element_of(e), context_of(e) + ": " + what);
}

void Reader::warn_at(const XMLElement* e, const std::string& what) {
  warnings_.push_back(
      Diagnostic{file_, e->GetLineNum(), element_of(e), context_of(e) + ": " + what});
}

const XMLElement* Reader::single_child(const XMLElement* e, const char* tag) const {
  const XMLElement* child = e->FirstChildElement(tag);
  if (child != nullptr) {
    if (const XMLElement* second = child->NextSiblingElement(tag)) {
      fail_at(second, std::string("second <") + tag + "> in " + element_of(e) +
                          " (the first is on line " + std::to_string(child->GetLineNum()) + ")");
    }
  }
  return child;
}

const char* Reader::required_attribute(const XMLElement* e, const char* name) const {
  const char* value = e->Attribute(name);
  if (value == nullptr) fail_at(e, std::string("missing attribute '") + name + "'");
  return value;
}

std::string Reader::required_name(const XMLElement* e) const {
  const char* name = e->Attribute("name");
  if (name == nullptr || *name == '\0') fail_at(e, "missing attribute 'name'");
  return name;
}

double Reader::number(const XMLElement* e, const char* name) const {
  double value = 0;
  const std::string why = parse_number(required_attribute(e, name), value);
  if (!why.empty()) fail_at(e, std::string("attribute '") + name + "': " + why);
  return value;
}

std::optional<double> Reader::optional_number(const XMLElement* e, const char* name) const {
  if (e->Attribute(name) == nullptr) return std::nullopt;
  return number(e, name);
}

Vec3 Reader::vec3(const XMLElement* e, const char* name, const Vec3& fallback) const {
  const char* text = e->Attribute(name);
  if (text == nullptr) return fallback;
  Vec3 value{};
  const std::string why = parse_vec3(text, value);
  if (!why.empty()) fail_at(e, std::string("attribute '") + name + "': " + why);
  return value;
}

Origin Reader::origin(const XMLElement* parent) const {
  Origin origin;
  if (const XMLElement* e = single_child(parent, "origin")) {
    origin.xyz = vec3(e, "xyz", origin.xyz);
    origin.rpy = vec3(e, "rpy", origin.rpy);
  }
  return origin;
}

Link Reader::read_link(const XMLElement* e) {
  Link link;
  link.line = e->GetLineNum();
  link.name = enter(e, "link");
  if (const XMLElement* inertial = single_child(e, "inertial")) {
    link.inertial = read_inertial(inertial);
  }
  return link;
}

Inertial Reader::read_inertial(const XMLElement* e) {
  Inertial inertial;
  inertial.line = e->GetLineNum();
  inertial.origin = origin(e);
  const XMLElement* mass = single_child(e, "mass");
  if (mass == nullptr) fail_at(e, "missing <mass>");
  inertial.mass = number(mass, "value");
  if (inertial.mass < 0) {
    fail_at(mass, "mass must not be negative (" + format_number(inertial.mass) + ")");
  }
  const XMLElement* inertia = single_child(e, "inertia");
  if (inertia == nullptr) fail_at(e, "missing <inertia>");
  inertial.ixx = number(inertia, "ixx");
  inertial.ixy = number(inertia, "ixy");
  inertial.ixz = number(inertia, "ixz");
  inertial.iyy = number(inertia, "iyy");
  inertial.iyz = number(inertia, "iyz");
  inertial.izz = number(inertia, "izz");
  const std::string problem = inertia_problem(inertial);
  if (!problem.empty()) warn_at(inertia, problem);
  return inertial;
}

JointType Reader::read_type(const XMLElement* e) const {
  const std::string type = required_attribute(e, "type");
  for (JointType t : {JointType::revolute, JointType::continuous, JointType::prismatic,
                      JointType::fixed, JointType::floating, JointType::planar}) {
    if (type == to_string(t)) return t;
  }
  fail_at(e, "unknown joint type " + quote(type) +
                 " (expected revolute, continuous, prismatic, fixed, floating or planar)");
}

std::string Reader::read_link_reference(const XMLElement* joint, const char* tag) const {
  const XMLElement* e = single_child(joint, tag);
  if (e == nullptr) fail_at(joint, std::string("missing <") + tag + ">");
  const std::string link = required_attribute(e, "link");
  if (link.empty()) fail_at(e, "attribute 'link' is empty");
  return link;
}

void Reader::read_axis(const XMLElement* e, Joint& joint) const {
  const Vec3 axis = vec3(e, "xyz", joint.axis);
  const double norm = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  if (norm == 0) {
    // Exporters write <axis xyz="0 0 0"/> on fixed joints; there the axis means nothing.
    if (joint.type == JointType::fixed || joint.type == JointType::floating) return;
    fail_at(e, "axis must not be zero");
  }
  joint.axis = {axis[0] / norm, axis[1] / norm, axis[2] / norm};
}

void Reader::read_limit(const XMLElement* e, Joint& joint) {
  const bool needs_limit = joint.type == JointType::revolute || joint.type == JointType::prismatic;
  if (e == nullptr) {
    if (needs_limit) {
      fail_at(owner_element_, std::string(to_string(joint.type)) + " joint needs a <limit>");
    }
    return;
  }
  joint.limit.lower = optional_number(e, "lower");
  joint.limit.upper = optional_number(e, "upper");
  if (needs_limit) {
    joint.limit.effort = number(e, "effort");
    joint.limit.velocity = number(e, "velocity");
  } else {
    joint.limit.effort = optional_number(e, "effort");
    joint.limit.velocity = optional_number(e, "velocity");
  }
  if (joint.limit.lower && joint.limit.upper && *joint.limit.lower > *joint.limit.upper) {
    warn_at(e, "lower limit " + format_number(*joint.limit.lower) + " is above upper limit " +
                   format_number(*joint.limit.upper));
  }
}

Mimic Reader::read_mimic(const XMLElement* e) const {
  Mimic mimic;
  mimic.line = e->GetLineNum();
  mimic.joint = required_attribute(e, "joint");
  if (mimic.joint.empty()) fail_at(e, "attribute 'joint' is empty");
  mimic.multiplier = optional_number(e, "multiplier").value_or(1);
  mimic.offset = optional_number(e, "offset").value_or(0);
  return mimic;
}

Joint Reader::read_joint(const XMLElement* e) {
  Joint joint;
  joint.line = e->GetLineNum();
  joint.name = enter(e, "joint");
  joint.type = read_type(e);
  joint.origin = origin(e);
  joint.parent = read_link_reference(e, "parent");
  joint.child = read_link_reference(e, "child");
  if (const XMLElement* axis = single_child(e, "axis")) read_axis(axis, joint);
  read_limit(single_child(e, "limit"), joint);
  if (const XMLElement* dynamics = single_child(e, "dynamics")) {
    joint.damping = optional_number(dynamics, "damping").value_or(0);
    joint.friction = optional_number(dynamics, "friction").value_or(0);
  }
  if (const XMLElement* mimic = single_child(e, "mimic")) joint.mimic = read_mimic(mimic);
  return joint;
}

Robot Reader::read(const tinyxml2::XMLDocument& document) {
  const XMLElement* root = document.RootElement();
  if (root == nullptr) fail(file_, 0, "<robot>", "no <robot> element");
  if (std::string(root->Name()) != "robot") {
    fail(file_, root->GetLineNum(), element_of(root),
         std::string("root element is <") + root->Name() + ">, expected <robot>");
  }
  Robot robot;
  robot.file = file_;
  const char* name = root->Attribute("name");
  if (name != nullptr && *name != '\0') {
    robot.name = name;
  } else {
    robot.name = "robot";
    warn_at(root, "missing attribute 'name'; the robot is called 'robot'");
  }
  std::unordered_map<std::string, int> link_lines, joint_lines;
  // Appends a link or joint, refusing a name already used by one of its kind.
  auto add = [this](const XMLElement* e, auto item, auto& list, auto& lines, const char* kind) {
    const auto [it, added] = lines.emplace(item.name, item.line);
    if (!added) {
      fail_at(e, std::string("duplicate ") + kind + " name (first defined on line " +
                     std::to_string(it->second) + ")");
    }
    list.push_back(std::move(item));
  };
  for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "link") add(e, read_link(e), robot.links, link_lines, "link");
    else if (tag == "joint") add(e, read_joint(e), robot.joints, joint_lines, "joint");
    // Everything else (material, gazebo, transmission, ...) does not matter for dynamics.
  }
  owner_element_ = nullptr;
  owner_.clear();
  if (robot.links.empty()) fail_at(root, "robot " + quote(robot.name) + " has no <link>");
  robot.warnings = std::move(warnings_);
  return robot;
}

}  // namespace

Robot read_document(const tinyxml2::XMLDocument& document, const std::string& file) {
  return Reader(file).read(document);
}

}  // namespace casadyn::urdf::detail
