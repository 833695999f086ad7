#include "casadyn/symbolic/dynamics.hpp"

#include <algorithm>
#include <stdexcept>

#include "casadyn/algorithms/frame_kinematics.hxx"
#include "casadyn/algorithms/identification.hxx"
#include "casadyn/algorithms/inertial_parameters.hxx"
#include "casadyn/model/jcalc.hxx"
#include "casadyn/symbolic/casadi_scalar.hpp"

namespace casadyn {

using casadi::SX;

namespace {

std::vector<SX> elements(const SX& x) {
  std::vector<SX> e(std::size_t(x.numel()));
  for (casadi_int i = 0; i < x.numel(); ++i) e[std::size_t(i)] = x(i);
  return e;
}

SX matrix(const std::vector<SX>& column_major, casadi_int rows, casadi_int cols) {
  return SX::reshape(SX::vertcat(column_major), rows, cols);
}

}  // namespace

struct SymbolicDynamics::Expressions {
  std::vector<std::string> in_names, out_names;
  std::vector<SX> in, out;
  std::vector<SX> base_out;  // of a derivative: the function's own outputs
};

SymbolicDynamics::SymbolicDynamics(Model model, SymbolicOptions options)
    : model_(std::move(model)), names_(model_), options_(options) {}

SymbolicDynamics::Expressions SymbolicDynamics::build(const FunctionName& f,
                                                      bool for_derivatives) const {
  const Model& m = model_;
  Expressions e;
  const std::vector<std::vector<SX>> in = add_inputs(m, f, options_.functions, e);
  Data<SX> data(m);
  add_parameters(f, e, data);
  std::vector<std::vector<SX>> out;
  evaluate(m, data, f.base(), in, out, options_.functions);
  if (f.kind == FunctionKind::gravity) {
    // Composite moments are smaller with joint offsets, RNEA(q, 0, 0) without (the snake):
    // keep the smaller expression (of what will be built: g, or its Jacobian).
    const std::vector<SX> zero(std::size_t(m.nv), SX(0.0));
    std::vector<std::vector<SX>> by_rnea;
    evaluate(m, data, {FunctionKind::inverse_dynamics}, {in[0], zero, zero}, by_rnea);
    const SX& q = e.in[0];
    auto size = [&](const std::vector<SX>& g) {
      const SX x = SX::vertcat(g);
      return casadi::Function("g", e.in, {for_derivatives ? SX::jacobian(x, q) : x}).n_nodes();
    };
    if (size(by_rnea[0]) < size(out[0])) out[0] = by_rnea[0];
  }
  add_outputs(outputs(m, f.base(), options_.functions), out, e);
  return e;
}

// d<out>_d<in> for every input: dense Jacobians of the vectorised output, q raw.
SymbolicDynamics::Expressions SymbolicDynamics::derivatives(const FunctionName& f) const {
  const Expressions base = build(f, true);
  Expressions d;
  d.in_names = base.in_names, d.in = base.in, d.base_out = base.out;
  const bool inverse_dynamics =
      f.kind == FunctionKind::inverse_dynamics || f.kind == FunctionKind::inverse_dynamics_fext;
  for (std::size_t o = 0; o < base.out.size(); ++o) {  // outputs outer, inputs inner
    const SX out = SX::vec(base.out[o]);
    for (std::size_t i = 0; i < base.in.size(); ++i) {
      d.out_names.push_back("d" + base.out_names[o] + "_d" + base.in_names[i]);
      if (inverse_dynamics && base.in_names[i] == "a" && !model_.mimic) {
        // dtau/da = M: CRBA builds it in about half the nodes of differentiating RNEA
        Data<SX> data(model_);
        add_parameters(f, d, data);
        d.out.push_back(matrix(crba(model_, data, elements(base.in[0])), model_.nv, model_.nv));
      } else {
        d.out.push_back(SX::densify(SX::jacobian(out, SX::vec(base.in[i]))));
      }
    }
  }
  return d;
}

// Forward-dynamics derivatives from those of inverse dynamics (Carpentier & Mansard 2018):
// da/dx = -M^-1 dID/dx at a = FD(q, v, tau), da/dtau = M^-1, with M^-1 applied through the
// tree-sparse L^T D L factorisation (never a symbolic inverse).
SymbolicDynamics::Expressions SymbolicDynamics::forward_dynamics_derivatives_by_id(
    const FunctionName& f) const {
  const Model& m = model_;
  const bool fext = f.kind == FunctionKind::forward_dynamics_fext;
  const Expressions fd = build(f);
  const SX& q = fd.in[0];
  const SX& v = fd.in[1];
  const SX a = SX::sym("a", m.nv);
  Data<SX> data(m);
  Expressions d;
  d.in_names = fd.in_names, d.in = fd.in;
  add_parameters(f, d, data);
  const std::vector<SX> qe = elements(q), ve = elements(v), ae = elements(a);
  std::vector<SX> fe;
  if (fext) fe = elements(fd.in[3]);
  const SX id = SX::vertcat(
      rnea(m, data, qe, ve, ae, fext ? body_wrenches_of_public_wrenches(m, data, fe) : nullptr));
  crba(m, data, qe);
  ltdl_factor(m, data);
  auto solve = [&](const SX& B, double sign) {  // sign * M^-1 B, column by column
    std::vector<SX> columns;
    for (casadi_int c = 0; c < B.size2(); ++c) {
      std::vector<SX> x(std::size_t(m.nv));
      for (int r = 0; r < m.nv; ++r) x[std::size_t(r)] = sign * B(r, c);
      ltdl_solve(m, data, x.data());
      columns.push_back(SX::vertcat(x));
    }
    return SX::horzcat(columns);
  };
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

// The symbols of f's inputs, into e as matrices and returned entry by entry (column-major).
std::vector<std::vector<SX>> SymbolicDynamics::add_inputs(const Model& m, const FunctionName& f,
                                                          const FunctionOptions& options,
                                                          Expressions& e) {
  std::vector<std::vector<SX>> in;
  for (const Argument& arg : inputs(m, f, options)) {
    e.in_names.push_back(arg.name);
    e.in.push_back(SX::sym(arg.name, arg.rows, arg.cols));
    in.push_back(elements(e.in.back()));
  }
  return in;
}

// The outputs' entries (column-major) into e as matrices of their shapes.
void SymbolicDynamics::add_outputs(const std::vector<Argument>& outs,
                                   const std::vector<std::vector<SX>>& out, Expressions& e) {
  for (std::size_t k = 0; k < outs.size(); ++k) {
    e.out_names.push_back(outs[k].name);
    e.out.push_back(matrix(out[k], outs[k].rows, outs[k].cols));
  }
}

void SymbolicDynamics::add_parameters(const FunctionName& f, Expressions& e, Data<SX>& data) const {
  auto input = [&e](const std::string& name, casadi_int n) {  // added on the first call only
    const auto at = std::find(e.in_names.begin(), e.in_names.end(), name);
    if (at != e.in_names.end()) return elements(e.in[std::size_t(at - e.in_names.begin())]);
    e.in_names.push_back(name);
    e.in.push_back(SX::sym(name, n));
    return elements(e.in.back());
  };
  const FunctionOptions& options = options_.functions;
  const ParameterOptions& parameters = options.parameters;
  if (options.takes_pi(f.kind)) {
    const std::vector<SX> pi = input("pi", parameter_count(model_, parameters));
    set_identified_parameters(model_, data, parameters, pi.data());
  }
  if (options.takes_gravity_vector(f.kind)) {
    const std::vector<SX> g = input("gravity_vector", 3);
    data.a_gravity.lin = Vec3<SX>(-g[0], -g[1], -g[2]);
  }
}

bool SymbolicDynamics::has_extra_inputs(const FunctionName& f) const {
  return options_.functions.adds_inputs(f.kind);
}

SymbolicDynamics::Expressions SymbolicDynamics::analytical_derivatives(
    const FunctionName& f) const {
  const Model& m = model_;
  Expressions d;
  const std::vector<std::vector<SX>> in = add_inputs(m, f, options_.functions, d);
  Data<SX> data(m);
  std::vector<std::vector<SX>> out;
  evaluate_derivatives(m, data, f, in, out);
  add_outputs(outputs(m, f, options_.functions), out, d);
  return d;
}

// Forward-dynamics derivatives with M^-1 applied by one solve kernel, called once per column
// (docs/catalogue.md "Symbolic choices"): an SX function of the inputs gives M's L^T D L factor
// (its entries on the tree's paths) and the columns B = dID/dx at a = FD; an SX kernel
// x = M^-1 b of the factor and one column (one kernel per pattern of the columns' rows), called
// for each column of [-B_q, -B_v, I, -B_f]; each output stores the kernels' structural
// nonzeros (a superset of the written-out form's, which folds more cancellations to 0).
casadi::Function SymbolicDynamics::forward_dynamics_derivatives_by_kernel(
    const FunctionName& f, const std::string& name) const {
  using casadi::MX;
  const Model& m = model_;
  const int nv = m.nv;
  Expressions parts;
  const std::vector<std::vector<SX>> in = add_inputs(m, f, options_.functions, parts);
  Data<SX> data(m);
  std::vector<Vector<SX>> columns;
  forward_dynamics_derivative_columns(m, data, f, in, columns);
  // the factor's entries that ltdl_solve reads, D and L on the tree's paths: (row, column)
  std::vector<std::pair<int, int>> entries;
  for (int k = 0; k < nv; ++k) {
    entries.emplace_back(k, k);
    for (int i = data.parent_dof[k]; i >= 0; i = data.parent_dof[i]) entries.emplace_back(k, i);
  }
  std::vector<SX> factor;
  for (const auto& [r, c] : entries) factor.push_back(data.ltdl[std::size_t(c) * nv + r]);
  std::vector<SX> core_out{SX::vertcat(factor)};
  for (const Vector<SX>& column : columns)
    core_out.push_back(SX::sparsify(-matrix(column, nv, casadi_int(column.size()) / nv)));
  if (options_.cse) core_out = SX::cse(core_out);
  const casadi::Function core(name + "_columns", parts.in, core_out);
  std::vector<MX> mx_in;
  for (std::size_t k = 0; k < parts.in.size(); ++k)
    mx_in.push_back(MX::sym(parts.in_names[k], parts.in[k].sparsity()));
  const std::vector<MX> r = core(mx_in);
  // the columns: -dID/dq, -dID/dv, I (da_dtau = M^-1), -dID/df_ext; each column's rows
  std::vector<casadi::Sparsity> blocks{core.sparsity_out(1), core.sparsity_out(2),
                                       casadi::Sparsity::diag(nv)};  // r[1], r[2], -, r[3]
  if (core.n_out() > 3) blocks.push_back(core.sparsity_out(3));
  auto rows = [](const casadi::Sparsity& sp, casadi_int c) {
    return std::vector<casadi_int>(sp.row() + sp.colind()[c], sp.row() + sp.colind()[c + 1]);
  };
  // One kernel per pattern of rows among the columns of dID/dq and dID/dv (on a tree: those of
  // a limb's dofs have the base's and that limb's rows), each reading only those rows; every other
  // column (e_k for M^-1, dID/df_ext's) calls the smallest kernel whose pattern holds its own
  // (zeros elsewhere). Over kMaxKernels patterns: one dense kernel.
  std::vector<std::vector<casadi_int>> kernel_rows;
  for (std::size_t k = 0; k < blocks.size(); ++k)
    for (casadi_int c = 0; k < 2 && c < blocks[k].size2(); ++c) {
      const std::vector<casadi_int> p = rows(blocks[k], c);
      if (!p.empty() && std::find(kernel_rows.begin(), kernel_rows.end(), p) == kernel_rows.end())
        kernel_rows.push_back(p);
    }
  std::vector<casadi_int> all_rows(static_cast<std::size_t>(nv));
  for (int i = 0; i < nv; ++i) all_rows[std::size_t(i)] = i;
  constexpr std::size_t kMaxKernels = 16;
  if (kernel_rows.size() > kMaxKernels) kernel_rows.clear();
  if (std::find(kernel_rows.begin(), kernel_rows.end(), all_rows) == kernel_rows.end())
    kernel_rows.push_back(all_rows);  // for the columns no pattern holds
  std::vector<casadi::Function> kernels;
  const SX l = SX::sym("ltdl", casadi_int(entries.size()));
  Data<SX> kernel_data(m);
  kernel_data.ltdl.assign(std::size_t(nv) * nv, SX(0.0));
  for (std::size_t e = 0; e < entries.size(); ++e)
    kernel_data.ltdl[std::size_t(entries[e].second) * nv + entries[e].first] = l(casadi_int(e));
  for (const std::vector<casadi_int>& k : kernel_rows) {
    const SX b = SX::sym("b", casadi::Sparsity(nv, 1, {0, casadi_int(k.size())}, k));
    std::vector<SX> x(std::size_t(nv), SX(0.0));
    for (std::size_t j = 0; j < k.size(); ++j) x[std::size_t(k[j])] = b.nz(casadi_int(j));
    ltdl_solve(m, kernel_data, x.data());
    const std::string suffix = kernels.empty() ? "" : "_" + std::to_string(kernels.size() + 1);
    kernels.emplace_back(name + "_solve" + suffix, std::vector<SX>{l, b},
                         std::vector<SX>{SX::sparsify(SX::vertcat(x))});
  }
  // the wrapper: a call of a kernel per column
  const std::vector<Argument> outs = outputs(m, f, options_.functions);
  std::vector<MX> out;
  std::vector<std::string> out_names;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    std::vector<MX> x;
    for (casadi_int c = 0; c < blocks[k].size2(); ++c) {
      const std::vector<casadi_int> p = rows(blocks[k], c);
      if (p.empty()) {
        x.push_back(MX(nv, 1));
        continue;
      }
      std::size_t best = kernels.size();
      for (std::size_t i = 0; i < kernels.size(); ++i)
        if (std::includes(kernel_rows[i].begin(), kernel_rows[i].end(), p.begin(), p.end()) &&
            (best == kernels.size() || kernel_rows[i].size() < kernel_rows[best].size()))
          best = i;
      const MX column = k == 2 ? MX(casadi::DM(casadi::Sparsity(nv, 1, {0, 1}, {c}), 1.0))
                               : r.at(k < 2 ? k + 1 : k)(casadi::Slice(), casadi::Slice(c, c + 1));
      x.push_back(kernels.at(best)(std::vector<MX>{r[0], column})[0]);
    }
    const MX block = MX::horzcat(x);
    out.push_back(options_.dense ? MX::densify(block) : block);
    out_names.push_back(outs.at(k).name);
  }
  return casadi::Function(name, mx_in, out, parts.in_names, out_names);
}

bool solves_by_kernel(const Model& model, const FunctionName& f, double above) {
  using K = FunctionKind;
  if (f.kind != K::forward_dynamics && f.kind != K::forward_dynamics_fext &&
      f.kind != K::forward_dynamics_crba)
    return false;
  if (!has_analytical_derivatives(model, f)) return false;
  double entries = 0;  // of the L^T D L factor: each dof's ancestors and itself
  std::vector<double> depth(model.bodies.size());
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    const double above = b.parent >= 0 ? depth[std::size_t(b.parent)] : 0.0;
    for (int k = 0; k < b.joint.nv; ++k) entries += above + k + 1;
    depth[i] = above + b.joint.nv;
  }
  const double columns =
      3.0 * model.nv + (f.kind == K::forward_dynamics_fext ? 6.0 * model.nb() : 0);
  return 4 * entries * columns > above;
}

// The smallest of the ways to build the derivative f, and its method.

std::pair<casadi::Function, std::string> SymbolicDynamics::derivative_function(
    const FunctionName& f, const std::string& name) const {
  auto make = [&](Expressions e, bool tangent) {
    if (tangent) to_tangent(f, e);
    return make_function(f, name, e);
  };
  const bool tangent = f.derivative == DerivativeForm::tangent;
  casadi::Function best;
  std::string method;
  // the analytical algorithms know neither symbolic pi or gravity nor joint friction
  const bool friction = options_.functions.parameters.friction;
  if (options_.derivatives == DerivativesMethod::analytical &&
      has_analytical_derivatives(model_, f) && !has_extra_inputs(f) &&
      !friction) {  // tangent already (or raw = tangent)
    if (solves_by_kernel(model_, f,
                         options_.solve_kernel_above))  // AD is larger still there (derivatives.md)
      return {forward_dynamics_derivatives_by_kernel(f, name), "analytical"};
    best = make(analytical_derivatives(f), false), method = "analytical";
    // AD is tried too where that is cheap: on small functions it is sometimes smaller (UR5's
    // gravity: 170 nodes against 409), on large ones never in the robots measured
    if (best.n_nodes() > kTryAdBelow) return {best, method};
  }
  auto keep = [&](const casadi::Function& g, const char* how) {
    if (best.is_null() || g.n_nodes() < best.n_nodes()) best = g, method = how;
  };
  keep(make(derivatives(f), tangent), "ad");
  if ((f.kind == FunctionKind::forward_dynamics || f.kind == FunctionKind::forward_dynamics_fext) &&
      !friction && !model_.mimic) {
    // differentiating through ABA, or the inverse-dynamics relation
    keep(make(forward_dynamics_derivatives_by_id(f), tangent), "ad");
  }
  return {best, method};
}

// A configuration input's columns times Q = d (q (+) dv) / d dv at 0 (nq x nv), a configuration
// output's rows by P, the tangent variation of a raw one at the output (nv x nq); both block
// diagonal by joint (model/jcalc.hxx).
void SymbolicDynamics::to_tangent(const FunctionName& f, Expressions& d) const {
  const Model& m = model_;
  if (m.additive()) return;  // the raw entries are the tangent ones
  auto blocks = [&](const SX& q, bool inverse) {
    const std::vector<SX> qe = elements(q);
    SX B = inverse ? SX(m.nv, m.nq) : SX(m.nq, m.nv);
    for (const Body& body : m.bodies) {
      const JointModel& joint = body.joint;
      if (joint.nv == 0) continue;  // a mimic joint of --mimic: no coordinates of its own
      std::vector<SX> block(std::size_t(joint.nq * joint.nv));
      if (inverse) tangent_map_inverse(joint, qe, block.data());
      else tangent_map(joint, qe, block.data());
      const casadi::Slice rows(joint.idx_q, joint.idx_q + joint.nq);
      const casadi::Slice cols(joint.idx_v, joint.idx_v + joint.nv);
      if (inverse) B(cols, rows) = matrix(block, joint.nv, joint.nq);
      else B(rows, cols) = matrix(block, joint.nq, joint.nv);
    }
    return B;
  };
  std::vector<Argument> ins = inputs(m, f.base(), options_.functions);
  const std::vector<Argument> outs = outputs(m, f.base(), options_.functions);
  for (std::size_t i = ins.size(); i < d.in.size(); ++i)  // pi, gravity_vector
    ins.push_back({d.in_names[i], int(d.in[i].size1()), 1});
  for (std::size_t k = 0; k < d.out.size(); ++k) {  // outputs outer, inputs inner
    const std::size_t o = k / ins.size(), i = k % ins.size();
    if (ins[i].configuration) d.out[k] = SX::mtimes(d.out[k], blocks(d.in[i], false));
    if (outs[o].configuration) d.out[k] = SX::mtimes(blocks(d.base_out.at(o), true), d.out[k]);
    d.out[k] = SX::densify(d.out[k]);
  }
}

// The raw-q form of tangent columns J_t (rows x nv) of an output y: J_t d integrate/d dv at 0
// inverted joint by joint, J_raw = J_t T^-1 on the joints whose q and v have the same size
// (tangent_map_inverse: exact for revolute, prismatic and planar joints) and on a floating
// joint's position (R(quat)^-1: R of a non-unit quaternion is not orthogonal); the columns of a
// floating joint's quaternion by CasADi's forward mode through y, four directions, exact at any
// quaternion (the analytical ones give only the three tangent directions, and those at unit
// quaternions).
casadi::MX SymbolicDynamics::raw_columns(const casadi::MX& tangent, const casadi::MX& y,
                                         const casadi::MX& q) const {
  const Model& m = model_;
  const SX qs = SX::sym("q", m.nq);
  const std::vector<SX> qe = elements(qs);
  SX inverse(m.nv, m.nq);
  std::vector<casadi_int>
      quaternion;  // the q entries of floating and spherical joints' quaternions
  for (const Body& body : m.bodies) {
    const JointModel& joint = body.joint;
    if (joint.nv == 0) continue;  // a mimic joint of --mimic
    const casadi::Slice rows(joint.idx_v, joint.idx_v + joint.nv);
    if (joint.kind == JointKind::floating) {
      const Mat3<SX> R = detail::rotation_of_quaternion(
          qe[std::size_t(joint.idx_q + 3)], qe[std::size_t(joint.idx_q + 4)],
          qe[std::size_t(joint.idx_q + 5)], qe[std::size_t(joint.idx_q + 6)]);
      SX r(3, 3);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r(i, j) = R(i, j);
      inverse(casadi::Slice(joint.idx_v, joint.idx_v + 3),
              casadi::Slice(joint.idx_q, joint.idx_q + 3)) = SX::inv_minor(r);
      for (int k = 3; k < 7; ++k) quaternion.push_back(joint.idx_q + k);
      continue;
    }
    if (joint.kind == JointKind::spherical) {  // its quaternion as a floating joint's
      for (int k = 0; k < 4; ++k) quaternion.push_back(joint.idx_q + k);
      continue;
    }
    std::vector<SX> block(std::size_t(joint.nq * joint.nv));
    tangent_map_inverse(joint, qe, block.data());
    inverse(rows, casadi::Slice(joint.idx_q, joint.idx_q + joint.nq)) =
        matrix(block, joint.nv, joint.nq);
  }
  const casadi::Function to_raw("to_raw", {qs}, {SX::sparsify(inverse)});
  using casadi::MX;
  MX raw = MX::mtimes(tangent, to_raw(std::vector<MX>{q})[0]);
  if (!quaternion.empty()) {
    // seeds e_k for each quaternion entry k; the forward derivatives are those columns
    const casadi_int n = casadi_int(quaternion.size());
    std::vector<casadi_int> column(std::size_t(n + 1));
    for (casadi_int c = 0; c <= n; ++c) column[std::size_t(c)] = c;
    const casadi::DM seeds(casadi::Sparsity(m.nq, n, column, quaternion), 1.0);
    const MX columns = MX::jtimes(y, q, MX(seeds));
    raw += MX::mtimes(columns, MX(casadi::DM(seeds.T())));
  }
  return raw;
}

casadi::Function SymbolicDynamics::function(const std::string& name,
                                            const std::string& prefix) const {
  return function(names_.parse(name), prefix);
}

casadi::Function SymbolicDynamics::function(const FunctionName& f,
                                            const std::string& prefix) const {
  return function_as(f, prefix + names_.plain(f));
}

casadi::Function SymbolicDynamics::function_as(const FunctionName& f,
                                               const std::string& name) const {
  if (f.derivative == DerivativeForm::none) return make_function(f, name, build(f));
  return derivative_function(f, name).first;
}

// The outputs as stored (docs/catalogue.md "Sparsity"): a matrix output (Argument::matrix, which
// every derivative output is) keeps only its structural nonzeros, dropping every entry that is
// the constant 0 (CasADi's SX folds 0 * x, x - x and the like into it, so that is zero for
// every input); vectors and scalars, and every output with SymbolicOptions::dense, are dense.
// An entry that is zero only at some inputs stays.
casadi::Function SymbolicDynamics::make_function(const FunctionName& f, const std::string& name,
                                                 const Expressions& e) const {
  // every derivative output is a matrix (with symbolic parameters there are more of them than
  // the catalogue's outputs: d<out>_dpi)
  const bool derivative = f.derivative != DerivativeForm::none;
  const std::vector<Argument> outs = outputs(model_, f.base(), options_.functions);
  std::vector<SX> out(e.out.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    const bool sparse = !options_.dense && (derivative || outs.at(k).shape == Argument::matrix);
    out[k] = sparse ? SX::sparsify(e.out[k]) : SX::densify(e.out[k]);
  }
  if (options_.cse) out = SX::cse(out);
  return casadi::Function(name, e.in, out, e.in_names, e.out_names);
}

}  // namespace casadyn
