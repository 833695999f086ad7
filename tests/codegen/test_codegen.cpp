// Layer 6: the generated, compiled functions against the numeric (double) path; the plain C
// API; byte-identical output; the cache; files outside the list left alone; --prefix.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include <casadi/casadi.hpp>
#include <nlohmann/json.hpp>

#include "casadyn/codegen/codegen.hpp"
#include "casadyn/symbolic/dynamics.hpp"
#include "test_support.hpp"

namespace casadyn {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string run(const std::string& command, int* status = nullptr) {
  std::string out;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  const int rc = ::pclose(pipe);
  if (status) *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

fs::path scratch_root() {
  return fs::temp_directory_path() / ("casadyn-test-codegen-" + std::to_string(::getpid()));
}

// Removes this process' scratch directories when every test has passed (kept for a look
// after a failure).
class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    if (!::testing::UnitTest::GetInstance()->Passed()) return;
    std::error_code ec;
    fs::remove_all(scratch_root(), ec);
  }
};
[[maybe_unused]] ::testing::Environment* const scratch_cleanup =
    ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = scratch_root() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The numeric path of a catalogue function: its outputs, column-major.
std::vector<double> numeric(const Model& m, const std::string& name,
                            const std::vector<std::vector<double>>& in) {
  Data<double> d(m);
  const std::vector<double>& q = in.at(0);
  auto frame_of = [&](const std::string&) { return FunctionNames(m).parse(name).frame; };
  if (name == "inverse_dynamics") return rnea(m, d, q, in[1], in[2]);
  if (name == "inverse_dynamics_fext") return rnea(m, d, q, in[1], in[2], &in[3]);
  if (name == "forward_dynamics") return aba(m, d, q, in[1], in[2]);
  if (name == "forward_dynamics_fext") return aba(m, d, q, in[1], in[2], &in[3]);
  if (name == "forward_dynamics_crba") return forward_dynamics_crba(m, d, q, in[1], in[2]);
  if (name == "mass_matrix") return crba(m, d, q);
  if (name == "coriolis") return coriolis(m, d, q, in[1]);
  if (name == "gravity") return gravity(m, d, q);
  if (name == "coriolis_matrix") return coriolis_matrix(m, d, q, in[1]);
  if (name == "kinetic_energy") return {kinetic_energy(m, d, q, in[1])};
  if (name == "potential_energy") return {potential_energy(m, d, q)};
  if (name == "center_of_mass") {
    const Vec3<double> c = center_of_mass(m, d, q);
    return {c[0], c[1], c[2]};
  }
  if (name == "integrate") return integrate(m, d, q, in[1]);
  if (name == "difference") return difference(m, d, q, in[1]);
  if (name.rfind("pose_", 0) == 0) {
    forward_kinematics(m, d, q);
    const Transform<double> X = frame_pose(m, d, frame_of("pose_"));
    std::vector<double> T(16, 0.0);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) T[r + 4 * c] = X.R(r, c);
      T[r + 12] = X.p[r];
    }
    T[15] = 1;
    return T;
  }
  if (name.rfind("jacobian_local_", 0) == 0)
    return frame_jacobian(m, d, q, frame_of("jacobian_local_"), JacobianFrame::local);
  if (name.rfind("jacobian_", 0) == 0)
    return frame_jacobian(m, d, q, frame_of("jacobian_"), JacobianFrame::world);
  throw std::invalid_argument(name);
}

std::vector<double> dense(const casadi::DM& x) { return casadi::DM::densify(x).nonzeros(); }

void expect_close(const std::vector<double>& got, const std::vector<double>& want, double tol,
                  const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  double scale = 0, error = 0;
  for (std::size_t k = 0; k < want.size(); ++k) {
    scale = std::max(scale, std::abs(want[k]));
    error = std::max(error, std::abs(got[k] - want[k]));
  }
  EXPECT_LE(error, tol * (1 + scale)) << what;
}

struct Generated {
  Model model;
  fs::path dir;
  GenerateResult result;
  nlohmann::json manifest;
  double seconds = 0;
};

Generated generate_into(const std::string& urdf_rel, bool floating, const fs::path& dir,
                        GenerateOptions options) {
  ModelOptions mo;
  mo.floating_base = floating;
  Generated g{Model::from_file(test::source_path(urdf_rel), mo), dir, {}, {}};
  options.out_dir = dir.string();
  options.urdf_path = urdf_rel;
  options.derivative_symbols = false;  // the symbols' own test sets them
  const auto t = std::chrono::steady_clock::now();
  g.result = generate(g.model, options);
  g.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  g.manifest = nlohmann::json::parse(read(dir / "manifest.json"));
  return g;
}

// Generated once per test program: the UR5 of the paper (fixed) and the floating mixed-joint
// tree, every function with derivatives.
const Generated& ur5() {
  static const Generated g = [] {
    GenerateOptions o;
    o.derivatives = true;
    return generate_into("models/paper/ur5_mod.urdf", false, fresh_dir("ur5"), o);
  }();
  return g;
}
const Generated& mixed() {
  static const Generated g = [] {
    // Every function, and the derivatives of a few (all of them cost a minute of compiling;
    // coriolis_matrix_derivatives alone is 209 214 instructions for this floating tree), at
    // -O1 to keep the test short.
    const Model m = Model::from_file(test::source_path("tests/models/mixed_joints.urdf"));
    GenerateOptions o;
    const FunctionNames names(m);
    for (const FunctionName& f : default_dynamics_functions())
      o.functions.push_back(names.plain(f));
    std::vector<std::string> frames;
    for (const FunctionName& f : names.frame_functions(m.leaf_links()))
      frames.push_back(names.plain(f));
    o.functions.insert(o.functions.end(), frames.begin(), frames.end());
    for (const char* f :
         {"inverse_dynamics_fext", "forward_dynamics", "mass_matrix", "kinetic_energy"})
      o.functions.push_back(std::string(f) + "_derivatives");
    o.functions.push_back(frames.at(1) + "_derivatives");  // jacobian_<first leaf>
    o.policy = CompilePolicy::exactly("-O1");
    return generate_into("tests/models/mixed_joints.urdf", true, fresh_dir("mixed"), o);
  }();
  return g;
}

// Every compiled function equals the numeric path; every compiled derivative equals the
// saved symbolic one and central differences of the compiled function.
void check_against_numeric(const Generated& g, unsigned seed, int at_least = 20) {
  const fs::path so = g.dir / g.manifest.at("library").get<std::string>();
  test::Sampler s(g.model, seed);
  int checked = 0;
  for (const nlohmann::json& entry : g.manifest.at("functions")) {
    const std::string name = entry.at("name"), symbol = entry.at("symbol");
    const casadi::Function compiled = casadi::external(symbol, so.string());
    for (int sample = 0; sample < 3; ++sample) {
      std::vector<std::vector<double>> in;
      std::vector<bool> is_configuration;
      std::vector<casadi::DM> args;
      for (const nlohmann::json& input : entry.at("inputs")) {
        const int rows = input.at("rows").get<int>(), cols = input.at("cols").get<int>();
        const std::string input_name = input.at("name");
        const bool configuration = input_name == "q" || input_name == "q0" || input_name == "q1";
        in.push_back(configuration ? s.q() : s.vector(rows * cols));
        is_configuration.push_back(configuration);
        args.push_back(casadi::DM::reshape(casadi::DM(in.back()), rows, cols));  // f_ext: 6 x nb
      }
      const std::vector<casadi::DM> out = compiled(args);
      const bool derivative = name.size() > 12 && name.substr(name.size() - 12) == "_derivatives";
      if (!derivative) {
        expect_close(dense(out.at(0)), numeric(g.model, name, in), 1e-10, name);
        continue;
      }
      const casadi::Function saved =
          casadi::Function::load((g.dir / (symbol + ".casadi")).string());
      const std::vector<casadi::DM> want = saved(args);
      const std::string base = name.substr(0, name.size() - 12);
      for (std::size_t i = 0; i < in.size(); ++i) {
        expect_close(dense(out[i]), dense(want[i]), 1e-10,
                     name + " vs its .casadi, output " + std::to_string(i));
        // central differences of the numeric path, column by column; in the tangent space
        // for configurations (a step along integrate; q_next's rows by difference)
        const std::vector<double> d = dense(out[i]);
        const std::size_t cols = is_configuration[i] ? std::size_t(g.model.nv) : in[i].size();
        const std::size_t rows = d.size() / cols;
        std::vector<double> fd(d.size());
        const double h = 1e-6;
        Data<double> data(g.model);
        const std::vector<double> y0 = numeric(g.model, base, in);
        for (std::size_t c = 0; c < cols; ++c) {
          std::vector<std::vector<double>> plus = in, minus = in;
          if (is_configuration[i]) {
            std::vector<double> e(cols, 0.0);
            e[c] = h, plus[i] = integrate(g.model, data, in[i], e);
            e[c] = -h, minus[i] = integrate(g.model, data, in[i], e);
          } else {
            plus[i][c] += h, minus[i][c] -= h;
          }
          std::vector<double> fp = numeric(g.model, base, plus), fm = numeric(g.model, base, minus);
          if (base == "integrate")
            fp = difference(g.model, data, y0, fp), fm = difference(g.model, data, y0, fm);
          for (std::size_t r = 0; r < rows; ++r) fd[r + rows * c] = (fp[r] - fm[r]) / (2 * h);
        }
        expect_close(d, fd, 1e-5, name + " vs central differences, output " + std::to_string(i));
      }
    }
    ++checked;
  }
  EXPECT_GE(checked, at_least);
}

// Every output's nnz, colind and row in the manifest are its CCS pattern in the library and
// the .casadi file; matrix outputs (and only those) are sparse, vectors and scalars dense.
void check_manifest_patterns(const Generated& g) {
  EXPECT_EQ(g.manifest.at("casadyn_version"), "0.2.0");
  EXPECT_FALSE(g.manifest.at("dense").get<bool>());
  const fs::path so = g.dir / "libur5.so";
  long long stored = 0, entries = 0;
  for (const nlohmann::json& entry : g.manifest.at("functions")) {
    const std::string symbol = entry.at("symbol");
    const casadi::Function compiled = casadi::external(symbol, so.string());
    const casadi::Function saved = casadi::Function::load((g.dir / (symbol + ".casadi")).string());
    const std::vector<Argument> outs =
        outputs(g.model, FunctionNames(g.model).parse(entry.at("name").get<std::string>()));
    ASSERT_EQ(entry.at("outputs").size(), outs.size()) << symbol;
    for (std::size_t o = 0; o < outs.size(); ++o) {
      const nlohmann::json& out = entry.at("outputs").at(o);
      const casadi::Sparsity sp = compiled.sparsity_out(casadi_int(o));
      EXPECT_EQ(sp, saved.sparsity_out(casadi_int(o))) << symbol;
      EXPECT_EQ(out.at("rows").get<casadi_int>(), sp.size1());
      EXPECT_EQ(out.at("cols").get<casadi_int>(), sp.size2());
      EXPECT_EQ(out.at("nnz").get<casadi_int>(), sp.nnz()) << symbol;
      EXPECT_EQ(out.at("colind").get<std::vector<casadi_int>>(), sp.get_colind()) << symbol;
      EXPECT_EQ(out.at("row").get<std::vector<casadi_int>>(), sp.get_row()) << symbol;
      if (outs[o].shape != Argument::matrix) {
        EXPECT_TRUE(sp.is_dense()) << symbol;
      }
      stored += sp.nnz(), entries += sp.numel();
    }
  }
  EXPECT_LT(stored, entries);  // the UR5's derivatives have structural zeros
}

TEST(Codegen, Ur5CompiledFunctionsEqualTheNumericPath) {
  const Generated& g = ur5();
  EXPECT_FALSE(g.result.cached);
  EXPECT_EQ(g.manifest.at("robot"), "ur5");
  EXPECT_EQ(g.manifest.at("library"), "libur5.so");
  EXPECT_EQ(g.manifest.at("source"), "ur5.c");
  EXPECT_EQ(g.manifest.at("cflags"), "-O3");
  EXPECT_EQ(g.manifest.at("nv"), 6);
  EXPECT_EQ(g.manifest.at("urdf"), "models/paper/ur5_mod.urdf");
  // the SHA-256 of the file (a URDF includes nothing), by the tested sha256_hex below
  EXPECT_EQ(g.manifest.at("urdf_sha256").get<std::string>(),
            sha256_hex(read(test::source_path("models/paper/ur5_mod.urdf"))));
  for (const char* f : {"ur5.c", "ur5.h", "libur5.so", "manifest.json", "inverse_dynamics.casadi",
                        "inverse_dynamics_derivatives.casadi", "pose_tool0.casadi"})
    EXPECT_TRUE(fs::exists(g.dir / f)) << f;
  check_against_numeric(g, 3);
  check_manifest_patterns(g);
}

TEST(Codegen, FloatingMixedJointTreeEqualsTheNumericPath) {
  const Generated& g = mixed();
  EXPECT_TRUE(g.manifest.at("floating_base").get<bool>());
  check_against_numeric(g, 5);
}

// Derivative symbols (docs/derivative_symbols.md): casadi::external on the library,
// differentiated by CasADi in C++ (jacobian, the Hessian of a weighted sum), against CasADi's AD
// of the SX function of the same name, on the UR5 on a floating base (the analytical derivatives
// chained to raw q), at a unit and a non-unit quaternion.
TEST(Codegen, DerivativeSymbolsMakeTheExternalDifferentiable) {
  using casadi::DM;
  using casadi::MX;
  using casadi::SX;
  GenerateOptions o;
  o.functions = {"inverse_dynamics", "forward_dynamics"};
  ModelOptions mo;
  mo.floating_base = true;
  const Model m = Model::from_file(test::source_path("models/paper/ur5_mod.urdf"), mo);
  const fs::path dir = fresh_dir("symbols");
  o.out_dir = dir.string();
  const GenerateResult r = generate(m, o);
  ASSERT_EQ(r.functions.size(), 2u);
  const nlohmann::json manifest = nlohmann::json::parse(read(dir / "manifest.json"));
  const SymbolicDynamics dynamics(m);
  for (const GeneratedFunction& g : r.functions) {
    EXPECT_EQ(g.derivative_symbols, (std::vector<std::string>{"jac_" + g.symbol, "adj1_" + g.symbol,
                                                              "jac_adj1_" + g.symbol}));
    const casadi::Function ext = casadi::external(g.symbol, (dir / "libur5.so").string());
    const casadi::Function sx = dynamics.function(g.name);
    std::vector<MX> mx_in;
    std::vector<SX> sx_in;
    for (casadi_int i = 0; i < sx.n_in(); ++i) {
      mx_in.push_back(MX::sym(sx.name_in(i), sx.sparsity_in(i)));
      sx_in.push_back(SX::sym(sx.name_in(i), sx.sparsity_in(i)));
    }
    const MX y_mx = ext(mx_in)[0];
    const SX y_sx = sx(sx_in)[0];
    const DM w = DM::linspace(-1.0, 1.0, y_sx.size1());
    std::vector<MX> d_mx;
    std::vector<SX> d_sx;
    for (casadi_int i = 0; i < sx.n_in(); ++i) {
      d_mx.push_back(MX::jacobian(y_mx, mx_in[std::size_t(i)]));
      d_sx.push_back(SX::jacobian(y_sx, sx_in[std::size_t(i)]));
      d_mx.push_back(MX::hessian(MX::dot(MX(w), y_mx), mx_in[std::size_t(i)]));
      d_sx.push_back(SX::hessian(SX::dot(SX(w), y_sx), sx_in[std::size_t(i)]));
    }
    const casadi::Function fm("fm", mx_in, d_mx), fs("fs", sx_in, d_sx);
    for (double norm : {1.0, 1.3}) {
      std::vector<DM> x;
      for (casadi_int i = 0; i < sx.n_in(); ++i) {
        DM xi = DM::zeros(sx.sparsity_in(i));
        for (casadi_int k = 0; k < xi.numel(); ++k) xi(k) = std::sin(1.0 + 3.0 * double(k + i));
        x.push_back(xi);
      }
      const double n = double(DM::norm_2(x[0](casadi::Slice(3, 7))));
      for (int k = 3; k < 7; ++k) x[0](k) = double(x[0](k)) * norm / n;
      const std::vector<DM> a = fm(x), b = fs(x);
      for (std::size_t k = 0; k < a.size(); ++k) {
        // Jacobians: CasADi's pattern; Hessians: within it (jac_adj1_ keeps the intersection
        // of two structural patterns, so it may be tighter)
        const casadi::Sparsity &p = fm.sparsity_out(casadi_int(k)),
                               &q = fs.sparsity_out(casadi_int(k));
        if (k % 2 == 0) EXPECT_EQ(p, q) << g.name << k;
        else EXPECT_TRUE(p.is_subset(q)) << g.name << k;
        const double scale = 1 + double(DM::norm_inf(b[k]));
        EXPECT_LE(double(DM::norm_inf(a[k] - b[k])), (k % 2 ? 1e-8 : 1e-9) * scale)
            << g.name << " output " << k << " |quat| " << norm;
      }
    }
  }
  // jac_ of both functions is their analytical derivatives
  for (const nlohmann::json& f : manifest.at("functions"))
    EXPECT_EQ(f.at("derivative_symbol_sizes").at(0).at("method"), "analytical") << f.at("name");
}

// tests/codegen/plain_c_main.c built for one function of g's library and run on x: its
// outputs as it prints them (dense, column-major, read from CCS through <symbol>_sparsity_out).
std::vector<double> run_plain_c(const Generated& g, const std::string& symbol,
                                const std::vector<double>& x) {
  const fs::path exe = g.dir.parent_path() / ("plain_c_" + symbol);
  int status = 0;
  const std::string build =
      "cc -std=c99 -Wall -Wextra -Werror -DROBOT_HEADER='\"ur5.h\"' -DFN=" + symbol + " -I" +
      g.dir.string() + " " + test::source_path("tests/codegen/plain_c_main.c") + " -L" +
      g.dir.string() + " -lur5 -Wl,-rpath," + g.dir.string() + " -lm -o " + exe.string();
  const std::string build_out = run(build, &status);
  EXPECT_EQ(status, 0) << build << "\n" << build_out;
  std::ostringstream command;
  command.precision(17);
  command << exe.string();
  for (double e : x) command << ' ' << e;
  std::istringstream out(run(command.str(), &status));
  EXPECT_EQ(status, 0) << command.str();
  std::vector<double> values;
  for (double t; out >> t;) values.push_back(t);
  return values;
}

const nlohmann::json& manifest_entry(const Generated& g, const std::string& name) {
  for (const nlohmann::json& f : g.manifest.at("functions"))
    if (f.at("name") == name) return f;
  throw std::invalid_argument(name);
}

TEST(Codegen, PlainCProgramCallsTheGeneratedApi) {
  const Generated& g = ur5();
  test::Sampler s(g.model, 9);
  const std::vector<double> q = s.q(), v = s.v(), a = s.a();
  std::vector<double> qva = q;
  qva.insert(qva.end(), v.begin(), v.end());
  qva.insert(qva.end(), a.begin(), a.end());
  Data<double> d(g.model);
  expect_close(run_plain_c(g, "inverse_dynamics", qva), rnea(g.model, d, q, v, a), 1e-10,
               "plain C inverse_dynamics");

  // A sparse output: the world Jacobian's first column has the constant axis (0, 0, 1), and
  // the C program reads its CCS through jacobian_tool0_sparsity_out.
  const nlohmann::json& jacobian = manifest_entry(g, "jacobian_tool0").at("outputs").at(0);
  EXPECT_LT(jacobian.at("nnz").get<int>(), 36);
  const int tool0 = FunctionNames(g.model).parse("jacobian_tool0").frame;
  expect_close(run_plain_c(g, "jacobian_tool0", q),
               frame_jacobian(g.model, d, q, tool0, JacobianFrame::world), 1e-10,
               "plain C jacobian_tool0");

  // dM/dq: the first joint moves nothing M depends on (its columns are not stored)
  const nlohmann::json& dM = manifest_entry(g, "mass_matrix_derivatives").at("outputs").at(0);
  EXPECT_LT(dM.at("nnz").get<int>(), 36 * 5);
  const casadi::Function external =
      casadi::external("mass_matrix_derivatives", (g.dir / "libur5.so").string());
  expect_close(run_plain_c(g, "mass_matrix_derivatives", q),
               dense(external(std::vector<casadi::DM>{casadi::DM(q)}).at(0)), 1e-15,
               "plain C mass_matrix_derivatives");
}

// The library compiled by clang and by cc (GCC) equals the numeric path; the compiler is
// recorded; --dense stores every entry, and its values are the sparse ones densified.
TEST(Codegen, BothCompilersAndDenseGiveTheSameFunctions) {
  ASSERT_EQ(default_c_compiler(), "cc") << "docs/benchmarks/compilers.md: GCC is the default";
  GenerateOptions o;
  o.functions = {"inverse_dynamics",
                 "mass_matrix",
                 "coriolis_matrix",
                 "jacobian_tilt_link",
                 "forward_dynamics_derivatives",
                 "mass_matrix_derivatives"};
  std::map<std::string, Generated> by;
  for (const char* compiler : {"clang", "cc"}) {
    o.compiler = compiler;
    const Generated& g = by[compiler] = generate_into("models/paper/pantilt.urdf", false,
                                                      fresh_dir(std::string("cc_") + compiler), o);
    EXPECT_EQ(g.manifest.at("compiler_command"), compiler);
    check_against_numeric(g, 4, 6);
  }
  EXPECT_NE(by["clang"].manifest.at("compiler").get<std::string>().find("clang"),
            std::string::npos);
  EXPECT_EQ(by["cc"].manifest.at("compiler").get<std::string>().find("clang"), std::string::npos);
  o.compiler = "";  // the default
  o.dense = true;
  const Generated dense_g =
      generate_into("models/paper/pantilt.urdf", false, fresh_dir("dense"), o);
  EXPECT_EQ(dense_g.manifest.at("compiler_command"), "cc");
  EXPECT_TRUE(dense_g.manifest.at("dense").get<bool>());
  check_against_numeric(dense_g, 4, 6);
  long long sparse_stored = 0;
  for (const nlohmann::json& entry : dense_g.manifest.at("functions"))
    for (const nlohmann::json& out : entry.at("outputs"))
      EXPECT_EQ(out.at("nnz").get<int>(), out.at("rows").get<int>() * out.at("cols").get<int>())
          << entry.at("name");
  for (const nlohmann::json& entry : by["clang"].manifest.at("functions"))
    for (const nlohmann::json& out : entry.at("outputs")) sparse_stored += out.at("nnz").get<int>();
  EXPECT_LT(sparse_stored, 2 + 4 + 4 + 12 + 3 * 4 + 8);  // pantilt: 2 DOF, all entries
}

TEST(Codegen, SameInputGivesByteIdenticalOutputAndLeavesOtherFilesAlone) {
  GenerateOptions o;
  o.derivatives = true;
  o.functions = {"inverse_dynamics", "forward_dynamics", "mass_matrix", "pose_tilt_link"};
  const fs::path a = fresh_dir("same_a"), b = fresh_dir("same_b");
  // files that are not casadyn's, one with a name like a generated one would have
  std::ofstream(b / "notes.txt") << "mine";
  std::ofstream(b / "pan_tilt_old.c") << "int x;";
  fs::create_directories(b / "sub");
  std::ofstream(b / "sub" / "inverse_dynamics.casadi") << "not casadi";
  const auto before = fs::last_write_time(b / "notes.txt");
  const Generated ga = generate_into("models/paper/pantilt.urdf", false, a, o);
  const Generated gb = generate_into("models/paper/pantilt.urdf", false, b, o);
  EXPECT_FALSE(gb.result.cached);  // another directory: no cache there
  for (const char* f : {"pan_tilt.c", "pan_tilt.h", "manifest.json"})
    EXPECT_EQ(read(a / f), read(b / f)) << f;
  EXPECT_EQ(read(b / "notes.txt"), "mine");
  EXPECT_EQ(fs::last_write_time(b / "notes.txt"), before);
  EXPECT_EQ(read(b / "pan_tilt_old.c"), "int x;");
  EXPECT_EQ(read(b / "sub" / "inverse_dynamics.casadi"), "not casadi");
  std::set<std::string> listed(gb.result.files.begin(), gb.result.files.end());
  listed.insert({".casadyn-cache", "notes.txt", "pan_tilt_old.c", "sub"});
  for (const fs::directory_entry& e : fs::directory_iterator(b))
    EXPECT_TRUE(listed.count(e.path().filename().string())) << "unexpected " << e.path();
  EXPECT_EQ(gb.result.functions.size(), 8u);
  EXPECT_EQ(gb.manifest.at("functions").size(), 8u);
}

TEST(Codegen, SecondGenerateReusesTheCache) {
  const Generated& first = ur5();
  const std::string manifest = read(first.dir / "manifest.json");
  const auto so_time = fs::last_write_time(first.dir / "libur5.so");
  GenerateOptions o;
  o.derivatives = true;
  const Generated again = generate_into("models/paper/ur5_mod.urdf", false, first.dir, o);
  EXPECT_TRUE(again.result.cached);
  EXPECT_LT(again.seconds, 1.0);
  EXPECT_EQ(read(first.dir / "manifest.json"), manifest);
  EXPECT_EQ(fs::last_write_time(first.dir / "libur5.so"), so_time);
  EXPECT_EQ(again.result.functions.size(), first.result.functions.size());
  EXPECT_EQ(again.result.files, first.result.files);

  // a listed file missing: regenerated
  const fs::path dir = fresh_dir("cache_small");
  GenerateOptions small;
  small.functions = {"gravity"};
  generate_into("models/paper/pantilt.urdf", false, dir, small);
  EXPECT_TRUE(generate_into("models/paper/pantilt.urdf", false, dir, small).result.cached);
  fs::remove(dir / "gravity.casadi");
  EXPECT_FALSE(generate_into("models/paper/pantilt.urdf", false, dir, small).result.cached);
  EXPECT_TRUE(fs::exists(dir / "gravity.casadi"));
  // other options: regenerated
  small.policy = CompilePolicy::exactly("-O1");
  const Generated changed = generate_into("models/paper/pantilt.urdf", false, dir, small);
  EXPECT_FALSE(changed.result.cached);
  EXPECT_EQ(changed.manifest.at("cflags"), "-O1");
}

TEST(Codegen, PrefixNamesEveryExportedSymbol) {
  GenerateOptions o;
  o.prefix = "pt_";
  o.functions = {"inverse_dynamics", "gravity"};
  o.frames = {"tilt_link"};
  const fs::path dir = fresh_dir("prefix");
  const Generated g = generate_into("models/paper/pantilt.urdf", false, dir, o);
  const std::string symbols = run("nm -D --defined-only " + (dir / "libpan_tilt.so").string());
  std::istringstream lines(symbols);
  int exported = 0;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string address, type, name;
    words >> address >> type >> name;
    if (type != "T") continue;
    ++exported;
    EXPECT_EQ(name.rfind("pt_", 0), 0u) << name;
  }
  EXPECT_GT(exported, 20);
  EXPECT_NE(symbols.find(" pt_inverse_dynamics\n"), std::string::npos);
  EXPECT_NE(symbols.find(" pt_pose_tilt_link\n"), std::string::npos);
  EXPECT_EQ(g.manifest.at("functions").at(0).at("name"), "inverse_dynamics");
  EXPECT_EQ(g.manifest.at("functions").at(0).at("symbol"), "pt_inverse_dynamics");
  EXPECT_NE(read(dir / "pan_tilt.h").find("int pt_inverse_dynamics(const casadi_real** arg"),
            std::string::npos);
  const casadi::Function f =
      casadi::external("pt_inverse_dynamics", (dir / "libpan_tilt.so").string());
  EXPECT_EQ(f.n_in(), 3);
}

TEST(Codegen, NoCompileWritesCodeAndCasadiFilesOnly) {
  GenerateOptions o;
  o.compile = false;
  o.functions = {"mass_matrix"};
  const fs::path dir = fresh_dir("no_compile");
  const Generated g = generate_into("models/paper/pantilt.urdf", false, dir, o);
  EXPECT_FALSE(fs::exists(dir / "libpan_tilt.so"));
  EXPECT_TRUE(g.manifest.at("library").is_null());
  EXPECT_TRUE(fs::exists(dir / "pan_tilt.c"));
  const casadi::Function f = casadi::Function::load((dir / "mass_matrix.casadi").string());
  EXPECT_EQ(f.name_out(0), "M");
}

TEST(Codegen, UnknownNamesAreRejected) {
  const Model m = Model::from_file(test::source_path("models/paper/pantilt.urdf"));
  GenerateOptions o;
  o.out_dir = fresh_dir("unknown").string();
  o.functions = {"no_such_function"};
  EXPECT_THROW(generate(m, o), std::invalid_argument);
  o.functions = {};
  o.frames = {"no_such_link"};
  EXPECT_THROW(generate(m, o), std::invalid_argument);
}

TEST(Codegen, Sha256) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(std::string(1000, 'a')),
            "41edece42d63e8d9bf515a9ba6932e1c20cbc9f5a5d134645adb5db1b9737ea3");
}

}  // namespace
}  // namespace casadyn
