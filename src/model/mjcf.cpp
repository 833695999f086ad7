// Model::from_mjcf: MuJoCo's bodies and joints as the algorithms' tree (docs/mjcf.md).
//
// The algorithms' joints have a motion subspace S that is constant in the child frame (c_J = 0,
// model/jcalc.hxx). A MuJoCo body's joints are each of that kind, so a body with n joints
// becomes n bodies, the first n - 1 massless: each joint turns the body about its anchor in
// the frame the joints before it have left (mj_kinematics). A free joint is a translation
// (q = position, v = its rate, world axes) then a spherical joint (body-frame angular
// velocity), which is MuJoCo's qvel. A MuJoCo body without joints moves with its parent.
// Model::public_bodies keeps MuJoCo's bodies for the interface.
#include <cmath>
#include <filesystem>
#include <unordered_map>
#include <unordered_set>

#include "../urdf/numbers.hpp"
#include "build.hpp"
#include "casadyn/model/jcalc.hxx"
#include "casadyn/model/model.hpp"

namespace casadyn {

namespace {

Vec3<double> vec(const mjcf::Vec3& v) { return {v[0], v[1], v[2]}; }

// pos and quat (w x y z) as the child frame in its parent's; the identity stays exact.
Transform<double> placement(const mjcf::Vec3& pos, const mjcf::Quat& quat) {
  Transform<double> X;
  if (quat != mjcf::Quat{1, 0, 0, 0})
    X.R = detail::rotation_of_quaternion(quat[1], quat[2], quat[3], quat[0]);
  X.p = vec(pos);
  return X;
}

}  // namespace

class MjcfModelBuilder {
 public:
  MjcfModelBuilder(const mjcf::Model& description, const ModelOptions& options)
      : d_(description), options_(options) {}

  Model build() {
    if (options_.floating_base)
      throw ModelOptionError(
          "--floating does not apply to MJCF: the file says which bodies are free (<freejoint>)");
    if (options_.mimic) throw ModelOptionError("--mimic does not apply to MJCF (no mimic joints)");
    model_.name = d_.name.empty() ? std::filesystem::path(d_.file).stem().string() : d_.name;
    model_.urdf_file = d_.file;
    model_.format = "mjcf";
    for (const std::string& f : d_.files)
      if (f != d_.file) model_.included_files.push_back(f);
    model_.gravity = options_.gravity.value_or(vec(d_.gravity));
    model_.warnings = d_.warnings;
    model_.locked = options_.lock;
    check_locked();
    name_bodies();
    for (std::size_t i = 0; i < d_.bodies.size(); ++i) add_body(int(i));
    add_sites();
    set_q_spring();
    model_.singular_ = detail::singular_joints(model_);
    return std::move(model_);
  }

 private:
  // Unnamed bodies are body<i> (i the MuJoCo id); a site named like a body is <name>_site.
  void name_bodies() {
    for (std::size_t i = 0; i < d_.bodies.size(); ++i) {
      const std::string& name = d_.bodies[i].name;
      body_names_.push_back(name.empty() ? "body" + std::to_string(i + 1) : name);
      taken_.insert(body_names_.back());
    }
  }

  void add_body(int i) {
    const mjcf::Body& b = d_.bodies[std::size_t(i)];
    PublicBody pub;
    pub.name = body_names_[std::size_t(i)];
    pub.parent = b.parent;
    // where the MuJoCo body's frame sits at qpos0: in the algorithms' body its parent moves with
    const int parent_body = b.parent < 0 ? -1 : model_.public_bodies[std::size_t(b.parent)].body;
    const Transform<double> X_parent_public =
        b.parent < 0 ? Transform<double>()
                     : model_.public_bodies[std::size_t(b.parent)].X_body_public;
    Transform<double> X_parent_joint = X_parent_public * placement(b.pos, b.quat);
    int body = parent_body;
    for (std::size_t k = 0; k < b.joints.size(); ++k) {
      const mjcf::Joint& j = b.joints[k];
      JointModel joint = joint_model(j);
      if (const auto locked = locked_.find(joint.name); locked != locked_.end()) {
        // --lock: a fixed joint at its value, X_J(value - ref)
        const std::vector<double> q(std::size_t(joint.idx_q + 1), locked->second - j.ref);
        X_parent_joint = X_parent_joint * jcalc(joint, q);
        continue;
      }
      pub.joints.push_back(joint.name);
      add_public_joint(j, joint);
      if (j.type == mjcf::JointType::free) {
        // xpos and xquat are qpos itself (the body's pos and quat are only its qpos0)
        JointModel translation =
            make_joint(JointKind::translation, {1, 0, 0}, {0, 0, 0}, model_.nq, model_.nv);
        copy_parameters(joint, translation);
        body = push_body(pub.name + "/" + joint.name + ":translation", -1, Transform<double>(),
                         std::move(translation));
        joint.idx_q = model_.nq, joint.idx_v = model_.nv;
        X_parent_joint = Transform<double>();
      }
      if (j.type == mjcf::JointType::hinge || j.type == mjcf::JointType::slide) {
        // qpos0 = ref is the XML pose: X_J(q - ref) = X_J(-ref) X_J(q), the first factor constant
        const std::vector<double> minus_ref(std::size_t(joint.idx_q + 1), -j.ref);
        if (j.ref != 0.0) X_parent_joint = X_parent_joint * jcalc(joint, minus_ref);
      }
      body = push_body(pub.name + "/" + joint.name, body, X_parent_joint, std::move(joint));
      X_parent_joint = Transform<double>();
    }
    // the last of its algorithms' bodies is the MuJoCo body (X: a locked last joint's)
    if (body != parent_body) model_.bodies[std::size_t(body)].name = pub.name;
    pub.body = body;
    pub.X_body_public = X_parent_joint;
    // the body's inertia, about its centre of mass in the frame iquat, joins its algorithms' body
    const Transform<double> X_com = placement(b.ipos, b.iquat);
    const Sym3<double> I_principal(b.inertia[0], b.inertia[1], b.inertia[2], 0, 0, 0);
    pub.inertia = Inertia<double>::from_com(b.mass, X_com.p, I_principal.rotated(X_com.R));
    const Inertia<double> Y = pub.X_body_public.act(pub.inertia);
    if (body < 0) {
      model_.world_inertia += Y;
    } else {
      model_.bodies[std::size_t(body)].inertia += Y;
      model_.bodies[std::size_t(body)].mass += b.mass;
    }
    Frame frame;
    frame.name = pub.name;
    frame.body = body;
    frame.X_body_frame = pub.X_body_public;
    frame.parent = b.parent < 0 ? -1 : frame_of_body_[std::size_t(b.parent)];
    frame_of_body_.push_back(int(model_.frames.size()));
    model_.frames.push_back(std::move(frame));
    model_.public_bodies.push_back(std::move(pub));
  }

  int push_body(std::string name, int parent, const Transform<double>& X_parent_joint,
                JointModel joint) {
    model_.nq += joint.nq;
    model_.nv += joint.nv;
    Body body;
    body.name = std::move(name);
    body.parent = parent;
    body.X_parent_joint = X_parent_joint;
    body.joint = std::move(joint);
    model_.bodies.push_back(std::move(body));
    return model_.nb() - 1;
  }

  JointModel joint_model(const mjcf::Joint& j) {
    const int id = joint_count_++;
    JointModel joint;
    switch (j.type) {
      case mjcf::JointType::hinge:
        joint = make_joint(JointKind::revolute, vec(j.axis), vec(j.pos), model_.nq, model_.nv);
        break;
      case mjcf::JointType::slide:
        joint = make_joint(JointKind::prismatic, vec(j.axis), vec(j.pos), model_.nq, model_.nv);
        break;
      case mjcf::JointType::ball:
        joint = make_joint(JointKind::spherical, {1, 0, 0}, vec(j.pos), model_.nq, model_.nv);
        break;
      case mjcf::JointType::free:  // its rotation; add_body puts a translation before it
        joint = make_joint(JointKind::spherical, {1, 0, 0}, {0, 0, 0}, model_.nq, model_.nv);
        break;
    }
    joint.name = j.name.empty() ? "joint" + std::to_string(id) : j.name;
    joint.type = mjcf::to_string(j.type);
    copy_parameters_from(j, joint);
    return joint;
  }

  static void copy_parameters_from(const mjcf::Joint& j, JointModel& joint) {
    joint.damping = j.damping;
    joint.armature = j.armature;
    joint.stiffness = j.stiffness;
    joint.friction = j.frictionloss;
    if (j.limited && (j.type == mjcf::JointType::hinge || j.type == mjcf::JointType::slide)) {
      joint.limit.lower = j.range[0];
      joint.limit.upper = j.range[1];
    }
  }

  static void copy_parameters(const JointModel& from, JointModel& to) {
    to.name = from.name, to.type = from.type;
    to.damping = from.damping, to.armature = from.armature, to.friction = from.friction;
    to.stiffness = from.stiffness;
  }

  // MuJoCo's joint as the interface lists it: a free joint is one joint of 7 q and 6 v.
  void add_public_joint(const mjcf::Joint& j, const JointModel& joint) {
    JointModel pub = joint;
    pub.idx_q = model_.nq, pub.idx_v = model_.nv;
    if (j.type == mjcf::JointType::free) pub.nq = 7, pub.nv = 6;
    model_.public_joints.push_back(std::move(pub));
  }

  // qpos_spring: springref for hinge and slide joints, qpos0 for the others (a ball joint's
  // identity, a free joint's body pos and quat)
  void set_q_spring() {
    model_.q_spring.assign(std::size_t(model_.nq), 0.0);
    std::size_t j = 0;
    for (const mjcf::Body& b : d_.bodies)
      for (const mjcf::Joint& joint : b.joints) {
        if (!joint.name.empty() && locked_.count(joint.name)) continue;
        double* x = model_.q_spring.data() + model_.public_joints[j++].idx_q;
        switch (joint.type) {
          case mjcf::JointType::hinge:
          case mjcf::JointType::slide:
            x[0] = joint.springref;
            break;
          case mjcf::JointType::ball:
            x[0] = 1.0;
            break;
          case mjcf::JointType::free:
            for (int k = 0; k < 3; ++k) x[k] = b.pos[std::size_t(k)];
            for (int k = 0; k < 4; ++k) x[3 + k] = b.quat[std::size_t(k)];
            break;
        }
      }
  }

  // ModelOptions::lock: each a hinge or slide joint of the file, named once (as for URDF); a
  // value outside the joint's range is a warning.
  void check_locked() {
    for (const LockedJoint& lock : options_.lock) {
      const mjcf::Joint* found = nullptr;
      for (const mjcf::Body& b : d_.bodies)
        for (const mjcf::Joint& j : b.joints)
          if (j.name == lock.joint) found = &j;
      if (!found) throw ModelOptionError("--lock: no joint '" + lock.joint + "' in the MJCF");
      if (found->type != mjcf::JointType::hinge && found->type != mjcf::JointType::slide)
        throw ModelOptionError("--lock: joint '" + lock.joint + "' is " +
                               mjcf::to_string(found->type) +
                               "; only hinge and slide joints can be locked");
      if (!std::isfinite(lock.value))
        throw ModelOptionError("--lock: joint '" + lock.joint + "': the value is not finite");
      if (!locked_.emplace(lock.joint, lock.value).second)
        throw ModelOptionError("--lock: joint '" + lock.joint + "' is given twice");
      if (found->limited && (lock.value < found->range[0] || lock.value > found->range[1]))
        warn(found->line, "joint '" + lock.joint + "'",
             "joint '" + lock.joint + "' locked at " + urdf::detail::format_number(lock.value) +
                 ", outside its range [" + urdf::detail::format_number(found->range[0]) + ", " +
                 urdf::detail::format_number(found->range[1]) + "]");
    }
  }

  void warn(int line, std::string element, std::string message) {
    detail::warn(model_, options_.strict, d_.file, line, std::move(element), std::move(message));
  }

  void add_sites() {
    auto add = [&](const mjcf::Site& s, int public_body, int id) {
      std::string name = s.name.empty() ? "site" + std::to_string(id) : s.name;
      if (taken_.count(name)) {
        warn(s.line, "site '" + name + "'",
             "site '" + name + "' is named like a body: its frame is '" + name + "_site'");
        name += "_site";
      }
      taken_.insert(name);
      Frame frame;
      frame.name = std::move(name);
      const Transform<double> X = placement(s.pos, s.quat);
      if (public_body < 0) {
        frame.X_body_frame = X;
      } else {
        const PublicBody& pub = model_.public_bodies[std::size_t(public_body)];
        frame.body = pub.body;
        frame.X_body_frame = pub.X_body_public * X;
        frame.parent = frame_of_body_[std::size_t(public_body)];
      }
      model_.frames.push_back(std::move(frame));
    };
    int id = 0;  // MuJoCo's site ids: the world's sites, then each body's, in body order
    for (const mjcf::Site& s : d_.world_sites) add(s, -1, id++);
    for (std::size_t i = 0; i < d_.bodies.size(); ++i)
      for (const mjcf::Site& s : d_.bodies[i].sites) add(s, int(i), id++);
  }

  const mjcf::Model& d_;
  const ModelOptions& options_;
  Model model_;
  std::vector<std::string> body_names_;
  std::unordered_set<std::string> taken_;  // frame names
  std::vector<int> frame_of_body_;
  std::unordered_map<std::string, double> locked_;  // ModelOptions::lock
  int joint_count_ = 0;
};

Model Model::from_mjcf(const mjcf::Model& description, const ModelOptions& options) {
  return MjcfModelBuilder(description, options).build();
}

}  // namespace casadyn
