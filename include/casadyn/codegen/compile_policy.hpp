// Which C compiler flags each generated function gets (docs/generate.md): the one policy that
// casadyn::generate and the benchmark both use.
#pragma once

#include <casadi/casadi.hpp>

#include <string>

#include "casadyn/symbolic/code_size.hpp"

namespace casadyn {

struct CompilePolicy {
  std::string cflags = "-O3";
  // Where true (the default flags), large functions get a lower -O level than cflags' (below),
  // by the compiler's rules (`clang`).
  bool lower_optimisation_for_large = true;
  // GCC (and any compiler but clang): a function with more than o1_above instructions is
  // compiled with -O1 instead of the -O level of cflags, and one with more than o0_above with
  // -O0: GCC's optimisers grow faster than linearly on CasADi's long straight-line code, and
  // -O0 code runs several times slower. Also -O0 for a function writing more than
  // o0_outputs_above output entries: CasADi guards every output store with its own branch, and
  // GCC's -O1 takes minutes on tens of thousands of them; below that -O1 pays for its compile
  // time. The thresholds and their measurements: docs/benchmarks/compilers.md.
  long o1_above = 10000, o0_above = 400000, o0_outputs_above = 12000;
  // The -O1 step's flags: with -fexpensive-optimizations, which costs no measurable compile
  // time on these functions and forms the FMAs of the x86-64-v3 clone (-O1 alone forms none;
  // docs/benchmarks/compilers.md).
  std::string o1_level = "-O1 -fexpensive-optimizations";
  // GCC: added to the flags of every SX function (straight-line code). Jump threading duplicates
  // the `arg[i] ? arg[i][k] : 0` tests CasADi writes on each input, after which sin(q) and cos(q)
  // of one joint read two different values and GCC's sincos pass cannot merge them; without it
  // nearly every function runs fewer instructions and the large builds take less CPU
  // (docs/benchmarks/compilers.md, "Jump threading"). Not on MX functions, whose solve kernels'
  // loops it slows, nor for clang, which merges none of the pairs either way.
  std::string gcc_flags = "-fno-thread-jumps";
  // Clang (generate sets `clang` from the compiler's --version): -O2 over clang_o2_above
  // instructions, -O0 over clang_o0_above. Clang is faster than GCC on the small functions and
  // superlinear on the large ones at -O1 and -O2 alike, so -O1 would save nothing; -O3 gives
  // the same code as -O2 here (docs/benchmarks/compilers.md).
  bool clang = false;
  long clang_o2_above = 10000, clang_o0_above = 400000;
  // -march=<march> after every function's flags, exact ones (--cflags) included, where not
  // empty (generate --march): code for that CPU family only (x86-64-v3: AVX2 and FMA, Intel
  // Haswell and AMD Excavator on; fewer instructions on every dynamics function,
  // docs/benchmarks/compilers.md "-march"). Empty by default: a generated library then runs on
  // any x86-64.
  std::string march;
  // GCC's function multiversioning, where not empty and march is: each generated function's
  // body is compiled once per target of this list (GCC's target_clones: x86-64-v3, with AVX2 and
  // FMA, and the generic x86-64), and the CPU picks at load time (an ifunc), so that the library
  // runs on any x86-64 and uses FMA and three-operand instructions where the CPU has them
  // (docs/generate.md "Target clones"). Not for functions compiled at -O0 (no gain, and the
  // largest ones), nor under clang; the <robot>.c file carries it behind a GCC >= 11 test.
  std::string target_clones = "arch=x86-64-v3,default";
  // ... and only up to this many instructions (the largest SX function in it): the compile time
  // of the largest functions, doubled, would be most of a big robot's build.
  long target_clones_up_to = 150000;
  // The generated code's sin and cos as one inline function (with_inline_trigonometry) rather
  // than libm calls: each call spills every live floating-point register (the x86-64 ABI saves
  // none of them), and the inline form lets a joint's sin(q) and cos(q) share one range
  // reduction (docs/generate.md "Trigonometry").
  bool inline_trigonometry = true;

  // Exactly these flags for every function (the CLI's --cflags).
  static CompilePolicy exactly(const std::string& flags) {
    CompilePolicy p;
    p.cflags = flags;
    p.lower_optimisation_for_large = false;
    return p;
  }
};

// Whether the first line of a compiler's --version names clang.
bool is_clang(const std::string& compiler_version);

// The flags `f` is compiled with under `policy` (by code_size(f)'s largest function).
std::string function_cflags(const casadi::Function& f, const CompilePolicy& policy);

// cflags with its -O options replaced by `level` ("-O1").
std::string with_optimisation(const std::string& cflags, const std::string& level);

// CasADi's generated C with sin(x) and cos(x) computed inline after its #include <math.h>:
// x reduced by k pi/2 (Cody and Waite's three-part constant, exact for |k| < 2^20), the Taylor
// polynomials of sin and cos on [-pi/4, pi/4] to degree 15 and 16, the quadrant's choice; libm's
// sin and cos for |x| >= 1e5, infinities and NaN. Within 1 ulp of glibc's for |x| < 100 and
// 2 ulp below 1e5 (tests/codegen/trigonometry_main.c). Unchanged where the text has no
// #include <math.h>.
std::string with_inline_trigonometry(const std::string& c_source);

// Whether f, compiled with `cflags`, gets policy.target_clones' bodies: clones asked for, no
// march, not clang, cflags above -O0, and f within target_clones_up_to instructions.
bool uses_target_clones(const casadi::Function& f, const std::string& cflags,
                        const CompilePolicy& policy);

// CasADi's generated C with GCC's target_clones(clones) on every function body CasADi writes
// (its static casadi_f<N>), behind a preprocessor test for GCC >= 11 on x86-64 (other compilers
// compile one body). `clones`: comma-separated targets ("arch=x86-64-v3,default").
std::string with_target_clones(const std::string& c_source, const std::string& clones);

}  // namespace casadyn
