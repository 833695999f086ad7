#include "casadyn/model/model.hpp"

#include <cmath>
#include <unordered_map>

#include "../urdf/numbers.hpp"
#include "build.hpp"
#include "casadyn/model/jcalc.hxx"

namespace casadyn {

namespace {
constexpr double kSnap = 1e-15;
}  // namespace

Mat3<double> rotation_of_rpy(const urdf::Vec3& rpy) {
  const double cr = std::cos(rpy[0]), sr = std::sin(rpy[0]);
  const double cp = std::cos(rpy[1]), sp = std::sin(rpy[1]);
  const double cy = std::cos(rpy[2]), sy = std::sin(rpy[2]);
  Mat3<double> R;
  // Rz(yaw) Ry(pitch) Rx(roll)
  R(0, 0) = cy * cp, R(0, 1) = cy * sp * sr - sy * cr, R(0, 2) = cy * sp * cr + sy * sr;
  R(1, 0) = sy * cp, R(1, 1) = sy * sp * sr + cy * cr, R(1, 2) = sy * sp * cr - cy * sr;
  R(2, 0) = -sp, R(2, 1) = cp * sr, R(2, 2) = cp * cr;
  // cos(pi/2) of a full-precision pi/2 is 6e-17, not 0: entries that are rounding noise
  // about 0 or +-1 are made exact, so that the products with them fold away in the symbolic
  // expressions. Only noise: rpy written to a few digits (1.57079632679 leaves 4.9e-12) is
  // kept as written, as every other library reads it (forward dynamics amplifies such a
  // change by cond(M)).
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double& x = R(i, j);
      if (std::abs(x) < kSnap) x = 0.0;
      else if (std::abs(std::abs(x) - 1.0) < kSnap) x = x > 0 ? 1.0 : -1.0;
    }
  return R;
}

urdf::Vec3 rpy_of(const Mat3<double>& R) {
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  if (std::abs(std::cos(pitch)) < 1e-12) {  // gimbal lock: put everything into yaw
    return {0.0, pitch, std::atan2(-R(0, 1), R(1, 1))};
  }
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

Transform<double> transform_of(const urdf::Origin& origin) {
  // rpy = 0 gives the exact identity (no 1 - 1e-17 entries), so zero offsets fold away.
  Transform<double> X;
  if (origin.rpy != urdf::Vec3{0, 0, 0}) X.R = rotation_of_rpy(origin.rpy);
  X.p = {origin.xyz[0], origin.xyz[1], origin.xyz[2]};
  return X;
}

int Model::frame_index(const std::string& frame_name) const {
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].name == frame_name) return static_cast<int>(i);
  return -1;
}

std::vector<std::string> Model::leaf_links() const {
  std::vector<bool> is_parent(frames.size(), false);
  for (const Frame& f : frames)
    if (f.parent >= 0) is_parent[f.parent] = true;
  std::vector<std::string> leaves;
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (!is_parent[i]) leaves.push_back(frames[i].name);
  return leaves;
}

int Model::body_of_joint(const std::string& joint_name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].joint.name == joint_name) return static_cast<int>(i);
  return -1;
}

std::vector<double> Model::dof_armature() const {
  std::vector<double> armature(std::size_t(nv), 0.0);
  for (const Body& body : bodies)
    for (int k = 0; k < body.joint.nv; ++k)
      armature[std::size_t(body.joint.idx_v + k)] = body.joint.armature;
  return armature;
}

bool Model::additive() const {
  for (const Body& body : bodies)
    if (body.joint.kind != JointKind::revolute && body.joint.kind != JointKind::prismatic)
      return false;
  return true;
}

void Model::require_forward_dynamics() const {
  if (!singular_.empty()) throw ModelError("forward dynamics is singular: " + singular_.front());
}

std::vector<LockedJoint> parse_lock_list(const std::string& list) {
  std::vector<LockedJoint> out;
  if (list.empty()) return out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    const std::string item = list.substr(start, comma == std::string::npos ? comma : comma - start);
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ModelOptionError("--lock: '" + item + "' is not JOINT=VALUE");
    LockedJoint locked{item.substr(0, eq), 0.0};
    const std::string why = urdf::detail::parse_number(item.substr(eq + 1), locked.value);
    if (!why.empty()) throw ModelOptionError("--lock: joint '" + locked.joint + "': " + why);
    out.push_back(std::move(locked));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

namespace detail {

namespace {

// Why d = S^T IA S vanishes at every configuration, or "".
std::string singular_reason(const Body& b, const Inertia<double>& Yc, bool leaf) {
  const ArticulatedInertia<double> I = ArticulatedInertia<double>::from(Yc);
  const double scale =
      1.0 + std::abs(Yc.mass) + std::abs(Yc.I.xx) + std::abs(Yc.I.yy) + std::abs(Yc.I.zz);
  const double tol = 1e-12 * scale;
  if (std::abs(Yc.mass) <= tol && std::abs(Yc.I.xx) + std::abs(Yc.I.yy) + std::abs(Yc.I.zz) <= tol)
    return "its subtree has no mass and no inertia";
  if (!leaf) return "";
  // A leaf is one rigid body: its d is S^T I S, the same at every configuration.
  for (int k = 0; k < b.joint.nv; ++k) {
    const double d = dot(b.joint.S[k], I * b.joint.S[k]);
    if (d + b.joint.armature <= tol) {
      return b.joint.kind == JointKind::revolute
                 ? "body '" + b.name +
                       "' has no inertia about the joint axis (a point mass on the axis)"
                 : "body '" + b.name + "' has no inertia along joint direction " +
                       std::to_string(k);
    }
  }
  return "";
}

}  // namespace

void warn(Model& model, bool strict, const std::string& file, int line, std::string element,
          std::string message) {
  urdf::Diagnostic d;
  d.file = file;
  d.line = line;
  d.element = std::move(element);
  d.message = std::move(message);
  if (strict) throw urdf::ParseError(d);
  model.warnings.push_back(std::move(d));
}

std::vector<std::string> singular_joints(const Model& model) {
  const int nb = model.nb();
  // Composite rigid inertia of each subtree at q = 0, expressed in its body frame.
  std::vector<Inertia<double>> composite(nb);
  std::vector<bool> leaf(nb, true);
  for (int i = nb - 1; i >= 0; --i) {
    composite[i] += model.bodies[i].inertia;
    const int p = model.bodies[i].parent;
    if (p >= 0) {
      composite[p] += model.bodies[i].X_parent_joint.act(composite[i]);
      leaf[p] = false;
    }
  }
  std::vector<std::string> singular;
  for (int i = 0; i < nb; ++i) {
    const Body& b = model.bodies[i];
    const std::string why = singular_reason(b, composite[i], leaf[i]);
    if (!why.empty()) singular.push_back("joint '" + b.joint.name + "': " + why);
  }
  return singular;
}

}  // namespace detail

// Builds a Model from a URDF description: one depth-first pass (iterative, so a chain of
// tens of thousands of links cannot overflow the stack) that merges fixed joints.
class ModelBuilder {
 public:
  ModelBuilder(const urdf::Robot& robot, const ModelOptions& options)
      : robot_(robot), options_(options) {}

  Model build() {
    model_.name = robot_.name;
    model_.urdf_file = robot_.file;
    model_.floating_base = options_.floating_base;
    model_.gravity = options_.gravity.value_or(Vec3<double>{0.0, 0.0, -9.81});
    model_.warnings = robot_.warnings;
    model_.locked = options_.lock;
    index_links();
    check_locked();
    model_.frames.resize(robot_.links.size());
    for (std::size_t i = 0; i < robot_.links.size(); ++i)
      model_.frames[i].name = robot_.links[i].name;

    const int root = link_index_.at(robot_.root);
    if (options_.floating_base) {
      urdf::Joint root_joint;
      root_joint.name = "root_joint";
      root_joint.type = urdf::JointType::floating;
      root_joint.child = robot_.root;
      add_body(root_joint, -1, Transform<double>());
      attach_link(root, model_.nb() - 1, Transform<double>());
    } else {
      attach_link(root, -1, Transform<double>());
    }
    // Depth-first, children in the order their joints appear in the file.
    std::vector<int> stack;
    push_children(root, stack);
    while (!stack.empty()) {
      const urdf::Joint& joint = robot_.joints[stack.back()];
      stack.pop_back();
      const int parent_link = link_index_.at(joint.parent);
      const int child_link = link_index_.at(joint.child);
      model_.frames[child_link].parent = parent_link;
      const Frame& parent_frame = model_.frames[parent_link];
      const Transform<double> X_body_joint = parent_frame.X_body_frame * transform_of(joint.origin);
      const auto locked = locked_.find(joint.name);
      if (joint.type == urdf::JointType::fixed) {
        attach_link(child_link, parent_frame.body, X_body_joint);
      } else if (locked != locked_.end()) {
        // a locked joint is a fixed joint at origin · X_J(value)
        const JointModel jm = make_joint(joint, 0, 0);  // nq = 1
        const std::vector<double> q(std::size_t(jm.nq), locked->second);
        attach_link(child_link, parent_frame.body, X_body_joint * jcalc(jm, q));
      } else {
        add_body(joint, parent_frame.body, X_body_joint);
        attach_link(child_link, model_.nb() - 1, Transform<double>());
      }
      push_children(child_link, stack);
    }
    finish();
    return std::move(model_);
  }

 private:
  void index_links() {
    for (std::size_t i = 0; i < robot_.links.size(); ++i)
      link_index_[robot_.links[i].name] = int(i);
    children_.resize(robot_.links.size());
    for (std::size_t j = 0; j < robot_.joints.size(); ++j)
      children_[link_index_.at(robot_.joints[j].parent)].push_back(int(j));
  }

  // ModelOptions::lock: each joint named once, a revolute, continuous or prismatic joint of
  // the URDF; a value outside the joint's limits is a warning (Pinocchio does not check).
  void check_locked() {
    std::unordered_map<std::string, int> joint_index;
    for (std::size_t j = 0; j < robot_.joints.size(); ++j)
      joint_index[robot_.joints[j].name] = int(j);
    for (const LockedJoint& lock : options_.lock) {
      const auto found = joint_index.find(lock.joint);
      if (found == joint_index.end())
        throw ModelOptionError("--lock: no joint '" + lock.joint + "' in the URDF");
      const urdf::Joint& joint = robot_.joints[found->second];
      if (joint.type != urdf::JointType::revolute && joint.type != urdf::JointType::continuous &&
          joint.type != urdf::JointType::prismatic)
        throw ModelOptionError("--lock: joint '" + lock.joint + "' is " +
                               urdf::to_string(joint.type) +
                               "; only revolute, continuous and prismatic joints can be locked");
      if (!std::isfinite(lock.value))
        throw ModelOptionError("--lock: joint '" + lock.joint + "': the value is not finite");
      if (!locked_.emplace(lock.joint, lock.value).second)
        throw ModelOptionError("--lock: joint '" + lock.joint + "' is given twice");
      const urdf::Limit& limit = joint.limit;
      if (joint.type != urdf::JointType::continuous &&
          ((limit.lower && lock.value < *limit.lower) ||
           (limit.upper && lock.value > *limit.upper)))
        warn_at(joint.line, "joint '" + joint.name + "'",
                "joint '" + joint.name + "' locked at " + urdf::detail::format_number(lock.value) +
                    ", outside its limits [" +
                    (limit.lower ? urdf::detail::format_number(*limit.lower) : "-inf") + ", " +
                    (limit.upper ? urdf::detail::format_number(*limit.upper) : "inf") + "]");
    }
  }

  void push_children(int link, std::vector<int>& stack) const {
    const auto& joints = children_[link];
    for (auto it = joints.rbegin(); it != joints.rend(); ++it) stack.push_back(*it);
  }

  // The link's frame sits at X_body_link in `body`; its inertia joins that body's.
  void attach_link(int link, int body, const Transform<double>& X_body_link) {
    Frame& frame = model_.frames[link];
    frame.body = body;
    frame.X_body_frame = X_body_link;
    const urdf::Link& l = robot_.links[link];
    if (!l.inertial) return;
    const urdf::Inertial& in = *l.inertial;
    const Transform<double> X_link_com = transform_of(in.origin);
    const Sym3<double> I_com(in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz);
    // About the COM in link axes: R I R^T (the inertial frame's rpy counts).
    const Inertia<double> Y_link =
        Inertia<double>::from_com(in.mass, X_link_com.p, I_com.rotated(X_link_com.R));
    const Inertia<double> Y_body = X_body_link.act(Y_link);
    if (body < 0) {
      model_.world_inertia += Y_body;
    } else {
      model_.bodies[body].inertia += Y_body;
      model_.bodies[body].mass += in.mass;
    }
  }

  void add_body(const urdf::Joint& joint, int parent, const Transform<double>& X_parent_joint) {
    Body body;
    body.name = joint.child;
    body.parent = parent;
    body.X_parent_joint = X_parent_joint;
    body.joint = make_joint(joint, model_.nq, model_.nv);
    const JointModel& jm = body.joint;
    model_.nq += jm.nq;
    model_.nv += jm.nv;
    model_.bodies.push_back(std::move(body));
    body_line_.push_back(joint.line);
  }

  // Massless-body warnings, and the structurally singular joints.
  void finish() {
    for (int i = 0; i < model_.nb(); ++i) {
      const Body& b = model_.bodies[i];
      const Inertia<double>& Y = b.inertia;
      const double scale =
          std::abs(Y.mass) + std::abs(Y.I.xx) + std::abs(Y.I.yy) + std::abs(Y.I.zz);
      if (scale == 0.0) {
        warn(i, "body '" + b.name + "' of joint '" + b.joint.name + "' has no mass and no inertia");
      }
    }
    model_.singular_ = detail::singular_joints(model_);
  }

  void warn(int body, std::string message) {
    warn_at(body_line_[body], "joint '" + model_.bodies[body].joint.name + "'", std::move(message));
  }

  void warn_at(int line, std::string element, std::string message) {
    detail::warn(model_, options_.strict, robot_.file, line, std::move(element),
                 std::move(message));
  }

  const urdf::Robot& robot_;
  const ModelOptions& options_;
  Model model_;
  std::unordered_map<std::string, int> link_index_;
  std::vector<std::vector<int>> children_;  // joint indices per parent link, file order
  std::vector<int> body_line_;
  std::unordered_map<std::string, double> locked_;  // ModelOptions::lock
};

Model Model::from_urdf(const urdf::Robot& robot, const ModelOptions& options) {
  if (options.mimic) return build_mimic_model(robot, options);
  return ModelBuilder(robot, options).build();
}

Model Model::from_file(const std::string& path, const ModelOptions& options) {
  if (mjcf::is_mjcf_file(path)) {
    mjcf::ReadOptions read;
    read.strict = options.strict;
    return from_mjcf(mjcf::read_file(path, read), options);
  }
  urdf::ReadOptions read;
  read.strict = options.strict;
  return from_urdf(urdf::read_file(path, read), options);
}

}  // namespace casadyn
