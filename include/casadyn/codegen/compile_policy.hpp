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
  // -O0: GCC's optimisers grow faster than linearly on CasADi's long straight-line code.
  // (-O0 code runs up to 10x slower: Talos floating forward_dynamics_derivatives, 166 556
  // instructions, 618 us at -O0 and 71 us at -O1, which GCC 12 compiles in 18 s of CPU.)
  // Also -O0 for a function writing more than o0_outputs_above output entries: CasADi guards
  // every output store with its own branch, and GCC's -O1 takes minutes on 50 000 of them
  // (Talos mass_matrix_derivatives dense: 56 316 entries, over 80 s of CPU at -O1, 8.5 s at
  // -O0). Below 12 000 entries -O1 pays (GCC 12 CPU at -O1 against -O0, and instructions per
  // call; docs/benchmarks/compilers.md): Talos mass_matrix_derivatives sparse, 5 365 entries,
  // 7.8 s against 2.4 s, 44 % fewer; a 48-dof chain's inverse_dynamics_derivatives, 6 912
  // entries, 19.0 s against 7.5 s, 1.86x fewer; Talos forward_dynamics_fext_derivatives, 11 742
  // in its columns' function, 10.8 s against 4.8 s, 3.1x fewer; a 60-dof chain's
  // inverse_dynamics_derivatives, 10 800, 35.6 s (1.1 GB).
  long o1_above = 10000, o0_above = 400000, o0_outputs_above = 12000;
  // GCC: added to the flags of every SX function (straight-line code). Jump threading duplicates
  // the `arg[i] ? arg[i][k] : 0` tests CasADi writes on each input, after which sin(q) and cos(q)
  // of one joint read two different values and GCC's sincos pass cannot merge them (Talos gravity:
  // 17 sin, 17 cos and 15 sincos calls; without threading 32 sincos). Measured on UR5, Panda and
  // Talos (GCC 12, callgrind): 24 of 25 functions run 0.2-13 % fewer instructions (Talos
  // gravity 5 648 -> 5 048, mass_matrix 13 265 -> 12 585; Panda mass_matrix 2 298 -> 2 010), Talos
  // inverse_dynamics_derivatives 0.4 % more; the Talos --derivatives build takes 14 % less CPU
  // (docs/benchmarks/compilers.md, "Jump threading"). Not on MX functions: on the solve
  // kernels' loops it costs (Talos forward_dynamics_fext_derivatives 844 524 -> 1 140 934).
  // Not for clang: clang 14 merges none of the pairs at -O2 or -O3 (32 sin and 32 cos in Talos
  // gravity; 14 sincos with -fno-math-errno), and its policy was not measured with any flag.
  std::string gcc_flags = "-fno-thread-jumps";
  // Clang (generate sets `clang` from the compiler's --version): -O2 over clang_o2_above
  // instructions, -O0 over clang_o0_above. Clang 14 is faster than GCC up to ~25 000
  // instructions (UR5 coriolis_matrix_derivatives, 26 325: 3 s at -O2, GCC -O1 5 s) and
  // superlinear above, at -O1 and -O2 alike (Talos inverse_dynamics_derivatives, 57 140: 29 s
  // at -O2 and at -O1, GCC -O1 7 s), so -O1 would save nothing; -O3 gives the same code as -O2
  // here (docs/benchmarks/compilers.md).
  bool clang = false;
  long clang_o2_above = 10000, clang_o0_above = 400000;
  // -march=<march> after every function's flags, exact ones (--cflags) included, where not
  // empty (generate --march): code for that CPU family only. x86-64-v3 (AVX2, FMA; Intel
  // Haswell and AMD Excavator on) runs 7-35 % fewer instructions on the dynamics functions
  // (Talos inverse_dynamics 16 118 -> 12 251, forward_dynamics_derivatives 251 276 ->
  // 187 033; docs/benchmarks/compilers.md, "-march"). Empty by default: a generated library
  // then runs on any x86-64.
  std::string march;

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

}  // namespace casadyn
