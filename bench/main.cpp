// casadyn-bench: times the dynamics functions of one robot in casadyn (compiled generated C,
// the numeric templates on double, CasADi's virtual machine) beside the peers (Pinocchio and
// KDL through their worker executables, PyBullet, urdf2casadi, adam and Pinocchio on CasADi
// (pinocchio-casadi) through Python scripts, Pinocchio's CppADCodeGen code generation through
// casadyn-bench-pinocchio-cppadcg), and
// prints a table of median ns per call with the speed-up over Pinocchio. How it measures, and
// the results of a full run: docs/benchmarks/README.md (bench/runners/run_benchmarks.py).
//
//   casadyn-bench URDF [--floating] [--json FILE] [--samples N] [--repeats R] [--seed S]
//                 [--functions LIST] [--no-derivatives] [--libraries LIST] [--cache DIR]
//   casadyn-bench --time-casadi DIR --library NAME [--urdf URDF] [--samples N] ...
//       compiles every DIR/*.casadi with casadyn's code generator flags and times it (the
//       urdf2casadi and adam comparisons; prints the workers' JSON)
#include <CLI/CLI.hpp>
#include <casadi/casadi.hpp>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "casadyn/catalogue/names.hpp"
#include "casadyn/codegen/codegen.hpp"
#include "casadyn/symbolic/dynamics.hpp"
#include "casadyn/symbolic/version.hpp"
#include "compiled.hpp"
#include "timing.hpp"

namespace fs = std::filesystem;
using json = nlohmann::json;
namespace cb = casadyn::bench;

namespace {

// The default set: every dynamics function of the catalogue without f_ext, and the derivatives
// of those with a joint-space vector output (ID, FD, C, G) and of the mass matrix.
std::vector<std::string> default_functions(bool derivatives) {
  std::vector<std::string> names, derived;
  for (const casadyn::FunctionSpec& f : casadyn::catalogue()) {
    if (f.per_frame || !f.in_default_set) continue;
    bool fext = false;
    for (const casadyn::ArgumentSpec& in : f.inputs) fext = fext || std::string(in.name) == "f_ext";
    if (fext) continue;
    names.push_back(f.name);
    const casadyn::Dim& rows = f.outputs[0].rows;
    const casadyn::Dim& cols = f.outputs[0].cols;
    const bool joint_vector = rows.of == casadyn::Dim::nv && cols.of == casadyn::Dim::constant;
    if (joint_vector || f.kind == casadyn::FunctionKind::mass_matrix)
      derived.push_back(std::string(f.name) + "_derivatives");
  }
  if (derivatives) names.insert(names.end(), derived.begin(), derived.end());
  return names;
}

const std::vector<std::string> kLibraries = {"casadyn-compiled",
                                             "casadyn-numeric",
                                             "casadyn-casadi-vm",
                                             "pinocchio",
                                             "kdl",
                                             "pybullet",
                                             "casadyn-compiled-python",
                                             "urdf2casadi-compiled",
                                             "adam-compiled",
                                             "pinocchio-casadi",
                                             "pinocchio-cppadcg",
                                             "pinocchio-cppadcg-ofast"};

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

// Runs a command, returns its stdout (stderr passes through) and exit status.
std::string run(const std::string& command, int* status) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  if (!p) {
    *status = -1;
    return out;
  }
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int rc = pclose(p);
  *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

// The inputs of every sample, in casadyn's q/v order.
struct Samples {
  int n = 0;
  std::vector<std::vector<double>> q, v, a, tau;
};

// q within the joint limits (angles clipped to [-pi, pi], unlimited prismatic and planar
// translations and the floating base position in [-1, 1], unit quaternions); v, a, tau in [-1, 1].
Samples draw_samples(const casadyn::Model& model, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  Samples s;
  s.n = n;
  for (int i = 0; i < n; ++i) {
    std::vector<double> q(model.nq);
    for (const casadyn::Body& body : model.bodies) {
      const casadyn::JointModel& j = body.joint;
      double* x = q.data() + j.idx_q;
      switch (j.kind) {
        case casadyn::JointKind::floating: {
          for (int k = 0; k < 3; ++k) x[k] = cb::draw(rng, -1, 1);
          std::normal_distribution<double> g(0, 1);
          double quat[4], norm = 0;
          for (double& c : quat) {
            c = g(rng);
            norm += c * c;
          }
          for (int k = 0; k < 4; ++k) x[3 + k] = quat[k] / std::sqrt(norm);
          break;
        }
        case casadyn::JointKind::planar:
          x[0] = cb::draw(rng, -1, 1), x[1] = cb::draw(rng, -1, 1),
          x[2] = cb::draw(rng, -M_PI, M_PI);
          break;
        default: {
          const double range = j.kind == casadyn::JointKind::revolute ? M_PI : 1.0;
          const double lo = std::max(-range, j.limit.lower.value_or(-range));
          const double hi = std::min(range, j.limit.upper.value_or(range));
          x[0] = lo < hi ? cb::draw(rng, lo, hi) : lo;
        }
      }
    }
    auto vec = [&](int size) {
      std::vector<double> x(size);
      for (double& c : x) c = cb::draw(rng, -1, 1);
      return x;
    };
    s.q.push_back(q);
    s.v.push_back(vec(model.nv));
    s.a.push_back(vec(model.nv));
    s.tau.push_back(vec(model.nv));
  }
  return s;
}

// Flat input buffers for a function with these input sizes: input 0 (size nq) gets q, inputs
// named v, a, tau get theirs, anything else uniform [-1, 1] (seeded).
struct Inputs {
  std::vector<std::vector<double>> data;  // per input: samples x nnz
  std::vector<long long> nnz;
  // per sample, the pointers to its inputs: made once, outside the timed loop (building them
  // per call cost about 700 instructions of allocation, more than a small function's work)
  std::vector<std::vector<const double*>> pointers;
  const std::vector<const double*>& at(int i) const { return pointers[std::size_t(i)]; }
};

Inputs make_inputs(const std::vector<long long>& nnz, const std::vector<std::string>& names,
                   const Samples& s, unsigned seed) {
  Inputs in;
  in.nnz = nnz;
  std::mt19937_64 rng(seed + 7);
  for (std::size_t k = 0; k < nnz.size(); ++k) {
    const std::string name = k < names.size() ? names[k] : "";
    const std::vector<std::vector<double>>* source = (k == 0 || name == "q") ? &s.q
                                                     : name == "v"           ? &s.v
                                                     : name == "a"           ? &s.a
                                                     : name == "tau"         ? &s.tau
                                                                             : nullptr;
    std::vector<double> flat;
    for (int i = 0; i < s.n; ++i) {
      if (source && static_cast<long long>((*source)[i].size()) == nnz[k]) {
        flat.insert(flat.end(), (*source)[i].begin(), (*source)[i].end());
      } else {
        for (long long c = 0; c < nnz[k]; ++c) flat.push_back(cb::draw(rng, -1, 1));
      }
    }
    in.data.push_back(flat);
  }
  for (int i = 0; i < s.n; ++i) {
    std::vector<const double*> p;
    for (std::size_t k = 0; k < in.data.size(); ++k) p.push_back(in.data[k].data() + i * nnz[k]);
    in.pointers.push_back(std::move(p));
  }
  return in;
}

// casadi::Function on CasADi's virtual machine, through its low-level call with
// preallocated work arrays.
cb::Result time_vm(const casadi::Function& f, const std::string& name, const Samples& s,
                   const cb::Options& options) {
  std::vector<long long> nnz;
  std::vector<std::string> names;
  for (casadi_int k = 0; k < f.n_in(); ++k)
    nnz.push_back(f.nnz_in(k)), names.push_back(f.name_in(k));
  const Inputs in = make_inputs(nnz, names, s, options.seed);
  std::vector<const double*> arg(f.sz_arg());
  std::vector<std::vector<double>> out;
  std::vector<double*> res(f.sz_res());
  for (casadi_int k = 0; k < f.n_out(); ++k)
    out.emplace_back(f.nnz_out(k) + 1), res[k] = out[k].data();
  std::vector<casadi_int> iw(f.sz_iw() + 1);
  std::vector<double> w(f.sz_w() + 1);
  const int mem = f.checkout();
  cb::Result r = cb::measure(name, "casadyn-casadi-vm", options, [&](int i) {
    const std::vector<const double*>& p = in.at(i);
    std::copy(p.begin(), p.end(), arg.begin());
    f(arg.data(), res.data(), iw.data(), w.data(), mem);
    return out[0][0];
  });
  f.release(mem);
  return r;
}

cb::Result time_compiled(const cb::SharedLibrary& lib, const std::string& symbol,
                         const std::string& name, const std::string& library,
                         const std::vector<std::string>& input_names, const Samples& s,
                         const cb::Options& options) {
  cb::CompiledFunction f(lib, symbol);
  const Inputs in = make_inputs(f.nnz_in(), input_names, s, options.seed);
  return cb::measure(name, library, options, [&](int i) { return f(in.at(i).data()); });
}

// The catalogue's evaluation on double (the numeric path of eval and Python): every function,
// and the analytical derivatives.
std::vector<cb::Result> time_numeric(const casadyn::Model& model,
                                     const std::vector<std::string>& names, const Samples& s,
                                     const cb::Options& options) {
  casadyn::Data<double> data(model);
  const casadyn::FunctionNames function_names(model);
  std::vector<cb::Result> results;
  std::vector<std::vector<double>> out;
  for (const std::string& name : names) {
    const casadyn::FunctionName f = function_names.parse(name);
    // derivatives: the analytical ones (tangent space), which the numeric path has
    const bool derivative = f.derivative != casadyn::DerivativeForm::none;
    if (derivative && !casadyn::has_analytical_derivatives(model, f)) continue;
    if (f.spec().needs_forward_dynamics && !model.singular_joints().empty()) continue;
    std::vector<std::vector<std::vector<double>>> in(std::size_t(s.n));  // per sample, per input
    for (int i = 0; i < s.n; ++i)
      for (const casadyn::Argument& arg : casadyn::inputs(model, f))
        in[std::size_t(i)].push_back(arg.name == "q"   ? s.q[i]
                                     : arg.name == "v" ? s.v[i]
                                     : arg.name == "a" ? s.a[i]
                                     : arg.name == "tau"
                                         ? s.tau[i]
                                         : std::vector<double>(std::size_t(arg.numel()), 0.1));
    results.push_back(cb::measure(name, "casadyn-numeric", options, [&](int i) {
      if (derivative) casadyn::evaluate_derivatives(model, data, f, in[std::size_t(i)], out);
      else casadyn::evaluate(model, data, f, in[std::size_t(i)], out);
      return out[0][0];
    }));
  }
  return results;
}

// A worker's JSON (a peer executable or a Python script); its results are appended.
void run_worker(const std::string& command, const std::string& label,
                std::vector<cb::Result>& results, json& versions, json& skipped) {
  int status = 0;
  const std::string out = run(command, &status);
  json j;
  try {
    j = json::parse(out.substr(out.find('{')));
  } catch (const std::exception&) {
    std::cerr << "casadyn-bench: " << label << " gave no result (status " << status
              << "): " << command << "\n";
    skipped[label] = "failed (status " + std::to_string(status) + ")";
    return;
  }
  if (j.contains("versions")) versions.update(j["versions"]);
  if (j.contains("version")) versions[j.value("library", label)] = j["version"];
  if (j.contains("skipped")) skipped[label] = j["skipped"];
  for (const json& r : j.value("results", json::array()))
    results.push_back({r["function"], r["library"], r["median_s"],
                       r.value("min_s", r["median_s"].get<double>()), r["samples"], r["repeats"]});
}

// Compiles every .casadi in dir with casadyn's default code generator flags (the same
// optimisation levels by instruction count as casadyn::generate) into dir/lib_bench.so.
// Returns (function name, symbol).
std::vector<std::pair<std::string, std::string>> compile_casadi_dir(
    const fs::path& dir, json& cflags, const std::string& flags_override,
    const std::string& march) {
  casadyn::CompilePolicy policy = flags_override.empty()
                                      ? casadyn::CompilePolicy()
                                      : casadyn::CompilePolicy::exactly(flags_override);
  policy.march = march;
  const std::string compiler = casadyn::default_c_compiler();
  int version_status = 0;
  policy.clang =
      casadyn::is_clang(first_line(run(compiler + " --version 2>/dev/null", &version_status)));
  std::vector<std::pair<std::string, std::string>> functions;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".casadi") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::string objects;
  std::vector<std::string> jobs;
  for (const fs::path& file : files) {
    const casadi::Function f = casadi::Function::load(file.string());
    const std::string name = file.stem().string();
    const std::string flags = casadyn::function_cflags(f, policy);
    cflags[name] = flags;
    casadi::CodeGenerator gen(f.name(), casadi::Dict{{"with_header", false}});
    gen.add(f);
    gen.generate((dir / "").string());
    const fs::path c = dir / (f.name() + ".c"), o = dir / (f.name() + ".o");
    jobs.push_back(compiler + " -c -fPIC " + flags + " -o " + quote(o.string()) + " " +
                   quote(c.string()));
    objects += " " + quote(o.string());
    functions.emplace_back(name, f.name());
  }
  // Compile in parallel, as casadyn::generate does.
  std::vector<std::thread> threads;
  std::vector<int> status(jobs.size(), 0);
  const unsigned width = std::max(1u, std::thread::hardware_concurrency());
  for (std::size_t start = 0; start < jobs.size(); start += width) {
    for (std::size_t k = start; k < std::min(jobs.size(), start + width); ++k)
      threads.emplace_back([&, k] { status[k] = std::system(jobs[k].c_str()); });
    for (auto& t : threads) t.join();
    threads.clear();
  }
  for (std::size_t k = 0; k < jobs.size(); ++k)
    if (status[k] != 0) throw std::runtime_error("compiling failed: " + jobs[k]);
  const std::string link =
      compiler + " -shared -fPIC -o " + quote((dir / "lib_bench.so").string()) + objects + " -lm";
  if (std::system(link.c_str()) != 0) throw std::runtime_error("linking failed: " + link);
  return functions;
}

void print_table(const std::string& robot, bool floating, const std::vector<cb::Result>& results) {
  std::vector<std::string> functions, libraries;
  std::map<std::pair<std::string, std::string>, double> t;
  for (const cb::Result& r : results) {
    if (std::find(functions.begin(), functions.end(), r.function) == functions.end())
      functions.push_back(r.function);
    t[{r.function, r.library}] = r.median_s;
  }
  for (const std::string& l : kLibraries)
    for (const cb::Result& r : results)
      if (r.library == l) {
        libraries.push_back(l);
        break;
      }
  for (const cb::Result& r : results)
    if (std::find(libraries.begin(), libraries.end(), r.library) == libraries.end())
      libraries.push_back(r.library);
  std::printf("\n%s%s: median ns per call (speed-up over Pinocchio: Pinocchio time / this time)\n",
              robot.c_str(), floating ? " (floating base)" : "");
  std::printf("%-34s", "function");
  for (const std::string& l : libraries) std::printf(" %22s", l.c_str());
  std::printf("\n");
  for (const std::string& f : functions) {
    std::printf("%-34s", f.c_str());
    const auto pin = t.find({f, "pinocchio"});
    for (const std::string& l : libraries) {
      const auto it = t.find({f, l});
      char cell[64] = "-";
      if (it != t.end()) {
        if (pin != t.end() && l != "pinocchio")
          std::snprintf(cell, sizeof cell, "%.0f (%.2fx)", it->second * 1e9,
                        pin->second / it->second);
        else std::snprintf(cell, sizeof cell, "%.0f", it->second * 1e9);
      }
      std::printf(" %22s", cell);
    }
    std::printf("\n");
  }
}

json results_json(const std::vector<cb::Result>& results) {
  json out = json::array();
  for (const cb::Result& r : results)
    out.push_back({{"function", r.function},
                   {"library", r.library},
                   {"median_s", r.median_s},
                   {"min_s", r.min_s},
                   {"samples", r.samples},
                   {"repeats", r.repeats}});
  return out;
}

int time_casadi_main(const std::string& dir, const std::string& library, const std::string& urdf,
                     bool floating, const std::string& cflags_override, const std::string& march,
                     const cb::Options& options) {
  Samples s;
  casadyn::Model model;
  casadyn::ModelOptions model_options;
  model_options.floating_base = floating;
  if (!urdf.empty()) model = casadyn::Model::from_file(urdf, model_options);
  json cflags;
  const auto functions = compile_casadi_dir(dir, cflags, cflags_override, march);
  // Without a URDF every input is drawn in [-1, 1]: an empty q of size 0 never matches.
  s = urdf.empty() ? Samples{options.samples, std::vector<std::vector<double>>(options.samples),
                             std::vector<std::vector<double>>(options.samples),
                             std::vector<std::vector<double>>(options.samples),
                             std::vector<std::vector<double>>(options.samples)}
                   : draw_samples(model, options.samples, options.seed);
  const cb::SharedLibrary lib((fs::path(dir) / "lib_bench.so").string());
  std::vector<cb::Result> results;
  for (const auto& [name, symbol] : functions)
    results.push_back(time_compiled(lib, symbol, name, library, {}, s, options));
  json j = {{"library", library}, {"cflags", cflags}, {"results", results_json(results)}};
  std::cout << j.dump() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"casadyn-bench: casadyn beside Pinocchio, KDL, PyBullet and urdf2casadi",
               "casadyn-bench"};
  std::string urdf, json_file, functions_list, only_list, libraries_list, cache, time_casadi,
      library, cflags_opt, march;
  bool floating = false, no_derivatives = false, quiet = false;
  cb::Options options;
  app.add_option("urdf", urdf, "URDF file");
  app.add_flag("--floating", floating, "Add a floating base (joint root_joint)");
  app.add_option("--json", json_file, "Write the results as JSON into this file");
  app.add_option("--samples", options.samples, "Distinct inputs, cycled (default 1000)");
  app.add_option("--repeats", options.repeats, "Timed passes over the samples (default 20)");
  app.add_option("--seed", options.seed, "Seed of the inputs (default 1)");
  app.add_option("--max-seconds", options.max_seconds,
                 "Fewer repeats (at least 3) where a measurement would take longer (default 4)");
  app.add_option("--functions", functions_list,
                 "Comma-separated catalogue names (default: the dynamics and derivatives)");
  app.add_flag("--no-derivatives", no_derivatives, "Leave out the _derivatives functions");
  app.add_option("--only", only_list,
                 "Time only these of the functions (the generated set stays --functions')");
  app.add_option("--libraries", libraries_list, "Comma-separated libraries (default: all)");
  app.add_option("--cache", cache,
                 "Folder for the generated code (default: build/bench-cache/<robot>)");
  app.add_option("--cflags", cflags_opt,
                 "Flags for every generated function (default: casadyn generate's, by size)");
  app.add_option("--march", march,
                 "-march=ARCH on every generated function, casadyn's and the peers' "
                 "(generate --march)");
  app.add_flag("--quiet", quiet, "No table on stdout");
  app.add_option("--time-casadi", time_casadi,
                 "Compile and time every DIR/*.casadi (urdf2casadi mode)");
  app.add_option("--library", library, "Library name of --time-casadi results");
  CLI11_PARSE(app, argc, argv);

  try {
    if (!time_casadi.empty())
      return time_casadi_main(time_casadi, library.empty() ? "external" : library, urdf, floating,
                              cflags_opt, march, options);
    if (urdf.empty()) {
      std::cerr << "casadyn-bench: a URDF is required\n" << app.help();
      return 2;
    }
    casadyn::ModelOptions model_options;
    model_options.floating_base = floating;
    const casadyn::Model model = casadyn::Model::from_file(urdf, model_options);
    const std::vector<std::string> libraries =
        libraries_list.empty() ? kLibraries : split(libraries_list);
    auto uses = [&](const std::string& l) {
      return std::find(libraries.begin(), libraries.end(), l) != libraries.end();
    };
    std::vector<std::string> names = split(functions_list);
    if (names.empty()) names = default_functions(!no_derivatives);
    const casadyn::FunctionNames function_names(model);
    for (std::string& n : names) n = function_names.plain(function_names.parse(n));  // any spelling
    if (!model.singular_joints().empty())  // no forward dynamics for this model
      names.erase(
          std::remove_if(names.begin(), names.end(),
                         [](const std::string& n) { return n.rfind("forward_dynamics", 0) == 0; }),
          names.end());

    const Samples s = draw_samples(model, options.samples, options.seed);
    std::vector<std::string> timed = names;  // generated: names; timed: --only of them
    if (!only_list.empty()) {
      const std::vector<std::string> only = split(only_list);
      timed.erase(std::remove_if(timed.begin(), timed.end(),
                                 [&](const std::string& n) {
                                   return std::find(only.begin(), only.end(), n) == only.end();
                                 }),
                  timed.end());
    }
    std::vector<cb::Result> results;
    json versions = {{"casadyn", casadyn::version}, {"casadi", casadyn::casadi_version()}};
    json skipped = json::object();
    const std::string robot_tag = fs::path(urdf).stem().string() + (floating ? "-floating" : "");
    const fs::path bin_dir = fs::canonical("/proc/self/exe").parent_path();
    const fs::path out_dir = cache.empty() ? bin_dir / "bench-cache" / robot_tag : fs::path(cache);
    std::string library_path;
    json generated_cflags = json::object();

    const bool need_generated =
        uses("casadyn-compiled") || uses("casadyn-casadi-vm") || uses("casadyn-compiled-python");
    if (need_generated) {
      casadyn::GenerateOptions g;
      g.out_dir = out_dir.string();
      g.functions = names;
      g.urdf_path = urdf;
      g.derivative_symbols = false;  // the functions themselves are timed
      if (!cflags_opt.empty()) g.policy = casadyn::CompilePolicy::exactly(cflags_opt);
      g.policy.march = march;
      if (!quiet)
        std::cerr << "casadyn-bench: generating " << names.size() << " functions into " << out_dir
                  << "\n";
      const casadyn::GenerateResult gen = casadyn::generate(model, g);
      for (const std::string& f : gen.files)
        if (f.rfind("lib", 0) == 0 && f.size() > 3 && f.substr(f.size() - 3) == ".so")
          library_path = (out_dir / f).string();
      std::ifstream manifest_in(out_dir / "manifest.json");
      const json manifest = json::parse(manifest_in);
      std::map<std::string, std::string> symbol_of;
      std::map<std::string, std::vector<std::string>> inputs_of;
      for (const json& f : manifest["functions"]) {
        symbol_of[f["name"]] = f["symbol"];
        generated_cflags[f["name"].get<std::string>()] =
            f.value("cflags", manifest.value("cflags", ""));
        for (const json& in : f["inputs"]) inputs_of[f["name"]].push_back(in["name"]);
      }
      if (library_path.empty())
        library_path = (out_dir / manifest["library"].get<std::string>()).string();
      if (uses("casadyn-compiled")) {
        const cb::SharedLibrary lib(library_path);
        for (const std::string& n : timed)
          if (symbol_of.count(n))
            results.push_back(
                time_compiled(lib, symbol_of[n], n, "casadyn-compiled", inputs_of[n], s, options));
      }
      if (uses("casadyn-casadi-vm"))
        for (const std::string& n : timed)
          if (symbol_of.count(n))
            results.push_back(
                time_vm(casadi::Function::load((out_dir / (symbol_of[n] + ".casadi")).string()), n,
                        s, options));
    }
    if (uses("casadyn-numeric")) {
      const std::vector<cb::Result> r = time_numeric(model, timed, s, options);
      results.insert(results.end(), r.begin(), r.end());
    }

    std::string worker_args = " " + quote(urdf) + (floating ? " --floating" : "") + " --samples " +
                              std::to_string(options.samples) + " --repeats " +
                              std::to_string(options.repeats) + " --seed " +
                              std::to_string(options.seed) + " --max-seconds " +
                              std::to_string(options.max_seconds) + " --functions " + quote([&] {
                                std::string l;
                                for (auto& n : timed) l += n + ",";
                                return l;
                              }());
    if (uses("pinocchio"))
      run_worker(quote((bin_dir / "casadyn-bench-pinocchio").string()) + worker_args, "pinocchio",
                 results, versions, skipped);
    if (uses("kdl"))
      run_worker(quote((bin_dir / "casadyn-bench-kdl").string()) + worker_args, "kdl", results,
                 versions, skipped);
    const std::string python = CASADYN_PYTHON,
                      workers = std::string(CASADYN_SOURCE_DIR) + "/bench/workers/";
    if ((uses("pybullet") || uses("casadyn-compiled-python")) && !library_path.empty())
      run_worker(quote(python) + " " + quote(workers + "bench_pybullet.py") + worker_args +
                     " --casadyn-lib " + quote(library_path),
                 "pybullet", results, versions, skipped);
    if (uses("urdf2casadi-compiled"))
      run_worker(quote(python) + " " + quote(workers + "bench_urdf2casadi.py") + worker_args +
                     " --bench " + quote((bin_dir / "casadyn-bench").string()) + " --work " +
                     quote((out_dir / "urdf2casadi").string()),
                 "urdf2casadi-compiled", results, versions, skipped);
    // adam in its own environment (setup.sh makes .venv-adam: its urdfdom-py clashes with .venv)
    const std::string adam_python = std::string(CASADYN_SOURCE_DIR) + "/.venv-adam/bin/python";
    if (uses("adam-compiled")) {
      if (!fs::exists(adam_python)) skipped["adam-compiled"] = "no .venv-adam (run ./setup.sh)";
      else
        run_worker(quote(adam_python) + " " + quote(workers + "bench_adam.py") + worker_args +
                       " --bench " + quote((bin_dir / "casadyn-bench").string()) + " --work " +
                       quote((out_dir / "adam").string()),
                   "adam-compiled", results, versions, skipped);
    }
    // Pinocchio's templates on casadi::SX (build/casadyn-bench-pinocchio-casadi makes the
    // .casadi files, the script checks them against Pinocchio and has --time-casadi time them)
    const fs::path pinocchio_casadi = bin_dir / "casadyn-bench-pinocchio-casadi";
    if (uses("pinocchio-casadi")) {
      if (!fs::exists(pinocchio_casadi))
        skipped["pinocchio-casadi"] =
            "no casadyn-bench-pinocchio-casadi (configure with "
            "-DCASADYN_BENCH_PINOCCHIO_CASADI=ON)";
      else
        run_worker(quote(python) + " " + quote(workers + "bench_pinocchio_casadi.py") +
                       worker_args + " --generator " + quote(pinocchio_casadi.string()) +
                       " --bench " + quote((bin_dir / "casadyn-bench").string()) + " --work " +
                       quote((out_dir / "pinocchio-casadi").string()),
                   "pinocchio-casadi", results, versions, skipped);
    }
    // Pinocchio's CppADCodeGen code generation: with casadyn's flags for each function (those
    // of casadyn's manifest, or --cflags) and with Pinocchio's own default, -Ofast
    const fs::path cppadcg = bin_dir / "casadyn-bench-pinocchio-cppadcg";
    for (const std::string variant : {"pinocchio-cppadcg", "pinocchio-cppadcg-ofast"}) {
      if (!uses(variant)) continue;
      if (!fs::exists(cppadcg)) {
        skipped[variant] =
            "no casadyn-bench-pinocchio-cppadcg (configure with "
            "-DCASADYN_BENCH_PINOCCHIO_CPPADCG=ON)";
        continue;
      }
      std::string flags;
      const std::string arch = march.empty() ? "" : " -march=" + march;
      if (variant == "pinocchio-cppadcg-ofast") flags = " --cflags " + quote("-Ofast" + arch);
      else if (!cflags_opt.empty()) flags = " --cflags " + quote(cflags_opt + arch);
      else if (fs::exists(out_dir / "manifest.json"))
        flags = " --casadyn-manifest " + quote((out_dir / "manifest.json").string());
      run_worker(quote(cppadcg.string()) + worker_args + " --library " + variant + flags +
                     " --work " + quote((out_dir / variant).string()),
                 variant, results, versions, skipped);
    }
    if (!quiet) {
      print_table(model.name, floating, results);
      for (auto it = skipped.begin(); it != skipped.end(); ++it)
        std::printf("%s: %s\n", it.key().c_str(), it.value().get<std::string>().c_str());
    }
    if (!json_file.empty()) {
      int status = 0;
      const json machine = {
          {"cpu_model", cpu_model()},
          {"cores", std::thread::hardware_concurrency()},
          {"load_average_at_end", load_average()},
          {"compiler", std::string(CASADYN_CXX_COMPILER) + " " + __VERSION__},
          {"cxx_flags", CASADYN_CXX_FLAGS},
          {"generated_code_compiler",
           first_line(run(casadyn::default_c_compiler() + " --version 2>/dev/null", &status))},
          {"generated_code_cflags", generated_cflags},
          {"library_versions", versions},
          {"skipped", skipped}};
      const json j = {{"machine", machine},
                      {"robot", model.name},
                      {"urdf", urdf},
                      {"floating_base", floating},
                      {"nq", model.nq},
                      {"nv", model.nv},
                      {"results", results_json(results)}};
      std::ofstream(json_file) << j.dump(1) << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "casadyn-bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
