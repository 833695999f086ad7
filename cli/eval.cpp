// `casadyn eval URDF --function NAME [--floating] [--gravity GX GY GZ]`: the numeric (double)
// path of the catalogue functions. One JSON sample per line on stdin, inputs by name; one
// JSON line per sample on stdout, outputs by name (matrices as lists of rows).
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "casadyn/algorithms/algorithms.hpp"
#include "commands.hpp"

namespace casadyn::cli {
namespace {

using nlohmann::json;
using Inputs = std::map<std::string, std::vector<double>>;

struct EvalOptions {
  std::string urdf, function;
  bool floating = false;
  std::vector<double> gravity{0.0, 0.0, -9.81};
};

// A catalogue function on double: its inputs by name, and its outputs for one sample.
struct Function {
  std::vector<std::string> inputs;
  std::function<json(const Inputs&)> evaluate;
  bool forward_dynamics = false;  // needs a model that is not structurally singular
};

// A bad sample: the message, without the "stdin:LINE: error: " in front.
class SampleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// rows x cols, column-major, as a list of rows.
json matrix(const std::vector<double>& m, int rows, int cols) {
  json out = json::array();
  for (int i = 0; i < rows; ++i) {
    json row = json::array();
    for (int j = 0; j < cols; ++j) row.push_back(m[i + rows * j]);
    out.push_back(std::move(row));
  }
  return out;
}

json pose(const Transform<double>& X) {
  json out = json::array();
  for (int i = 0; i < 3; ++i) out.push_back({X.R(i, 0), X.R(i, 1), X.R(i, 2), X.p[i]});
  out.push_back({0.0, 0.0, 0.0, 1.0});
  return out;
}

const std::vector<std::string> fixed_names{
    "inverse_dynamics", "inverse_dynamics_fext",  "forward_dynamics", "forward_dynamics_fext",
    "forward_dynamics_crba", "mass_matrix",       "coriolis",         "gravity",
    "coriolis_matrix",  "kinetic_energy",         "potential_energy", "center_of_mass"};

std::vector<std::string> function_names(const Model& model) {
  std::vector<std::string> names = fixed_names;
  for (const char* prefix : {"pose_", "jacobian_", "jacobian_local_"})
    for (const Frame& frame : model.frames) names.push_back(prefix + c_identifier(frame.name));
  return names;
}

// The frame whose C identifier is `id` (the first in file order), or -1.
int frame_of_identifier(const Model& model, const std::string& id) {
  for (std::size_t i = 0; i < model.frames.size(); ++i)
    if (c_identifier(model.frames[i].name) == id) return static_cast<int>(i);
  return -1;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// The function called `name`, computing into `data`; none where the catalogue has no such.
std::optional<Function> find_function(const Model& m, Data<double>& d, const std::string& name) {
  const int nv = m.nv;
  if (name == "inverse_dynamics")
    return Function{{"q", "v", "a"}, [&m, &d](const Inputs& in) {
                      return json{{"tau", rnea(m, d, in.at("q"), in.at("v"), in.at("a"))}};
                    }};
  if (name == "inverse_dynamics_fext")
    return Function{{"q", "v", "a", "f_ext"}, [&m, &d](const Inputs& in) {
                      return json{{"tau", rnea(m, d, in.at("q"), in.at("v"), in.at("a"),
                                               &in.at("f_ext"))}};
                    }};
  if (name == "forward_dynamics")
    return Function{{"q", "v", "tau"},
                    [&m, &d](const Inputs& in) {
                      return json{{"a", aba(m, d, in.at("q"), in.at("v"), in.at("tau"))}};
                    },
                    true};
  if (name == "forward_dynamics_fext")
    return Function{{"q", "v", "tau", "f_ext"},
                    [&m, &d](const Inputs& in) {
                      return json{{"a", aba(m, d, in.at("q"), in.at("v"), in.at("tau"),
                                            &in.at("f_ext"))}};
                    },
                    true};
  if (name == "forward_dynamics_crba")
    return Function{{"q", "v", "tau"},
                    [&m, &d](const Inputs& in) {
                      return json{{"a", forward_dynamics_crba(m, d, in.at("q"), in.at("v"),
                                                              in.at("tau"))}};
                    },
                    true};
  if (name == "mass_matrix")
    return Function{{"q"}, [&m, &d, nv](const Inputs& in) {
                      return json{{"M", matrix(crba(m, d, in.at("q")), nv, nv)}};
                    }};
  if (name == "coriolis")
    return Function{{"q", "v"}, [&m, &d](const Inputs& in) {
                      return json{{"c", coriolis(m, d, in.at("q"), in.at("v"))}};
                    }};
  if (name == "gravity")
    return Function{{"q"}, [&m, &d](const Inputs& in) {
                      return json{{"g", gravity(m, d, in.at("q"))}};
                    }};
  if (name == "coriolis_matrix")
    return Function{{"q", "v"}, [&m, &d, nv](const Inputs& in) {
                      return json{{"C", matrix(coriolis_matrix(m, d, in.at("q"), in.at("v")),
                                               nv, nv)}};
                    }};
  if (name == "kinetic_energy")
    return Function{{"q", "v"}, [&m, &d](const Inputs& in) {
                      return json{{"T", kinetic_energy(m, d, in.at("q"), in.at("v"))}};
                    }};
  if (name == "potential_energy")
    return Function{{"q"}, [&m, &d](const Inputs& in) {
                      return json{{"U", potential_energy(m, d, in.at("q"))}};
                    }};
  if (name == "center_of_mass")
    return Function{{"q"}, [&m, &d](const Inputs& in) {
                      const Vec3<double> com = center_of_mass(m, d, in.at("q"));
                      return json{{"com", {com[0], com[1], com[2]}}};
                    }};

  // Frame functions. "jacobian_local_X" is the local Jacobian of X where a frame X exists,
  // else the world Jacobian of a frame called "local_X".
  if (starts_with(name, "pose_")) {
    const int frame = frame_of_identifier(m, name.substr(5));
    if (frame >= 0)
      return Function{{"q"}, [&m, &d, frame](const Inputs& in) {
                        forward_kinematics(m, d, in.at("q"));
                        return json{{"T", pose(frame_pose(m, d, frame))}};
                      }};
  }
  using Prefix = std::pair<std::string, JacobianFrame>;
  const Prefix jacobians[] = {{"jacobian_local_", JacobianFrame::local},
                              {"jacobian_", JacobianFrame::world}};
  for (const auto& [prefix, axes] : jacobians) {
    if (!starts_with(name, prefix)) continue;
    const int frame = frame_of_identifier(m, name.substr(prefix.size()));
    if (frame >= 0)
      return Function{{"q"}, [&m, &d, nv, frame, axes = axes](const Inputs& in) {
                        return json{{"J", matrix(frame_jacobian(m, d, in.at("q"), frame, axes),
                                                 6, nv)}};
                      }};
  }
  return std::nullopt;
}

// At most 40 characters of a text quoted in a message (a line may be megabytes).
std::string shortened(const std::string& text) {
  return text.size() <= 40 ? text : text.substr(0, 37) + "...";
}

// What a JSON value is, for a message: short values as written, the type of others (a
// deeply nested array dumped back would be as long as the line and recurse as deep).
std::string describe(const json& x) { return x.is_structured() ? x.type_name() : shortened(x.dump()); }

double finite_number(const json& x, const std::string& what) {
  if (!x.is_number()) throw SampleError(what + " is not a number: " + describe(x));
  const double value = x.get<double>();
  if (!std::isfinite(value)) throw SampleError(what + " is not finite");
  return value;
}

std::vector<double> vector_input(const json& x, const std::string& name, int size) {
  if (!x.is_array()) throw SampleError("input '" + name + "' is not a list");
  if (static_cast<int>(x.size()) != size)
    throw SampleError("input '" + name + "' has " + std::to_string(x.size()) +
                      " entries, expected " + std::to_string(size));
  std::vector<double> out(size);
  for (int i = 0; i < size; ++i)
    out[i] = finite_number(x[i], "entry " + std::to_string(i) + " of '" + name + "'");
  return out;
}

// f_ext: a list of nb wrenches [fx, fy, fz, nx, ny, nz]; column j of the 6 x nb result.
std::vector<double> wrenches_input(const json& x, int nb) {
  if (!x.is_array()) throw SampleError("input 'f_ext' is not a list of wrenches");
  if (static_cast<int>(x.size()) != nb)
    throw SampleError("input 'f_ext' has " + std::to_string(x.size()) +
                      " wrenches, expected one per body: " + std::to_string(nb));
  std::vector<double> out;
  out.reserve(6 * nb);
  for (int j = 0; j < nb; ++j) {
    const std::string name = "f_ext[" + std::to_string(j) + "]";
    const std::vector<double> wrench = vector_input(x[j], name, 6);
    out.insert(out.end(), wrench.begin(), wrench.end());
  }
  return out;
}

// nlohmann's message without its "[json.exception.parse_error.101] " in front.
std::string without_id(const std::string& message) {
  const std::size_t end = message.rfind("] ", message.find(' '));
  return end == std::string::npos ? message : message.substr(end + 2);
}

Inputs parse_sample(const std::string& line, const Function& function, const Model& model) {
  json sample;
  try {
    sample = json::parse(line);
  } catch (const json::out_of_range& e) {
    // nlohmann refuses a number beyond the range of double (1e999) rather than making it inf.
    throw SampleError("non-finite number: " + without_id(e.what()));
  } catch (const json::exception& e) {
    throw SampleError("broken JSON: " + without_id(e.what()));
  }
  if (!sample.is_object()) throw SampleError("a sample must be a JSON object of inputs");
  std::string expected;
  for (const std::string& name : function.inputs) expected += (expected.empty() ? "" : ", ") + name;
  for (const auto& item : sample.items()) {
    bool known = false;
    for (const std::string& name : function.inputs) known = known || item.key() == name;
    if (!known) throw SampleError("unknown input '" + shortened(item.key()) + "' (inputs: " + expected + ")");
  }
  Inputs inputs;
  for (const std::string& name : function.inputs) {
    const auto it = sample.find(name);
    if (it == sample.end())
      throw SampleError("missing input '" + name + "' (inputs: " + expected + ")");
    if (name == "f_ext")
      inputs[name] = wrenches_input(*it, model.nb());
    else
      inputs[name] = vector_input(*it, name, name == "q" ? model.nq : model.nv);
  }
  return inputs;
}

bool blank(const std::string& line) {
  return line.find_first_not_of(" \t\r\n") == std::string::npos;
}

int run_eval(const EvalOptions& options) {
  ModelOptions model_options;
  model_options.floating_base = options.floating;
  model_options.gravity = {options.gravity[0], options.gravity[1], options.gravity[2]};
  const Model model = load_model(options.urdf, model_options);
  Data<double> data(model);

  const std::optional<Function> function = find_function(model, data, options.function);
  if (!function) {
    std::string message = "unknown function '" + options.function + "'; the functions are:";
    for (const std::string& name : function_names(model)) message += "\n  " + name;
    throw UsageError(message);
  }
  if (function->forward_dynamics) {
    try {
      model.require_forward_dynamics();
    } catch (const ModelError& e) {
      std::cerr << options.urdf << ": error: " << e.what() << '\n';
      return 1;
    }
  }

  std::string line;
  for (int line_number = 1; std::getline(std::cin, line); ++line_number) {
    if (blank(line)) continue;
    try {
      const Inputs inputs = parse_sample(line, *function, model);
      std::cout << function->evaluate(inputs).dump() << '\n' << std::flush;
    } catch (const std::exception& e) {
      // SampleError, and NumericError where a sample makes the dynamics singular.
      std::cerr << "stdin:" << line_number << ": error: " << e.what() << '\n';
      return 1;
    }
  }
  return 0;
}

}  // namespace

Command add_eval(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* eval =
      app.add_subcommand("eval", "Evaluate a catalogue function on JSON lines from stdin");
  eval->add_option("urdf", options->urdf, "URDF file")->required();
  eval->add_option("--function", options->function, "Function name (DESIGN.md catalogue)")
      ->required();
  eval->add_flag("--floating", options->floating, "Add a floating base (joint root_joint)");
  eval->add_option("--gravity", options->gravity, "Gravity in the world frame (default 0 0 -9.81)")
      ->expected(3);
  return {eval, [options] { return run_eval(*options); }};
}

}  // namespace casadyn::cli
