// The subcommands of the `casadyn` program. Each one adds itself to the application and
// returns itself with the function that runs it once the command line has been parsed; the
// run function returns the exit status (docs/cli.md: 0 success, 1 bad input,
// 2 bad usage). A later subcommand (generate) adds one declaration here and one line in
// main.cpp.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "casadyn/catalogue/options.hpp"
#include "casadyn/model/model.hpp"

namespace casadyn::cli {

struct Command {
  CLI::App* app;
  std::function<int()> run;
};

Command add_info(CLI::App& app);
Command add_eval(CLI::App& app);
Command add_generate(CLI::App& app);

// Bad usage found after parsing (an unknown function name, ...): exit status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The model options of info, eval and generate (docs/reduced_models.md).
struct ModelCliOptions {
  std::string lock;  // --lock JOINT=VALUE,...
  bool mimic = false;
  void add(CLI::App* command);
  // Into `options`; throws UsageError on a malformed list.
  void apply(ModelOptions& options) const;
};

// Loads the model and prints its warnings on stderr as "FILE:LINE: warning: message".
// Throws urdf::ParseError (main prints it as "FILE:LINE: error: message"), UsageError where a
// model option does not apply to the URDF (ModelOptionError).
Model load_model(const std::string& urdf_path, const ModelOptions& options);

// The function options of eval and generate, one CLI flag each (call_option_table).
void add_call_options(CLI::App* cmd, CallOptions& options);
// The options with the empty items of their lists dropped ("a,,b" is a and b).
CallOptions without_empty_items(CallOptions options);

}  // namespace casadyn::cli
