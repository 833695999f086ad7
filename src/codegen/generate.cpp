// casadyn::generate, step by step: the functions asked for, the resource limit, the cache,
// building and compiling each function, <robot>.c/.h, the library and its check, the files
// and the manifest.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <tuple>

#include "cache.hpp"
#include "casadyn/codegen/codegen.hpp"
#include "casadyn/codegen/manifest.hpp"
#include "casadyn/symbolic/dynamics.hpp"
#include "casadyn/symbolic/version.hpp"
#include "estimate.hpp"
#include "process.hpp"

namespace casadyn {

namespace {

using codegen::shell_quote;
using codegen::fs::path;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

bool is_matrix_derivative(const FunctionName& f) {
  return f.derivative != DerivativeForm::none &&
         (f.kind == FunctionKind::mass_matrix || f.kind == FunctionKind::coriolis_matrix);
}

// Compiled against symbolic, at one random point.
void check(const casadi::Function& compiled, const casadi::Function& symbolic, std::mt19937& rng,
           double tolerance) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<casadi::DM> args;
  for (casadi_int i = 0; i < symbolic.n_in(); ++i) {
    casadi::DM x = casadi::DM::zeros(symbolic.sparsity_in(i));
    for (casadi_int k = 0; k < x.nnz(); ++k) x->at(std::size_t(k)) = uniform(rng);
    args.push_back(x);
  }
  const std::vector<casadi::DM> want = symbolic(args), got = compiled(args);
  for (std::size_t o = 0; o < want.size(); ++o) {
    const std::vector<double> w = casadi::DM::densify(want[o]).nonzeros();
    const std::vector<double> g = casadi::DM::densify(got[o]).nonzeros();
    double scale = 0, error = 0;
    for (std::size_t k = 0; k < w.size(); ++k) {
      scale = std::max(scale, std::abs(w[k]));
      error =
          std::isnan(g[k]) != std::isnan(w[k]) ? INFINITY : std::max(error, std::abs(g[k] - w[k]));
    }
    if (!(error <= tolerance * (1 + scale)))
      throw CodegenError("the compiled " + symbolic.name() + " differs from the symbolic one in " +
                         symbolic.name_out(casadi_int(o)) + " by " + std::to_string(error));
  }
}

// A derivative symbol of a Built function (SymbolicDynamics::derivative_symbols).
struct BuiltSymbol {
  casadi::Function f;
  std::string method, cflags;
};

struct Built {
  std::string name;      // the catalogue's plain name
  std::string spelling;  // KIND:FRAME[:derivatives], the name that reads one way only
  std::string method;    // of a derivative: "analytical" or "ad"
  casadi::Function f;
  std::string cflags;
  double estimate = 0;               // estimate_instructions
  std::vector<BuiltSymbol> symbols;  // jac_, adj1_, jac_adj1_ (derivative_symbols)
};

// One run of generate() over a scratch directory.
class Generator {
 public:
  Generator(const Model& model, const GenerateOptions& options, const GenerateProgress& progress)
      : model_(model),
        options_(resolved(options)),
        progress_(progress),
        names_(model),
        robot_(robot_identifier(model.name)),
        library_("lib" + robot_ + ".so") {}

  GenerateResult run() {
    if (options_.out_dir.empty()) throw std::invalid_argument("no output directory");
    functions_ = generate_functions(model_, options_);
    check_estimate();
    const path dir = options_.out_dir;
    codegen::fs::create_directories(dir);
    // The file the model was read from (options.urdf_path is only what the manifest says).
    const std::string urdf_file = !model_.urdf_file.empty() ? model_.urdf_file : options_.urdf_path;
    // the model's file and every file it includes (MJCF), each its path and its text
    std::string sources = urdf_file.empty() ? std::string() : codegen::read_file(urdf_file);
    for (const std::string& included : model_.included_files)
      sources += "\n" + included + "\n" + codegen::read_file(included);
    urdf_sha256_ = sha256_hex(sources);
    compiler_ = options_.compile ? codegen::compiler_version(options_.compiler, scratch_.path) : "";
    policy_.clang = is_clang(compiler_);
    std::vector<std::string> plain_names;
    for (const FunctionName& f : functions_) plain_names.push_back(names_.plain(f));
    const std::string key =
        codegen::cache_key(model_, options_, plain_names, urdf_sha256_, compiler_);
    if (std::optional<GenerateResult> cached = codegen::cached(dir, key)) return *cached;

    const Clock::time_point t_all = Clock::now();
    build_all();
    report_symbols_over_limit();
    report("building " + std::to_string(built_.size()) + " functions", seconds_since(t_all));
    if (built_.empty()) throw std::invalid_argument("no function to generate");
    write_sources();
    if (options_.compile) {
      link_library();
      check_library();
    }
    save_files(dir);
    write_manifest(dir);
    codegen::save_cache(dir, key, result_.files);
    return std::move(result_);
  }

 private:
  void report(const std::string& step, double seconds) const {
    if (progress_) progress_(step, seconds);
  }

  // The resource limit, before anything is built: an estimate from the model's size alone (a
  // huge model's Data<SX> and nv x nv matrices alone could exhaust memory).
  void check_estimate() {
    const TreeSize tree(model_);
    double total = 0;
    for (const FunctionName& f : functions_) {
      estimates_.push_back(codegen::estimate(
          model_, tree, f, options_.derivatives_method == DerivativesMethod::analytical));
      // Left out of the default set anyway where this big (decided on the real count below).
      if (options_.functions.empty() && is_matrix_derivative(f) &&
          estimates_.back() > double(options_.default_matrix_derivative_limit))
        continue;
      total += estimates_.back();
    }
    if (options_.max_instructions > 0 && total > double(options_.max_instructions))
      throw InstructionLimitError(
          codegen::limit_message(codegen::about(total), options_.max_instructions));
  }

  // Every function, each compiled in its own translation unit (in parallel, with its own
  // flags) while the next is built.
  void build_all() {
    SymbolicOptions symbolic;
    symbolic.cse = options_.cse;
    symbolic.functions = options_.call.resolve(model_);
    symbolic.derivatives = options_.derivatives_method;
    symbolic.dense = options_.dense;
    const SymbolicDynamics dynamics(model_, symbolic);
    long long total_instructions = 0;   // of the functions kept so far
    long long symbol_instructions = 0;  // of their derivative symbols
    for (std::size_t i = 0; i < functions_.size(); ++i) {
      const FunctionName& name = functions_[i];
      const std::string plain = names_.plain(name);
      const Clock::time_point t = Clock::now();
      casadi::Function f;
      std::string method;
      try {
        const std::string symbol = unique_symbol(options_.prefix + plain);
        if (name.derivative == DerivativeForm::none) {
          f = dynamics.function_as(name, symbol);
        } else {
          std::tie(f, method) = dynamics.derivative_function(name, symbol);
        }
      } catch (const ModelError& e) {
        if (!options_.functions.empty()) throw;
        result_.left_out.push_back(plain + ": " + e.what());
        continue;
      }
      report("building " + plain, seconds_since(t));
      const CodeSize size = code_size(f);
      if (options_.functions.empty() && is_matrix_derivative(name) &&
          size.n_instructions > options_.default_matrix_derivative_limit) {
        result_.left_out.push_back(plain + " (" + std::to_string(size.n_instructions) +
                                   " instructions, " + std::to_string(size.n_nodes) +
                                   " nodes) is over the default limit of " +
                                   std::to_string(options_.default_matrix_derivative_limit) +
                                   " instructions; name it in --functions to generate it");
        continue;
      }
      total_instructions += size.n_instructions;
      if (options_.max_instructions > 0 && total_instructions > options_.max_instructions)
        throw InstructionLimitError(
            codegen::limit_message("at least " + std::to_string(total_instructions),
                                   options_.max_instructions) +
            " (counted after building " + plain + ")");
      const std::string cflags = function_cflags(f, policy_);
      if (options_.compile) compile_unit(plain, f, cflags);
      built_.push_back({plain, names_.spelled(name), method, f, cflags, estimates_[i], {}});
      if (options_.derivative_symbols && name.derivative == DerivativeForm::none)
        symbol_instructions +=
            build_symbols(dynamics, name, built_.back(), total_instructions + symbol_instructions);
    }
  }

  // The derivative symbols of b (the function `name`) into b.symbols, each compiled in its own
  // translation unit; returns their instructions. They never make generate refuse: where they
  // would take the instructions of the functions and symbols kept so far (`total_before`) over
  // max_instructions, the second-order one, then all three, are left out, with a message.
  long long build_symbols(const SymbolicDynamics& dynamics, const FunctionName& name, Built& b,
                          long long total_before) {
    const Clock::time_point t = Clock::now();
    const std::vector<SymbolicDynamics::DerivativeSymbol> symbols =
        dynamics.derivative_symbols(name, b.f, options_.max_second_order_nodes);
    if (symbols.size() < 3)
      result_.left_out.push_back("jac_adj1_" + b.f.name() + " (the second order of " + b.name +
                                 ") is over the limit of " +
                                 std::to_string(options_.max_second_order_nodes) +
                                 " nodes; --max-second-order-nodes 0 builds it");
    std::vector<long long> sizes;  // instructions of each symbol
    for (const SymbolicDynamics::DerivativeSymbol& s : symbols)
      sizes.push_back(code_size(s.f).n_instructions);
    auto over = [&] {
      long long n = total_before;
      for (long long size : sizes) n += size;
      return options_.max_instructions > 0 && n > options_.max_instructions;
    };
    if (sizes.size() == 3 && over()) {
      sizes.pop_back();
      over_limit_second_order_.push_back(b.name);
    }
    if (!sizes.empty() && over()) {
      sizes.clear();
      over_limit_all_.push_back(b.name);
    }
    long long instructions = 0;
    for (std::size_t k = 0; k < sizes.size(); ++k) {
      const SymbolicDynamics::DerivativeSymbol& s = symbols[k];
      b.symbols.push_back({s.f, s.method, function_cflags(s.f, policy_)});
      instructions += sizes[k];
    }
    report("building the derivative symbols of " + b.name, seconds_since(t));
    for (const BuiltSymbol& s : b.symbols)
      if (options_.compile) compile_unit(s.f.name(), s.f, s.cflags);
    return instructions;
  }

  // One message for the derivative symbols left out by max_instructions.
  void report_symbols_over_limit() {
    auto join = [](const std::vector<std::string>& names) {
      std::string s;
      for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
      return s;
    };
    if (over_limit_second_order_.empty() && over_limit_all_.empty()) return;
    std::string m = "derivative symbols that would take the functions over --max-instructions " +
                    std::to_string(options_.max_instructions) + ": ";
    if (!over_limit_second_order_.empty())
      m += "jac_adj1_ of " + join(over_limit_second_order_) + (over_limit_all_.empty() ? "" : "; ");
    if (!over_limit_all_.empty()) m += "all three of " + join(over_limit_all_);
    result_.left_out.push_back(m);
  }

  // The symbol, with the smallest free _k (k >= 2) where two functions' plain names are the
  // same (jacobian_local:foo and jacobian:local_foo are both jacobian_local_foo).
  std::string unique_symbol(const std::string& symbol) {
    std::string s = symbol;
    for (int k = 2; std::find(symbols_.begin(), symbols_.end(), s) != symbols_.end(); ++k)
      s = symbol + "_" + std::to_string(k);
    symbols_.push_back(s);
    return s;
  }

  void compile_unit(const std::string& name, const casadi::Function& f, const std::string& cflags) {
    const Clock::time_point t = Clock::now();
    casadi::CodeGenerator part(f.name(), casadi::Dict{{"with_header", false}});
    part.add(f);
    part.generate((scratch_.path / "").string());
    const bool clones = uses_target_clones(f, cflags, policy_);
    if (clones || policy_.inline_trigonometry) {
      std::string c = codegen::read_file(scratch_.path / (f.name() + ".c"));
      if (policy_.inline_trigonometry) c = with_inline_trigonometry(c);
      if (clones) c = with_target_clones(c, policy_.target_clones);
      codegen::write_atomically(scratch_.path, f.name() + ".c", c);
    }
    report("generating C for " + name, seconds_since(t));
    if (built_.empty()) t_compile_ = Clock::now();
    compile(name, f.name(), cflags);
  }

  // scratch/<unit>.c into scratch/<unit>.o, in the pool.
  void compile(const std::string& what, const std::string& unit, const std::string& cflags) {
    const std::string base = scratch_.path.string() + "/" + unit;
    pool_.add(what,
              options_.compiler + " -c -fPIC " + cflags + " -o " + shell_quote(base + ".o") + " " +
                  shell_quote(base + ".c"),
              base + ".log");
  }

  // <robot>.c and <robot>.h: every function in one file.
  void write_sources() {
    const Clock::time_point t = Clock::now();
    casadi::CodeGenerator all(options_.prefix + robot_, casadi::Dict{{"with_header", true}});
    for (const Built& b : built_) {
      all.add(b.f);
      for (const BuiltSymbol& s : b.symbols) all.add(s.f);
    }
    const path sources = scratch_.path / "sources";
    codegen::fs::create_directories(sources);
    all.generate((sources / "").string());
    const bool clones = !options_.policy.target_clones.empty() && options_.policy.march.empty();
    if (clones || options_.policy.inline_trigonometry) {
      const std::string name = options_.prefix + robot_ + ".c";
      std::string c = codegen::read_file(sources / name);
      if (options_.policy.inline_trigonometry) c = with_inline_trigonometry(c);
      if (clones) c = with_target_clones(c, options_.policy.target_clones);
      codegen::write_atomically(sources, name, c);
    }
    report("generating " + robot_ + ".c", seconds_since(t));
  }

  // The three configuration functions <robot>.h declares (the per-function units export their
  // own, named after each function), then every object into lib<robot>.so.
  void link_library() {
    int major = 0, minor = 0, patch = 0;
    std::sscanf(casadi_version().c_str(), "%d.%d.%d", &major, &minor, &patch);
    const std::string g = options_.prefix + robot_;
    std::ostringstream c;
    c << "#define casadi_int long long int\n"
      << "void " << g << "_casadi_version(int* major, int* minor, int* patch) { *major = " << major
      << "; *minor = " << minor << "; *patch = " << patch << "; }\n"
      << "int " << g << "_casadi_int_size(void) { return (int) sizeof(casadi_int); }\n"
      << "int " << g << "_casadi_real_size(void) { return (int) sizeof(double); }\n";
    codegen::write_atomically(scratch_.path, "casadyn_robot_info.c", c.str());
    compile("configuration functions", "casadyn_robot_info", options_.policy.cflags);
    const std::vector<std::string> failures = pool_.finish();
    if (!failures.empty()) throw CodegenError("compiling failed: " + failures.front());
    std::string objects = " " + shell_quote((scratch_.path / "casadyn_robot_info.o").string());
    for (const Built& b : built_) {
      objects += " " + shell_quote((scratch_.path / (b.f.name() + ".o")).string());
      for (const BuiltSymbol& s : b.symbols)
        objects += " " + shell_quote((scratch_.path / (s.f.name() + ".o")).string());
    }
    std::string output;
    const std::string link = options_.compiler + " -shared -fPIC " + options_.policy.cflags +
                             " -o " + shell_quote((scratch_.path / library_).string()) + objects +
                             " -lm";
    if (codegen::run_command(link, scratch_.path / "link.log", &output) != 0)
      throw CodegenError("linking failed: " + link + "\n" + output);
    report("compiling " + library_, seconds_since(t_compile_));
  }

  void check_library() const {
    const Clock::time_point t = Clock::now();
    std::mt19937 rng(options_.seed);
    const std::string library = (scratch_.path / library_).string();
    std::size_t n = 0;
    for (const Built& b : built_) {
      check(casadi::external(b.f.name(), library), b.f, rng, options_.check_tolerance);
      for (const BuiltSymbol& s : b.symbols)
        check(casadi::external(s.f.name(), library), s.f, rng, options_.check_tolerance);
      n += 1 + b.symbols.size();
    }
    report("checking " + std::to_string(n) + " compiled functions", seconds_since(t));
  }

  // Into DIR, each file atomically.
  void save_files(const path& dir) {
    const Clock::time_point t = Clock::now();
    for (const Built& b : built_) {
      const std::string file = b.f.name() + ".casadi";
      const path tmp = codegen::temporary_beside(dir, file);
      b.f.save(tmp.string());
      codegen::fs::rename(tmp, dir / file);
      result_.files.push_back(file);
    }
    report("saving " + std::to_string(built_.size()) + " .casadi files", seconds_since(t));
    const path sources = scratch_.path / "sources";
    codegen::copy_atomically(sources / (options_.prefix + robot_ + ".c"), dir, robot_ + ".c");
    codegen::copy_atomically(sources / (options_.prefix + robot_ + ".h"), dir, robot_ + ".h");
    result_.files.push_back(robot_ + ".c");
    result_.files.push_back(robot_ + ".h");
    if (options_.compile) {
      codegen::copy_atomically(scratch_.path / library_, dir, library_);
      result_.files.push_back(library_);
    }
  }

  void write_manifest(const path& dir) {
    const Json fields = model_manifest(model_, options_.call.resolve(model_).parameters);
    Json manifest;
    manifest["casadyn_version"] = version;
    manifest["robot"] = fields.at("robot");
    manifest["urdf"] = options_.urdf_path;
    manifest["urdf_sha256"] = urdf_sha256_;
    for (const auto& [k, value] : fields.items())
      if (!manifest.contains(k)) manifest[k] = value;
    Json functions = Json::array();
    for (const Built& b : built_) {
      Json f = function_manifest(b.name, b.f);
      f["spelling"] = b.spelling;
      if (!b.method.empty()) f["method"] = b.method;
      f["n_instructions_estimate"] = static_cast<long long>(b.estimate);
      if (options_.compile) {
        f["cflags"] = b.cflags;
        f["target_clones"] =
            uses_target_clones(b.f, b.cflags, policy_) ? policy_.target_clones : "";
      }
      f["file"] = b.f.name() + ".casadi";
      std::vector<std::string> symbols;
      Json details = Json::array();
      for (const BuiltSymbol& s : b.symbols) {
        symbols.push_back(s.f.name());
        const CodeSize size = code_size(s.f);
        Json d = {{"symbol", s.f.name()},
                  {"method", s.method},
                  {"n_nodes", size.n_nodes},
                  {"n_instructions", size.n_instructions}};
        if (options_.compile) {
          d["cflags"] = s.cflags;
          d["target_clones"] =
              uses_target_clones(s.f, s.cflags, policy_) ? policy_.target_clones : "";
        }
        details.push_back(std::move(d));
      }
      if (b.method.empty()) {  // not a *_derivatives function
        f["derivative_symbols"] = symbols;
        f["derivative_symbol_sizes"] = std::move(details);
      }
      functions.push_back(std::move(f));
      const CodeSize size = code_size(b.f);
      result_.functions.push_back({b.name, b.f.name(), options_.compile ? b.cflags : "",
                                   size.n_nodes, size.n_instructions, symbols});
    }
    manifest["functions"] = std::move(functions);
    manifest["source"] = robot_ + ".c";
    manifest["header"] = robot_ + ".h";
    manifest["library"] = options_.compile ? Json(library_) : Json(nullptr);
    manifest["cflags"] = options_.policy.cflags;
    manifest["cse"] = options_.cse;
    const Json call = call_options_json(options_.call);
    for (auto it = call.begin(); it != call.end(); ++it) manifest[it.key()] = it.value();
    manifest["dense"] = options_.dense;
    manifest["derivative_symbols"] = options_.derivative_symbols;
    manifest["prefix"] = options_.prefix;
    manifest["casadi_version"] = casadi_version();
    manifest["compiler"] = compiler_;
    manifest["compiler_command"] = options_.compile ? options_.compiler : "";
    manifest["left_out"] = result_.left_out;
    codegen::write_atomically(dir, "manifest.json", manifest.dump(2) + "\n");
    result_.files.push_back("manifest.json");
  }

  // The options with the compiler command resolved (default_c_compiler()).
  static GenerateOptions resolved(GenerateOptions options) {
    if (options.compiler.empty()) options.compiler = default_c_compiler();
    return options;
  }

  const Model& model_;
  const GenerateOptions options_;
  const GenerateProgress& progress_;
  const FunctionNames names_;
  const std::string robot_, library_;
  codegen::ScratchDir scratch_;
  codegen::CompilePool pool_{options_.compile
                                 ? (options_.jobs > 0
                                        ? options_.jobs
                                        : int(std::max(1u, std::thread::hardware_concurrency())))
                                 : 0};
  std::vector<FunctionName> functions_;
  std::vector<double> estimates_;
  std::string urdf_sha256_, compiler_;
  CompilePolicy policy_ = options_.policy;  // with the compiler's rules (CompilePolicy::clang)
  std::vector<Built> built_;
  std::vector<std::string> symbols_;
  // functions whose jac_adj1_, or all of whose symbols, max_instructions left out
  std::vector<std::string> over_limit_second_order_, over_limit_all_;
  Clock::time_point t_compile_;
  GenerateResult result_;
};

}  // namespace

std::vector<FunctionName> generate_functions(const Model& model, const GenerateOptions& options) {
  const FunctionNames names(model);
  std::vector<FunctionName> base;
  for (const std::string& text : options.functions) base.push_back(names.parse(text));
  if (options.functions.empty()) base = default_dynamics_functions();
  std::vector<std::string> frames = options.frames;
  if (frames.empty() && options.functions.empty()) frames = model.leaf_links();
  for (const FunctionName& f : names.frame_functions(frames)) base.push_back(f);
  std::vector<FunctionName> functions;
  auto add = [&](const FunctionName& f) {
    if (std::find(functions.begin(), functions.end(), f) == functions.end()) functions.push_back(f);
  };
  const FunctionOptions function_options = options.call.resolve(model);
  for (const FunctionName& f : base) {
    try {
      check_options(f, function_options);
    } catch (const std::invalid_argument& e) {
      throw FunctionNameError(e.what());
    }
    add(f);
    if (options.derivatives && f.derivative == DerivativeForm::none)
      add({f.kind, f.frame, DerivativeForm::tangent});
  }
  return functions;
}

GenerateResult generate(const Model& model, const GenerateOptions& options,
                        const GenerateProgress& progress) {
  return Generator(model, options, progress).run();
}

}  // namespace casadyn
