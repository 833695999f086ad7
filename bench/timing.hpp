// The timing loop shared by casadyn-bench and its worker executables (header only, no
// dependency: the Pinocchio worker must not link casadyn_core).
//
// One measurement: a warm-up pass over every sample, then `repeats` timed passes over the
// `samples` distinct inputs (cycled in order); the per-call time of a pass is its wall time
// over the number of samples; the result is the median over the passes.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace casadyn::bench {

struct Options {
  int samples = 1000;
  int repeats = 20;
  unsigned seed = 1;
  // At most about this many seconds per measurement: fewer repeats (at least 3) where one
  // pass is slow (the CasADi VM on the largest derivatives).
  double max_seconds = 4.0;
};

struct Result {
  std::string function, library;
  double median_s = 0;
  double min_s = 0;  // the fastest pass: less sensitive to a loaded machine than the median
  int samples = 0, repeats = 0;
};

// Values the compiler cannot drop: every call's first output goes into it.
inline volatile double sink = 0;

// call(i) evaluates sample i and returns one of its outputs (kept in `sink`).
template <class Call>
Result measure(const std::string& function, const std::string& library, const Options& options,
               Call&& call) {
  using Clock = std::chrono::steady_clock;
  const int n = std::max(1, options.samples);
  double acc = 0;
  const Clock::time_point t0 = Clock::now();
  for (int i = 0; i < n; ++i) acc += call(i);  // warm-up
  const double warm = std::chrono::duration<double>(Clock::now() - t0).count();
  int repeats = options.repeats;
  if (warm * repeats > options.max_seconds)
    repeats = std::max(std::min(3, options.repeats), static_cast<int>(options.max_seconds / warm));
  std::vector<double> per_call;
  for (int r = 0; r < repeats; ++r) {
    const Clock::time_point t = Clock::now();
    for (int i = 0; i < n; ++i) acc += call(i);
    per_call.push_back(std::chrono::duration<double>(Clock::now() - t).count() / n);
  }
  sink = sink + acc;
  std::sort(per_call.begin(), per_call.end());
  const std::size_t m = per_call.size();
  const double median = m % 2 ? per_call[m / 2] : 0.5 * (per_call[m / 2 - 1] + per_call[m / 2]);
  return {function, library, median, per_call.front(), n, repeats};
}

// Uniform in [lo, hi] with finite bounds; [-pi, pi] (or [-1, 1] for a translation) where the
// URDF gives none.
inline double draw(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

inline std::string json_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out;
}

// The workers' stdout: {"library": ..., "version": ..., "skipped": ..., "results": [...]}.
inline void print_worker_json(const std::string& library, const std::string& version,
                              const std::vector<Result>& results, const std::string& skipped = "") {
  std::printf("{\"library\": \"%s\", \"version\": \"%s\"", json_escape(library).c_str(),
              json_escape(version).c_str());
  if (!skipped.empty()) std::printf(", \"skipped\": \"%s\"", json_escape(skipped).c_str());
  std::printf(", \"results\": [");
  for (std::size_t i = 0; i < results.size(); ++i) {
    const Result& r = results[i];
    std::printf(
        "%s{\"function\": \"%s\", \"library\": \"%s\", \"median_s\": %.6e, \"min_s\": %.6e, "
        "\"samples\": %d, \"repeats\": %d}",
        i ? ", " : "", r.function.c_str(), r.library.c_str(), r.median_s, r.min_s, r.samples,
        r.repeats);
  }
  std::printf("]}\n");
}

// Common worker arguments: URDF [--floating] [--samples N] [--repeats R] [--seed S]
// [--max-seconds T] [--functions a,b,c]. Returns false on bad usage.
struct WorkerArgs {
  std::string urdf;
  bool floating = false;
  Options options;
  std::vector<std::string> functions;  // empty: all the worker offers
  bool wants(const std::string& name) const {
    return functions.empty() ||
           std::find(functions.begin(), functions.end(), name) != functions.end();
  }
};

// The items of a comma-separated list, empty ones left out.
inline std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> items;
  std::string item;
  for (char c : list + ",") {
    if (c != ',') item += c;
    else if (!item.empty()) items.push_back(item), item.clear();
  }
  return items;
}

// A worker's own arguments beyond the common ones: called with each argument that
// parse_worker_args does not know (a second positional one too) and a way to take its value;
// false where the worker does not know it either.
using ExtraArg =
    std::function<bool(const std::string& arg, const std::function<std::string()>& next)>;

// False (after printing the usage of `program` on stderr, with `extra_usage` for `extra`'s
// arguments) where the arguments are bad.
inline bool parse_worker_args(int argc, char** argv, WorkerArgs& args, const char* program,
                              const ExtraArg& extra = {}, const char* extra_usage = "") {
  auto usage = [program, extra_usage] {
    std::fprintf(stderr,
                 "usage: %s URDF [--floating] [--samples N] [--repeats R] [--seed S] "
                 "[--max-seconds T] [--functions LIST]%s\n",
                 program, extra_usage);
    return false;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--floating") args.floating = true;
    else if (a == "--samples") args.options.samples = std::stoi(next());
    else if (a == "--repeats") args.options.repeats = std::stoi(next());
    else if (a == "--seed") args.options.seed = static_cast<unsigned>(std::stoul(next()));
    else if (a == "--max-seconds") args.options.max_seconds = std::stod(next());
    else if (a == "--functions") {
      const std::vector<std::string> items = split_list(next());
      args.functions.insert(args.functions.end(), items.begin(), items.end());
    } else if (!a.empty() && a[0] != '-' && args.urdf.empty()) args.urdf = a;
    else if (!extra || !extra(a, next)) return usage();
  }
  return !args.urdf.empty() || usage();
}

}  // namespace casadyn::bench
