// Layer 6: the compile policy's levels by function size (CompilePolicy, function_cflags), on
// SX functions built to sit on either side of each threshold.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include <casadi/casadi.hpp>

#include "casadyn/codegen/compile_policy.hpp"

namespace casadyn {
namespace {

using casadi::SX;

// A function of one input with about `instructions` operations and `outputs` output entries.
casadi::Function sized(int instructions, int outputs) {
  const SX x = SX::sym("x");
  SX y = x;
  for (int k = 0; k < instructions; ++k) y = sin(y);
  SX out = SX::zeros(outputs, 1);
  for (int k = 0; k < outputs; ++k) out(k) = y * double(k + 2);
  return casadi::Function("f", {x}, {out});
}

TEST(CompilePolicy, LevelsByInstructionsAndOutputEntries) {
  const CompilePolicy gcc;
  ASSERT_EQ(gcc.cflags, "-O3");
  const casadi::Function small = sized(100, 10);
  EXPECT_EQ(function_cflags(small, gcc), "-O3 -fno-thread-jumps");
  const casadi::Function large = sized(int(gcc.o1_above) + 10, 10);
  ASSERT_GT(large.n_instructions(), gcc.o1_above);
  EXPECT_EQ(function_cflags(large, gcc), "-fno-thread-jumps -O1 -fexpensive-optimizations");
  // output entries: at the threshold -O1 (by the instructions the entries cost), over it -O0
  const casadi::Function at = sized(10, int(gcc.o0_outputs_above));
  ASSERT_LT(at.n_instructions(), gcc.o0_above);
  EXPECT_EQ(function_cflags(at, gcc), "-fno-thread-jumps -O1 -fexpensive-optimizations");
  EXPECT_EQ(function_cflags(sized(10, int(gcc.o0_outputs_above) + 1), gcc),
            "-fno-thread-jumps -O0");
  // a function calling others (the solve kernels' MX): its levels by its largest SX function,
  // without the flag meant for straight-line code
  const casadi::MX x = casadi::MX::sym("x");
  const casadi::Function calls("g", {x}, {large(std::vector<casadi::MX>{x}).at(0)});
  EXPECT_EQ(function_cflags(calls, gcc), "-O1 -fexpensive-optimizations");
}

TEST(CompilePolicy, ClangLevelsAndExactFlags) {
  CompilePolicy clang;
  clang.clang = true;
  EXPECT_EQ(function_cflags(sized(100, 10), clang), "-O3");  // no GCC-only flag
  EXPECT_EQ(function_cflags(sized(int(clang.clang_o2_above) + 10, 10), clang), "-O2");
  // the output-entry rule is GCC's only
  EXPECT_EQ(function_cflags(sized(10, 20000), clang), "-O2");
  // --cflags: exactly these, whatever the size
  const CompilePolicy exact = CompilePolicy::exactly("-O2 -g");
  EXPECT_EQ(function_cflags(sized(int(exact.o1_above) + 10, 20000), exact), "-O2 -g");
  EXPECT_EQ(with_optimisation("-O3 -g -march=native", "-O1"), "-g -march=native -O1");
}

TEST(CompilePolicy, MarchFollowsEveryLevelAndExactFlags) {
  CompilePolicy gcc;
  gcc.march = "x86-64-v3";
  EXPECT_EQ(function_cflags(sized(100, 10), gcc), "-O3 -fno-thread-jumps -march=x86-64-v3");
  EXPECT_EQ(function_cflags(sized(int(gcc.o1_above) + 10, 10), gcc),
            "-fno-thread-jumps -O1 -fexpensive-optimizations -march=x86-64-v3");
  CompilePolicy exact = CompilePolicy::exactly("-O2");
  exact.march = "native";
  EXPECT_EQ(function_cflags(sized(100, 10), exact), "-O2 -march=native");
}

TEST(CompilePolicy, InlineTrigonometryMatchesLibm) {
  // tests/codegen/trigonometry_main.c with the generated code's inline sin and cos, compiled
  // generic and for x86-64-v3 (the two target clones), against libm (the program checks)
  std::ifstream in(std::string(CASADYN_SOURCE_DIR) + "/tests/codegen/trigonometry_main.c");
  std::stringstream text;
  text << in.rdbuf();
  const std::string program = with_inline_trigonometry(text.str());
  ASSERT_NE(program.find("casadyn_sin_cos"), std::string::npos);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("casadyn_trig_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "trig.c") << program;
  for (const std::string flags : {"-O2", "-O3 -march=x86-64-v3"}) {
    const std::string exe = (dir / "trig").string();
    const std::string build =
        "cc " + flags + " -o " + exe + " " + (dir / "trig.c").string() + " -lm 2>&1";
    ASSERT_EQ(std::system(build.c_str()), 0) << build;
    if (flags.find("x86-64-v3") != std::string::npos &&
        (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")))
      continue;
    EXPECT_EQ(std::system(exe.c_str()), 0) << flags;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace casadyn
