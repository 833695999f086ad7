// Layer 7: C code from the symbolic functions, compiled into a shared library, loaded back and
// checked, with manifest.json (docs/cli.md, generate, and "manifest.json").
//
//   casadyn::Model model = casadyn::Model::from_file("ur5.urdf");
//   casadyn::GenerateOptions options;
//   options.out_dir = "out";
//   casadyn::generate(model, options);  // out/ur5.c, ur5.h, libur5.so, *.casadi, manifest.json
//
// Differences from docs/design.md (docs/generate.md): lib<robot>.so is compiled from one
// translation unit per function, holding the same CasADi code as <robot>.c, so that the functions
// compile in parallel and each with its own flags; large functions get a lower optimisation level
// by default (functions[].cflags in the manifest says which).
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "casadyn/catalogue/names.hpp"
#include "casadyn/codegen/compile_policy.hpp"
#include "casadyn/model/model.hpp"
#include "casadyn/symbolic/dynamics.hpp"

namespace casadyn {

struct GenerateOptions {
  std::string out_dir;
  // Function names, any spelling FunctionNames::parse accepts. Empty: every dynamics
  // function of the default set and the frame functions of `frames`.
  std::vector<std::string> functions;
  // Link names whose pose_/jacobian_/jacobian_local_ functions are added. Empty: the leaf
  // links where `functions` is empty, none otherwise.
  std::vector<std::string> frames;
  // The function options of every function (catalogue/options.hpp, their CLI flags).
  CallOptions call;
  bool derivatives = false;  // also <name>_derivatives for every function
  // jac_<f>, adj1_<f>, jac_adj1_<f> beside every function f but the *_derivatives ones, so
  // that casadi::external(f) is differentiable to second order (docs/derivative_symbols.md);
  // --no-derivative-symbols leaves them out
  bool derivative_symbols = true;
  // A jac_adj1_ symbol over this many nodes (an estimate before building it, then its count)
  // is left out, with a message (left_out), the other two kept; IPOPT then needs
  // hessian_approximation=limited-memory for that function. Left out by default: Talos'
  // forward dynamics (2.5 M nodes), Solo12's forward_dynamics_contact on four feet (2.1 M;
  // 18 s to build and 70 s to compile at -O0). 0: no limit.
  long long max_second_order_nodes = 1000000;
  bool compile = true;  // lib<robot>.so, loaded back and checked
  bool cse = true;      // CasADi's common subexpression elimination on every function
  // Every output dense; otherwise matrix outputs store their structural nonzeros in CCS order
  // (SymbolicOptions::dense, docs/catalogue.md "Sparsity").
  bool dense = false;
  // analytical derivatives where a function has them (manifest functions[].method)
  DerivativesMethod derivatives_method = DerivativesMethod::analytical;
  CompilePolicy policy;  // the flags of each function (codegen/compile_policy.hpp)
  // In the default set (`functions` empty), derivatives of matrix outputs (mass_matrix,
  // coriolis_matrix) bigger than this many instructions are left out, with a message.
  long default_matrix_derivative_limit = 400000;
  // Resource limit (docs/generate.md "Resource limits"): the total instructions of the functions
  // generated. generate() refuses (InstructionLimitError) where an estimate from the model's size
  // alone, made before any function is built, exceeds it, and again where the real count of the
  // functions built so far does. 0: no limit. Talos floating, default set with derivatives:
  // 1.96 M instructions, a few minutes of compiling.
  long long max_instructions = 5000000;
  std::string prefix;  // prepended to every exported C symbol (and function name)
  // The URDF path as given (manifest "urdf"). The content hashed is that of model.urdf_file
  // (this path where the model has none).
  std::string urdf_path;
  // The C compiler command (run through the shell); empty: default_c_compiler().
  std::string compiler;
  int jobs = 0;                    // parallel compiler processes; 0: the hardware threads
  unsigned seed = 20240531;        // the random point of the check
  double check_tolerance = 1e-10;  // |compiled - symbolic| <= tol (1 + |symbolic|inf)
};

struct GeneratedFunction {
  std::string name, symbol, cflags;
  long long n_nodes = 0, n_instructions = 0;
  std::vector<std::string> derivative_symbols;  // jac_<symbol>, adj1_<symbol>, jac_adj1_<symbol>
};

struct GenerateResult {
  bool cached = false;  // the cache key matched: nothing was regenerated
  std::vector<GeneratedFunction> functions;
  std::vector<std::string> files;     // written into out_dir (file names)
  std::vector<std::string> left_out;  // messages on functions left out of the default set
};

// A rough estimate of a function's n_instructions (with CSE) from the model's size alone (nv,
// nb, the depth of each body in the tree), without building anything: coefficients fitted on
// UR5, Panda, a 60-DOF chain and Talos (docs/generate.md "Resource limits").
double estimate_instructions(const Model& model, const FunctionName& f, bool analytical = true);

// One step done ("compiling libur5.so", seconds). Steps: building each function, code
// generation, compiling, checking, saving.
using GenerateProgress = std::function<void(const std::string& step, double seconds)>;

// A failure in generating, compiling or checking (the message says which step and function).
class CodegenError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The functions asked for are over GenerateOptions::max_instructions (the message names the
// CLI option --max-instructions that lifts the limit).
class InstructionLimitError : public CodegenError {
 public:
  using CodegenError::CodegenError;
};

// Writes into options.out_dir (created if missing) manifest.json, <robot>.c, <robot>.h,
// lib<robot>.so (compile) and <function>.casadi, each atomically, and last the cache key file
// .casadyn-cache. Touches no other file. Throws FunctionNameError (an invalid_argument) for an
// unknown function or link name, ModelError for a forward-dynamics function asked of a singular
// model, CodegenError where compiling or the check fails, InstructionLimitError over
// options.max_instructions (before building anything where the estimate is over).
GenerateResult generate(const Model& model, const GenerateOptions& options,
                        const GenerateProgress& progress = {});

// The functions generate() would build for these options (before the size limits). Throws
// FunctionNameError for an unknown or ambiguous function name, an unknown link, or a function
// whose options are missing (a *_fext_frames function without its frames).
std::vector<FunctionName> generate_functions(const Model& model, const GenerateOptions& options);

// The default C compiler: "cc" (GCC here). Measured against clang 14 (docs/benchmarks/
// compilers.md): GCC at its levels compiles the large functions faster and runs the small ones
// in fewer instructions; --cc clang selects clang, with its own levels (CompilePolicy).
std::string default_c_compiler();

// SHA-256 of a byte string, lowercase hex.
std::string sha256_hex(const std::string& bytes);

}  // namespace casadyn
