#include "casadyn/codegen/codegen.hpp"

#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

#include <casadi/casadi.hpp>
#include <nlohmann/json.hpp>

#include "casadyn/symbolic/dynamics.hpp"
#include "casadyn/symbolic/version.hpp"

namespace casadyn {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

const char* const kCacheFile = ".casadyn-cache";
const std::string kDerivatives = "_derivatives";

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CodegenError("cannot read " + path.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs a shell command; returns its exit status and (in `output`) its stdout and stderr.
int run_command(const std::string& command, const fs::path& log, std::string* output) {
  const int status = std::system((command + " >" + shell_quote(log.string()) + " 2>&1").c_str());
  if (output) {
    std::error_code ec;
    *output = fs::exists(log, ec) ? read_file(log) : std::string();
  }
  if (status == -1) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// The first line of `<compiler> --version` (part of the cache key).
std::string compiler_version(const std::string& compiler, const fs::path& tmp) {
  std::string out;
  if (run_command(compiler + " --version", tmp / "cc-version.log", &out) != 0)
    throw CodegenError("the C compiler '" + compiler + "' does not run: " + out);
  return out.substr(0, out.find('\n'));
}

// cflags with its -O options replaced by `level`.
std::string with_optimisation(const std::string& cflags, const std::string& level) {
  std::istringstream in(cflags);
  std::string word, out;
  while (in >> word)
    if (word.rfind("-O", 0) != 0) out += word + " ";
  return out + level;
}

// Writes `bytes` to dir/name through a temporary file in dir and a rename.
void write_atomically(const fs::path& dir, const std::string& name, const std::string& bytes) {
  const fs::path tmp = dir / ("." + name + ".tmp-" + std::to_string(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out.flush()) throw CodegenError("cannot write " + tmp.string());
  }
  fs::rename(tmp, dir / name);
}

void copy_atomically(const fs::path& from, const fs::path& dir, const std::string& name) {
  const fs::path tmp = dir / ("." + name + ".tmp-" + std::to_string(::getpid()));
  fs::copy_file(from, tmp, fs::copy_options::overwrite_existing);
  fs::rename(tmp, dir / name);
}

// A private scratch directory under the system's temporary directory, removed on exit.
struct ScratchDir {
  fs::path path;
  ScratchDir() {
    std::string templ = (fs::temp_directory_path() / "casadyn-generate-XXXXXX").string();
    if (!::mkdtemp(templ.data())) throw CodegenError("cannot create a temporary directory");
    path = templ;
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// Compiler processes run by a few threads while the main thread goes on building functions.
class CompilePool {
 public:
  explicit CompilePool(int threads) {
    for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
  }
  ~CompilePool() { finish(); }

  void add(std::string what, std::string command, fs::path log) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      jobs_.push_back({std::move(what), std::move(command), std::move(log)});
    }
    cv_.notify_one();
  }
  // Waits for every job; returns the failures ("what: compiler output").
  std::vector<std::string> finish() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    cv_.notify_all();
    for (std::thread& t : workers_)
      if (t.joinable()) t.join();
    return failures_;
  }

 private:
  struct Job {
    std::string what, command;
    fs::path log;
  };
  void work() {
    for (;;) {
      Job job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        cv_.wait(lock, [this] { return done_ || !jobs_.empty(); });
        if (jobs_.empty()) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      std::string output;
      if (run_command(job.command, job.log, &output) != 0) {
        std::lock_guard<std::mutex> lock(mutex_);
        failures_.push_back(job.what + ": " + job.command + "\n" + output);
      }
    }
  }
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Job> jobs_;
  bool done_ = false;
  std::vector<std::string> failures_;
  std::vector<std::thread> workers_;
};

ojson io_json(const casadi::Function& f, bool inputs) {
  ojson list = ojson::array();
  const casadi_int n = inputs ? f.n_in() : f.n_out();
  for (casadi_int i = 0; i < n; ++i) {
    const casadi::Sparsity& sp = inputs ? f.sparsity_in(i) : f.sparsity_out(i);
    list.push_back({{"name", inputs ? f.name_in(i) : f.name_out(i)},
                    {"rows", sp.size1()},
                    {"cols", sp.size2()}});
  }
  return list;
}

bool is_matrix_derivative(const std::string& name) {
  return name == "mass_matrix" + kDerivatives || name == "coriolis_matrix" + kDerivatives;
}

// The model fields of the manifest: the CLI's JSON where given, else the basic ones.
ojson model_fields(const Model& model, const std::string& json_text) {
  if (!json_text.empty()) return ojson::parse(json_text);
  return {{"robot", model.name},
          {"floating_base", model.floating_base},
          {"gravity", {model.gravity[0], model.gravity[1], model.gravity[2]}},
          {"nq", model.nq},
          {"nv", model.nv}};
}

struct Built {
  std::string name;
  casadi::Function f;
  std::string cflags;
  double estimate = 0;  // estimate_instructions
};

// Compiled against symbolic, at one random point.
void check(const casadi::Function& compiled, const casadi::Function& symbolic, std::mt19937& rng,
           double tolerance) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<casadi::DM> args;
  for (casadi_int i = 0; i < symbolic.n_in(); ++i) {
    casadi::DM x = casadi::DM::zeros(symbolic.sparsity_in(i));
    for (casadi_int k = 0; k < x.nnz(); ++k) x->at(k) = uniform(rng);
    args.push_back(x);
  }
  const std::vector<casadi::DM> want = symbolic(args), got = compiled(args);
  for (std::size_t o = 0; o < want.size(); ++o) {
    const std::vector<double> w = casadi::DM::densify(want[o]).nonzeros();
    const std::vector<double> g = casadi::DM::densify(got[o]).nonzeros();
    double scale = 0, error = 0;
    for (std::size_t k = 0; k < w.size(); ++k) {
      scale = std::max(scale, std::abs(w[k]));
      error = std::isnan(g[k]) != std::isnan(w[k]) ? INFINITY : std::max(error, std::abs(g[k] - w[k]));
    }
    if (!(error <= tolerance * (1 + scale)))
      throw CodegenError("the compiled " + symbolic.name() + " differs from the symbolic one in " +
                         symbolic.name_out(casadi_int(o)) + " by " + std::to_string(error));
  }
}

// `amount`: "about 1960000" (the estimate) or "at least 1318" (the functions built so far).
std::string limit_message(const std::string& amount, long long limit) {
  return "the functions asked for would be " + amount + " instructions (limit " +
         std::to_string(limit) +
         "): the C code would take too long to compile; lift the limit with --max-instructions N "
         "(0: no limit), or ask for fewer functions/derivatives";
}

// Three significant digits, written out: "1960000".
std::string about(double instructions) {
  char g[32], n[64];
  std::snprintf(g, sizeof g, "%.3g", instructions);
  std::snprintf(n, sizeof n, "about %.0f", std::stod(g));
  return n;
}

GenerateResult cached_result(const fs::path& dir, const std::vector<std::string>& files) {
  GenerateResult result;
  result.cached = true;
  result.files = files;
  const ojson manifest = ojson::parse(read_file(dir / "manifest.json"));
  for (const ojson& f : manifest.at("functions"))
    result.functions.push_back({f.at("name").get<std::string>(), f.at("symbol").get<std::string>(),
                                f.value("cflags", std::string()), f.at("n_nodes").get<long long>(),
                                f.at("n_instructions").get<long long>()});
  if (manifest.contains("left_out"))
    for (const ojson& m : manifest.at("left_out")) result.left_out.push_back(m.get<std::string>());
  return result;
}


// The model's size as the estimator uses it: depth[i] is the number of velocity coordinates on
// the path from the world to body i, own joint included.
struct TreeSize {
  double nv = 0, nq = 0, nb = 0;
  double sum_depth = 0;     // sum over bodies of depth (mass_matrix, coriolis_matrix work)
  double mass_entries = 0;  // structural non-zeros of the mass matrix
  double sum_depth2 = 0;    // sum of depth^2 (the Cholesky factorisation of forward_dynamics_crba)
  std::vector<double> depth;
};

TreeSize tree_size(const Model& model) {
  TreeSize t;
  t.nv = model.nv, t.nq = model.nq, t.nb = model.nb();
  t.depth.resize(model.bodies.size());
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    const double own = b.joint.nv;
    t.depth[i] = own + (b.parent >= 0 ? t.depth[static_cast<std::size_t>(b.parent)] : 0.0);
    t.sum_depth += t.depth[i];
    t.mass_entries += own * (2 * t.depth[i] - own);
    t.sum_depth2 += t.depth[i] * t.depth[i];
  }
  return t;
}

// The estimate for a function name (see estimate_instructions) given the tree's size.
double estimate(const Model& model, const TreeSize& t, const std::string& name) {
  const bool derivative = ends_with(name, kDerivatives);
  const std::string base = derivative ? name.substr(0, name.size() - kDerivatives.size()) : name;
  // Instructions of the function itself, and the input entries its derivative effectively
  // depends on, as vectors of nv (a tree's coupling: each output entry depends on its body's
  // ancestors and descendants, mass_entries / nv of them on average).
  double f = 0, inputs = 0, ratio = 0;
  const double coupling = t.nv > 0 ? t.mass_entries / t.nv : 0;
  const double id = 140 * t.nv;
  if (base == "inverse_dynamics" || base == "coriolis") {
    f = id, inputs = (base == "coriolis" ? 2 : 3) * coupling, ratio = base == "coriolis" ? 0.65 : 0.43;
  } else if (base == "inverse_dynamics_fext") {
    f = id + 10 * t.nb, inputs = 3 * coupling, ratio = 0.43;  // linear in f_ext: cheap
  } else if (base == "forward_dynamics" || base == "forward_dynamics_fext") {
    f = 220 * t.nv + 6.3 * t.sum_depth + (base == "forward_dynamics_fext" ? 10 * t.nb : 0),
    inputs = 3 * coupling, ratio = base == "forward_dynamics_fext" ? 0.4 : 0.35;
  } else if (base == "forward_dynamics_crba") {
    f = id + 20 * t.sum_depth + t.sum_depth2, inputs = 3 * coupling, ratio = 0.39;
  } else if (base == "mass_matrix") {
    f = 20 * t.sum_depth + t.mass_entries, inputs = coupling, ratio = 0.5;
  } else if (base == "coriolis_matrix") {
    f = 316 * t.nv + 42.6 * t.sum_depth, inputs = 2 * coupling, ratio = 0.8;
  } else if (base == "gravity") {
    f = 12 * t.nv + 0.7 * t.sum_depth, inputs = coupling, ratio = 0.45;
    // Scalar and 3-vector outputs: their derivatives are a small multiple of the function.
  } else if (base == "potential_energy") {
    f = 16 * t.nv, inputs = 1, ratio = 0.6;
  } else if (base == "kinetic_energy") {
    f = 50 * t.nv, inputs = 1, ratio = 1;
  } else if (base == "center_of_mass") {
    f = 40 * t.nv, inputs = 1, ratio = 0.8;
  } else {
    for (const char* prefix : {"jacobian_local_", "jacobian_", "pose_"}) {
      const std::string p = prefix;
      if (base.rfind(p, 0) != 0) continue;
      double depth = 0;
      for (const Frame& frame : model.frames)
        if (c_identifier(frame.name) == base.substr(p.size())) {
          depth = frame.body >= 0 ? t.depth[static_cast<std::size_t>(frame.body)] : 0.0;
          break;
        }
      const double per = p == "pose_" ? 30 : p == "jacobian_" ? 45 : 70;
      f = 20 + per * depth, inputs = depth, ratio = p == "pose_" ? 0.55 : p == "jacobian_" ? 1.0 : 1.3;
      break;
    }
  }
  return derivative ? f + ratio * f * inputs : f;
}

}  // namespace

double estimate_instructions(const Model& model, const std::string& name) {
  return estimate(model, tree_size(model), name);
}

std::vector<std::string> generate_function_names(const Model& model, const GenerateOptions& options) {
  const SymbolicDynamics dynamics(model);
  std::vector<std::string> base = options.functions;
  if (base.empty()) base = SymbolicDynamics::dynamics_names();
  std::vector<std::string> frames = options.frames;
  if (frames.empty() && options.functions.empty()) frames = model.leaf_links();
  for (const std::string& name : dynamics.frame_function_names(frames))
    if (std::find(base.begin(), base.end(), name) == base.end()) base.push_back(name);
  std::vector<std::string> all_frames;
  for (const Frame& frame : model.frames) all_frames.push_back(frame.name);
  std::vector<std::string> known = SymbolicDynamics::dynamics_names();
  for (const std::string& name : dynamics.frame_function_names(all_frames)) known.push_back(name);
  for (const std::string& name : base) {
    const std::string b = ends_with(name, kDerivatives) ? name.substr(0, name.size() - kDerivatives.size()) : name;
    if (std::find(known.begin(), known.end(), b) == known.end())
      throw std::invalid_argument("unknown function '" + name + "'");
  }
  std::vector<std::string> names;
  auto add = [&](const std::string& name) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  };
  for (const std::string& name : base) {
    add(name);
    if (options.derivatives && !ends_with(name, kDerivatives)) add(name + kDerivatives);
  }
  return names;
}

GenerateResult generate(const Model& model, const GenerateOptions& options,
                        const GenerateProgress& progress) {
  if (options.out_dir.empty()) throw std::invalid_argument("no output directory");
  auto report = [&](const std::string& step, double seconds) {
    if (progress) progress(step, seconds);
  };
  const std::vector<std::string> names = generate_function_names(model, options);
  // The resource limit, before anything is built: an estimate from the model's size alone (a
  // huge model's Data<SX> and nv x nv matrices alone could exhaust memory).
  std::vector<double> estimates;
  {
    const TreeSize tree = tree_size(model);
    double total = 0;
    for (const std::string& name : names) {
      estimates.push_back(estimate(model, tree, name));
      // Left out of the default set anyway where this big (decided on the real count below).
      if (options.functions.empty() && is_matrix_derivative(name) &&
          estimates.back() > double(options.default_matrix_derivative_limit))
        continue;
      total += estimates.back();
    }
    if (options.max_instructions > 0 && total > double(options.max_instructions))
      throw InstructionLimitError(limit_message(about(total), options.max_instructions));
  }
  const std::string robot = robot_identifier(model.name);
  const fs::path dir = options.out_dir;
  fs::create_directories(dir);
  ScratchDir scratch;

  // The cache key: the URDF's content, the model options, every option and the versions.
  // The file the model was read from (options.urdf_path is only what the manifest says).
  const std::string urdf_file = !model.urdf_file.empty() ? model.urdf_file : options.urdf_path;
  const std::string urdf_sha256 = sha256_hex(urdf_file.empty() ? std::string() : read_file(urdf_file));
  const std::string compiler = options.compile ? compiler_version(options.compiler, scratch.path) : "";
  ojson key_fields = {
      {"casadyn", version}, {"casadi", casadi_version()}, {"compiler", compiler},
      {"urdf_sha256", urdf_sha256}, {"urdf", options.urdf_path},
      {"floating_base", model.floating_base},
      {"gravity", {model.gravity[0], model.gravity[1], model.gravity[2]}},
      {"functions", names}, {"compile", options.compile}, {"cse", options.cse}, {"cflags", options.cflags},
      {"lower", options.lower_optimisation_for_large}, {"o1_above", options.o1_above},
      {"o0_above", options.o0_above}, {"o0_outputs", options.o0_outputs_above}, {"default_set", options.functions.empty()},
      {"matrix_limit", options.default_matrix_derivative_limit},
      {"max_instructions", options.max_instructions}, {"prefix", options.prefix},
      {"compiler_command", options.compiler}, {"model_fields", options.model_fields_json},
      {"seed", options.seed}, {"tolerance", options.check_tolerance}};
  const std::string key = sha256_hex(key_fields.dump());
  std::error_code ec;
  if (fs::exists(dir / kCacheFile, ec)) {
    try {
      const ojson cache = ojson::parse(read_file(dir / kCacheFile));
      const auto files = cache.at("files").get<std::vector<std::string>>();
      bool all = cache.at("key").get<std::string>() == key;
      for (const std::string& file : files) all = all && fs::exists(dir / file, ec);
      if (all) return cached_result(dir, files);
    } catch (const std::exception&) {  // a broken cache file: regenerate
    }
    fs::remove(dir / kCacheFile);  // no stale key may survive a half-done run
  }

  GenerateResult result;
  const Clock::time_point t_all = Clock::now();
  SymbolicOptions symbolic;
  symbolic.cse = options.cse;
  const SymbolicDynamics dynamics(model, symbolic);
  const int jobs = options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  CompilePool pool(options.compile ? jobs : 0);
  Clock::time_point t_compile;
  std::vector<Built> built;
  long long total_instructions = 0;  // of the functions kept so far
  for (const std::string& name : names) {
    const Clock::time_point t = Clock::now();
    casadi::Function f;
    try {
      f = dynamics.function(name, options.prefix);
    } catch (const ModelError& e) {
      if (!options.functions.empty()) throw;
      result.left_out.push_back(name + ": " + e.what());
      continue;
    }
    report("building " + name, seconds_since(t));
    if (options.functions.empty() && is_matrix_derivative(name) &&
        f.n_instructions() > options.default_matrix_derivative_limit) {
      result.left_out.push_back(name + " (" + std::to_string(f.n_instructions()) +
                                " instructions, " + std::to_string(f.n_nodes()) +
                                " nodes) is over the default limit of " +
                                std::to_string(options.default_matrix_derivative_limit) +
                                " instructions; name it in --functions to generate it");
      continue;
    }
    total_instructions += f.n_instructions();
    if (options.max_instructions > 0 && total_instructions > options.max_instructions)
      throw InstructionLimitError(limit_message("at least " + std::to_string(total_instructions),
                                               options.max_instructions) +
                                  " (counted after building " + name + ")");
    std::string cflags = options.cflags;
    if (options.lower_optimisation_for_large) {
      casadi_int output_entries = 0;
      for (casadi_int o = 0; o < f.n_out(); ++o) output_entries += f.nnz_out(o);
      if (f.n_instructions() > options.o0_above || output_entries > options.o0_outputs_above)
        cflags = with_optimisation(cflags, "-O0");
      else if (f.n_instructions() > options.o1_above) cflags = with_optimisation(cflags, "-O1");
    }
    if (options.compile) {
      // One translation unit per function: compiled in parallel, each with its own flags.
      const Clock::time_point t_gen = Clock::now();
      casadi::CodeGenerator part(f.name(), casadi::Dict{{"with_header", false}});
      part.add(f);
      part.generate((scratch.path / "").string());
      report("generating C for " + name, seconds_since(t_gen));
      if (built.empty()) t_compile = Clock::now();
      const fs::path c = scratch.path / (f.name() + ".c");
      pool.add(name,
               options.compiler + " -c -fPIC " + cflags + " -o " +
                   shell_quote(scratch.path.string() + "/" + f.name() + ".o") + " " +
                   shell_quote(c.string()),
               scratch.path / (f.name() + ".log"));
    }
    built.push_back({name, f, cflags, estimates[std::size_t(&name - names.data())]});
  }
  report("building " + std::to_string(built.size()) + " functions", seconds_since(t_all));
  if (built.empty()) throw std::invalid_argument("no function to generate");

  // <robot>.c and <robot>.h: every function in one file.
  {
    const Clock::time_point t = Clock::now();
    casadi::CodeGenerator all(options.prefix + robot, casadi::Dict{{"with_header", true}});
    for (const Built& b : built) all.add(b.f);
    const fs::path sources = scratch.path / "sources";
    fs::create_directories(sources);
    all.generate((sources / "").string());
    report("generating " + robot + ".c", seconds_since(t));
  }

  const std::string library = "lib" + robot + ".so";
  if (options.compile) {
    {
      // The three configuration functions <robot>.h declares (the per-function units export
      // their own, named after each function).
      int major = 0, minor = 0, patch = 0;
      std::sscanf(casadi_version().c_str(), "%d.%d.%d", &major, &minor, &patch);
      const std::string g = options.prefix + robot;
      std::ostringstream c;
      c << "#define casadi_int long long int\n"
        << "void " << g << "_casadi_version(int* major, int* minor, int* patch) { *major = " << major
        << "; *minor = " << minor << "; *patch = " << patch << "; }\n"
        << "int " << g << "_casadi_int_size(void) { return (int) sizeof(casadi_int); }\n"
        << "int " << g << "_casadi_real_size(void) { return (int) sizeof(double); }\n";
      const fs::path file = scratch.path / "casadyn_robot_info.c";
      std::ofstream(file) << c.str();
      pool.add("configuration functions",
               options.compiler + " -c -fPIC " + options.cflags + " -o " +
                   shell_quote(scratch.path.string() + "/casadyn_robot_info.o") + " " +
                   shell_quote(file.string()),
               scratch.path / "casadyn_robot_info.log");
    }
    const std::vector<std::string> failures = pool.finish();
    if (!failures.empty()) throw CodegenError("compiling failed: " + failures.front());
    std::string objects = " " + shell_quote((scratch.path / "casadyn_robot_info.o").string());
    for (const Built& b : built) objects += " " + shell_quote((scratch.path / (b.f.name() + ".o")).string());
    std::string output;
    const std::string link = options.compiler + " -shared -fPIC " + options.cflags + " -o " +
                             shell_quote((scratch.path / library).string()) + objects + " -lm";
    if (run_command(link, scratch.path / "link.log", &output) != 0)
      throw CodegenError("linking failed: " + link + "\n" + output);
    report("compiling " + library, seconds_since(t_compile));

    const Clock::time_point t = Clock::now();
    std::mt19937 rng(options.seed);
    for (const Built& b : built)
      check(casadi::external(b.f.name(), (scratch.path / library).string()), b.f, rng,
            options.check_tolerance);
    report("checking " + std::to_string(built.size()) + " compiled functions", seconds_since(t));
  }

  // Into DIR, each file atomically; the cache key last.
  const Clock::time_point t_save = Clock::now();
  for (const Built& b : built) {
    const std::string file = b.f.name() + ".casadi";
    const fs::path tmp = dir / ("." + file + ".tmp-" + std::to_string(::getpid()));
    b.f.save(tmp.string());
    fs::rename(tmp, dir / file);
    result.files.push_back(file);
  }
  report("saving " + std::to_string(built.size()) + " .casadi files", seconds_since(t_save));
  const fs::path sources = scratch.path / "sources";
  copy_atomically(sources / (options.prefix + robot + ".c"), dir, robot + ".c");
  copy_atomically(sources / (options.prefix + robot + ".h"), dir, robot + ".h");
  result.files.push_back(robot + ".c");
  result.files.push_back(robot + ".h");
  if (options.compile) {
    copy_atomically(scratch.path / library, dir, library);
    result.files.push_back(library);
  }

  ojson manifest;
  manifest["casadyn_version"] = version;
  const ojson fields = model_fields(model, options.model_fields_json);
  manifest["robot"] = fields.value("robot", model.name);
  manifest["urdf"] = options.urdf_path;
  manifest["urdf_sha256"] = urdf_sha256;
  for (const char* k : {"floating_base", "gravity", "nq", "nv", "joints", "bodies", "frames"})
    if (fields.contains(k)) manifest[k] = fields[k];
  for (const auto& [k, value] : fields.items())
    if (!manifest.contains(k)) manifest[k] = value;
  ojson functions = ojson::array();
  for (const Built& b : built) {
    ojson f = {{"name", b.name},
               {"symbol", b.f.name()},
               {"inputs", io_json(b.f, true)},
               {"outputs", io_json(b.f, false)},
               {"n_instructions", b.f.n_instructions()},
               {"n_nodes", b.f.n_nodes()},
               {"n_instructions_estimate", static_cast<long long>(b.estimate)}};
    if (options.compile) f["cflags"] = b.cflags;
    f["file"] = b.f.name() + ".casadi";
    functions.push_back(std::move(f));
    result.functions.push_back({b.name, b.f.name(), options.compile ? b.cflags : "",
                                b.f.n_nodes(), b.f.n_instructions()});
  }
  manifest["functions"] = std::move(functions);
  manifest["source"] = robot + ".c";
  manifest["header"] = robot + ".h";
  manifest["library"] = options.compile ? ojson(library) : ojson(nullptr);
  manifest["cflags"] = options.cflags;
  manifest["cse"] = options.cse;
  manifest["prefix"] = options.prefix;
  manifest["casadi_version"] = casadi_version();
  manifest["compiler"] = compiler;
  manifest["left_out"] = result.left_out;
  write_atomically(dir, "manifest.json", manifest.dump(2) + "\n");
  result.files.push_back("manifest.json");

  write_atomically(dir, kCacheFile, ojson{{"key", key}, {"files", result.files}}.dump(2) + "\n");
  return result;
}

}  // namespace casadyn
