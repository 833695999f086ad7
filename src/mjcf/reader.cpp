// Reads the MJCF element tree: <compiler>, <option>, <default> classes, assets, and the body
// tree with each element placed in its body's frame (the compiler step, compile.cpp, then
// combines the masses).
#include "reader.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <string_view>
#include <system_error>

#include "../urdf/numbers.hpp"

namespace casadyn::mjcf::detail {
namespace {

using Words = std::initializer_list<std::string_view>;

constexpr double kPi = 3.14159265358979323846;

// The attributes MuJoCo 4.0.0's schema accepts on the elements read here (mj_printSchema).
// The orientation attributes are in each list where the element has them.
constexpr std::string_view kOrientation = "quat axisangle xyaxes zaxis euler";
constexpr std::string_view kBodyAttributes =
    "name childclass pos mocap gravcomp sleep simple fuse user";
constexpr std::string_view kFrameAttributes = "name childclass pos";
constexpr std::string_view kInertialAttributes = "pos mass diaginertia fullinertia";
constexpr std::string_view kJointAttributes =
    "type group pos axis springdamper limited actuatorfrclimited solreflimit solimplimit "
    "solreffriction solimpfriction stiffness range actuatorfrcrange actuatorgravcomp margin "
    "ref springref armature damping frictionloss user springyield";
constexpr std::string_view kFreejointAttributes = "name group align";
constexpr std::string_view kGeomAttributes =
    "type contype conaffinity condim group priority size material friction mass density "
    "shellinertia solmix solref solimp margin gap fromto pos hfield mesh fitscale rgba "
    "fluidshape fluidcoef user adhesion surfacevel castshadow";
constexpr std::string_view kSiteAttributes = "type group pos material size fromto rgba user mesh";
constexpr std::string_view kMeshAttributes =
    "content_type file vertex normal texcoord face refpos refquat scale smoothnormal maxhullvert "
    "inertia builtin params material";
constexpr std::string_view kDefaultMeshAttributes = "scale maxhullvert inertia";
constexpr std::string_view kCompilerAttributes =
    "alignfree angle assetdir autolimits balanceinertia boundinertia boundmass conflict "
    "coordinate discardvisual eulerseq fitaabb fusestatic inertiafromgeom inertiagrouprange "
    "meshdir passthrough savecanonical savecompiled saveinertial settotalmass strippath "
    "texturedir usethread";
constexpr std::string_view kOptionAttributes =
    "actuatorgroupdisable ccd_iterations ccd_tolerance cone density gravity impratio "
    "integrator iterations jacobian ls_iterations ls_tolerance magnetic noslip_iterations "
    "noslip_tolerance o_friction o_margin o_solimp o_solref sdf_initpoints sdf_iterations "
    "sleep_tolerance solver timestep tolerance viscosity wind";

// The children that <mujoco>, <default> and <asset> may have.
constexpr std::string_view kSections =
    "compiler option size statistic visual default extension custom asset contact deformable "
    "equality tendon actuator sensor keyframe worldbody";
constexpr std::string_view kDefaultChildren =
    "mesh texture material joint geom site camera light pair equality tendon general motor "
    "position velocity intvelocity orientation pid damper cylinder muscle adhesion dcmotor";
constexpr std::string_view kAssetChildren = "mesh hfield skin texture material model";

// Word lists are space-separated.
bool contains(std::string_view words, std::string_view word) {
  std::size_t start = 0;
  while (start <= words.size()) {
    const std::size_t end = std::min(words.find(' ', start), words.size());
    if (words.substr(start, end - start) == word) return true;
    start = end + 1;
  }
  return false;
}

std::string list(std::string_view words) {
  std::string text(words);
  for (std::size_t i = text.find(' '); i != std::string::npos; i = text.find(' ', i + 2)) {
    text.replace(i, 1, ", ");
  }
  return text;
}

std::string list(Words words) {
  std::string text;
  for (std::string_view w : words) text += (text.empty() ? "" : " ") + std::string(w);
  return list(text);
}

std::string quote(std::string_view text) { return "'" + std::string(text) + "'"; }

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::vector<std::string_view> tokens(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && is_space(text[i])) ++i;
    std::size_t j = i;
    while (j < text.size() && !is_space(text[j])) ++j;
    if (j > i) out.push_back(text.substr(i, j - i));
    i = j;
  }
  return out;
}

const Words kGeomTypes = {"plane",    "hfield", "sphere", "capsule", "ellipsoid",
                          "cylinder", "box",    "mesh",   "sdf"};
// MuJoCo's mjGEOMINFO: how many of size's numbers each type uses.
const int kGeomSizes[] = {3, 0, 1, 2, 3, 2, 3, 0, 0};

// Where the elements being read are: their body, their class, the frames around them.
struct Scope {
  int body = -1;  // index in Model::bodies; -1: the world
  const Defaults* defaults = nullptr;
  bool in_frame = false;
  Pose frame;         // the enclosing frames, in the body's frame
  std::string owner;  // " in body 'thigh'", for messages
};

class Reader {
 public:
  Reader(const Document& document, Model& model) : document_(document), model_(model) {}
  std::vector<BodyState> read();
  const CompilerOptions& compiler() const { return compiler_; }
  std::vector<MeshAsset> take_meshes() { return std::move(meshes_); }

 private:
  const std::string& file_of(const Node& n) const {
    return document_.files[static_cast<std::size_t>(n.file)];
  }
  // "joint 'hip'" where the element has a name, else "<joint>".
  static std::string describe(const Node& n) {
    const char* name = n.attribute("name");
    if (name != nullptr && *name != '\0') return n.tag() + " " + quote(name);
    return "<" + n.tag() + ">";
  }
  [[noreturn]] void fail_at(const Node& n, const std::string& where,
                            const std::string& what) const {
    fail(file_of(n), n.line(), describe(n), where + ": " + what);
  }
  // One warning per kind of thing that is not modelled, at its first place.
  void warn_once(const std::string& kind, const Node& n, const std::string& message) {
    if (!warned_.insert(kind).second) return;
    model_.warnings.push_back(urdf::Diagnostic{file_of(n), n.line(), describe(n), message});
  }

  // `element`: also name and class (which class defaults do not take).
  void check_attributes(const Node& n, std::string_view allowed, bool orientation,
                        const std::string& where, bool element = false) const;
  void check_children(const Node& n, std::string_view allowed, const std::string& where) const;
  int numbers(const Node& n, const char* name, double* out, int max, bool exact,
              const std::string& where) const;
  bool number(const Node& n, const char* name, double& out, const std::string& where) const {
    return numbers(n, name, &out, 1, true, where) == 1;
  }
  bool integer(const Node& n, const char* name, int& out, const std::string& where) const;
  int keyword(const Node& n, const char* name, Words words, const std::string& where) const;
  bool boolean(const Node& n, const char* name, bool& out, const std::string& where) const;
  bool automatic(const Node& n, const char* name, Auto& out, const std::string& where) const;
  void orientation(const Node& n, Orientation& o, const std::string& where) const;
  Quat resolved(const Node& n, const Orientation& o, const std::string& where) const;

  void read_compiler(const Node& n);
  void read_option(const Node& n);
  void read_default(const Node& n, Defaults& target);
  void read_asset(const Node& n);
  void read_joint_spec(const Node& n, JointSpec& joint, const std::string& where) const;
  void read_geom_spec(const Node& n, GeomSpec& geom, const std::string& where) const;
  void read_site_spec(const Node& n, SiteSpec& site, const std::string& where) const;
  void read_mesh_spec(const Node& n, MeshSpec& mesh, const std::string& where) const;
  void read_mesh(const Node& n, const std::string& name);

  const Defaults& class_of(const Node& n, const Scope& scope) const;
  const Defaults& childclass_of(const Node& n, const Scope& scope) const;
  void read_children(const Node& n, const Scope& scope);
  void read_body(const Node& n, const Scope& scope);
  void read_frame(const Node& n, const Scope& scope);
  void read_inertial(const Node& n, const Scope& scope);
  void add_joint(const Node& n, const Scope& scope);
  void add_freejoint(const Node& n, const Scope& scope);
  Joint compile_joint(const Node& n, const JointSpec& spec, const Scope& scope,
                      const std::string& where) const;
  void add_geom(const Node& n, const Scope& scope);
  void add_site(const Node& n, const Scope& scope);
  std::array<double, 3> fromto_pose(const Node& n, GeomType type, const std::array<double, 6>& ft,
                                    const Vec3& pos, std::array<double, 3> size, Pose& pose,
                                    const std::string& where) const;

  // Names are unique per kind (body, joint, geom, site), as MuJoCo requires.
  void unique_name(const Node& n, const std::string& kind, const std::string& where);

  const Document& document_;
  Model& model_;
  CompilerOptions compiler_;
  std::map<std::string, Defaults> classes_;  // "main": the top-level <default>
  std::map<std::string, std::array<double, 4>> hfields_;
  std::vector<MeshAsset> meshes_;
  std::map<std::string, int> mesh_index_;  // name -> index in meshes_
  std::set<std::string> warned_;
  std::vector<BodyState> states_;
  std::map<std::string, std::string> names_;  // "body 'torso'" -> where it is first
};

void Reader::unique_name(const Node& n, const std::string& kind, const std::string& where) {
  const char* name = n.attribute("name");
  if (name == nullptr || *name == '\0') return;
  const std::string place = file_of(n) + ":" + std::to_string(n.line());
  const auto [it, added] = names_.emplace(kind + " " + quote(name), place);
  if (!added) {
    fail_at(n, where,
            "repeated " + kind + " name " + quote(name) + " (the first is at " + it->second + ")");
  }
}

void Reader::check_attributes(const Node& n, std::string_view allowed, bool orientation,
                              const std::string& where, bool element) const {
  for (const tinyxml2::XMLAttribute* a = n.xml->FirstAttribute(); a; a = a->Next()) {
    const std::string_view name = a->Name();
    if (contains(allowed, name) || (orientation && contains(kOrientation, name)) ||
        (element && (name == "name" || name == "class"))) {
      continue;
    }
    fail_at(n, where, "unrecognized attribute " + quote(name));
  }
}

void Reader::check_children(const Node& n, std::string_view allowed,
                            const std::string& where) const {
  for (const Node& c : n.children) {
    if (!contains(allowed, c.tag())) {
      fail_at(c, describe(c),
              "unrecognized element in " + where + " (expected one of " + list(allowed) + ")");
    }
  }
}

int Reader::numbers(const Node& n, const char* name, double* out, int max, bool exact,
                    const std::string& where) const {
  const char* text = n.attribute(name);
  if (text == nullptr) return 0;
  const std::vector<std::string_view> parts = tokens(text);
  if (parts.empty()) return 0;  // MuJoCo reads an empty value as absent
  const int count = static_cast<int>(parts.size());
  const std::string attribute = std::string("attribute ") + quote(name) + ": ";
  if (count > max || (exact && count < max)) {
    fail_at(n, where,
            attribute + "expected " + (exact ? "" : "at most ") + std::to_string(max) +
                (max == 1 ? " number" : " numbers") + ", got " + std::to_string(count) + " (" +
                quote(text) + ")");
  }
  for (int i = 0; i < count; ++i) {
    double value = 0;
    const std::string why = urdf::detail::parse_number(parts[static_cast<std::size_t>(i)], value);
    if (!why.empty()) fail_at(n, where, attribute + why);
    out[i] = value;
  }
  return count;
}

bool Reader::integer(const Node& n, const char* name, int& out, const std::string& where) const {
  const char* text = n.attribute(name);
  if (text == nullptr) return false;
  const std::vector<std::string_view> parts = tokens(text);
  if (parts.empty()) return false;
  int value = 0;
  const std::string_view token = parts[0];
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (parts.size() != 1 || ec != std::errc() || end != token.data() + token.size()) {
    fail_at(n, where,
            std::string("attribute ") + quote(name) + ": expected an integer, got " + quote(text));
  }
  out = value;
  return true;
}

int Reader::keyword(const Node& n, const char* name, Words words, const std::string& where) const {
  const char* text = n.attribute(name);
  if (text == nullptr) return -1;
  int index = 0;
  for (std::string_view w : words) {
    if (w == text) return index;
    ++index;
  }
  fail_at(n, where,
          std::string("attribute ") + quote(name) + ": invalid keyword " + quote(text) +
              " (expected " + list(words) + ")");
}

bool Reader::boolean(const Node& n, const char* name, bool& out, const std::string& where) const {
  const int k = keyword(n, name, {"false", "true"}, where);
  if (k >= 0) out = k == 1;
  return k >= 0;
}

bool Reader::automatic(const Node& n, const char* name, Auto& out, const std::string& where) const {
  const int k = keyword(n, name, {"false", "true", "auto"}, where);
  if (k >= 0) out = static_cast<Auto>(k);
  return k >= 0;
}

void Reader::orientation(const Node& n, Orientation& o, const std::string& where) const {
  struct Alternative {
    const char* name;
    Orientation::Kind kind;
    int count;
  };
  static const Alternative alternatives[] = {{"axisangle", Orientation::Kind::axisangle, 4},
                                             {"xyaxes", Orientation::Kind::xyaxes, 6},
                                             {"zaxis", Orientation::Kind::zaxis, 3},
                                             {"euler", Orientation::Kind::euler, 3}};
  std::string given;
  for (const char* name : {"quat", "axisangle", "xyaxes", "zaxis", "euler"}) {
    if (n.attribute(name) != nullptr) given += (given.empty() ? "" : ", ") + std::string(name);
  }
  if (given.find(',') != std::string::npos) {
    fail_at(n, where, "multiple orientation specifiers are not allowed (" + given + ")");
  }
  // An orientation given here replaces the class's.
  Quat quat{};
  if (numbers(n, "quat", quat.data(), 4, true, where) > 0) {
    if (quat[0] == 0 && quat[1] == 0 && quat[2] == 0 && quat[3] == 0) {
      fail_at(n, where, "attribute 'quat': zero quaternion is not allowed");
    }
    o = Orientation{};
    o.quat = quat;
  }
  for (const Alternative& a : alternatives) {
    std::array<double, 6> values{};
    if (numbers(n, a.name, values.data(), a.count, true, where) > 0) {
      o = Orientation{};
      o.kind = a.kind;
      o.values = values;
    }
  }
}

Quat Reader::resolved(const Node& n, const Orientation& o, const std::string& where) const {
  Quat quat{1, 0, 0, 0};
  const std::string why = resolve(o, compiler_.degree, compiler_.eulerseq, quat);
  if (!why.empty()) fail_at(n, where, "orientation: " + why);
  return quat;
}

void Reader::read_compiler(const Node& n) {
  const std::string where = "<compiler>";
  check_attributes(n, kCompilerAttributes, false, where);
  check_children(n, "lengthrange", where);
  if (keyword(n, "coordinate", {"local", "global"}, where) == 1) {
    fail_at(n, where,
            "coordinate='global' is not supported (MuJoCo 4 refuses it too: load and save the "
            "model in MuJoCo 2.3.3 or older to convert it)");
  }
  const int angle = keyword(n, "angle", {"radian", "degree"}, where);
  if (angle >= 0) compiler_.degree = angle == 1;
  if (const char* seq = n.attribute("eulerseq")) {
    const std::string text = seq;
    if (text.size() != 3 || text.find_first_not_of("xyzXYZ") != std::string::npos) {
      fail_at(n, where, "attribute 'eulerseq': expected 3 of x, y, z, X, Y, Z, got " + quote(text));
    }
    compiler_.eulerseq = text;
  }
  automatic(n, "inertiafromgeom", compiler_.inertiafromgeom, where);
  double range[2];
  if (numbers(n, "inertiagrouprange", range, 2, true, where) > 0) {
    for (int i = 0; i < 2; ++i) {
      if (range[i] != std::floor(range[i]) || std::abs(range[i]) > 1e9) {
        fail_at(n, where, "attribute 'inertiagrouprange': expected 2 integers");
      }
      compiler_.inertiagrouprange[i] = static_cast<int>(range[i]);
    }
  }
  number(n, "boundmass", compiler_.boundmass, where);
  number(n, "boundinertia", compiler_.boundinertia, where);
  boolean(n, "balanceinertia", compiler_.balanceinertia, where);
  number(n, "settotalmass", compiler_.settotalmass, where);
  boolean(n, "autolimits", compiler_.autolimits, where);
  bool flag = false;
  if (boolean(n, "fusestatic", flag, where) && flag) {
    fail_at(n, where,
            "fusestatic='true' is not supported (it merges static bodies into their parents)");
  }
  flag = false;
  if (boolean(n, "alignfree", flag, where) && flag) {
    fail_at(n, where,
            "alignfree='true' is not supported (it moves free bodies' frames to their inertial "
            "frames)");
  }
  boolean(n, "fitaabb", compiler_.fitaabb, where);
  boolean(n, "strippath", compiler_.strippath, where);
  if (const char* dir = n.attribute("assetdir")) compiler_.meshdir = dir;
  if (const char* dir = n.attribute("meshdir")) compiler_.meshdir = dir;
}

void Reader::read_option(const Node& n) {
  const std::string where = "<option>";
  check_attributes(n, kOptionAttributes, false, where);
  check_children(n, "flag", where);
  numbers(n, "gravity", model_.gravity.data(), 3, true, where);
  double density = 0, viscosity = 0;
  number(n, "density", density, where);
  number(n, "viscosity", viscosity, where);
  if (density != 0 || viscosity != 0) {
    warn_once("fluid", n,
              "<option> density or viscosity: fluid forces are not modelled (the dynamics "
              "ignore them)");
  }
  for (const Node& flag : n.children) {
    for (const char* name : {"gravity", "spring", "damper"}) {
      const char* value = flag.attribute(name);
      if (value != nullptr && std::string(value) == "disable") {
        warn_once(std::string("flag ") + name, flag,
                  std::string("<flag ") + name +
                      "='disable'> is not modelled: the dynamics keep the " + name +
                      (std::string(name) == "gravity" ? "" : " forces"));
      }
    }
  }
}

void Reader::read_joint_spec(const Node& n, JointSpec& j, const std::string& where) const {
  const int type = keyword(n, "type", {"hinge", "slide", "ball", "free"}, where);
  if (type >= 0) j.type = static_cast<JointType>(type);
  numbers(n, "pos", j.pos.data(), 3, true, where);
  numbers(n, "axis", j.axis.data(), 3, true, where);
  number(n, "ref", j.ref, where);
  number(n, "springref", j.springref, where);
  number(n, "armature", j.armature, where);
  number(n, "frictionloss", j.frictionloss, where);
  number(n, "springyield", j.springyield, where);
  numbers(n, "stiffness", j.stiffness.data(), 3, false, where);
  numbers(n, "damping", j.damping.data(), 3, false, where);
  automatic(n, "limited", j.limited, where);
  automatic(n, "actuatorfrclimited", j.actuatorfrclimited, where);
  numbers(n, "range", j.range.data(), 2, true, where);
  numbers(n, "actuatorfrcrange", j.actuatorfrcrange.data(), 2, true, where);
  numbers(n, "springdamper", j.springdamper.data(), 2, true, where);
}

void Reader::read_geom_spec(const Node& n, GeomSpec& g, const std::string& where) const {
  const int type = keyword(n, "type", kGeomTypes, where);
  if (type >= 0) g.type = static_cast<GeomType>(type);
  numbers(n, "size", g.size.data(), 3, false, where);
  number(n, "mass", g.mass, where);
  number(n, "density", g.density, where);
  boolean(n, "shellinertia", g.shellinertia, where);
  integer(n, "group", g.group, where);
  numbers(n, "pos", g.pos.data(), 3, true, where);
  orientation(n, g.orientation, where);
  if (numbers(n, "fromto", g.fromto.data(), 6, true, where) > 0) g.has_fromto = true;
  if (const char* mesh = n.attribute("mesh")) g.mesh = mesh;
  if (const char* hfield = n.attribute("hfield")) g.hfield = hfield;
  number(n, "fitscale", g.fitscale, where);
  integer(n, "contype", g.contype, where);
  integer(n, "conaffinity", g.conaffinity, where);
  const int fluid = keyword(n, "fluidshape", {"none", "ellipsoid"}, where);
  if (fluid >= 0) g.fluid = fluid == 1;
}

void Reader::read_site_spec(const Node& n, SiteSpec& s, const std::string& where) const {
  const int type = keyword(n, "type", kGeomTypes, where);
  if (type >= 0) s.type = static_cast<GeomType>(type);
  numbers(n, "size", s.size.data(), 3, false, where);
  numbers(n, "pos", s.pos.data(), 3, true, where);
  orientation(n, s.orientation, where);
  if (numbers(n, "fromto", s.fromto.data(), 6, true, where) > 0) s.has_fromto = true;
  int group = 0;
  integer(n, "group", group, where);
}

void Reader::read_mesh_spec(const Node& n, MeshSpec& m, const std::string& where) const {
  numbers(n, "scale", m.scale.data(), 3, true, where);
  if (integer(n, "maxhullvert", m.maxhullvert, where) && m.maxhullvert != -1 && m.maxhullvert < 4) {
    fail_at(n, where, "maxhullvert must be larger than 3 (or -1: no limit)");
  }
  const int inertia = keyword(n, "inertia", {"convex", "legacy", "exact", "shell"}, where);
  if (inertia >= 0) m.inertia = static_cast<MeshInertia>(inertia);
}

void Reader::read_default(const Node& n, Defaults& target) {
  const std::string where = describe(n);
  check_attributes(n, "class", false, where);
  std::set<std::string> seen;
  for (const Node& c : n.children) {
    const std::string tag = c.tag();
    if (tag == "default") continue;
    if (!contains(kDefaultChildren, tag)) {
      fail_at(c, describe(c),
              "unrecognized element in <default> (expected one of default, " +
                  list(kDefaultChildren) + ")");
    }
    if (!seen.insert(tag).second) fail_at(c, describe(c), "more than one <" + tag + "> in a class");
    const std::string inner = "<default> <" + tag + ">";
    // Class defaults take every attribute but the name and class.
    if (tag == "joint") {
      check_attributes(c, kJointAttributes, false, inner);
      read_joint_spec(c, target.joint, inner);
    } else if (tag == "geom") {
      check_attributes(c, kGeomAttributes, true, inner);
      read_geom_spec(c, target.geom, inner);
    } else if (tag == "site") {
      check_attributes(c, kSiteAttributes, true, inner);
      read_site_spec(c, target.site, inner);
    } else if (tag == "mesh") {
      check_attributes(c, kDefaultMeshAttributes, false, inner);
      read_mesh_spec(c, target.mesh, inner);
    }
  }
  for (const Node& c : n.children) {
    if (c.tag() != "default") continue;
    const char* name = c.attribute("class");
    if (name == nullptr || *name == '\0') fail_at(c, "<default>", "empty class name");
    if (classes_.count(name) != 0) {
      fail_at(c, "<default class=" + quote(name) + ">", "repeated default class name");
    }
    // A nested class starts from its parent as it is now.
    Defaults& child = classes_.emplace(name, target).first->second;
    read_default(c, child);
  }
}

void Reader::read_asset(const Node& n) {
  check_children(n, kAssetChildren, "<asset>");
  for (const Node& c : n.children) {
    const std::string tag = c.tag();
    if (tag != "mesh" && tag != "hfield") continue;
    // An asset without a name is called after its file, without directory and extension.
    std::string name = c.attribute("name") != nullptr ? c.attribute("name") : "";
    const char* file = c.attribute("file");
    if (name.empty() && file != nullptr) name = std::filesystem::path(file).stem().string();
    if (tag == "hfield") {
      std::array<double, 4> size{};
      if (numbers(c, "size", size.data(), 4, true, describe(c)) == 0) {
        fail_at(c, describe(c), "missing attribute 'size'");
      }
      hfields_[name] = size;
      continue;
    }
    read_mesh(c, name);
  }
}

void Reader::read_mesh(const Node& n, const std::string& name) {
  const std::string where = name.empty() ? "<mesh>" : "mesh " + quote(name);
  check_attributes(n, kMeshAttributes, false, where, true);
  check_children(n, "plugin", where);
  // a mesh without a name (nor a file to name it) is one no geom can use
  if (!name.empty() && !mesh_index_.emplace(name, static_cast<int>(meshes_.size())).second) {
    fail_at(n, where, "repeated mesh name " + quote(name));
  }
  MeshAsset mesh;
  mesh.name = name;
  mesh.node = &n;
  const char* class_name = n.attribute("class");
  const auto it = classes_.find(class_name != nullptr ? class_name : "main");
  if (it == classes_.end()) fail_at(n, where, "unknown default class name " + quote(class_name));
  mesh.spec = it->second.mesh;
  read_mesh_spec(n, mesh.spec, where);
  numbers(n, "refpos", mesh.refpos.data(), 3, true, where);
  numbers(n, "refquat", mesh.refquat.data(), 4, true, where);
  mesh.plugin = !n.children.empty();
  const char* builtin = n.attribute("builtin");
  mesh.builtin = builtin != nullptr && std::string(builtin) != "none";
  // vertex and face: MuJoCo keeps the vertices in single precision
  for (const std::string_view token : tokens(n.attribute("vertex") ? n.attribute("vertex") : "")) {
    double value = 0;
    const std::string why = urdf::detail::parse_number(token, value);
    if (!why.empty()) fail_at(n, where, "attribute 'vertex': " + why);
    // beyond float's range: infinite, as MuJoCo's float parsing makes it (then refused)
    constexpr double kLargest = std::numeric_limits<float>::max();
    const float single = value > kLargest    ? std::numeric_limits<float>::infinity()
                         : value < -kLargest ? -std::numeric_limits<float>::infinity()
                                             : static_cast<float>(value);
    mesh.inline_mesh.vertices.push_back(single);
  }
  for (const std::string_view token : tokens(n.attribute("face") ? n.attribute("face") : "")) {
    int value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size()) {
      fail_at(n, where, "attribute 'face': expected integers, got " + quote(token));
    }
    mesh.inline_mesh.faces.push_back(value);
  }
  const char* file = n.attribute("file");
  if (file != nullptr && *file != '\0') {
    if (!mesh.inline_mesh.vertices.empty()) {
      fail_at(n, where, "repeated vertex specification (a file and the attribute 'vertex')");
    }
    // Resolved as MuJoCo does: against meshdir (or assetdir), itself against the model's folder.
    namespace fs = std::filesystem;
    fs::path path(file);
    if (compiler_.strippath) path = path.filename();
    if (!path.is_absolute()) path = fs::path(document_.directory) / compiler_.meshdir / path;
    mesh.path = path.lexically_normal().string();
    // Listed for the cache key wherever it exists; read only where a geom's mass needs it.
    std::error_code ec;
    std::vector<std::string>& files = model_.files;
    if (fs::is_regular_file(path, ec) &&
        std::find(files.begin(), files.end(), mesh.path) == files.end()) {
      files.push_back(mesh.path);
    }
  }
  meshes_.push_back(std::move(mesh));
}

const Defaults& Reader::class_of(const Node& n, const Scope& scope) const {
  const char* name = n.attribute("class");
  if (name == nullptr) return *scope.defaults;
  const auto it = classes_.find(name);
  if (it == classes_.end()) {
    fail_at(n, describe(n) + scope.owner, "unknown default class name " + quote(name));
  }
  return it->second;
}

const Defaults& Reader::childclass_of(const Node& n, const Scope& scope) const {
  const char* name = n.attribute("childclass");
  if (name == nullptr) return *scope.defaults;
  const auto it = classes_.find(name);
  if (it == classes_.end()) {
    fail_at(n, describe(n), "unknown default childclass " + quote(name));
  }
  return it->second;
}

void Reader::read_children(const Node& n, const Scope& scope) {
  const bool world = scope.body < 0;
  bool inertial = false;
  for (const Node& c : n.children) {
    const std::string tag = c.tag();
    const std::string where = describe(c) + scope.owner;
    if (tag != "body" && tag != "frame") class_of(c, scope);  // an unknown class is an error
    if (tag == "body") {
      read_body(c, scope);
    } else if (tag == "frame") {
      read_frame(c, scope);
    } else if (tag == "geom") {
      add_geom(c, scope);
    } else if (tag == "site") {
      add_site(c, scope);
    } else if (tag == "camera" || tag == "light") {
      // no mass, no joint: nothing for the dynamics
    } else if (tag == "inertial" || tag == "joint" || tag == "freejoint") {
      if (world) {
        fail_at(c, where,
                std::string("the world body cannot have ") +
                    (tag == "inertial" ? "inertia" : "joints"));
      }
      if (tag == "inertial") {
        if (inertial) fail_at(c, where, "more than one <inertial> in a body");
        inertial = true;
        read_inertial(c, scope);
      } else if (tag == "joint") {
        add_joint(c, scope);
      } else {
        add_freejoint(c, scope);
      }
    } else if (tag == "replicate" || tag == "attach" || tag == "composite" || tag == "flexcomp" ||
               tag == "plugin") {
      fail_at(c, where, "<" + tag + "> is not supported (it changes the bodies or their forces)");
    } else {
      fail_at(c, where, "unrecognized element");
    }
  }
}

void Reader::read_body(const Node& n, const Scope& scope) {
  const std::string where = describe(n);
  check_attributes(n, kBodyAttributes, true, where);
  const Defaults& defaults = childclass_of(n, scope);
  unique_name(n, "body", where);
  BodyState state;
  state.node = &n;
  state.where = where;
  numbers(n, "pos", state.local.pos.data(), 3, true, where);
  Orientation o;
  orientation(n, o, where);
  state.local.quat = resolved(n, o, where);
  Body body;
  body.name = n.attribute("name") != nullptr ? n.attribute("name") : "";
  body.parent = scope.body;
  body.line = n.line();
  boolean(n, "mocap", body.mocap, where);
  const Pose pose = scope.in_frame ? compose(scope.frame, state.local) : state.local;
  body.pos = pose.pos;
  body.quat = pose.quat;
  double gravcomp = 0;
  if (number(n, "gravcomp", gravcomp, where) && gravcomp != 0) {
    warn_once("gravcomp", n, where + ": gravity compensation (gravcomp) is not modelled");
  }
  keyword(n, "fuse", {"false", "auto"}, where);  // only acts with fusestatic, refused
  keyword(n, "simple", {"false", "auto"}, where);
  keyword(n, "sleep", {"auto", "never", "allowed", "init"}, where);
  const int index = static_cast<int>(model_.bodies.size());
  model_.bodies.push_back(std::move(body));
  states_.push_back(std::move(state));
  Scope inner;
  inner.body = index;
  inner.defaults = &defaults;
  inner.owner = " in " + where;
  read_children(n, inner);
}

void Reader::read_frame(const Node& n, const Scope& scope) {
  const std::string where = describe(n) + scope.owner;
  check_attributes(n, kFrameAttributes, true, where);
  Scope inner = scope;
  inner.defaults = &childclass_of(n, scope);
  Pose local;
  numbers(n, "pos", local.pos.data(), 3, true, where);
  Orientation o;
  orientation(n, o, where);
  local.quat = resolved(n, o, where);
  inner.frame = scope.in_frame ? compose(scope.frame, local) : local;
  inner.in_frame = true;
  read_children(n, inner);
}

void Reader::read_inertial(const Node& n, const Scope& scope) {
  const std::string where = describe(n) + scope.owner;
  check_attributes(n, kInertialAttributes, true, where);
  if (n.attribute("fullinertia") != nullptr) {
    for (const char* name : {"quat", "axisangle", "xyaxes", "zaxis", "euler"}) {
      if (n.attribute(name) != nullptr) {
        fail_at(n, where, std::string("fullinertia and ") + name + " cannot both be given");
      }
    }
  }
  BodyState& state = states_[static_cast<std::size_t>(scope.body)];
  Body& body = model_.bodies[static_cast<std::size_t>(scope.body)];
  state.explicit_inertial = true;
  if (numbers(n, "pos", body.ipos.data(), 3, true, where) == 0) {
    fail_at(n, where, "missing attribute 'pos'");
  }
  if (!number(n, "mass", body.mass, where)) fail_at(n, where, "missing attribute 'mass'");
  Vec3 diagonal{0, 0, 0};
  numbers(n, "diaginertia", diagonal.data(), 3, true, where);
  Sym3 full{};
  Orientation o;
  orientation(n, o, where);
  Quat iquat = resolved(n, o, where);
  if (numbers(n, "fullinertia", full.data(), 6, true, where) > 0) {
    if (diagonal[0] != 0 || diagonal[1] != 0 || diagonal[2] != 0) {
      fail_at(n, where, "fullinertia and diaginertia cannot both be given");
    }
    if (!principal_axes(full, diagonal, iquat)) {
      fail_at(n, where, "fullinertia: inertia must have positive eigenvalues");
    }
  }
  body.inertia = diagonal;
  Pose pose{body.ipos, iquat};
  if (scope.in_frame) pose = compose(scope.frame, pose);
  body.ipos = pose.pos;
  body.iquat = pose.quat;
}

void Reader::add_joint(const Node& n, const Scope& scope) {
  const std::string where = describe(n) + scope.owner;
  check_attributes(n, kJointAttributes, false, where, true);
  unique_name(n, "joint", where);
  JointSpec spec = class_of(n, scope).joint;
  read_joint_spec(n, spec, where);
  Joint joint = compile_joint(n, spec, scope, where);
  if (joint.frictionloss != 0) {
    warn_once("frictionloss", n, where + ": frictionloss (dry friction) is not modelled");
  }
  BodyState& state = states_[static_cast<std::size_t>(scope.body)];
  model_.bodies[static_cast<std::size_t>(scope.body)].joints.push_back(std::move(joint));
  state.joints.push_back(&n);
}

void Reader::add_freejoint(const Node& n, const Scope& scope) {
  const std::string where = describe(n) + scope.owner;
  check_attributes(n, kFreejointAttributes, false, where);
  unique_name(n, "joint", where);
  if (keyword(n, "align", {"false", "true", "auto"}, where) == 1) {
    fail_at(n, where, "align='true' is not supported (it moves the body's frame to its COM)");
  }
  int group = 0;
  integer(n, "group", group, where);
  // <freejoint> takes nothing from the classes, unlike <joint type="free">.
  JointSpec spec;
  spec.type = JointType::free;
  Joint joint = compile_joint(n, spec, scope, where);
  BodyState& state = states_[static_cast<std::size_t>(scope.body)];
  model_.bodies[static_cast<std::size_t>(scope.body)].joints.push_back(std::move(joint));
  state.joints.push_back(&n);
}

Joint Reader::compile_joint(const Node& n, const JointSpec& s, const Scope& scope,
                            const std::string& where) const {
  Joint j;
  j.name = n.attribute("name") != nullptr ? n.attribute("name") : "";
  j.type = s.type;
  j.line = n.line();
  const bool free = s.type == JointType::free, ball = s.type == JointType::ball;
  const bool angular = s.type == JointType::hinge || ball;
  if (s.springdamper[0] != 0 || s.springdamper[1] != 0) {
    fail_at(n, where,
            "springdamper is not supported (it sets stiffness and damping from the "
            "mass matrix)");
  }
  if (s.springyield != 0) fail_at(n, where, "springyield is not supported");
  if (s.stiffness[1] != 0 || s.stiffness[2] != 0 || s.damping[1] != 0 || s.damping[2] != 0) {
    fail_at(n, where,
            "nonlinear stiffness or damping (more than one coefficient) is not "
            "supported");
  }
  // limits: auto means limited where a range is given, if autolimits
  const auto limited = [&](Auto flag, const std::array<double, 2>& range, const char* what) {
    if (free || (ball && std::string(what) != "range")) return false;
    const bool has_range = !(range[0] == 0 && range[1] == 0);
    if (flag == Auto::automatic && !compiler_.autolimits && has_range) {
      fail_at(n, where,
              std::string("has '") + what + "' but not '" +
                  (std::string(what) == "range" ? "limited" : "actuatorfrclimited") +
                  "': set the compiler option autolimits='true', or give it explicitly");
    }
    return flag == Auto::on || (flag == Auto::automatic && range[0] < range[1]);
  };
  j.limited = limited(s.limited, s.range, "range");
  j.range[0] = s.range[0];
  j.range[1] = s.range[1];
  if (j.limited) {
    if (!ball && j.range[0] >= j.range[1]) {
      fail_at(n, where, "range[0] should be smaller than range[1]");
    }
    if (ball && j.range[0] != 0) fail_at(n, where, "range[0] should be 0 in a ball joint");
    if (compiler_.degree && angular) {
      j.range[0] *= kPi / 180;
      j.range[1] *= kPi / 180;
    }
  }
  if (limited(s.actuatorfrclimited, s.actuatorfrcrange, "actuatorfrcrange") &&
      s.actuatorfrcrange[0] >= s.actuatorfrcrange[1]) {
    fail_at(n, where, "actuatorfrcrange[0] should be smaller than actuatorfrcrange[1]");
  }
  j.axis = free || ball ? Vec3{0, 0, 1} : s.axis;
  if (scope.in_frame && !free && !ball) j.axis = rotate(scope.frame.quat, j.axis);
  if (normalize(j.axis.data(), 3) < kEps) fail_at(n, where, "axis too small");
  j.pos = free ? Vec3{0, 0, 0} : s.pos;
  if (scope.in_frame && !free) j.pos = compose(scope.frame, Pose{j.pos, {1, 0, 0, 0}}).pos;
  j.ref = s.ref;
  j.springref = s.springref;
  if (s.type == JointType::hinge && compiler_.degree) {
    j.ref *= kPi / 180;
    j.springref *= kPi / 180;
  }
  if (free || ball) j.ref = j.springref = 0;  // their qpos0 is the body's pose, or identity
  j.stiffness = s.stiffness[0];
  j.damping = s.damping[0];
  j.armature = s.armature;
  j.frictionloss = s.frictionloss;
  return j;
}

std::array<double, 3> Reader::fromto_pose(const Node& n, GeomType type,
                                          const std::array<double, 6>& ft, const Vec3& pos,
                                          std::array<double, 3> size, Pose& pose,
                                          const std::string& where) const {
  if (type != GeomType::capsule && type != GeomType::cylinder && type != GeomType::ellipsoid &&
      type != GeomType::box) {
    fail_at(n, where, "fromto requires a capsule, cylinder, box or ellipsoid");
  }
  if (pos[0] != 0 || pos[1] != 0 || pos[2] != 0) {
    fail_at(n, where, "both pos and fromto are given");
  }
  Vec3 direction{ft[0] - ft[3], ft[1] - ft[4], ft[2] - ft[5]};
  const double half_length = normalize(direction.data(), 3) / 2;
  if (half_length < kEps) fail_at(n, where, "fromto points too close");
  size[1] = half_length;
  // box and ellipsoid: the first size is both transverse half-sizes
  if (type == GeomType::ellipsoid || type == GeomType::box) {
    size[2] = size[1];
    size[1] = size[0];
  }
  pose.pos = {(ft[0] + ft[3]) / 2, (ft[1] + ft[4]) / 2, (ft[2] + ft[5]) / 2};
  pose.quat = z_to_quat(direction);
  return size;
}

void Reader::add_geom(const Node& n, const Scope& scope) {
  const std::string where = describe(n) + scope.owner;
  check_attributes(n, kGeomAttributes, true, where, true);
  unique_name(n, "geom", where);
  check_children(n, "", where);  // <plugin>: SDF geoms are not supported
  PlacedGeom g;
  g.spec = class_of(n, scope).geom;
  read_geom_spec(n, g.spec, where);
  g.node = &n;
  g.where = where;
  GeomSpec& s = g.spec;
  const bool mesh = s.type == GeomType::mesh || s.type == GeomType::sdf || !s.mesh.empty();
  if ((s.type == GeomType::mesh || s.type == GeomType::sdf) && s.mesh.empty()) {
    fail_at(n, where, std::string(to_string(s.type)) + " geom needs attribute 'mesh'");
  }
  if (!s.mesh.empty()) {
    const auto it = mesh_index_.find(s.mesh);
    if (it == mesh_index_.end()) fail_at(n, where, "unknown mesh " + quote(s.mesh));
    g.mesh = it->second;
    if (s.type == GeomType::mesh || s.type == GeomType::sdf) {
      if (s.shellinertia) {
        fail_at(n, where,
                "for mesh geoms, inertia should be specified in the mesh asset (its "
                "inertia=\"shell\"), not by shellinertia");
      }
      // MuJoCo computes the convex hull of a mesh that a geom collides with
      if (s.contype != 0 || s.conaffinity != 0)
        meshes_[static_cast<std::size_t>(g.mesh)].collides = true;
    } else if (s.type == GeomType::plane || s.type == GeomType::hfield) {
      fail_at(n, where, std::string("a ") + to_string(s.type) + " geom cannot be fitted to a mesh");
    }
  }
  if ((s.type == GeomType::hfield) != !s.hfield.empty()) {
    fail_at(n, where, "an hfield geom needs attribute 'hfield', and only an hfield geom has one");
  }
  if (s.fluid) warn_once("fluid", n, where + ": fluid forces (fluidshape) are not modelled");
  Pose pose{s.pos, s.orientation.quat};
  if (s.has_fromto) {
    if (mesh) fail_at(n, where, "fromto cannot be used with a mesh geom");
    s.size = fromto_pose(n, s.type, s.fromto, s.pos, s.size, pose, where);
  } else {
    pose.quat = resolved(n, s.orientation, where);
  }
  if (s.type == GeomType::plane) {
    if (s.size[2] <= 0) fail_at(n, where, "plane size[2] must be positive");
  } else if (!mesh) {
    for (int i = 0; i < kGeomSizes[static_cast<int>(s.type)]; ++i) {
      if (s.size[static_cast<std::size_t>(i)] <= 0) {
        fail_at(n, where, "size[" + std::to_string(i) + "] must be positive");
      }
    }
  }
  if (s.type == GeomType::hfield) {
    const auto it = hfields_.find(s.hfield);
    if (it == hfields_.end()) fail_at(n, where, "unknown hfield " + quote(s.hfield));
    const std::array<double, 4>& h = it->second;
    s.size = {h[0], h[1], 0.25 * h[2] + 0.5 * h[3]};
  }
  if (scope.in_frame) pose = compose(scope.frame, pose);
  s.pos = pose.pos;
  g.quat = pose.quat;
  if (scope.body >= 0) states_[static_cast<std::size_t>(scope.body)].geoms.push_back(g);
}

void Reader::add_site(const Node& n, const Scope& scope) {
  const std::string where = describe(n) + scope.owner;
  check_attributes(n, kSiteAttributes, true, where, true);
  unique_name(n, "site", where);
  SiteSpec s = class_of(n, scope).site;
  read_site_spec(n, s, where);
  if (s.type == GeomType::mesh || s.type == GeomType::hfield || s.type == GeomType::plane ||
      s.type == GeomType::sdf) {
    fail_at(n, where, std::string(to_string(s.type)) + " sites are not allowed");
  }
  Pose pose{s.pos, s.orientation.quat};
  if (s.has_fromto) {
    s.size = fromto_pose(n, s.type, s.fromto, s.pos, s.size, pose, where);
  } else {
    pose.quat = resolved(n, s.orientation, where);
  }
  if (scope.in_frame) pose = compose(scope.frame, pose);
  normalize(pose.quat.data(), 4);
  for (int i = 0; i < kGeomSizes[static_cast<int>(s.type)]; ++i) {
    if (s.size[static_cast<std::size_t>(i)] <= 0) {
      fail_at(n, where, "size[" + std::to_string(i) + "] must be positive");
    }
  }
  Site site;
  site.name = n.attribute("name") != nullptr ? n.attribute("name") : "";
  site.pos = pose.pos;
  site.quat = pose.quat;
  site.line = n.line();
  if (scope.body < 0) {
    model_.world_sites.push_back(std::move(site));
  } else {
    model_.bodies[static_cast<std::size_t>(scope.body)].sites.push_back(std::move(site));
  }
}

std::vector<BodyState> Reader::read() {
  const Node& root = document_.root;
  check_attributes(root, "model", false, "<mujoco>");
  check_children(root, kSections, "<mujoco>");
  if (const char* name = root.attribute("model")) model_.name = name;
  names_.emplace("body 'world'", "the world body");
  // MuJoCo reads the sections by kind, in this order, wherever they are in the file.
  const auto each = [&root](const char* tag, auto&& f) {
    for (const Node& c : root.children) {
      if (c.tag() == tag) f(c);
    }
  };
  each("compiler", [this](const Node& c) { read_compiler(c); });
  each("option", [this](const Node& c) { read_option(c); });
  Defaults& main = classes_["main"];
  each("default", [this, &main](const Node& c) {
    const char* name = c.attribute("class");
    if (name != nullptr && std::string(name) != "main") {
      fail_at(c, "<default>", "the top-level class is 'main' and cannot be renamed");
    }
    read_default(c, main);
  });
  each("asset", [this](const Node& c) { read_asset(c); });
  const auto warn_children = [this](const char* kind, const char* what) {
    return [this, kind, what](const Node& c) {
      if (!c.children.empty()) {
        warn_once(kind, c.children.front(),
                  "<" + c.tag() + ">: " + what + " are not modelled (the dynamics ignore them)");
      }
    };
  };
  each("contact", warn_children("contact", "contact pairs and excludes"));
  each("equality", warn_children("equality", "equality constraints"));
  each("tendon", warn_children("tendon", "tendons"));
  each("actuator", warn_children("actuator", "actuators"));
  each("deformable", [this](const Node& c) {
    for (const Node& d : c.children) {
      if (d.tag() == "flex") fail_at(d, describe(d), "<flex> is not supported (deformables)");
    }
  });
  Scope world;
  world.defaults = &main;
  world.owner = " in the world body";
  each("worldbody", [this, &world](const Node& c) {
    if (c.xml->FirstAttribute() != nullptr) {
      fail_at(c, "<worldbody>", "the world body cannot have attributes");
    }
    read_children(c, world);
  });
  return std::move(states_);
}

}  // namespace

const char* to_string(GeomType type) {
  const auto index = static_cast<std::size_t>(type);
  return index < kGeomTypes.size() ? kGeomTypes.begin()[index].data() : "unknown";
}

Model read_document(const Document& document, CompilerOptions& compiler,
                    std::vector<BodyState>& states, std::vector<MeshAsset>& meshes) {
  Model model;
  Reader reader(document, model);
  states = reader.read();
  compiler = reader.compiler();
  meshes = reader.take_meshes();
  return model;
}

}  // namespace casadyn::mjcf::detail
