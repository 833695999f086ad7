#include "casadyn/algorithms/base_parameters.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/algorithms/identification.hxx"
#include "casadyn/algorithms/inertial_parameters.hxx"

namespace casadyn {

std::vector<double> inertial_parameters(const Model& model) {
  std::vector<double> pi(10 * std::size_t(model.n_public_bodies()));
  if (!model.public_bodies.empty()) {  // MJCF: MuJoCo's bodies, each in its frame
    for (std::size_t b = 0; b < model.public_bodies.size(); ++b)
      parameters_of_inertia(model.public_bodies[b].inertia, pi.data() + 10 * b);
    return pi;
  }
  for (int i = 0; i < model.nb(); ++i)
    parameters_of_inertia(model.bodies[i].inertia, pi.data() + 10 * i);
  return pi;
}

std::vector<int> friction_dofs(const Model& model) {
  std::vector<int> dofs;
  for (const Body& body : model.bodies)
    if (body.joint.nv == 1) dofs.push_back(body.joint.idx_v);
  return dofs;
}

int parameter_count(const Model& model, const ParameterOptions& options) {
  return 10 * (model.n_public_bodies() + int(options.payloads.size())) +
         (options.friction ? 3 * int(friction_dofs(model).size()) : 0);
}

std::vector<double> identified_parameters(const Model& model, const ParameterOptions& options) {
  std::vector<double> pi = inertial_parameters(model);
  pi.resize(10 * (std::size_t(model.n_public_bodies()) + options.payloads.size()), 0.0);
  if (options.friction) {
    std::vector<double> fv, fc, ia;
    for (const Body& body : model.bodies)
      if (body.joint.nv == 1) {
        fv.push_back(body.joint.damping), fc.push_back(body.joint.friction);
        ia.push_back(body.joint.armature);
      }
    pi.insert(pi.end(), fv.begin(), fv.end());
    pi.insert(pi.end(), fc.begin(), fc.end());
    pi.insert(pi.end(), ia.begin(), ia.end());
  }
  return pi;
}

void check_payloads(const Model& model, const std::vector<int>& frames) {
  for (int f : frames)
    if (model.frames.at(std::size_t(f)).body < 0)
      throw ModelError("payload at link '" + model.frames[std::size_t(f)].name +
                       "': the link is fixed to the world, a payload there moves no joint");
}

namespace {

// splitmix64: the same numbers on every platform and standard library.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  double uniform(double lo, double hi) {  // [lo, hi)
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return lo + (hi - lo) * double(z >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

// A generic configuration: angles in [-pi, pi], displacements in [-1, 1], unit quaternions.
std::vector<double> random_q(const Model& model, Random& random) {
  std::vector<double> q(static_cast<std::size_t>(model.nq));
  for (const Body& body : model.bodies) {
    const JointModel& joint = body.joint;
    double* x = q.data() + joint.idx_q;
    switch (joint.kind) {
      case JointKind::revolute:
        x[0] = random.uniform(-M_PI, M_PI);
        break;
      case JointKind::prismatic:
        x[0] = random.uniform(-1, 1);
        break;
      case JointKind::translation:
        for (int k = 0; k < 3; ++k) x[k] = random.uniform(-1, 1);
        break;
      case JointKind::spherical: {  // w x y z
        for (int k = 0; k < 4; ++k) x[k] = random.uniform(-1, 1);
        const double n = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3]);
        for (int k = 0; k < 4; ++k) x[k] = n > 0 ? x[k] / n : (k == 0 ? 1.0 : 0.0);
        break;
      }
      case JointKind::planar:
        x[0] = random.uniform(-1, 1), x[1] = random.uniform(-1, 1);
        x[2] = random.uniform(-M_PI, M_PI);
        break;
      case JointKind::floating: {
        for (int k = 0; k < 7; ++k) x[k] = random.uniform(-1, 1);
        const double n = std::sqrt(x[3] * x[3] + x[4] * x[4] + x[5] * x[5] + x[6] * x[6]);
        for (int k = 3; k < 7; ++k) x[k] = n > 0 ? x[k] / n : (k == 6 ? 1.0 : 0.0);
        break;
      }
    }
  }
  return q;
}

}  // namespace

BaseParameters compute_base_parameters(const Model& model, const ParameterOptions& options) {
  const int nb = model.nb(), nv = model.nv, n = parameter_count(model, options);
  check_payloads(model, options.payloads);
  if (nb > kBaseParameterMaxBodies)
    throw ModelError("base parameters: the model has " + std::to_string(nb) +
                     " moving bodies, more than the " + std::to_string(kBaseParameterMaxBodies) +
                     " this numerical computation takes");
  BaseParameters base;
  base.parameters = n;
  base.tolerance = kBaseParameterTolerance;
  // W: the regressor on enough samples for 1.5 n rows (at least 20 samples), column-major.
  base.samples = nv > 0 ? std::max(20, (3 * n + 2 * nv - 1) / (2 * nv)) : 0;
  const int m = base.samples * nv;
  std::vector<double> W(static_cast<std::size_t>(m) * std::size_t(n));
  Random random(20260001);
  Data<double> data(model);
  std::vector<double> v(static_cast<std::size_t>(nv)), a(static_cast<std::size_t>(nv)), Y,
      coulomb(static_cast<std::size_t>(nv));
  const double g = std::sqrt(dot(model.gravity, model.gravity));
  for (int s = 0; s < base.samples; ++s) {
    const std::vector<double> q = random_q(model, random);
    for (double& x : v) x = random.uniform(-1, 1);
    for (double& x : a) x = random.uniform(-1, 1);
    if (options.any_gravity) {  // a random direction of the model's magnitude
      Vec3<double> u{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
      data.a_gravity.lin = (-g / std::sqrt(dot(u, u))) * u;
    }
    for (int i = 0; i < nv; ++i) coulomb[std::size_t(i)] = coulomb_sign(v[std::size_t(i)]);
    extend_regressor(model, options, nv, joint_torque_regressor(model, data, q, v, a), &v, &coulomb,
                     &a, Y);
    for (int c = 0; c < n; ++c)
      std::copy_n(Y.data() + std::size_t(c) * nv, nv,
                  W.data() + std::size_t(c) * m + std::size_t(s) * nv);
  }
  auto w = [&](int r, int c) -> double& { return W[std::size_t(c) * m + std::size_t(r)]; };

  // Householder QR with column pivoting (Golub & Van Loan, alg. 5.4.1): at step k the
  // remaining column of largest norm (recomputed: no downdating error) comes first.
  std::vector<int> perm(static_cast<std::size_t>(n));
  std::iota(perm.begin(), perm.end(), 0);
  double r00 = 0;
  int rank = 0;
  for (int k = 0; k < std::min(m, n); ++k) {
    int best = k;
    double best_norm = -1;
    for (int c = k; c < n; ++c) {
      double s = 0;
      for (int r = k; r < m; ++r) s += w(r, c) * w(r, c);
      if (s > best_norm) best_norm = s, best = c;
    }
    best_norm = std::sqrt(best_norm);
    if (k == 0) r00 = best_norm;
    if (!(best_norm > base.tolerance * r00) || r00 == 0) {
      base.largest_dropped = r00 > 0 ? best_norm / r00 : 0;
      break;
    }
    base.smallest_kept = best_norm / r00;
    if (best != k) {
      std::swap(perm[std::size_t(k)], perm[std::size_t(best)]);
      for (int r = 0; r < m; ++r) std::swap(w(r, k), w(r, best));
    }
    // reflector H = 1 - 2 u u^T / u^T u taking column k below the diagonal to -sign * norm e_k
    const double alpha = w(k, k) >= 0 ? -best_norm : best_norm;
    std::vector<double> u(static_cast<std::size_t>(m - k));
    for (int r = k; r < m; ++r) u[std::size_t(r - k)] = w(r, k);
    u[0] -= alpha;
    double uu = 0;
    for (double x : u) uu += x * x;
    for (int c = k; c < n; ++c) {
      double s = 0;
      for (int r = k; r < m; ++r) s += u[std::size_t(r - k)] * w(r, c);
      s *= 2 / uu;
      for (int r = k; r < m; ++r) w(r, c) -= s * u[std::size_t(r - k)];
    }
    rank = k + 1;
  }
  base.count = rank;

  // pi_b (pivot order) = pi_P1 + beta pi_P2, beta = R11^-1 R12 by back substitution; entries
  // below 1e-11 in magnitude are rounding of exact zeros and are set to 0.
  std::vector<std::vector<double>> rows(static_cast<std::size_t>(rank),
                                        std::vector<double>(static_cast<std::size_t>(n)));
  for (int j = rank; j < n; ++j) {
    std::vector<double> beta(static_cast<std::size_t>(rank));
    for (int i = rank - 1; i >= 0; --i) {
      double s = w(i, j);
      for (int l = i + 1; l < rank; ++l) s -= w(i, l) * beta[std::size_t(l)];
      beta[std::size_t(i)] = s / w(i, i);
    }
    for (int i = 0; i < rank; ++i)
      if (std::abs(beta[std::size_t(i)]) > 1e-11)
        rows[std::size_t(i)][std::size_t(perm[std::size_t(j)])] = beta[std::size_t(i)];
  }
  std::vector<int> order(static_cast<std::size_t>(rank));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int x, int y) { return perm[x] < perm[y]; });
  for (int i : order) {
    rows[std::size_t(i)][std::size_t(perm[std::size_t(i)])] = 1.0;
    base.columns.push_back(perm[std::size_t(i)]);
    base.matrix.insert(base.matrix.end(), rows[std::size_t(i)].begin(), rows[std::size_t(i)].end());
  }
  return base;
}

// An immutable list, replaced as a whole when an entry is added (copy on write): readers never
// lock, and an entry, once in a list, is owned by every later list, so references to it stay
// valid as long as the model. Models ask for few option sets, so a linear search suffices.
struct BaseParameterCache {
  std::vector<std::pair<ParameterOptions, std::shared_ptr<const BaseParameters>>> entries;

  const BaseParameters* find(const ParameterOptions& options) const {
    for (const auto& [o, base] : entries)
      if (o == options) return base.get();
    return nullptr;
  }
};

const BaseParameters& base_parameters(const Model& model, const ParameterOptions& options) {
  std::shared_ptr<const BaseParameterCache> cache = std::atomic_load(&model.base_parameters_cache);
  if (cache)
    if (const BaseParameters* found = cache->find(options)) return *found;
  const auto computed =
      std::make_shared<const BaseParameters>(compute_base_parameters(model, options));
  for (;;) {  // another thread may have added an entry meanwhile: retry on the newer list
    if (cache)
      if (const BaseParameters* found = cache->find(options)) return *found;  // its result wins
    auto next = cache ? std::make_shared<BaseParameterCache>(*cache)
                      : std::make_shared<BaseParameterCache>();
    next->entries.emplace_back(options, computed);
    std::shared_ptr<const BaseParameterCache> added = next;
    if (std::atomic_compare_exchange_strong(&model.base_parameters_cache, &cache, added))
      return *computed;
  }
}

}  // namespace casadyn
