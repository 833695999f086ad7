#include "robot.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <utility>

#include "casadyn/codegen/manifest.hpp"
#include "casadyn/symbolic/dynamics.hpp"
#include "ranges.hpp"

namespace casadyn::python {

namespace {

ModelOptions model_options(const RobotOptions& options) {
  ModelOptions out;
  out.floating_base = options.floating_base;
  if (options.gravity) {
    const std::array<double, 3>& g = *options.gravity;
    out.gravity = Vec3<double>{g[0], g[1], g[2]};
  }
  if (options.lock_joints.size() != options.lock_values.size())
    throw std::invalid_argument("RobotOptions: lock_joints and lock_values differ in length");
  out.mimic = options.mimic;
  for (std::size_t i = 0; i < options.lock_joints.size(); ++i)
    out.lock.push_back({options.lock_joints[i], options.lock_values[i]});
  return out;
}

std::string shape_text(long rows, long cols) {
  return "(" + std::to_string(rows) + ", " + std::to_string(cols) + ")";
}

// A file that holds text while it lives (generate reads the URDF it hashes from a file).
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::string& text) {
    namespace fs = std::filesystem;
    std::random_device seed;
    for (int attempt = 0; attempt < 100 && path_.empty(); ++attempt) {
      const fs::path candidate =
          fs::temp_directory_path() / ("casadyn-" + std::to_string(seed()) + ".urdf");
      std::FILE* file = std::fopen(candidate.c_str(), "wx");  // fails where it exists
      if (file == nullptr) continue;
      const bool ok = std::fwrite(text.data(), 1, text.size(), file) == text.size();
      if (std::fclose(file) == 0 && ok) path_ = candidate.string();
      else fs::remove(candidate);
    }
    if (path_.empty()) throw std::runtime_error("cannot write a temporary file for the URDF text");
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace

Robot::Robot(Model model, std::string xml)
    : model_(std::move(model)), names_(model_), xml_(std::move(xml)) {}

std::unique_ptr<Robot> Robot::from_file(const std::string& path, const RobotOptions& options) {
  return std::unique_ptr<Robot>(new Robot(Model::from_file(path, model_options(options)), ""));
}

std::unique_ptr<Robot> Robot::from_string(const std::string& xml, const RobotOptions& options) {
  const ModelOptions m = model_options(options);
  // MJCF text: its includes and meshes relative to the current directory
  Model model = mjcf::is_mjcf_text(xml)
                    ? Model::from_mjcf(mjcf::read_string(xml, mjcf::ReadOptions{m.strict}), m)
                    : Model::from_urdf(urdf::read_string(xml, urdf::ReadOptions{m.strict}), m);
  return std::unique_ptr<Robot>(new Robot(std::move(model), xml));
}

std::string Robot::manifest_json() const { return model_manifest(model_).dump(); }

std::string Robot::catalogue_json() const { return catalogue_manifest(model_).dump(); }

std::pair<FunctionName, FunctionOptions> Robot::checked(const std::string& name,
                                                        const CallOptions& options) const {
  const FunctionName f = names_.parse(name);
  // the library's parser of the options, as generate's and the CLI's
  FunctionOptions function_options = options.resolve(model_);
  try {
    check_options(f, function_options);
  } catch (const std::invalid_argument& e) {
    throw FunctionNameError(e.what());
  }
  return {f, std::move(function_options)};
}

namespace {
SymbolicOptions symbolic_options(const FunctionOptions& function_options) {
  SymbolicOptions out;
  out.functions = function_options;
  return out;
}
}  // namespace

FunctionInfo Robot::describe(const std::string& name, const CallOptions& options) const {
  const auto [f, function_options] = checked(name, options);
  FunctionInfo info;
  info.plain = names_.plain(f);
  info.spelled = names_.spelled(f);
  info.inputs = inputs(model_, f, function_options);
  info.outputs = outputs(model_, f, function_options);
  info.per_frame = f.spec().per_frame;
  info.derivative = f.derivative != DerivativeForm::none;
  info.analytical = !info.derivative || (has_analytical_derivatives(model_, f) &&
                                         !function_options.parameters.friction);
  const bool pi = function_options.takes_pi(f.kind);
  const bool gravity = function_options.takes_gravity_vector(f.kind);
  if (pi || gravity) {
    // pi, gravity_vector the last inputs; the double path takes neither: CasADi's virtual
    // machine
    info.analytical = false;
    if (!info.derivative) {
      if (pi)
        info.inputs.push_back(
            {"pi", parameter_count(model_, function_options.parameters), 1, Argument::vector});
      if (gravity) info.inputs.push_back({"gravity_vector", 3, 1, Argument::vector});
    } else {
      // the outputs d<out>_dpi are the symbolic function's: read its arguments
      if (f.spec().needs_forward_dynamics) model_.require_forward_dynamics();
      const casadi::Function g =
          SymbolicDynamics(model_, symbolic_options(function_options)).function(f);
      auto arguments = [](const std::vector<Argument>& catalogue,
                          const std::vector<std::string>& names, auto sparsity) {
        std::vector<Argument> out;
        for (std::size_t k = 0; k < names.size(); ++k) {
          auto same = [&](const Argument& a) { return a.name == names[k]; };
          const auto it = std::find_if(catalogue.begin(), catalogue.end(), same);
          if (it != catalogue.end()) {
            out.push_back(*it);
          } else {
            const casadi::Sparsity sp = sparsity(casadi_int(k));
            const bool vector = names[k] == "pi" || names[k] == "gravity_vector";
            out.push_back({names[k], int(sp.size1()), int(sp.size2()),
                           vector ? Argument::vector : Argument::matrix, false});
          }
        }
        return out;
      };
      info.inputs =
          arguments(info.inputs, g.name_in(), [&](casadi_int k) { return g.sparsity_in(k); });
      info.outputs =
          arguments(info.outputs, g.name_out(), [&](casadi_int k) { return g.sparsity_out(k); });
    }
  }
  return info;
}

std::vector<std::string> Robot::function_names(bool derivatives) const {
  std::vector<FunctionName> functions = default_dynamics_functions();
  std::vector<std::string> links;
  for (const Frame& frame : model_.frames) links.push_back(frame.name);
  for (const FunctionName& f : names_.frame_functions(links)) functions.push_back(f);
  std::vector<std::string> out;
  for (const FunctionName& f : functions) {
    out.push_back(names_.plain(f));
    if (derivatives) out.push_back(names_.plain({f.kind, f.frame, DerivativeForm::tangent}));
  }
  return out;
}

std::string Robot::serialized_function(const std::string& name, const std::string& prefix,
                                       const CallOptions& options) const {
  const auto [f, function_options] = checked(name, options);
  if (f.spec().needs_forward_dynamics) model_.require_forward_dynamics();
  return SymbolicDynamics(model_, symbolic_options(function_options))
      .function(f, prefix)
      .serialize();
}

void Robot::evaluate(const std::string& name, const CallOptions& options,
                     const std::vector<Batch>& in, const std::vector<OutputBatch>& out,
                     int threads) const {
  const auto [f, function_options] = checked(name, options);
  const FunctionInfo info = describe(name, options);
  if (threads < 1)
    throw std::invalid_argument("threads must be 1 or more, not " + std::to_string(threads));
  if (f.spec().needs_forward_dynamics) model_.require_forward_dynamics();
  if (in.size() != info.inputs.size())
    throw std::invalid_argument(info.plain + " takes " + std::to_string(info.inputs.size()) +
                                " inputs, got " + std::to_string(in.size()));
  if (out.size() != info.outputs.size())
    throw std::invalid_argument(info.plain + " has " + std::to_string(info.outputs.size()) +
                                " outputs");
  const long n = in.empty() ? 1 : in[0].n;
  for (std::size_t k = 0; k < in.size(); ++k) {
    const Argument& a = info.inputs[k];
    if (in[k].rows != a.rows || in[k].cols != a.cols || in[k].n != n)
      throw std::invalid_argument("input '" + a.name + "' of " + info.plain + " has shape " +
                                  shape_text(in[k].rows, in[k].cols) + " x " +
                                  std::to_string(in[k].n) + " samples, expected " +
                                  shape_text(a.rows, a.cols) + " x " + std::to_string(n));
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    const Argument& a = info.outputs[k];
    if (out[k].rows != a.rows || out[k].cols != a.cols || out[k].n != n)
      throw std::invalid_argument("output buffer '" + a.name + "' has the wrong shape");
  }

  casadi::Function symbolic;
  if (!info.analytical)
    symbolic = SymbolicDynamics(model_, symbolic_options(function_options)).function(f);
  // samples [begin, end) with one Data workspace; the first failure stops the range
  auto run_range = [&, &f_name = f, &f_options = function_options](long begin, long end) {
    Data<double> data(model_);
    std::vector<std::vector<double>> sample(in.size()), values;
    std::vector<casadi::DM> args(in.size());
    for (long s = begin; s < end; ++s) {
      // C order (numpy) to the catalogue's column-major, and back
      for (std::size_t k = 0; k < in.size(); ++k) {
        const long rows = in[k].rows, cols = in[k].cols;
        const double* x = in[k].data + s * rows * cols;
        sample[k].resize(std::size_t(rows * cols));
        for (long i = 0; i < rows; ++i)
          for (long j = 0; j < cols; ++j) sample[k][std::size_t(i + rows * j)] = x[i * cols + j];
      }
      try {
        if (!info.analytical) {
          for (std::size_t k = 0; k < in.size(); ++k)
            args[k] = casadi::DM::reshape(casadi::DM(sample[k]), in[k].rows, in[k].cols);
          values.clear();
          for (const casadi::DM& y : symbolic(args))
            values.push_back(casadi::DM::densify(y).nonzeros());
        } else if (info.derivative) {
          evaluate_derivatives(model_, data, f_name, sample, values);
        } else {
          casadyn::evaluate(model_, data, f_name, sample, values, f_options);
        }
      } catch (const NumericError& e) {
        throw NumericError(n == 1 ? std::string(e.what())
                                  : "sample " + std::to_string(s) + ": " + e.what());
      }
      for (std::size_t k = 0; k < out.size(); ++k) {
        const long rows = out[k].rows, cols = out[k].cols;
        double* y = out[k].data + s * rows * cols;
        for (long i = 0; i < rows; ++i)
          for (long j = 0; j < cols; ++j) y[i * cols + j] = values[k][std::size_t(i + rows * j)];
      }
    }
  };
  // CasADi's virtual machine runs in the caller's thread (which holds the GIL); the analytical
  // double path in `threads` threads, each its own Data, on contiguous ranges of samples
  const long workers = info.analytical ? std::max(1L, std::min<long>(threads, n)) : 1;
  if (workers == 1) {
    run_range(0, n);
    return;
  }
  if (const std::exception_ptr e =
          run_ranges(n, workers, [&](long, long begin, long end) { run_range(begin, end); }))
    std::rethrow_exception(e);
}

GenerateResult Robot::generate(GenerateOptions options) const {
  if (xml_.empty()) {
    if (options.urdf_path.empty()) options.urdf_path = model_.urdf_file;
    return casadyn::generate(model_, options);
  }
  const TemporaryFile file(xml_);
  Model model = model_;
  model.urdf_file = file.path();
  options.urdf_path = "<string>";
  return casadyn::generate(model, options);
}

}  // namespace casadyn::python
