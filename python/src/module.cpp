// casadyn._casadyn: the nanobind glue of the Python package (python/casadyn/__init__.py wraps
// it; the work is in robot.cpp). No casadi object crosses this boundary: functions leave as
// CasADi's serialisation (text), arrays as numpy arrays, model fields as JSON text.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/array.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/unique_ptr.h>
#include <nanobind/stl/vector.h>

#include <casadi/casadi.hpp>

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "batch.hpp"
#include "casadyn/symbolic/version.hpp"
#include "casadyn/version.hpp"
#include "robot.hpp"

namespace nb = nanobind;

namespace casadyn::python {
namespace {

using InArray = nb::ndarray<const double, nb::ndim<3>, nb::c_contig, nb::device::cpu>;
using OutArray = nb::ndarray<nb::numpy, double, nb::ndim<3>>;
using IntoArray = nb::ndarray<double, nb::ndim<3>, nb::device::cpu>;  // any strides

// An output buffer of `count` doubles, owned by the returned capsule. From 4 MiB on, 2 MiB
// aligned with huge pages advised: a fresh batch's outputs are otherwise faulted in 4 KiB at
// a time on their first write, which costs large outputs (the derivatives) a good part of
// their computation.
std::pair<double*, nb::capsule> allocate(std::size_t count) {
  constexpr std::size_t huge = std::size_t(2) << 20;
  const std::size_t bytes = std::max<std::size_t>(count, 1) * sizeof(double);
  void* data = nullptr;
  if (bytes < 2 * huge) {
    data = std::malloc(bytes);
  } else {
    const std::size_t rounded = (bytes + huge - 1) / huge * huge;
    data = std::aligned_alloc(huge, rounded);
    if (data != nullptr) ::madvise(data, rounded, MADV_HUGEPAGE);  // advice: may be ignored
  }
  if (data == nullptr) throw std::bad_alloc();
  return {static_cast<double*>(data), nb::capsule(data, [](void* p) noexcept { std::free(p); })};
}

// The exceptions of the package (python/casadyn/__init__.py documents them).
struct Exceptions {
  PyObject* error = nullptr;
  PyObject* urdf = nullptr;
  PyObject* model = nullptr;
  PyObject* numeric = nullptr;
  PyObject* codegen = nullptr;
  PyObject* limit = nullptr;
};
Exceptions exceptions;

PyObject* new_exception(nb::module_& m, const char* name, const char* doc, PyObject* bases) {
  const std::string qualified = std::string("casadyn.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases, nullptr);
  if (type == nullptr) throw nb::python_error();
  m.attr(name) = nb::handle(type);
  return type;
}

PyObject* bases(PyObject* a, PyObject* b) {
  PyObject* tuple = b == nullptr ? PyTuple_Pack(1, a) : PyTuple_Pack(2, a, b);
  if (tuple == nullptr) throw nb::python_error();
  return tuple;
}

void add_exceptions(nb::module_& m) {
  Exceptions& x = exceptions;
  x.error = new_exception(m, "Error", "Base class of casadyn's exceptions.", PyExc_Exception);
  x.urdf = new_exception(m, "URDFError",
                         "The URDF cannot be read or is no valid robot; the message is "
                         "'FILE:LINE: error: ...' ('<string>' for Robot.from_string).",
                         bases(x.error, PyExc_ValueError));
  x.model = new_exception(m, "ModelError",
                          "The model cannot do what was asked (forward dynamics of a "
                          "structurally singular model); the message names the joint.",
                          bases(x.error, PyExc_ValueError));
  x.numeric = new_exception(m, "NumericError",
                            "A sample makes the numeric dynamics singular (a pivot that is not "
                            "positive, a NaN in q); the message names the joint and the sample.",
                            bases(x.error, PyExc_ArithmeticError));
  x.codegen =
      new_exception(m, "CodegenError", "Generating, compiling or checking the C code failed.",
                    bases(x.error, PyExc_RuntimeError));
  x.limit = new_exception(m, "InstructionLimitError",
                          "generate() refused: the functions are over max_instructions.",
                          bases(x.codegen, nullptr));
  nb::register_exception_translator([](const std::exception_ptr& p, void*) {
    try {
      std::rethrow_exception(p);
    } catch (const urdf::ParseError& e) {
      PyErr_SetString(exceptions.urdf, e.what());
    } catch (const ModelError& e) {
      PyErr_SetString(exceptions.model, e.what());
    } catch (const NumericError& e) {
      PyErr_SetString(exceptions.numeric, e.what());
    } catch (const InstructionLimitError& e) {
      PyErr_SetString(exceptions.limit, e.what());
    } catch (const CodegenError& e) {
      PyErr_SetString(exceptions.codegen, e.what());
    }
  });
}

nb::dict argument_dict(const Argument& a) {
  static const char* shapes[] = {"scalar", "vector", "matrix"};
  nb::dict d;
  d["name"] = a.name;
  d["rows"] = a.rows;
  d["cols"] = a.cols;
  d["shape"] = shapes[a.shape];
  d["configuration"] = a.configuration;
  return d;
}

nb::dict describe(const Robot& robot, const std::string& name, const CallOptions& options) {
  const FunctionInfo info = robot.describe(name, options);
  nb::list ins, outs;
  for (const Argument& a : info.inputs) ins.append(argument_dict(a));
  for (const Argument& a : info.outputs) outs.append(argument_dict(a));
  nb::dict d;
  d["name"] = info.plain;
  d["spelling"] = info.spelled;
  d["inputs"] = ins;
  d["outputs"] = outs;
  d["per_frame"] = info.per_frame;
  d["derivative"] = info.derivative;
  d["analytical"] = info.analytical;
  return d;
}

// Inputs as (n, rows, cols) C-contiguous float64 arrays; outputs likewise, allocated here. The
// analytical functions in `threads` threads, without the GIL (Robot::evaluate).
nb::list evaluate(const Robot& robot, const std::string& name, const CallOptions& options,
                  const std::vector<InArray>& in, int threads) {
  if (threads < 1)
    throw std::invalid_argument("threads must be 1 or more, not " + std::to_string(threads));
  const FunctionInfo info = robot.describe(name, options);
  std::vector<Batch> batches;
  for (const InArray& a : in)
    batches.push_back({a.data(), long(a.shape(0)), long(a.shape(1)), long(a.shape(2))});
  const long n = batches.empty() ? 1 : batches[0].n;
  std::vector<OutputBatch> outputs;
  nb::list result;
  for (const Argument& a : info.outputs) {
    const auto [data, owner] = allocate(std::size_t(n) * std::size_t(a.rows) * std::size_t(a.cols));
    result.append(
        OutArray(data, {std::size_t(n), std::size_t(a.rows), std::size_t(a.cols)}, owner));
    outputs.push_back({data, n, a.rows, a.cols});
  }
  if (info.analytical) {
    // the library's double path touches no CasADi and no Python object
    nb::gil_scoped_release release;
    robot.evaluate(name, options, batches, outputs, threads);
  } else {
    robot.evaluate(name, options, batches, outputs, threads);
  }
  return result;
}

nb::dict generate(const Robot& robot, const std::string& out_dir,
                  const std::vector<std::string>& functions, const std::vector<std::string>& frames,
                  bool derivatives, bool derivative_symbols, long long max_second_order_nodes,
                  const std::string& derivatives_method, bool compile, const std::string& cflags,
                  bool cflags_given, const std::string& march, bool target_clones,
                  const std::string& prefix, bool cse, long long max_instructions, int jobs,
                  const CallOptions& call) {
  GenerateOptions options;
  options.call = call;
  options.out_dir = out_dir;
  options.functions = functions;
  options.frames = frames;
  options.derivatives = derivatives;
  options.derivative_symbols = derivative_symbols;
  options.max_second_order_nodes = max_second_order_nodes;
  if (derivatives_method == "analytical")
    options.derivatives_method = DerivativesMethod::analytical;
  else if (derivatives_method == "ad") options.derivatives_method = DerivativesMethod::ad;
  else
    throw std::invalid_argument("derivatives_method must be 'analytical' or 'ad', not '" +
                                derivatives_method + "'");
  options.compile = compile;
  if (cflags_given) options.policy = CompilePolicy::exactly(cflags);
  options.policy.march = march;
  if (!target_clones) options.policy.target_clones.clear();
  options.prefix = prefix;
  options.cse = cse;
  options.max_instructions = max_instructions;
  options.jobs = jobs;
  const GenerateResult r = robot.generate(options);
  nb::list names, files, left_out;
  for (const GeneratedFunction& f : r.functions) names.append(f.name);
  for (const std::string& f : r.files) files.append(f);
  for (const std::string& m : r.left_out) left_out.append(m);
  nb::dict d;
  d["cached"] = r.cached;
  d["functions"] = names;
  d["files"] = files;
  d["left_out"] = left_out;
  return d;
}

// Whether `a` is n samples of rows x cols, each row-major (C order) or column-major (CasADi's
// order); anything else is refused (std::invalid_argument).
bool column_major_layout(const IntoArray& a, long n, long rows, long cols, std::size_t o) {
  if (long(a.shape(0)) != n || long(a.shape(1)) != rows || long(a.shape(2)) != cols)
    throw std::invalid_argument("out[" + std::to_string(o) + "] has the wrong shape");
  const bool sample_step = n <= 1 || a.stride(0) == rows * cols;
  const bool row_major = (rows == 1 || a.stride(1) == cols) && (cols == 1 || a.stride(2) == 1);
  const bool column_major = (rows == 1 || a.stride(1) == 1) && (cols == 1 || a.stride(2) == rows);
  if (!sample_step || !(row_major || column_major))
    throw std::invalid_argument("out[" + std::to_string(o) +
                                "]: each sample's block must be C-ordered or column-major, "
                                "the samples one after another");
  return !row_major;
}

// A generated library's function on (n, rows, cols) C-contiguous float64 inputs: outputs
// (n, rows, cols), dense (a dense matrix output column-major in each sample: numpy strides),
// allocated here or written into `out` (returned); the loop in C++ with the GIL released
// (batch.hpp).
nb::list evaluate_batch(const std::string& library, const std::string& symbol,
                        const std::vector<InArray>& in, int threads,
                        const std::optional<std::vector<IntoArray>>& out) {
  if (threads < 1)
    throw std::invalid_argument("threads must be 1 or more, not " + std::to_string(threads));
  const BatchFunction f(library, symbol);
  std::vector<BatchArray> inputs;
  for (const InArray& a : in)
    inputs.push_back(
        {const_cast<double*>(a.data()), long(a.shape(0)), long(a.shape(1)), long(a.shape(2))});
  f.check(inputs);
  const long n = inputs.empty() ? 1 : inputs[0].n;
  if (out && out->size() != f.outputs().size())
    throw std::invalid_argument(symbol + " has " + std::to_string(f.outputs().size()) +
                                " outputs, out holds " + std::to_string(out->size()));
  std::vector<BatchArray> outputs;
  nb::list result;
  for (std::size_t o = 0; o < f.outputs().size(); ++o) {
    const auto [rows, cols] = f.outputs()[o];
    if (out) {
      const IntoArray& a = (*out)[o];
      outputs.push_back({a.data(), n, rows, cols, column_major_layout(a, n, rows, cols, o)});
      result.append(nb::cast(a));
      continue;
    }
    const auto [data, owner] = allocate(std::size_t(n) * std::size_t(rows) * std::size_t(cols));
    // a dense matrix output stays in CasADi's column-major order (strides in elements): the
    // generated code writes it in place
    const bool column_major = f.dense_output(o) && rows > 1 && cols > 1;
    const std::size_t shape[3] = {std::size_t(n), std::size_t(rows), std::size_t(cols)};
    const int64_t strides[3] = {rows * cols, column_major ? 1 : cols, column_major ? rows : 1};
    result.append(OutArray(data, 3, shape, owner, strides));
    outputs.push_back({data, n, rows, cols, column_major});
  }
  {
    nb::gil_scoped_release release;
    f.run(inputs, outputs, threads);
  }
  return result;
}

}  // namespace
}  // namespace casadyn::python

NB_MODULE(_casadyn, m) {
  using namespace casadyn::python;
  m.doc() = "casadyn's C++ core (use the casadyn package, not this module)";
  m.attr("version") = casadyn::version;
  m.attr("casadi_version") = casadyn::casadi_version();
  add_exceptions(m);

  nb::class_<RobotOptions>(m, "RobotOptions")
      .def(nb::init<>())
      .def_rw("floating_base", &RobotOptions::floating_base)
      .def_rw("gravity", &RobotOptions::gravity)
      .def_rw("lock_joints", &RobotOptions::lock_joints)
      .def_rw("lock_values", &RobotOptions::lock_values)
      .def_rw("mimic", &RobotOptions::mimic);

  // casadyn::CallOptions from a dict {name: value} of call_option_table's names, each a list
  // of str or a bool (casadyn._robot checks and normalises the keywords first)
  using casadyn::CallOption, casadyn::CallOptions, casadyn::call_option_table;
  nb::class_<CallOptions>(m, "CallOptions")
      .def("__init__", [](CallOptions* self, const nb::dict& values) {
        new (self) CallOptions();
        for (const CallOption& o : call_option_table()) {
          if (!values.contains(o.name)) continue;
          if (o.list) self->*o.list = nb::cast<std::vector<std::string>>(values[o.name]);
          else self->*o.on = nb::cast<bool>(values[o.name]);
        }
      });
  // [(name, "list" | "flag")] in call_option_table's order
  m.def("call_options", [] {
    nb::list out;
    for (const CallOption& o : call_option_table())
      out.append(nb::make_tuple(o.name, o.list ? "list" : "flag"));
    return out;
  });

  nb::class_<Robot>(m, "Robot")
      .def_static("from_file", &Robot::from_file, nb::arg("path"), nb::arg("options"))
      .def_static("from_string", &Robot::from_string, nb::arg("xml"), nb::arg("options"))
      .def_prop_ro("name", [](const Robot& r) { return r.model().name; })
      .def_prop_ro("nq", [](const Robot& r) { return r.model().nq; })
      .def_prop_ro("nv", [](const Robot& r) { return r.model().nv; })
      .def_prop_ro("nb", [](const Robot& r) { return r.model().n_public_bodies(); })
      .def_prop_ro("floating_base", [](const Robot& r) { return r.model().floating_base; })
      .def_prop_ro("urdf_file", [](const Robot& r) { return r.model().urdf_file; })
      .def("manifest_json", &Robot::manifest_json)
      .def("catalogue_json", &Robot::catalogue_json)
      .def("describe", &describe, nb::arg("name"), nb::arg("options"))
      .def("function_names", &Robot::function_names, nb::arg("derivatives"))
      .def("serialized_function", &Robot::serialized_function, nb::arg("name"), nb::arg("prefix"),
           nb::arg("options"))
      .def("evaluate", &evaluate, nb::arg("name"), nb::arg("options"), nb::arg("inputs"),
           nb::arg("threads") = 1)
      .def("generate", &generate, nb::arg("out_dir"), nb::arg("functions"), nb::arg("frames"),
           nb::arg("derivatives"), nb::arg("derivative_symbols"), nb::arg("max_second_order_nodes"),
           nb::arg("derivatives_method"), nb::arg("compile"), nb::arg("cflags"),
           nb::arg("cflags_given"), nb::arg("march"), nb::arg("target_clones"), nb::arg("prefix"),
           nb::arg("cse"), nb::arg("max_instructions"), nb::arg("jobs"), nb::arg("options"));
  m.def("evaluate_batch", &evaluate_batch, nb::arg("library"), nb::arg("symbol"), nb::arg("inputs"),
        nb::arg("threads"), nb::arg("out").noconvert() = nb::none());
}
