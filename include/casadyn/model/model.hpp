// Layer 3: the kinematic tree the algorithms run on, built from a URDF or MJCF description.
// Bodies are in topological order (parent index < own index), fixed joints are merged
// (the child link stays a frame), and every moving joint owns a slice of q and v.
// Immutable after construction; the mutable scratch space is algorithms' Data.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "casadyn/mjcf/mjcf.hpp"
#include "casadyn/model/joint.hpp"
#include "casadyn/spatial/spatial.hpp"
#include "casadyn/urdf/urdf.hpp"

namespace casadyn {

// A moving body: the links rigidly attached to one moving joint's child, merged.
struct Body {
  std::string name;  // the child link of its joint
  int parent = -1;   // index in Model::bodies, -1 for the world
  JointModel joint;
  Transform<double> X_parent_joint;  // joint frame in the parent body's frame
  Inertia<double> inertia;           // merged inertia about the body origin, body axes
  double mass = 0;
};

// Every URDF link is a frame, rigidly attached to a body (or to the world: body -1).
struct Frame {
  std::string name;
  int body = -1;
  Transform<double> X_body_frame;
  int parent = -1;  // the frame of the parent link in the URDF tree, -1 for the root link
};

// A body as the model's interface numbers them (f_ext columns, inertial parameters, the
// manifest's bodies) where that is not Model::bodies: MJCF's, one per MuJoCo body, each moving
// with one of the algorithms' bodies. Those add a massless body before each joint of a MuJoCo
// body but its last (a body with several joints; a free joint is a translation and a
// spherical joint), and a MuJoCo body without joints moves with its parent's.
struct PublicBody {
  std::string name;
  int parent = -1;                  // index in Model::public_bodies, -1 for the world
  std::vector<std::string> joints;  // its joints, in q order (none: welded to its parent)
  int body = -1;                    // the algorithms' body it moves with, -1 for the world
  Transform<double> X_body_public;  // its frame in that body's
  Inertia<double> inertia;          // about its origin, its axes (its inertial parameters; .mass)
};

struct BaseParameters;      // algorithms/base_parameters.hpp
struct BaseParameterCache;  // algorithms/base_parameters.cpp

// A joint held at a value (--lock JOINT=VALUE): replaced by a fixed joint whose origin is
// origin · X_J(value) (Pinocchio's buildReducedModel).
struct LockedJoint {
  std::string joint;
  double value = 0;  // the angle (revolute, continuous) or the displacement (prismatic)
};

struct ModelOptions {
  bool floating_base = false;  // a floating joint "root_joint" between the world and the root
  // in the world frame; absent: MJCF's <option gravity>, or (0, 0, -9.81)
  std::optional<Vec3<double>> gravity;
  bool strict = false;  // model warnings become errors
  // Reduced model (docs/reduced_models.md): revolute, continuous and prismatic
  // joints of the URDF held at these values, each named once.
  std::vector<LockedJoint> lock;
  // Mimic joints resolved (q_mimic = multiplier · q_target + offset); otherwise independent
  bool mimic = false;
};

class Model;

// A mimic joint of --mimic, its target resolved through chains (never a mimic joint itself).
struct MimicJoint {
  std::string joint, target;
  double multiplier = 1, offset = 0;
};

// --mimic (docs/reduced_models.md): the model's q and v are those of the independent
// joints; the algorithms run on `full`, where every mimic joint is an independent joint, at
// q_full = G q + o, v_full = G v (catalogue/mimic.hxx). Per entry of the full q (v): the entry
// of the model's q (v) it follows, and its multiplier and offset (1 and 0 where it is the
// entry of an independent joint). The model's own mimic joints have empty q and v slices
// (JointModel nq = nv = 0): no algorithm runs on that model directly.
struct MimicMap {
  std::shared_ptr<const Model> full;
  std::vector<int> q_source, v_source;
  std::vector<double> q_multiplier, q_offset, v_multiplier;
  std::vector<int> q_free, v_free;  // the full entries of the model's q, v entries
  std::vector<MimicJoint> joints;   // in the full model's q order
};

// An error in building or using a model (names the joint or the body at fault).
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A model option that cannot apply to this URDF (a locked joint that does not exist, is
// fixed, floating or planar, or is named twice; a malformed --lock list): bad usage.
class ModelOptionError : public ModelError {
 public:
  using ModelError::ModelError;
};

// "JOINT=VALUE,JOINT=VALUE" (the CLI's --lock) as a list; an empty text is an empty list.
// Throws ModelOptionError on an empty item, a missing '=' or name, or a value that is not a
// finite number.
std::vector<LockedJoint> parse_lock_list(const std::string& list);

// The model of ModelOptions::mimic (src/model/mimic.cpp; Model::from_urdf calls it). Throws
// urdf::ParseError for a mimic cycle or a mimic of a fixed joint, ModelOptionError for a
// locked mimic joint.
Model build_mimic_model(const urdf::Robot& robot, const ModelOptions& options);

class Model {
 public:
  // Builds the tree. Throws urdf::ParseError where the description cannot be a model, or
  // (strict) where it has warnings.
  static Model from_urdf(const urdf::Robot& robot, const ModelOptions& options = {});
  // MJCF (docs/mjcf.md): q is MuJoCo's qpos, v its qvel (model/mjcf.cpp).
  static Model from_mjcf(const mjcf::Model& description, const ModelOptions& options = {});
  // A file whose root element is <mujoco> is read as MJCF, any other as URDF.
  static Model from_file(const std::string& path, const ModelOptions& options = {});

  std::string name;
  std::string urdf_file;                    // the model's file, URDF or MJCF
  std::string format = "urdf";              // "urdf" or "mjcf"
  std::vector<std::string> included_files;  // MJCF: its includes (hashed with the file)
  bool floating_base = false;
  Vec3<double> gravity;
  int nq = 0, nv = 0;
  std::vector<Body> bodies;
  std::vector<Frame> frames;               // one per URDF link, in file order
  Inertia<double> world_inertia;           // links fixed to the world (no effect on the dynamics)
  std::vector<urdf::Diagnostic> warnings;  // the reader's and the model's
  std::vector<LockedJoint> locked;         // ModelOptions::lock (manifest model_options)
  std::shared_ptr<const MimicMap> mimic;   // ModelOptions::mimic; null without
  // base_parameters(model, options)'s results, each computed on first use (a cache: the
  // model's meaning does not change); reset it after changing a copy's inertias
  mutable std::shared_ptr<const BaseParameterCache> base_parameters_cache;

  // MJCF: MuJoCo's bodies and joints (a free joint is one joint of 7 q and 6 v entries);
  // empty for URDF, whose interface bodies and joints are `bodies` and their joints
  std::vector<PublicBody> public_bodies;
  std::vector<JointModel> public_joints;
  // MJCF: the configuration where the joints' springs rest (MuJoCo's qpos_spring, nq); empty
  // for URDF (no springs)
  std::vector<double> q_spring;

  int nb() const { return static_cast<int>(bodies.size()); }
  // The interface's bodies: f_ext has this many columns, pi ten entries per body
  int n_public_bodies() const {
    return public_bodies.empty() ? nb() : static_cast<int>(public_bodies.size());
  }
  // -1 where there is none
  int frame_index(const std::string& frame_name) const;
  // Links that are no joint's parent, in file order.
  std::vector<std::string> leaf_links() const;
  int body_of_joint(const std::string& joint_name) const;
  // The joints' armature per v index (all zero for URDF).
  std::vector<double> dof_armature() const;
  // Every joint is revolute or prismatic: q is a plain vector, q (+) dv = q + dv, and a raw
  // derivative in q is the tangent one.
  bool additive() const;

  // Throws ModelError naming the joint where forward dynamics is structurally singular
  // (d = S^T IA S vanishes at every configuration).
  void require_forward_dynamics() const;
  // Joint names with that problem, and why, for `info`.
  const std::vector<std::string>& singular_joints() const { return singular_; }

 private:
  std::vector<std::string> singular_;
  friend class ModelBuilder;
  friend class MjcfModelBuilder;
};

// URDF rpy of a rotation matrix (R = Rz(yaw) Ry(pitch) Rx(roll)), and back.
urdf::Vec3 rpy_of(const Mat3<double>& R);
Mat3<double> rotation_of_rpy(const urdf::Vec3& rpy);
Transform<double> transform_of(const urdf::Origin& origin);

}  // namespace casadyn
