// casadyn-bench-mujoco: casadyn's compiled inverse dynamics, mass matrix and forward dynamics
// of one MJCF model beside MuJoCo's own, both from C++, and prints the results as JSON lines on
// stdout. Links the mujoco wheel's libmujoco only; casadyn's functions come from the library of
// `casadyn generate MODEL.xml --out DIR` through dlopen (compiled.hpp).
//
//   casadyn-bench-mujoco MODEL.xml DIR [--samples N] [--repeats R] [--seed S] [--max-seconds T]
//                        [--functions LIST] [--libraries LIST]
//
// Both sides compute the same thing: MuJoCo's model with constraints, contacts, actuation,
// springs, dampers and fluid forces off (what casadyn's functions leave out). MuJoCo's paths,
// each from qpos, qvel and qacc (or qfrc_applied) copied into its mjData:
//   inverse_dynamics  mj_kinematics, mj_comPos, mj_comVel, mj_rne(flg_acc = 1), plus
//                     armature * qacc (what mj_inverse adds to mj_rne); checked against
//                     mj_inverse's qfrc_inverse
//   mass_matrix       mj_kinematics, mj_comPos, mj_crb, mj_fullM (dense, armature included);
//                     checked against mj_fullM after mj_forward
//   forward_dynamics  mj_forward with qfrc_applied = tau
// and, beside mj_forward, "mujoco-minimal": the smooth dynamics only (mj_kinematics,
// mj_comPos, mj_crb, mj_factorM, mj_comVel, mj_rne(flg_acc = 0), then qacc = M^-1 (tau - bias)
// by mj_solveM), checked against mj_forward's qacc.
// "empty" is the harness alone: the timing loop around a call that returns an input.
//
// Output, one JSON object a line: the model (nq, nv, MuJoCo's version, this build's flags), then
// per function its check (the largest relative error of each comparison) and one line per
// library timed (median_ns, min_ns: bench/timing.hpp's measure; MuJoCo's with ratio_to_casadyn,
// its median over casadyn's).
//
// Each function is checked at every sample before it is timed: casadyn's output against
// MuJoCo's, and MuJoCo's timed path against its public answer, relative error
// max |x - x_ref| / (1 + max |x_ref|) at most 1e-9; a function that fails is reported and not
// timed, and the exit status is 1.
#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "compiled.hpp"
#include "timing.hpp"

namespace {

namespace cb = casadyn::bench;
using json = nlohmann::json;

constexpr double kTolerance = 1e-9;
const char* const kArmatureNote =
    "MuJoCo's inverse_dynamics path is mj_rne(flg_acc=1) plus armature * qacc, what mj_inverse "
    "adds (mj_rne leaves the armature out)";

// MuJoCo's model and data, with what casadyn's dynamics leave out turned off.
struct MuJoCo {
  std::unique_ptr<mjModel, void (*)(mjModel*)> m{nullptr, mj_deleteModel};
  std::unique_ptr<mjData, void (*)(mjData*)> d{nullptr, mj_deleteData};

  explicit MuJoCo(const std::string& path) {
    char error[1000] = "";
    m.reset(mj_loadXML(path.c_str(), nullptr, error, sizeof error));
    if (!m) throw std::runtime_error("mj_loadXML " + path + ": " + error);
    m->opt.disableflags |=
        mjDSBL_CONSTRAINT | mjDSBL_CONTACT | mjDSBL_ACTUATION | mjDSBL_SPRING | mjDSBL_DAMPER;
    m->opt.density = 0;
    m->opt.viscosity = 0;
    d.reset(mj_makeData(m.get()));
  }
};

// Every sample's inputs, flat (sample i at i * nq or i * nv).
struct States {
  int n = 0;
  std::vector<double> q, v, a, tau;
};

// qpos near qpos0 (+ [-1, 1] on each hinge, slide and free-joint position, unit quaternions
// for ball and free joints), qvel, qacc, tau in [-1, 1].
States draw_states(const mjModel* m, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0, 1);
  States s{n, {}, {}, {}, {}};
  for (int i = 0; i < n; ++i) {
    std::vector<double> q(m->qpos0, m->qpos0 + m->nq);
    for (int j = 0; j < m->njnt; ++j) {
      double* x = q.data() + m->jnt_qposadr[j];
      const int type = m->jnt_type[j];
      if (type == mjJNT_FREE)
        for (int k = 0; k < 3; ++k) x[k] += cb::draw(rng, -1, 1);
      if (type == mjJNT_FREE || type == mjJNT_BALL) {
        double* quat = x + (type == mjJNT_FREE ? 3 : 0);
        double norm = 0;
        for (int k = 0; k < 4; ++k) quat[k] = normal(rng), norm += quat[k] * quat[k];
        for (int k = 0; k < 4; ++k) quat[k] /= std::sqrt(norm);
      } else {
        x[0] += cb::draw(rng, -1, 1);
      }
    }
    s.q.insert(s.q.end(), q.begin(), q.end());
    for (std::vector<double>* x : {&s.v, &s.a, &s.tau})
      for (int k = 0; k < m->nv; ++k) x->push_back(cb::draw(rng, -1, 1));
  }
  return s;
}

// One of MuJoCo's paths: out from qpos q, qvel v and u (qacc or tau).
using MujocoPath = void (*)(const mjModel*, mjData*, const double* q, const double* v,
                            const double* u, double* out);

// RNE with acceleration: tau = M(q) a + bias(q, v), then + armature a (mj_inverse's M has it).
void mujoco_inverse_dynamics(const mjModel* m, mjData* d, const double* q, const double* v,
                             const double* a, double* tau) {
  mju_copy(d->qpos, q, m->nq);
  mju_copy(d->qvel, v, m->nv);
  mju_copy(d->qacc, a, m->nv);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_comVel(m, d);
  mj_rne(m, d, 1, tau);
  for (int i = 0; i < m->nv; ++i) tau[i] += m->dof_armature[i] * a[i];
}

// Composite rigid bodies into d->M (sparse, armature included), then dense.
void mujoco_mass_matrix(const mjModel* m, mjData* d, const double* q, const double*, const double*,
                        double* M) {
  mju_copy(d->qpos, q, m->nq);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);
  mj_fullM(m, d, M);
}

// The whole forward pipeline with qfrc_applied = tau.
void mujoco_forward_dynamics(const mjModel* m, mjData* d, const double* q, const double* v,
                             const double* tau, double* qacc) {
  mju_copy(d->qpos, q, m->nq);
  mju_copy(d->qvel, v, m->nv);
  mju_copy(d->qfrc_applied, tau, m->nv);
  mj_forward(m, d);
  mju_copy(qacc, d->qacc, m->nv);
}

// The smooth dynamics alone: qacc = M^-1 (tau - bias), M factored by mj_factorM.
void mujoco_forward_dynamics_minimal(const mjModel* m, mjData* d, const double* q, const double* v,
                                     const double* tau, double* qacc) {
  mju_copy(d->qpos, q, m->nq);
  mju_copy(d->qvel, v, m->nv);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);
  mj_factorM(m, d);
  mj_comVel(m, d);
  mj_rne(m, d, 0, d->qfrc_bias);
  for (int i = 0; i < m->nv; ++i) qacc[i] = tau[i] - d->qfrc_bias[i];
  mj_solveM(m, d, qacc, qacc, 1);
}

// MuJoCo's public answers the timed paths are checked against.
void reference_inverse_dynamics(const mjModel* m, mjData* d, const double* q, const double* v,
                                const double* a, double* tau) {
  mju_copy(d->qpos, q, m->nq);
  mju_copy(d->qvel, v, m->nv);
  mju_copy(d->qacc, a, m->nv);
  mju_zero(d->qfrc_applied, m->nv);
  mj_inverse(m, d);
  mju_copy(tau, d->qfrc_inverse, m->nv);
}

void reference_mass_matrix(const mjModel* m, mjData* d, const double* q, const double*,
                           const double*, double* M) {
  mju_copy(d->qpos, q, m->nq);
  mju_zero(d->qfrc_applied, m->nv);
  mj_forward(m, d);
  mj_fullM(m, d, M);
}

// max |x - ref| / (1 + max |ref|); infinite where x has a NaN or an infinity (so that it fails).
double relative_error(const std::vector<double>& x, const std::vector<double>& ref) {
  double diff = 0, scale = 0;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    if (!std::isfinite(x[k])) return std::numeric_limits<double>::infinity();
    diff = std::max(diff, std::abs(x[k] - ref[k])), scale = std::max(scale, std::abs(ref[k]));
  }
  return diff / (1 + scale);
}

// One function of the comparison: its casadyn input u (a or tau) and MuJoCo's paths.
struct Comparison {
  std::string function;
  const std::vector<double> States::*u;  // nullptr: q only
  int out_size;
  std::vector<std::pair<std::string, MujocoPath>> mujoco;  // (library, path)
  MujocoPath reference;
};

// One result line; with casadyn's time of the same function, the speed ratio
// (this library's median / casadyn's).
void print_result(const std::string& model, const cb::Result& r,
                  const cb::Result* casadyn = nullptr) {
  json line = {{"model", model},          {"function", r.function},
               {"library", r.library},    {"median_ns", r.median_s * 1e9},
               {"min_ns", r.min_s * 1e9}, {"samples", r.samples},
               {"repeats", r.repeats}};
  if (casadyn) line["ratio_to_casadyn"] = r.median_s / casadyn->median_s;
  std::cout << line.dump() << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  cb::WorkerArgs args;
  std::string dir;
  std::vector<std::string> libraries = {"casadyn-compiled", "mujoco", "mujoco-minimal", "empty"};
  auto extra = [&](const std::string& a, const std::function<std::string()>& next) {
    if (a == "--libraries") libraries = cb::split_list(next());
    else if (!a.empty() && a[0] != '-' && dir.empty()) dir = a;
    else return false;
    return true;
  };
  if (!cb::parse_worker_args(argc, argv, args, "casadyn-bench-mujoco", extra,
                             " GENERATED_DIR [--libraries LIST]") ||
      dir.empty() || args.floating) {
    std::fprintf(stderr,
                 "casadyn-bench-mujoco: an MJCF file and casadyn generate's folder for it (no "
                 "--floating: MJCF has its own free joints)\n");
    return 2;
  }
  auto uses = [&](const std::string& l) {
    return std::find(libraries.begin(), libraries.end(), l) != libraries.end();
  };
  try {
    MuJoCo mj(args.urdf);
    const mjModel* m = mj.m.get();
    mjData* d = mj.d.get();
    std::ifstream manifest_in(dir + "/manifest.json");
    if (!manifest_in) throw std::runtime_error("no " + dir + "/manifest.json");
    const json manifest = json::parse(manifest_in);
    if (manifest["nq"] != m->nq || manifest["nv"] != m->nv)
      throw std::runtime_error(dir + "/manifest.json: nq, nv are not MuJoCo's (" +
                               std::to_string(m->nq) + ", " + std::to_string(m->nv) + ")");
    const cb::SharedLibrary lib(dir + "/" + manifest["library"].get<std::string>());
    const std::string model = manifest["robot"];
    std::cout << json{{"model", model},
                      {"mjcf", args.urdf},
                      {"nq", m->nq},
                      {"nv", m->nv},
                      {"mujoco_version", mj_versionString()},
                      {"bench_compiler", std::string(CASADYN_CXX_COMPILER) + " " + __VERSION__},
                      {"bench_flags", CASADYN_CXX_FLAGS},
                      {"note", kArmatureNote}}
                     .dump()
              << std::endl;

    const States s = draw_states(m, std::max(1, args.options.samples), args.options.seed);
    const int nq = m->nq, nv = m->nv;
    // Sample i's inputs q, v and u (a or tau), computed in every timed call, "empty"'s too.
    auto pointers = [&](int i, const double* u, const double*(&in)[3]) {
      in[0] = s.q.data() + i * nq, in[1] = s.v.data() + i * nv, in[2] = u + i * nv;
    };
    const std::vector<Comparison> comparisons = {
        {"inverse_dynamics",
         &States::a,
         nv,
         {{"mujoco", mujoco_inverse_dynamics}},
         reference_inverse_dynamics},
        {"mass_matrix", nullptr, nv * nv, {{"mujoco", mujoco_mass_matrix}}, reference_mass_matrix},
        {"forward_dynamics",
         &States::tau,
         nv,
         {{"mujoco", mujoco_forward_dynamics}, {"mujoco-minimal", mujoco_forward_dynamics_minimal}},
         mujoco_forward_dynamics}};
    bool failed = false;
    for (const Comparison& c : comparisons) {
      if (!args.wants(c.function)) continue;
      std::string symbol;
      for (const json& f : manifest["functions"])
        if (f["name"] == c.function) symbol = f["symbol"];
      if (symbol.empty()) throw std::runtime_error(dir + ": no " + c.function + " in the manifest");
      cb::CompiledFunction f(lib, symbol);
      const double* u = c.u ? (s.*(c.u)).data() : s.v.data();  // M takes q alone
      auto inputs = [&](int i, const double*(&in)[3]) { pointers(i, u, in); };

      // The check: casadyn against each MuJoCo path, each path against MuJoCo's answer.
      json errors = json::object();
      std::vector<double> want(std::size_t(c.out_size)), ref(want.size());
      for (const auto& [library, path] : c.mujoco) {
        double err = 0, path_err = 0;
        for (int i = 0; i < s.n; ++i) {
          const double* in[3];
          inputs(i, in);
          f(in);
          path(m, d, in[0], in[1], in[2], want.data());
          c.reference(m, d, in[0], in[1], in[2], ref.data());
          // (casadyn's M column-major, MuJoCo's row-major: the same, M is symmetric)
          err = std::max(err, relative_error(f.dense_output(0), want));
          path_err = std::max(path_err, relative_error(want, ref));
        }
        errors["casadyn_vs_" + library] = err;
        errors[library + "_vs_reference"] = path_err;
      }
      bool passed = true;
      for (const auto& e : errors.items()) passed = passed && e.value().get<double>() <= kTolerance;
      failed = failed || !passed;
      std::cout << json{{"model", model},
                        {"function", c.function},
                        {"check", passed ? "passed" : "failed"},
                        {"tolerance", kTolerance},
                        {"samples", s.n},
                        {"max_relative_error", errors}}
                       .dump()
                << std::endl;
      if (!passed) continue;

      std::unique_ptr<cb::Result> casadyn;
      if (uses("casadyn-compiled")) {
        casadyn = std::make_unique<cb::Result>(
            cb::measure(c.function, "casadyn-compiled", args.options, [&](int i) {
              const double* in[3];
              inputs(i, in);
              return f(in);
            }));
        print_result(model, *casadyn);
      }
      std::vector<double> out(std::size_t(c.out_size));
      for (const auto& [library, path] : c.mujoco) {
        if (!uses(library)) continue;
        const cb::Result r = cb::measure(c.function, library, args.options, [&](int i) {
          const double* in[3];
          inputs(i, in);
          path(m, d, in[0], in[1], in[2], out.data());
          return out[0];
        });
        print_result(model, r, casadyn.get());
      }
    }
    // The harness alone, for instruction counts: the same loop and input pointers, no call.
    if (uses("empty"))
      print_result(model, cb::measure("empty", "empty", args.options, [&](int i) {
                     const double* in[3];
                     pointers(i, s.a.data(), in);
                     return in[0][0];
                   }));
    return failed ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "casadyn-bench-mujoco: " << e.what() << "\n";
    return 1;
  }
}
