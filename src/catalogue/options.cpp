#include "casadyn/catalogue/options.hpp"

#include <cmath>
#include <stdexcept>

#include "casadyn/algorithms/contact.hxx"
#include "casadyn/catalogue/catalogue.hpp"
#include "casadyn/catalogue/names.hpp"

namespace casadyn {

const std::vector<CallOption>& call_option_table() {
  using O = CallOptions;
  static const std::vector<CallOption> table = {
      {"fext_frames", "fext-frames",
       "Links of the wrenches f_frames of *_fext_frames (world axes, at the link)",
       &O::fext_frames},
      {"contacts", "contacts",
       "Contacts LINK:3d or LINK:6d of forward_dynamics_contact and impulse_dynamics",
       &O::contacts},
      {"payloads", "payload",
       "A payload on this link: 10 more inertial parameters in pi (the regressors' columns, "
       "the base parameters; zero in the model's values)",
       &O::payloads},
      {"friction_parameters", "friction-parameters",
       "Joint viscous fv, Coulomb fc (fc tanh(v / 0.01)) and armature Ia per 1-dof joint, in pi "
       "after the payloads, in the dynamics and the regressors",
       nullptr, &O::friction_parameters},
      {"symbolic_parameters", "symbolic-parameters",
       "pi (10 per body, then payloads and friction parameters) as the input pi of every "
       "function that depends on inertia",
       nullptr, &O::symbolic_parameters},
      {"symbolic_gravity", "symbolic-gravity",
       "The gravity vector as the input gravity_vector (after pi) of every function that "
       "gravity enters",
       nullptr, &O::symbolic_gravity},
  };
  return table;
}

bool FunctionOptions::takes_pi(FunctionKind kind) const {
  return symbolic_parameters && depends_on_inertia(kind);
}

bool FunctionOptions::takes_gravity_vector(FunctionKind kind) const {
  return parameters.any_gravity && depends_on_gravity(kind);
}

void check_options(const FunctionName& f, const FunctionOptions& options) {
  for (const ArgumentSpec& s : f.spec().inputs)
    if (s.cols.of == Dim::frames && options.fext_frames.empty())
      throw std::invalid_argument(std::string(f.spec().name) +
                                  " needs the frames of its wrenches (--fext-frames FRAME,...)");
  for (const ArgumentSpec& s : f.spec().outputs)
    if (s.rows.of == Dim::contact_rows && options.contacts.empty())
      throw std::invalid_argument(std::string(f.spec().name) +
                                  " needs contacts (--contacts FRAME:3d,FRAME:6d,...)");
}

namespace {

// Contacts spelled LINK:3d or LINK:6d (the link name may hold ':'; the dimension is read from
// the end). Throws FunctionNameError for an unknown link or dimension.
std::vector<Contact> parse_contacts(const Model& model, const FunctionNames& names,
                                    const std::vector<std::string>& specs) {
  std::vector<Contact> out;
  if (model.mimic && !specs.empty())
    throw FunctionNameError("--contacts is not available with --mimic");
  for (const std::string& spec : specs) {
    const std::size_t colon = spec.rfind(':');
    const std::string dim = colon == std::string::npos ? "" : spec.substr(colon + 1);
    if (dim != "3d" && dim != "6d")
      throw FunctionNameError("contact '" + spec + "': expected LINK:3d or LINK:6d");
    out.push_back({names.frame(spec.substr(0, colon)), dim == "3d" ? 3 : 6});
  }
  return out;
}

}  // namespace

FunctionOptions CallOptions::resolve(const Model& model) const {
  const FunctionNames names(model);
  FunctionOptions out;
  for (const std::string& link : fext_frames) out.fext_frames.push_back(names.frame(link));
  for (const std::string& link : payloads) out.parameters.payloads.push_back(names.frame(link));
  try {
    check_payloads(model, out.parameters.payloads);
  } catch (const ModelError& e) {
    throw FunctionNameError(e.what());
  }
  // The friction parameters are per DOF of the model's joints; under --mimic the functions are
  // composed from the full model, whose DOFs those are not (not supported).
  if (friction_parameters && model.mimic)
    throw FunctionNameError("--friction-parameters with --mimic is not supported");
  out.parameters.friction = friction_parameters;
  out.parameters.any_gravity = symbolic_gravity;
  out.symbolic_parameters = symbolic_parameters;
  out.contacts = parse_contacts(model, names, contacts);
  try {
    check_contacts(model, out.contacts);
  } catch (const std::invalid_argument& e) {
    throw FunctionNameError(e.what());
  }
  return out;
}

int FunctionOptions::contact_rows() const {
  int m = 0;
  for (const Contact& c : contacts) m += c.dim;
  return m;
}

void check_contacts(const Model& model, const std::vector<Contact>& contacts) {
  if (contacts.empty()) return;
  if (model.mimic) throw std::invalid_argument("--contacts is not available with --mimic");
  // A generic configuration (no joint at a special angle, a rotated floating base), zero
  // velocity: the rows' dependence there is structural, not a singular pose.
  std::vector<double> q(std::size_t(model.nq), 0.0), v(std::size_t(model.nv), 0.0);
  for (const Body& body : model.bodies) {
    const JointModel& j = body.joint;
    for (int k = 0; k < j.nq; ++k)
      q[std::size_t(j.idx_q + k)] = 0.3 + 0.17 * double(j.idx_q + k) / model.nq;
    const double w[4] = {0.1, -0.2, 0.3, 0.9}, n = std::sqrt(0.01 + 0.04 + 0.09 + 0.81);
    if (j.kind == JointKind::floating)
      for (int k = 0; k < 4; ++k) q[std::size_t(j.idx_q + 3 + k)] = w[k] / n;
    if (j.kind == JointKind::spherical)  // w first
      for (int k = 0; k < 4; ++k) q[std::size_t(j.idx_q + k)] = w[(k + 3) % 4] / n;
  }
  Data<double> data(model);
  detail::contact_rows(model, data, q, &v, contacts);
  crba(model, data, q);
  try {
    ltdl_factor(model, data);
  } catch (const NumericError&) {
    return;  // forward dynamics is singular: refused by require_forward_dynamics
  }
  try {
    detail::operational_space_inverse(model, data);
  } catch (const NumericError&) {
    std::string list;
    for (const Contact& c : contacts)
      list += (list.empty() ? "" : ", ") + model.frames.at(std::size_t(c.frame)).name + ":" +
              std::to_string(c.dim) + "d";
    throw std::invalid_argument(
        "the contacts " + list + " are rank-deficient for this model: their " +
        std::to_string(int(data.gamma.size())) +
        " rows of J are dependent (two 6d contacts on one body, a contact on a link fixed to the "
        "world, more rows than the joints below them can move)");
  }
}

}  // namespace casadyn
