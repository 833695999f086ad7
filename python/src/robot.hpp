// Layer 9 (Python): what the extension casadyn._casadyn does, in plain C++ and without any
// Python type, so that module.cpp is only the nanobind glue. A Robot holds one model and serves
// the catalogue through the library's calls: the symbolic functions (serialised, to cross into
// Python's casadi by casadi.Function.deserialize), the numeric path on double on batches of
// samples, and generate.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "casadyn/catalogue/names.hpp"
#include "casadyn/codegen/codegen.hpp"
#include "casadyn/model/model.hpp"
#include "casadyn/symbolic/dynamics.hpp"

namespace casadyn::python {

struct RobotOptions {
  bool floating_base = false;
  std::optional<std::array<double, 3>> gravity;  // absent: the model's (ModelOptions::gravity)
  // ModelOptions::lock: joint i held at lock_values[i]
  std::vector<std::string> lock_joints;
  std::vector<double> lock_values;
  bool mimic = false;  // ModelOptions::mimic
};

// The function options of robot.function/evaluate/describe/generate are casadyn::CallOptions
// (catalogue/options.hpp), parsed and checked by CallOptions::resolve as the CLI's.

// One catalogue function of a model, as Python sees it.
struct FunctionInfo {
  std::string plain, spelled;  // "jacobian_local_tool0", "jacobian_local:tool0"
  std::vector<Argument> inputs, outputs;
  bool per_frame = false, derivative = false;
  // evaluate() runs the library's double path (the catalogue's evaluation, or the analytical
  // derivatives); otherwise the symbolic function on CasADi's virtual machine.
  bool analytical = true;
};

// A batch of values of one argument: n samples, each rows x cols in C order (row-major), one
// after the other (numpy's (n, rows, cols) C-contiguous array).
struct Batch {
  const double* data = nullptr;
  long n = 0, rows = 0, cols = 0;
};

struct OutputBatch {
  double* data = nullptr;
  long n = 0, rows = 0, cols = 0;
};

class Robot {
 public:
  // Throws urdf::ParseError (FILE:LINE messages; "<string>" for text) or ModelError.
  static std::unique_ptr<Robot> from_file(const std::string& path, const RobotOptions& options);
  static std::unique_ptr<Robot> from_string(const std::string& xml, const RobotOptions& options);
  Robot(const Robot&) = delete;  // names_ refers to model_
  Robot& operator=(const Robot&) = delete;

  const Model& model() const { return model_; }
  const FunctionNames& names() const { return names_; }
  // manifest.json's model fields (model_manifest) and info --json's catalogue, as JSON text.
  std::string manifest_json() const;
  std::string catalogue_json() const;

  // Throws FunctionNameError (std::invalid_argument) for an unknown or ambiguous name, an
  // unknown link in the options, a bad or rank-deficient contact set, or a function whose
  // options are missing (a *_fext_frames function without its frames).
  FunctionInfo describe(const std::string& name, const CallOptions& options = {}) const;
  // The frame-less functions of generate's default set, then pose_, jacobian_, jacobian_local_
  // of every link; each followed by its _derivatives where `derivatives`.
  std::vector<std::string> function_names(bool derivatives) const;

  // The catalogue function, serialised by casadi::Function::serialize. Throws
  // FunctionNameError or ModelError (forward dynamics of a singular model).
  std::string serialized_function(const std::string& name, const std::string& prefix,
                                  const CallOptions& options = {}) const;

  // Evaluates `name` on n samples: in[k] is the k-th input (each of n samples of its shape),
  // out[k] receives the k-th output. Analytical (FunctionInfo) functions use no CasADi and may
  // run without the GIL, in `threads` threads (each with its own Data, on a contiguous range of
  // samples; the same values as one thread); the others call the symbolic function on CasADi's
  // virtual machine, in the calling thread. Throws std::invalid_argument on shapes or threads
  // < 1, ModelError, NumericError (a singular sample, naming the sample's index: the first
  // such sample, whatever `threads`).
  void evaluate(const std::string& name, const CallOptions& options, const std::vector<Batch>& in,
                const std::vector<OutputBatch>& out, int threads = 1) const;

  // casadyn::generate for this model (for a model read from text, the text goes to a
  // temporary file for the cache key, and the manifest's "urdf" is "<string>").
  GenerateResult generate(GenerateOptions options) const;

 private:
  Robot(Model model, std::string xml);
  // The parsed function name and its options, checked (describe's exceptions).
  std::pair<FunctionName, FunctionOptions> checked(const std::string& name,
                                                   const CallOptions& options) const;
  Model model_;
  FunctionNames names_;
  std::string xml_;  // the URDF text where the model was read from a string
};

}  // namespace casadyn::python
