// `casadyn eval URDF --function NAME [--floating] [--gravity GX GY GZ] [--lock ...]`: the numeric
// (double) path of the catalogue functions. One JSON sample per line on stdin, inputs by name; one
// JSON line per sample on stdout, outputs by name (matrices as lists of rows).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "casadyn/catalogue/names.hpp"
#include "casadyn/codegen/codegen.hpp"
#include "casadyn/symbolic/dynamics.hpp"
#include "commands.hpp"

namespace casadyn::cli {
namespace {

using nlohmann::json;

struct EvalOptions {
  std::string urdf, function;
  bool floating = false;
  std::vector<double> gravity;  // empty: the model's (MJCF's <option gravity>, or 0 0 -9.81)
  CallOptions call;
  ModelCliOptions model;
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
    for (int j = 0; j < cols; ++j) row.push_back(m[std::size_t(i + rows * j)]);
    out.push_back(std::move(row));
  }
  return out;
}

json output_json(const Argument& out, const std::vector<double>& value) {
  switch (out.shape) {
    case Argument::scalar:
      return value.at(0);
    case Argument::vector:
      return value;
    case Argument::matrix:
      break;
  }
  return matrix(value, out.rows, out.cols);
}

// At most 40 characters of a text quoted in a message (a line may be megabytes).
std::string shortened(const std::string& text) {
  return text.size() <= 40 ? text : text.substr(0, 37) + "...";
}

// What a JSON value is, for a message: short values as written, the type of others (a
// deeply nested array dumped back would be as long as the line and recurse as deep).
std::string describe(const json& x) {
  return x.is_structured() ? x.type_name() : shortened(x.dump());
}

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

// f_ext (f_frames): a list of nb (k) wrenches [fx, fy, fz, nx, ny, nz]; column j of the
// 6 x nb (6 x k) result.
std::vector<double> wrenches_input(const json& x, const std::string& input, int nb) {
  if (!x.is_array()) throw SampleError("input '" + input + "' is not a list of wrenches");
  const char* per = input == "f_ext" ? "one per body" : "one per frame of --fext-frames";
  if (static_cast<int>(x.size()) != nb)
    throw SampleError("input '" + input + "' has " + std::to_string(x.size()) +
                      " wrenches, expected " + per + ": " + std::to_string(nb));
  std::vector<double> out;
  out.reserve(6 * nb);
  for (int j = 0; j < nb; ++j) {
    const std::string name = input + "[" + std::to_string(j) + "]";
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

// The sample's inputs, in the function's order.
std::vector<std::vector<double>> parse_sample(const std::string& line,
                                              const std::vector<Argument>& inputs) {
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
  for (const Argument& in : inputs) expected += (expected.empty() ? "" : ", ") + in.name;
  for (const auto& item : sample.items()) {
    bool known = false;
    for (const Argument& in : inputs) known = known || item.key() == in.name;
    if (!known)
      throw SampleError("unknown input '" + shortened(item.key()) + "' (inputs: " + expected + ")");
  }
  std::vector<std::vector<double>> values;
  for (const Argument& in : inputs) {
    const auto it = sample.find(in.name);
    if (it == sample.end())
      throw SampleError("missing input '" + in.name + "' (inputs: " + expected + ")");
    // f_ext and f_frames, the matrix inputs: lists of wrenches (their columns)
    values.push_back(in.shape == Argument::matrix ? wrenches_input(*it, in.name, in.cols)
                                                  : vector_input(*it, in.name, in.rows));
  }
  return values;
}

// The catalogue for a message: the frame-less functions, then the frame functions of up to
// 50 frames (a 20 000-link chain's would be 60 000 lines).
std::string function_list(const FunctionNames& names, const Model& model) {
  std::string list;
  for (const FunctionName& f : default_dynamics_functions()) list += "\n  " + names.plain(f);
  const std::size_t shown = std::min<std::size_t>(model.frames.size(), 50);
  std::vector<std::string> links;
  for (std::size_t i = 0; i < shown; ++i) links.push_back(model.frames[i].name);
  for (const FunctionName& f : names.frame_functions(links)) list += "\n  " + names.plain(f);
  if (shown < model.frames.size())
    list +=
        "\n  ... and the same for " + std::to_string(model.frames.size() - shown) + " more frames";
  list +=
      "\n  (each also with _derivatives or _derivatives_raw, or spelled KIND:FRAME[:derivatives])";
  return list;
}

// A casadi::Function on the inputs (column-major each), its outputs dense, column-major.
std::vector<std::vector<double>> call(const casadi::Function& f,
                                      const std::vector<std::vector<double>>& in) {
  std::vector<casadi::DM> args;
  for (std::size_t i = 0; i < in.size(); ++i)
    args.push_back(casadi::DM::reshape(casadi::DM(in[i]), f.size1_in(casadi_int(i)),
                                       f.size2_in(casadi_int(i))));
  std::vector<std::vector<double>> out;
  for (const casadi::DM& y : f(args)) out.push_back(casadi::DM::densify(y).nonzeros());
  return out;
}

bool blank(const std::string& line) {
  return line.find_first_not_of(" \t\r\n") == std::string::npos;
}

int run_eval(const EvalOptions& options) {
  ModelOptions model_options;
  model_options.floating_base = options.floating;
  if (!options.gravity.empty())
    model_options.gravity = {options.gravity[0], options.gravity[1], options.gravity[2]};
  options.model.apply(model_options);
  const Model model = load_model(options.urdf, model_options);
  Data<double> data(model);

  const FunctionNames names(model);
  FunctionName function;
  try {
    function = names.parse(options.function);
  } catch (const FunctionNameError& e) {
    if (!e.readings().empty()) throw UsageError(e.what());
    throw UsageError(std::string(e.what()) + "; the functions are:" + function_list(names, model));
  }
  FunctionOptions function_options;
  try {
    // the library's parser of the options (generate's and the Python package's)
    function_options = without_empty_items(options.call).resolve(model);
    check_options(function, function_options);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  // Derivatives: the analytical ones on the numeric path, in the tangent space (also the raw
  // ones where every joint is additive, so that the two are the same); the others (mass
  // matrix, frames, energies, ...) by the symbolic function on CasADi's virtual machine.
  // With symbolic pi or gravity (where the function takes them), the symbolic function too, its
  // inputs read from the samples; with friction parameters its derivatives.
  const bool derivative = function.derivative != DerivativeForm::none;
  const bool extra = function_options.adds_inputs(function.kind);
  const bool numeric = !extra && (!derivative || (has_analytical_derivatives(model, function) &&
                                                  !function_options.parameters.friction));
  if (function.spec().needs_forward_dynamics) {
    try {
      model.require_forward_dynamics();
    } catch (const ModelError& e) {
      std::cerr << options.urdf << ": error: " << e.what() << '\n';
      return 1;
    }
  }
  std::vector<Argument> inputs = casadyn::inputs(model, function, function_options);
  std::vector<Argument> outputs = casadyn::outputs(model, function, function_options);
  casadi::Function symbolic;
  if (!numeric) {
    SymbolicOptions symbolic_options;
    symbolic_options.functions = function_options;
    symbolic = SymbolicDynamics(model, symbolic_options).function(function);
    for (casadi_int i = casadi_int(inputs.size()); i < symbolic.n_in(); ++i)  // pi, gravity_vector
      inputs.push_back({symbolic.name_in(i), int(symbolic.size1_in(i)), 1, Argument::vector});
    std::vector<Argument> catalogue_outputs;  // and d<out>_dpi, d<out>_dgravity_vector
    catalogue_outputs.swap(outputs);
    for (casadi_int i = 0; i < symbolic.n_out(); ++i) {
      const auto same = [&](const Argument& o) { return o.name == symbolic.name_out(i); };
      const auto it = std::find_if(catalogue_outputs.begin(), catalogue_outputs.end(), same);
      outputs.push_back(it != catalogue_outputs.end()
                            ? *it
                            : Argument{symbolic.name_out(i), int(symbolic.size1_out(i)),
                                       int(symbolic.size2_out(i)), Argument::matrix});
    }
  }

  std::string line;
  std::vector<std::vector<double>> values;
  for (int line_number = 1; std::getline(std::cin, line); ++line_number) {
    if (blank(line)) continue;
    try {
      const std::vector<std::vector<double>> sample = parse_sample(line, inputs);
      if (!numeric) values = call(symbolic, sample);
      else if (derivative) evaluate_derivatives(model, data, function, sample, values);
      else evaluate(model, data, function, sample, values, function_options);
      json answer = json::object();
      for (std::size_t k = 0; k < outputs.size(); ++k)
        answer[outputs[k].name] = output_json(outputs[k], values[k]);
      std::cout << answer.dump() << '\n' << std::flush;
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
  eval->add_option("--function", options->function,
                   "Function name or KIND:FRAME[:derivatives] (docs/design.md catalogue)")
      ->required();
  eval->add_flag("--floating", options->floating, "Add a floating base (joint root_joint)");
  add_call_options(eval, options->call);
  eval->add_option("--gravity", options->gravity,
                   "Gravity in the world frame (default: MJCF's <option gravity>, or 0 0 -9.81)")
      ->expected(3);
  options->model.add(eval);
  return {eval, [options] { return run_eval(*options); }};
}

}  // namespace casadyn::cli
