// casadyn: the command-line tool (docs/cli.md).
#include <algorithm>
#include <exception>
#include <iostream>
#include <vector>

#include <CLI/CLI.hpp>

#include "casadyn/symbolic/version.hpp"
#include "casadyn/urdf/urdf.hpp"
#include "commands.hpp"

namespace casadyn::cli {

void ModelCliOptions::add(CLI::App* command) {
  command->add_option("--lock", lock,
                      "Comma-separated JOINT=VALUE: those joints fixed at those values (angle in "
                      "rad, displacement in m)");
  command->add_flag("--mimic", mimic,
                    "Resolve mimic joints: q_mimic = multiplier * q_target + offset (default: "
                    "independent joints)");
}

void ModelCliOptions::apply(ModelOptions& options) const {
  try {
    options.lock = parse_lock_list(lock);
    options.mimic = mimic;
  } catch (const ModelOptionError& e) {
    throw UsageError(e.what());
  }
}

Model load_model(const std::string& urdf_path, const ModelOptions& options) {
  Model model;
  try {
    model = Model::from_file(urdf_path, options);
  } catch (const ModelOptionError& e) {
    throw UsageError(e.what());
  }
  for (const urdf::Diagnostic& warning : model.warnings)
    std::cerr << warning.format("warning") << '\n';
  return model;
}

void add_call_options(CLI::App* cmd, CallOptions& options) {
  for (const CallOption& o : call_option_table()) {
    const std::string flag = std::string("--") + o.flag;
    if (o.on) {
      cmd->add_flag(flag, options.*o.on, o.help);
      continue;
    }
    cmd->add_option(flag, options.*o.list, std::string(o.help) + " (comma-separated; repeatable)")
        ->delimiter(',')
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  }
}

CallOptions without_empty_items(CallOptions options) {
  for (const CallOption& o : call_option_table()) {
    if (!o.list) continue;
    std::vector<std::string>& items = options.*o.list;
    items.erase(std::remove(items.begin(), items.end(), std::string()), items.end());
  }
  return options;
}

}  // namespace casadyn::cli

int main(int argc, char** argv) {
  namespace cli = casadyn::cli;
  std::ios::sync_with_stdio(false);  // eval reads and writes many lines
  CLI::App app{"casadyn: rigid-body dynamics from a URDF", "casadyn"};
  app.require_subcommand(1);
  app.set_version_flag("--version", casadyn::version);

  const std::vector<cli::Command> commands{cli::add_info(app), cli::add_eval(app),
                                           cli::add_generate(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every other parse error is bad usage (not CLI11's codes).
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    for (const cli::Command& command : commands)
      if (command.app->parsed()) return command.run();
    return 2;
  } catch (const cli::UsageError& e) {
    std::cerr << "casadyn: error: " << e.what() << '\n';
    return 2;
  } catch (const casadyn::urdf::ParseError& e) {
    std::cerr << e.diagnostic().format("error") << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "casadyn: error: " << e.what() << '\n';
    return 1;
  }
}
