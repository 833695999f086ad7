// casadyn-bench-pinocchio-casadi: Pinocchio's rnea, aba, crba, computeRNEADerivatives and
// computeABADerivatives instantiated on casadi::SX (Pinocchio's free-flyer conventions, which
// are casadyn's: q = [position, quaternion x y z w, joints], v with the base twist in the base
// frame), each made a casadi::Function with CSE and saved as OUT/<casadyn name>.casadi. It links
// Pinocchio and CasADi only, never casadyn. bench/workers/bench_pinocchio_casadi.py checks the
// functions against Pinocchio's numeric values and has `casadyn-bench --time-casadi` compile and
// time them with casadyn's flags.
//
//   casadyn-bench-pinocchio-casadi URDF --out DIR [--floating] [--functions LIST]
//
// Prints {"library", "version", "nq", "nv", "sizes": {name: {n_nodes, n_instructions,
// build_s}}, "not_built": [names]} on stdout ("not_built": the functions asked for that a
// CASADYN_BENCH_PINOCCHIO_CASADI=SMOKE build does not have).
#include <pinocchio/parsers/urdf.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "functions.hpp"

namespace pc = casadyn::bench::pinocchio_casadi;

int main(int argc, char** argv) {
  std::string urdf, out, functions;
  bool floating = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--floating") floating = true;
    else if ((arg == "--out" || arg == "--functions") && i + 1 < argc)
      (arg == "--out" ? out : functions) = argv[++i];
    else if (!arg.empty() && arg[0] != '-' && urdf.empty()) urdf = arg;
    else {
      std::fprintf(stderr,
                   "usage: casadyn-bench-pinocchio-casadi URDF --out DIR [--floating] "
                   "[--functions LIST]\n");
      return 2;
    }
  }
  if (urdf.empty() || out.empty()) {
    std::fprintf(stderr, "casadyn-bench-pinocchio-casadi: URDF and --out DIR are required\n");
    return 2;
  }
  const std::vector<pc::Offered>& builders = pc::offered();
  std::vector<std::string> wanted;
  std::stringstream list(functions);
  for (std::string name; std::getline(list, name, ',');)
    if (!name.empty()) wanted.push_back(name);
  for (const std::string& name : wanted) {
    bool known = false;
    for (const pc::Offered& b : builders) known = known || b.name == name;
    if (!known) {
      std::fprintf(stderr, "casadyn-bench-pinocchio-casadi: unknown function '%s'\n", name.c_str());
      return 2;
    }
  }
  try {
    pinocchio::Model model;
    if (floating) pinocchio::urdf::buildModel(urdf, pinocchio::JointModelFreeFlyer(), model);
    else pinocchio::urdf::buildModel(urdf, model);
    std::filesystem::create_directories(out);
    std::ostringstream sizes, not_built;
    bool first = true;
    for (const pc::Offered& offered : builders) {
      const std::string name = offered.name;
      if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), name) == wanted.end())
        continue;
      if (!offered.build) {  // CASADYN_BENCH_PINOCCHIO_CASADI=SMOKE
        not_built << (not_built.tellp() > 0 ? ", " : "") << "\"" << name << "\"";
        continue;
      }
      const auto start = std::chrono::steady_clock::now();
      const casadi::Function f = offered.build(model);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      f.save((std::filesystem::path(out) / (name + ".casadi")).string());
      sizes << (first ? "" : ", ") << "\"" << name << "\": {\"n_nodes\": " << f.n_nodes()
            << ", \"n_instructions\": " << f.n_instructions() << ", \"build_s\": " << seconds
            << "}";
      first = false;
    }
    std::cout << "{\"library\": \"pinocchio-casadi\", \"version\": \"" << PINOCCHIO_VERSION
              << "\", \"casadi\": \"" << casadi::CasadiMeta::version() << "\", \"nq\": " << model.nq
              << ", \"nv\": " << model.nv << ", \"sizes\": {" << sizes.str()
              << "}, \"not_built\": [" << not_built.str() << "]}\n";
  } catch (const std::exception& e) {
    std::fprintf(stderr, "casadyn-bench-pinocchio-casadi: %s\n", e.what());
    return 1;
  }
  return 0;
}
