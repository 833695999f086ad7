// Layer 1: reads URDF text into a plain description of links and joints, with diagnostics.
// No dynamics here: the model layer turns this description into a kinematic tree.
#pragma once

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace casadyn::urdf {

using Vec3 = std::array<double, 3>;

// A placement `<origin xyz rpy>`: the child frame in the parent frame. rpy is URDF's
// fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
struct Origin {
  Vec3 xyz{0, 0, 0};
  Vec3 rpy{0, 0, 0};
};

// `<inertial>`: mass, and the inertia tensor about the COM in the inertial frame `origin`.
struct Inertial {
  Origin origin;
  double mass = 0;
  double ixx = 0, ixy = 0, ixz = 0, iyy = 0, iyz = 0, izz = 0;
  int line = 0;  // line of the <inertial> element
};

struct Link {
  std::string name;
  std::optional<Inertial> inertial;  // absent: zero mass and inertia
  int line = 0;                      // line of the <link> element in the source
};

enum class JointType { revolute, continuous, prismatic, fixed, floating, planar };

// Name as written in URDF ("revolute", ...).
const char* to_string(JointType type);

struct Limit {
  std::optional<double> lower, upper, effort, velocity;
};

struct Mimic {
  std::string joint;
  double multiplier = 1;
  double offset = 0;
  int line = 0;  // line of the <mimic> element
};

struct Joint {
  std::string name;
  JointType type = JointType::fixed;
  std::string parent, child;
  Origin origin;
  Vec3 axis{1, 0, 0};  // normalised on load
  Limit limit;         // fields absent where the URDF gives none
  double damping = 0, friction = 0;
  std::optional<Mimic> mimic;
  int line = 0;
};

// A diagnostic points at a place in the source.
struct Diagnostic {
  std::string file;  // as given to the reader ("<string>" for text)
  int line = 0;      // 0 where no line applies
  std::string element;
  std::string message;
  // "FILE:LINE: warning: message" (or error:)
  std::string format(const char* severity) const;
};

// The one exception type of the reader: file, line, element and what was expected.
class ParseError : public std::runtime_error {
 public:
  explicit ParseError(Diagnostic diagnostic);
  const Diagnostic& diagnostic() const { return diagnostic_; }

 private:
  Diagnostic diagnostic_;
};

struct Robot {
  std::string name;
  std::string file;
  std::vector<Link> links;    // in file order
  std::vector<Joint> joints;  // in file order
  std::string root;           // the one link that is no joint's child
  std::vector<Diagnostic> warnings;
};

struct ReadOptions {
  bool strict = false;  // warnings become errors (the first one is thrown)
};

// What the reader accepts, where the URDF spec is silent or loose:
// - Numbers parse with std::from_chars, the same in every locale. Surrounding whitespace and
//   one leading '+' are accepted; nan, inf, out-of-range values (1e999, also underflow such
//   as 1e-400), "1,5", hex and trailing text are errors. Vectors: exactly 3 numbers.
// - Every message starts with where it is: "joint 'elbow' <limit>: missing attribute
//   'effort'" (the owner link or joint, then the elements down to the one at fault); file
//   and XML level messages ("file not found", "malformed XML: ...") have no prefix.
//   Diagnostic::element is the owner ("joint 'elbow'") at the owner's own line, else the
//   tag ("<limit>").
// - A robot without a name is called "robot", with a warning.
// - A child element that may appear once (<origin>, <axis>, <limit>, <parent>, <inertial>,
//   ...) appearing twice is an error. Unknown elements (visual, gazebo, ...) are ignored.
// - <limit> is required for revolute and prismatic joints, with effort and velocity; lower
//   and upper stay absent when not given (the spec's default is 0; the manifest says null).
// - <axis> without xyz keeps (1, 0, 0). A zero axis is an error, except on fixed and
//   floating joints, where the axis means nothing (exporters write "0 0 0") and stays
//   (1, 0, 0).
// - A mimic must name another existing joint; floating and planar joints cannot mimic or be
//   mimicked; a fixed joint may carry one. Each mimic gives a warning.
// - Warnings: a non-physical inertia (an eigenvalue below -tol, or principal moments with
//   the two smaller summing to less than the largest by more than tol, tol =
//   1e-9 max(1, trace)), lower limit above upper, a mimic, a missing robot name. They are
//   sorted by line. With strict, the first is thrown, after all errors were checked.

// Reads a URDF file. Throws ParseError on any error (including an unreadable file).
Robot read_file(const std::string& path, const ReadOptions& options = {});

// Reads URDF text; `file` names it in diagnostics.
Robot read_string(const std::string& text, const ReadOptions& options = {},
                  const std::string& file = "<string>");

}  // namespace casadyn::urdf
