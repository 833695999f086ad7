#include "casadyn/symbolic/dynamics.hpp"

#include <stdexcept>

#include "casadyn/symbolic/casadi_scalar.hpp"

namespace casadyn {

using casadi::SX;

namespace {

std::vector<SX> elements(const SX& x) {
  std::vector<SX> e(x.numel());
  for (casadi_int i = 0; i < x.numel(); ++i) e[i] = x(i);
  return e;
}

SX column(const std::vector<SX>& x) { return SX::vertcat(x); }

SX matrix(const std::vector<SX>& column_major, casadi_int rows, casadi_int cols) {
  return SX::reshape(SX::vertcat(column_major), rows, cols);
}

SX homogeneous(const Transform<SX>& X) {
  SX T = SX::zeros(4, 4);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T(r, c) = X.R(r, c);
    T(r, 3) = X.p[r];
  }
  T(3, 3) = 1;
  return T;
}

const std::string kDerivatives = "_derivatives";

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

struct SymbolicDynamics::Expressions {
  std::vector<std::string> in_names, out_names;
  std::vector<SX> in, out;
};

SymbolicDynamics::SymbolicDynamics(Model model, SymbolicOptions options)
    : model_(std::move(model)), options_(options) {}

const std::vector<std::string>& SymbolicDynamics::dynamics_names() {
  static const std::vector<std::string> names = {
      "inverse_dynamics", "inverse_dynamics_fext", "forward_dynamics", "forward_dynamics_fext",
      "forward_dynamics_crba", "mass_matrix", "coriolis", "gravity", "coriolis_matrix",
      "kinetic_energy", "potential_energy", "center_of_mass"};
  return names;
}

std::vector<std::string> SymbolicDynamics::frame_function_names(const std::vector<std::string>& links) const {
  std::vector<std::string> names;
  for (const std::string& link : links) {
    if (model_.frame_index(link) < 0) throw std::invalid_argument("no link named '" + link + "'");
    const std::string id = c_identifier(link);
    names.insert(names.end(), {"pose_" + id, "jacobian_" + id, "jacobian_local_" + id});
  }
  return names;
}

SymbolicDynamics::Expressions SymbolicDynamics::build(const std::string& name, bool for_derivatives) const {
  const Model& m = model_;
  const SX q = SX::sym("q", m.nq), v = SX::sym("v", m.nv), a = SX::sym("a", m.nv),
           tau = SX::sym("tau", m.nv), f = SX::sym("f_ext", 6, m.nb());
  const std::vector<SX> qe = elements(q), ve = elements(v), ae = elements(a), te = elements(tau),
                        fe = elements(f);
  Data<SX> data(m);
  Expressions e;
  auto set = [&](std::vector<std::string> in_names, std::vector<SX> in, std::string out_name, SX out) {
    e.in_names = std::move(in_names), e.in = std::move(in);
    e.out_names = {std::move(out_name)}, e.out = {std::move(out)};
  };
  if (name == "inverse_dynamics") {
    set({"q", "v", "a"}, {q, v, a}, "tau", column(rnea(m, data, qe, ve, ae)));
  } else if (name == "inverse_dynamics_fext") {
    set({"q", "v", "a", "f_ext"}, {q, v, a, f}, "tau", column(rnea(m, data, qe, ve, ae, &fe)));
  } else if (name == "forward_dynamics") {
    set({"q", "v", "tau"}, {q, v, tau}, "a", column(aba(m, data, qe, ve, te)));
  } else if (name == "forward_dynamics_fext") {
    set({"q", "v", "tau", "f_ext"}, {q, v, tau, f}, "a", column(aba(m, data, qe, ve, te, &fe)));
  } else if (name == "forward_dynamics_crba") {
    m.require_forward_dynamics();
    set({"q", "v", "tau"}, {q, v, tau}, "a", column(forward_dynamics_crba(m, data, qe, ve, te)));
  } else if (name == "mass_matrix") {
    set({"q"}, {q}, "M", matrix(crba(m, data, qe), m.nv, m.nv));
  } else if (name == "coriolis") {
    set({"q", "v"}, {q, v}, "c", column(coriolis(m, data, qe, ve)));
  } else if (name == "gravity") {
    // Composite moments are smaller with joint offsets, RNEA(q, 0, 0) without (the snake):
    // keep the smaller expression.
    const SX composite = column(gravity(m, data, qe));
    const std::vector<SX> zero(m.nv, SX(0.0));
    const SX by_rnea = column(rnea(m, data, qe, zero, zero));
    auto size = [&](const SX& g) {  // of what will be built: g, or its Jacobian
      return casadi::Function("g", {q}, {for_derivatives ? SX::jacobian(g, q) : g}).n_nodes();
    };
    const bool smaller = size(by_rnea) < size(composite);
    set({"q"}, {q}, "g", smaller ? by_rnea : composite);
  } else if (name == "coriolis_matrix") {
    set({"q", "v"}, {q, v}, "C", matrix(coriolis_matrix(m, data, qe, ve), m.nv, m.nv));
  } else if (name == "kinetic_energy") {
    set({"q", "v"}, {q, v}, "T", kinetic_energy(m, data, qe, ve));
  } else if (name == "potential_energy") {
    set({"q"}, {q}, "U", potential_energy(m, data, qe));
  } else if (name == "center_of_mass") {
    const Vec3<SX> com = center_of_mass(m, data, qe);
    set({"q"}, {q}, "com", SX::vertcat({com[0], com[1], com[2]}));
  } else {
    for (std::size_t i = 0; i < m.frames.size(); ++i) {
      const std::string id = c_identifier(m.frames[i].name);
      if (name == "pose_" + id) {
        forward_kinematics(m, data, qe);
        set({"q"}, {q}, "T", homogeneous(frame_pose(m, data, int(i))));
        return e;
      }
      for (auto axes : {JacobianFrame::world, JacobianFrame::local}) {
        if (name == (axes == JacobianFrame::world ? "jacobian_" : "jacobian_local_") + id) {
          set({"q"}, {q}, "J", matrix(frame_jacobian(m, data, qe, int(i), axes), 6, m.nv));
          return e;
        }
      }
    }
    throw std::invalid_argument("unknown function '" + name + "'");
  }
  return e;
}

// d<out>_d<in> for every input: dense Jacobians of the vectorised output.
SymbolicDynamics::Expressions SymbolicDynamics::derivatives(const std::string& name) const {
  const Expressions base = build(name, true);
  Expressions d;
  d.in_names = base.in_names, d.in = base.in;
  const SX out = SX::vec(base.out.at(0));
  const bool inverse_dynamics = name == "inverse_dynamics" || name == "inverse_dynamics_fext";
  for (std::size_t i = 0; i < base.in.size(); ++i) {
    d.out_names.push_back("d" + base.out_names[0] + "_d" + base.in_names[i]);
    if (inverse_dynamics && base.in_names[i] == "a") {
      // dtau/da = M: CRBA builds it in about half the nodes of differentiating RNEA
      Data<SX> data(model_);
      d.out.push_back(matrix(crba(model_, data, elements(base.in[0])), model_.nv, model_.nv));
    } else {
      d.out.push_back(SX::densify(SX::jacobian(out, SX::vec(base.in[i]))));
    }
  }
  return d;
}

// Forward-dynamics derivatives from those of inverse dynamics (Carpentier & Mansard 2018):
// da/dx = -M^-1 dID/dx at a = FD(q, v, tau), da/dtau = M^-1, with M^-1 applied through the
// tree-sparse L^T D L factorisation (never a symbolic inverse).
SymbolicDynamics::Expressions SymbolicDynamics::forward_dynamics_derivatives_by_id(const std::string& name) const {
  const Model& m = model_;
  const bool fext = name == "forward_dynamics_fext";
  const Expressions fd = build(name);
  const SX& q = fd.in[0];
  const SX& v = fd.in[1];
  const SX a = SX::sym("a", m.nv);
  Data<SX> data(m);
  const std::vector<SX> qe = elements(q), ve = elements(v), ae = elements(a);
  std::vector<SX> fe;
  if (fext) fe = elements(fd.in[3]);
  const SX id = column(rnea(m, data, qe, ve, ae, fext ? &fe : nullptr));
  crba(m, data, qe);
  ltdl_factor(m, data);
  auto solve = [&](const SX& B, double sign) {  // sign * M^-1 B, column by column
    std::vector<SX> columns;
    for (casadi_int c = 0; c < B.size2(); ++c) {
      std::vector<SX> x(m.nv);
      for (int r = 0; r < m.nv; ++r) x[r] = sign * B(r, c);
      ltdl_solve(m, data, x.data());
      columns.push_back(column(x));
    }
    return SX::horzcat(columns);
  };
  Expressions d;
  d.in_names = fd.in_names, d.in = fd.in;
  for (std::size_t i = 0; i < fd.in.size(); ++i) {
    d.out_names.push_back("da_d" + fd.in_names[i]);
    if (fd.in_names[i] == "tau") {
      d.out.push_back(solve(SX::eye(m.nv), 1.0));
    } else {
      const SX dID = SX::densify(SX::jacobian(id, SX::vec(fd.in[i])));
      d.out.push_back(SX::substitute(solve(dID, -1.0), a, fd.out[0]));
    }
  }
  return d;
}

casadi::Function SymbolicDynamics::function(const std::string& name, const std::string& prefix) const {
  const bool is_derivative = ends_with(name, kDerivatives);
  const std::string base = is_derivative ? name.substr(0, name.size() - kDerivatives.size()) : name;
  auto make = [&](const Expressions& e) {
    const std::vector<SX> out = options_.cse ? SX::cse(e.out) : e.out;
    return casadi::Function(prefix + name, e.in, out, e.in_names, e.out_names);
  };
  if (!is_derivative) return make(build(base));
  casadi::Function by_ad = make(derivatives(base));
  if (base == "forward_dynamics" || base == "forward_dynamics_fext") {
    // keep the smaller of differentiating through ABA and the inverse-dynamics relation
    casadi::Function by_id = make(forward_dynamics_derivatives_by_id(base));
    if (by_id.n_nodes() < by_ad.n_nodes()) return by_id;
  }
  return by_ad;
}

}  // namespace casadyn
