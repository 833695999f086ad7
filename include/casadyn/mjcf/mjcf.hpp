// Layer 1: reads MJCF (MuJoCo's XML) into a plain description of bodies, joints and sites,
// with MuJoCo's compiler applied (defaults, orientations, includes, inertia from geoms,
// settotalmass, ...): every number here is the one MuJoCo's compiled mjModel holds. No
// dynamics here: the model layer turns this description into a kinematic tree.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "casadyn/urdf/urdf.hpp"  // Diagnostic, ParseError: one error type for every reader

namespace casadyn::mjcf {

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  // w, x, y, z (MuJoCo's order), unit

enum class JointType { hinge, slide, ball, free };

// Name as written in MJCF ("hinge", ...).
const char* to_string(JointType type);

struct Joint {
  std::string name;  // "" where the file gives none
  JointType type = JointType::hinge;
  Vec3 pos{0, 0, 0};   // the anchor in the body frame (jnt_pos)
  Vec3 axis{0, 0, 1};  // unit, body frame (jnt_axis); unused for ball and free
  // hinge and slide: qpos0 (ref) and qpos_spring (springref), in radians or metres
  double ref = 0, springref = 0;
  double stiffness = 0, frictionloss = 0;
  // per dof (1 for hinge and slide, 3 for ball, 6 for free), as MuJoCo's dof_* arrays
  double damping = 0, armature = 0;
  bool limited = false;      // after autolimits
  double range[2] = {0, 0};  // radians or metres (ball: the angle's upper bound in range[1])
  int line = 0;
};

struct Site {
  std::string name;       // "" where the file gives none
  Vec3 pos{0, 0, 0};      // in its body's frame (site_pos)
  Quat quat{1, 0, 0, 0};  // site_quat
  int line = 0;
};

struct Body {
  std::string name;           // "" where the file gives none (the model layer names it body<id>)
  int parent = -1;            // index in Model::bodies, -1 for the world
  Vec3 pos{0, 0, 0};          // body_pos: the body frame in its parent's, at qpos0
  Quat quat{1, 0, 0, 0};      // body_quat
  std::vector<Joint> joints;  // in file order (MuJoCo's)
  bool mocap = false;
  // After the compiler (inertiafromgeom, boundmass, boundinertia, balanceinertia,
  // settotalmass): body_mass, body_ipos, body_iquat, body_inertia (the principal moments
  // about the centre of mass, in the frame iquat).
  double mass = 0;
  Vec3 ipos{0, 0, 0};
  Quat iquat{1, 0, 0, 0};
  Vec3 inertia{0, 0, 0};
  std::vector<Site> sites;  // in file order
  int line = 0;
};

struct Model {
  std::string name;  // <mujoco model=...>, "" where absent
  std::string file;  // as given to the reader
  // Every file read (the model, its includes, meshes), for the hash of the cache key.
  std::vector<std::string> files;
  Vec3 gravity{0, 0, -9.81};  // <option gravity>
  // MuJoCo's bodies without the world, in MuJoCo's order (body id i + 1 is bodies[i]):
  // depth-first, children in file order, so a parent comes before its children.
  std::vector<Body> bodies;
  std::vector<Site> world_sites;  // sites of <worldbody>
  // What the file has that the dynamics does not model (tendons, actuators, equality
  // constraints, frictionloss, fluid forces, contacts), one warning each, and the other
  // warnings; sorted by line.
  std::vector<urdf::Diagnostic> warnings;
};

struct ReadOptions {
  bool strict = false;  // warnings become errors (the first one is thrown)
};

// True where the file's root element is <mujoco> (false where it cannot be read or parsed:
// the URDF reader then reports the error).
bool is_mjcf_file(const std::string& path);
// The same for text.
bool is_mjcf_text(const std::string& text);

// Reads an MJCF file (includes and meshes relative to it, as MuJoCo resolves them). Throws
// urdf::ParseError ("FILE:LINE: error: ...") on any error, including what the reader does not
// support (named, never skipped).
Model read_file(const std::string& path, const ReadOptions& options = {});

// Reads MJCF text; `file` names it in diagnostics, includes are relative to `directory`.
Model read_string(const std::string& text, const ReadOptions& options = {},
                  const std::string& file = "<string>", const std::string& directory = ".");

}  // namespace casadyn::mjcf
