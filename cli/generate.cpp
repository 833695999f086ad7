// `casadyn generate URDF --out DIR [--floating] [--functions LIST] [--frames LIST]
// [--derivatives] [--no-derivative-symbols] [--no-compile] [--dense] [--cc COMPILER] [--cflags
// FLAGS] [--march ARCH]
// [--prefix P] [the function options of catalogue/options.hpp]
// [--max-instructions N] [--lock JOINT=VALUE,...]`: manifest.json, <robot>.c,
// <robot>.h, lib<robot>.so and <function>.casadi in DIR (docs/cli.md).
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "casadyn/codegen/codegen.hpp"
#include "commands.hpp"

namespace casadyn::cli {
namespace {

struct GenerateCliOptions {
  std::string urdf, out, functions, frames, prefix;
  std::string cflags, compiler, march;
  long long max_instructions = GenerateOptions().max_instructions;
  long long max_second_order_nodes = GenerateOptions().max_second_order_nodes;
  std::string derivatives_method = "analytical";
  bool floating = false, derivatives = false, no_compile = false, no_cse = false, dense = false;
  bool no_derivative_symbols = false, no_target_clones = false;
  CallOptions call;
  ModelCliOptions model;
};

std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> items;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

bool is_c_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// "casadyn: compiling libur5.so ... 2.3 s" for every step that took a second or more.
void progress_line(const std::string& step, double seconds) {
  if (seconds < 1.0) return;
  char line[64];
  std::snprintf(line, sizeof line, " ... %.1f s", seconds);
  std::cerr << "casadyn: " << step << line << std::endl;
}

int run_generate(const GenerateCliOptions& o) {
  if (!o.prefix.empty() && !is_c_identifier(o.prefix))
    throw UsageError("--prefix must be a C identifier: '" + o.prefix + "'");
  if (o.max_instructions < 0) throw UsageError("--max-instructions must be 0 (no limit) or more");
  const auto t = std::chrono::steady_clock::now();
  ModelOptions model_options;
  model_options.floating_base = o.floating;
  o.model.apply(model_options);
  const Model model = load_model(o.urdf, model_options);
  progress_line("parsing " + o.urdf,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count());

  GenerateOptions options;
  options.out_dir = o.out;
  options.functions = split_list(o.functions);
  options.frames = split_list(o.frames);
  options.call = without_empty_items(o.call);
  options.derivatives = o.derivatives;
  options.derivative_symbols = !o.no_derivative_symbols;
  options.max_second_order_nodes = o.max_second_order_nodes;
  options.compile = !o.no_compile;
  options.cse = !o.no_cse;
  options.dense = o.dense;
  options.compiler = o.compiler;
  options.derivatives_method =
      o.derivatives_method == "ad" ? DerivativesMethod::ad : DerivativesMethod::analytical;
  if (!o.cflags.empty()) options.policy = CompilePolicy::exactly(o.cflags);
  options.policy.march = o.march;
  if (o.no_target_clones) options.policy.target_clones.clear();
  options.prefix = o.prefix;
  options.max_instructions = o.max_instructions;
  options.urdf_path = o.urdf;
  try {
    generate_functions(model, options);  // unknown or ambiguous names, unknown links: bad usage
  } catch (const FunctionNameError& e) {
    throw UsageError(e.what());
  }

  const GenerateResult result = generate(model, options, progress_line);
  if (result.cached)
    std::cerr << "casadyn: " << o.out
              << " is up to date (cache key matches), nothing regenerated\n";
  for (const std::string& message : result.left_out)
    std::cerr << "casadyn: left out " << message << '\n';

  std::size_t width = 8;
  for (const GeneratedFunction& f : result.functions) width = std::max(width, f.symbol.size());
  std::printf("%-*s %10s %14s  %s\n", int(width), "function", "n_nodes", "n_instructions",
              options.compile ? "cflags" : "");
  for (const GeneratedFunction& f : result.functions)
    std::printf("%-*s %10lld %14lld  %s\n", int(width), f.symbol.c_str(), f.n_nodes,
                f.n_instructions, f.cflags.c_str());
  std::printf("wrote %zu files into %s\n", result.files.size(), o.out.c_str());
  return 0;
}

}  // namespace

Command add_generate(CLI::App& app) {
  auto o = std::make_shared<GenerateCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "generate", "C code, a compiled library, .casadi files and manifest.json for a URDF");
  cmd->add_option("urdf", o->urdf, "URDF file")->required();
  cmd->add_option("--out", o->out, "Output directory")->required();
  cmd->add_flag("--floating", o->floating, "Add a floating base (joint root_joint)");
  cmd->add_option("--functions", o->functions,
                  "Comma-separated function names (default: every dynamics function)");
  cmd->add_option("--frames", o->frames,
                  "Comma-separated link names for pose_/jacobian_ functions (default: leaf links)");
  cmd->add_flag("--derivatives", o->derivatives, "Also <name>_derivatives for every function");
  cmd->add_flag("--no-derivative-symbols", o->no_derivative_symbols,
                "Leave out jac_<f>, adj1_<f>, jac_adj1_<f> (the derivatives CasADi's external "
                "takes from the library)");
  cmd->add_option("--max-second-order-nodes", o->max_second_order_nodes,
                  "Leave out a jac_adj1_<f> symbol over this many nodes (0: no limit)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--derivatives-method", o->derivatives_method,
                  "analytical (where a function has them, else AD) or ad (CasADi's AD everywhere)")
      ->check(CLI::IsMember({"analytical", "ad"}))
      ->capture_default_str();
  add_call_options(cmd, o->call);
  cmd->add_flag("--no-compile", o->no_compile, "Write the C code, do not compile it");
  cmd->add_flag("--no-cse", o->no_cse,
                "Skip common subexpression elimination (for comparing expression sizes)");
  cmd->add_flag("--dense", o->dense,
                "Store every entry of every output (default: matrix outputs store their "
                "structural nonzeros, CCS)");
  cmd->add_option("--cc", o->compiler,
                  "C compiler command (default: cc; docs/benchmarks/compilers.md compares "
                  "clang)")
      ->allow_extra_args(false);
  cmd->add_option("--cflags", o->cflags,
                  "C compiler flags for every function (default: -O3, -O1/-O0 for large ones)")
      ->allow_extra_args(false);
  cmd->add_option("--march", o->march,
                  "Add -march=ARCH to every function's flags, e.g. x86-64-v3 (AVX2 and FMA) or "
                  "native; the library then runs only on such CPUs (default: none, any x86-64)")
      ->allow_extra_args(false);
  cmd->add_flag("--no-target-clones", o->no_target_clones,
                "One generic x86-64 body per function (default: GCC also compiles each for "
                "x86-64-v3, AVX2 and FMA, the CPU choosing at load time)");
  cmd->add_option("--prefix", o->prefix, "Prefix for every exported C symbol");
  cmd->add_option("--max-instructions", o->max_instructions,
                  "Refuse where the functions would total more instructions than this "
                  "(0: no limit)")
      ->capture_default_str();
  o->model.add(cmd);
  return {cmd, [o] { return run_generate(*o); }};
}

}  // namespace casadyn::cli
