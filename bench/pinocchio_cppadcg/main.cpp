// casadyn-bench-pinocchio-cppadcg: Pinocchio's own code generation (functions.hpp) on one URDF:
// generates the C of each function, compiles it with the flags given, checks it against
// Pinocchio's numeric algorithms (each generator's reference, functions.hpp) on 5 of the samples
// and times the ones that agree with bench/timing.hpp's protocol (the generated zero-order forward
// function through dlopen/dlsym, called as CppADCodeGen's ForwardZero calls it, on preallocated
// arrays). A function that differs is reported in "skipped" with its error, untimed (CppADCodeGen's
// floating-base derivatives: Pinocchio issue #1749). Prints the worker JSON on stdout, the
// generation times on stderr.
//
//   casadyn-bench-pinocchio-cppadcg URDF --work DIR [--library NAME]
//       [--cflags FLAGS | --casadyn-manifest FILE] [--reuse] [--floating] [--samples N]
//       [--repeats R] [--seed S] [--max-seconds T] [--functions LIST]
//
// --cflags: one flag set for every function (Pinocchio's own default: -Ofast);
// --casadyn-manifest: casadyn generate's manifest.json, each function compiled with the flags
// casadyn compiled its own with (equal flags); without either, casadyn's default -O3.
// --reuse: load DIR's library of a function where it exists instead of generating it again
// (bench/runners/bench_callgrind.py: the generation stays outside valgrind).
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/parsers/urdf.hpp>
// Only the C interface of CppADCodeGen's generated libraries (its C++ loader would instantiate
// the whole of FunctorGenericModel here).
#include <cppad/cg/lang/c/lang_c_atomic_fun.hpp>
#include <dlfcn.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../pinocchio_samples.hpp"
#include "../timing.hpp"
#include "functions.hpp"

namespace {

namespace cb = casadyn::bench;
namespace cg = casadyn::bench::pinocchio_cppadcg;
namespace fs = std::filesystem;

// One generated function of a CppADCodeGen model library: <f>_info and <f>_forward_zero, called
// as CppADCodeGen's FunctorGenericModel::ForwardZero calls them (one input and one output array;
// Pinocchio's models have no atomic functions).
class Loaded {
 public:
  Loaded(const std::string& so, const std::string& f) : handle_(dlopen(so.c_str(), RTLD_NOW)) {
    if (!handle_) throw std::runtime_error(dlerror());
    using Info =
        void (*)(const char**, unsigned long*, unsigned long*, unsigned int*, unsigned int*);
    const auto info = reinterpret_cast<Info>(dlsym(handle_, (f + "_info").c_str()));
    zero_ = reinterpret_cast<Zero>(dlsym(handle_, (f + "_forward_zero").c_str()));
    if (!info || !zero_)
      throw std::runtime_error(so + ": no " + f + "_info or " + f + "_forward_zero");
    const char* name = nullptr;
    unsigned int n_inputs = 0, n_outputs = 0;
    info(&name, &n_out_, &n_in_, &n_inputs, &n_outputs);  // CppADCodeGen's order: m, n
    if (n_inputs != 1 || n_outputs != 1) throw std::runtime_error(f + ": not one input and output");
  }
  Loaded(const Loaded&) = delete;
  Loaded& operator=(const Loaded&) = delete;
  ~Loaded() { dlclose(handle_); }
  unsigned long n_in() const { return n_in_; }
  unsigned long n_out() const { return n_out_; }
  void operator()(const double* x, double* y) const {
    const double* in[1] = {x};
    double* out[1] = {y};
    zero_(in, out, atomic_);
  }

 private:
  using Zero = void (*)(double const* const*, double* const*, LangCAtomicFun);
  void* handle_;
  Zero zero_ = nullptr;
  unsigned long n_in_ = 0, n_out_ = 0;
  LangCAtomicFun atomic_{nullptr, nullptr, nullptr};
};

bool is_derivative(const std::string& f) {
  return f == "inverse_dynamics_derivatives" || f == "forward_dynamics_derivatives";
}

// Entry k of f's output is compared: Pinocchio fills the upper triangle of M (dtau_da) and
// M^-1 (da_dtau) only, in the numeric and the generated code alike.
bool compared(const std::string& f, int nv, Eigen::Index k) {
  if (!is_derivative(f) || k < 2 * nv * nv) return true;
  const Eigen::Index r = (k - 2 * nv * nv) / nv, c = (k - 2 * nv * nv) % nv;
  return c >= r;
}

std::vector<std::string> split_flags(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// The flags of each function: --cflags for all, else casadyn's manifest's, else casadyn's -O3.
std::map<std::string, std::string> manifest_flags(const std::string& manifest) {
  std::map<std::string, std::string> flags;
  if (manifest.empty()) return flags;
  std::ifstream in(manifest);
  if (!in) throw std::runtime_error("cannot read " + manifest);
  const nlohmann::json m = nlohmann::json::parse(in);
  for (const auto& f : m.at("functions"))
    flags[f.at("name").get<std::string>()] = f.value("cflags", m.value("cflags", "-O3"));
  return flags;
}

}  // namespace

int main(int argc, char** argv) {
  // This worker's own arguments first; the rest are casadyn-bench's worker arguments.
  std::string work, library = "pinocchio-cppadcg", cflags, manifest;
  bool reuse = false;
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--reuse") {
      reuse = true;
    } else if ((a == "--work" || a == "--library" || a == "--cflags" ||
                a == "--casadyn-manifest") &&
               i + 1 < argc) {
      std::string& target = a == "--work"      ? work
                            : a == "--library" ? library
                            : a == "--cflags"  ? cflags
                                               : manifest;
      target = argv[++i];
    } else {
      rest.push_back(argv[i]);
    }
  }
  cb::WorkerArgs args;
  if (!cb::parse_worker_args(int(rest.size()), rest.data(), args,
                             "casadyn-bench-pinocchio-cppadcg --work DIR [--library NAME] "
                             "[--cflags FLAGS | --casadyn-manifest FILE] [--reuse]"))
    return 2;
  if (work.empty()) {
    std::fprintf(stderr, "casadyn-bench-pinocchio-cppadcg: --work DIR is required\n");
    return 2;
  }
  try {
    const std::map<std::string, std::string> casadyn_flags = manifest_flags(manifest);
    pinocchio::Model model;
    if (args.floating)
      pinocchio::urdf::buildModel(args.urdf, pinocchio::JointModelFreeFlyer(), model);
    else pinocchio::urdf::buildModel(args.urdf, model);
    pinocchio::Data data(model);
    fs::create_directories(work);
    fs::current_path(work);  // CppADCodeGen compiles in the current folder

    const int n = args.options.samples;
    std::mt19937_64 rng(args.options.seed);
    std::vector<Eigen::VectorXd> q(n), v(n), u(n), x(n);
    for (int i = 0; i < n; ++i) {
      q[i] = cb::draw_configuration(model, rng);
      v[i] = cb::draw_vector(model.nv, rng);
      u[i] = cb::draw_vector(model.nv, rng);
      x[i].resize(model.nq + 2 * model.nv);
      x[i] << q[i], v[i], u[i];
    }
    std::vector<cb::Result> results;
    std::string skipped, flags_used;
    for (const cg::Offered& offered : cg::offered()) {
      const std::string f = offered.name;
      if (!args.wants(f)) continue;
      if (!offered.generate) {
        skipped += (skipped.empty() ? "" : "; ") + f +
                   ": not built (configure with -DCASADYN_BENCH_PINOCCHIO_CPPADCG=ON)";
        continue;
      }
      const auto it = casadyn_flags.find(f);
      const std::string flags = !cflags.empty()             ? cflags
                                : it != casadyn_flags.end() ? it->second
                                                            : "-O3";
      flags_used += (flags_used.empty() ? "" : "; ") + f + ": " + flags;
      // CodeGenBase names the library <library>_<model name>
      const std::string stem = "cg_" + f;
      fs::path so = fs::absolute(stem + "_" + model.name + ".so");
      if (!(reuse && fs::exists(so))) {
        const auto t0 = std::chrono::steady_clock::now();
        so = fs::absolute(offered.generate(model, f, stem, split_flags(flags)));
        std::fprintf(stderr,
                     "casadyn-bench-pinocchio-cppadcg: %s generated and compiled (%s) in %.1f s\n",
                     f.c_str(), flags.c_str(),
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
      const Loaded generated(so.string(), f);
      const unsigned long n_in = f == "mass_matrix" ? model.nq : model.nq + 2 * model.nv;
      if (generated.n_in() != n_in) throw std::runtime_error(f + ": input size differs");
      Eigen::VectorXd y(generated.n_out());
      auto eval = [&](int i) {
        generated(x[std::size_t(i)].data(), y.data());
        return y[0];
      };
      double worst = 0, scale = 0;
      for (int i = 0; i < std::min(n, 5); ++i) {
        const Eigen::VectorXd ref = offered.reference(model, data, q[i], v[i], u[i]);
        if (ref.size() != y.size()) throw std::runtime_error(f + ": output size differs");
        eval(i);
        for (Eigen::Index k = 0; k < ref.size(); ++k)
          if (compared(f, model.nv, k)) {
            worst = std::max(worst, std::abs(y[k] - ref[k]));
            scale = std::max(scale, std::abs(ref[k]));
          }
      }
      if (!(worst <= 1e-8 * (1 + scale))) {  // NaN too
        char msg[200];
        std::snprintf(msg, sizeof msg,
                      "%s differs from Pinocchio's numeric values: max error %.3g (max |ref| %.3g)",
                      f.c_str(), worst, scale);
        skipped += (skipped.empty() ? "" : "; ") + std::string(msg);
        continue;
      }
      results.push_back(cb::measure(f, library, args.options, eval));
    }
    cb::print_worker_json(
        library,
        std::string(PINOCCHIO_VERSION) + ", " + cg::versions() + " (cflags " + flags_used + ")",
        results, skipped);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "casadyn-bench-pinocchio-cppadcg: %s\n", e.what());
    return 1;
  }
  return 0;
}
