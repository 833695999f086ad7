// --mimic (docs/reduced_models.md): a model whose q and v are the independent joints',
// over the full model in which every mimic joint is an independent joint. The algorithms run
// on the full model at q_full = G q + o, v_full = G v (catalogue/mimic.hxx).
#include <unordered_map>

#include "casadyn/model/model.hpp"

namespace casadyn {

namespace {

bool moving(urdf::JointType type) {
  return type == urdf::JointType::revolute || type == urdf::JointType::continuous ||
         type == urdf::JointType::prismatic;
}

[[noreturn]] void fail(const urdf::Robot& robot, const urdf::Joint& joint, std::string message) {
  throw urdf::ParseError(urdf::Diagnostic{robot.file, joint.mimic->line, "<mimic>",
                                          "joint '" + joint.name + "' <mimic>: " + message});
}

// Every moving joint with a <mimic>, resolved through chains (a mimics b mimics c: q_a =
// m_a (m_b q_c + o_b) + o_a) to a target without one.
std::vector<MimicJoint> resolve(const urdf::Robot& robot) {
  std::unordered_map<std::string, const urdf::Joint*> by_name;
  for (const urdf::Joint& joint : robot.joints) by_name[joint.name] = &joint;
  std::vector<MimicJoint> out;
  for (const urdf::Joint& joint : robot.joints) {
    if (!joint.mimic || !moving(joint.type)) continue;  // a fixed joint's <mimic> is moot
    MimicJoint m{joint.name, joint.mimic->joint, joint.mimic->multiplier, joint.mimic->offset};
    const urdf::Joint* target = by_name.at(m.target);
    for (std::size_t steps = 0; target->mimic && moving(target->type); ++steps) {
      if (steps > robot.joints.size()) fail(robot, joint, "the mimic joints form a cycle");
      m.offset += m.multiplier * target->mimic->offset;
      m.multiplier *= target->mimic->multiplier;
      m.target = target->mimic->joint;
      target = by_name.at(m.target);
    }
    if (!moving(target->type))
      fail(robot, joint,
           "it follows the " + std::string(urdf::to_string(target->type)) + " joint '" + m.target +
               "'; --mimic needs a revolute, continuous or prismatic target");
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace

Model build_mimic_model(const urdf::Robot& robot, const ModelOptions& options) {
  const std::vector<MimicJoint> mimics = resolve(robot);
  std::unordered_map<std::string, const MimicJoint*> mimic_of;
  for (const MimicJoint& m : mimics) mimic_of[m.joint] = &m;
  // A locked target locks its mimic joints at multiplier * value + offset; a mimic joint is
  // no coordinate of its own and cannot be locked.
  ModelOptions full_options = options;
  full_options.mimic = false;
  std::unordered_map<std::string, double> locked;
  for (const LockedJoint& l : options.lock) {
    if (mimic_of.count(l.joint))
      throw ModelOptionError("--lock: joint '" + l.joint + "' mimics '" +
                             mimic_of.at(l.joint)->target + "' (--mimic): lock that joint");
    locked[l.joint] = l.value;
  }
  std::vector<MimicJoint> moving_mimics;
  for (const MimicJoint& m : mimics) {
    const auto it = locked.find(m.target);
    if (it != locked.end())
      full_options.lock.push_back({m.joint, m.multiplier * it->second + m.offset});
    else moving_mimics.push_back(m);
  }
  Model full = Model::from_urdf(robot, full_options);
  full.locked = options.lock;
  // the reader's "mimic is recorded but the joints stay independent" does not hold here
  std::vector<urdf::Diagnostic> warnings;
  for (urdf::Diagnostic& w : full.warnings)
    if (w.element != "<mimic>") warnings.push_back(std::move(w));
  full.warnings = warnings;

  Model reduced = full;
  std::unordered_map<std::string, const MimicJoint*> follows;
  for (const MimicJoint& m : moving_mimics) follows[m.joint] = &m;
  // The independent joints keep their order; a mimic joint's slices become empty.
  reduced.nq = reduced.nv = 0;
  std::unordered_map<std::string, int> reduced_body;
  for (std::size_t b = 0; b < reduced.bodies.size(); ++b) {
    JointModel& j = reduced.bodies[b].joint;
    reduced_body[j.name] = int(b);
    if (follows.count(j.name)) j.nq = j.nv = 0;
    j.idx_q = reduced.nq, j.idx_v = reduced.nv;
    reduced.nq += j.nq, reduced.nv += j.nv;
  }
  auto map = std::make_shared<MimicMap>();
  map->q_source.resize(std::size_t(full.nq)), map->v_source.resize(std::size_t(full.nv));
  map->q_multiplier.assign(std::size_t(full.nq), 1.0),
      map->q_offset.assign(std::size_t(full.nq), 0.0);
  map->v_multiplier.assign(std::size_t(full.nv), 1.0);
  for (std::size_t b = 0; b < full.bodies.size(); ++b) {
    const JointModel& f = full.bodies[b].joint;
    const auto m = follows.find(f.name);
    if (m == follows.end()) {
      const JointModel& r = reduced.bodies[b].joint;
      for (int k = 0; k < f.nq; ++k) {
        map->q_source[std::size_t(f.idx_q + k)] = r.idx_q + k;
        map->q_free.push_back(f.idx_q + k);
      }
      for (int k = 0; k < f.nv; ++k) {
        map->v_source[std::size_t(f.idx_v + k)] = r.idx_v + k;
        map->v_free.push_back(f.idx_v + k);
      }
      continue;
    }
    const JointModel& target =
        reduced.bodies[std::size_t(reduced_body.at(m->second->target))].joint;
    map->q_source[std::size_t(f.idx_q)] = target.idx_q;
    map->v_source[std::size_t(f.idx_v)] = target.idx_v;
    map->q_multiplier[std::size_t(f.idx_q)] = m->second->multiplier;
    map->q_offset[std::size_t(f.idx_q)] = m->second->offset;
    map->v_multiplier[std::size_t(f.idx_v)] = m->second->multiplier;
    map->joints.push_back(*m->second);
  }
  map->full = std::make_shared<const Model>(std::move(full));
  reduced.mimic = std::move(map);
  return reduced;
}

}  // namespace casadyn
