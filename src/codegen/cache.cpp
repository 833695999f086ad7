#include "cache.hpp"

#include <nlohmann/json.hpp>

#include "casadyn/codegen/manifest.hpp"
#include "casadyn/symbolic/version.hpp"
#include "process.hpp"

namespace casadyn::codegen {

namespace {
const char* const kCacheFile = ".casadyn-cache";
using ojson = nlohmann::ordered_json;
}  // namespace

std::string cache_key(const Model& model, const GenerateOptions& options,
                      const std::vector<std::string>& function_names,
                      const std::string& urdf_sha256, const std::string& compiler_version) {
  const CompilePolicy& p = options.policy;
  const ojson fields = {{"casadyn", version},
                        {"casadi", casadi_version()},
                        {"compiler", compiler_version},
                        {"urdf_sha256", urdf_sha256},
                        {"urdf", options.urdf_path},
                        {"floating_base", model.floating_base},
                        {"gravity", {model.gravity[0], model.gravity[1], model.gravity[2]}},
                        {"model_options", model_options_json(model)},
                        {"functions", function_names},
                        {"compile", options.compile},
                        {"cse", options.cse},
                        {"call_options", call_options_json(options.call)},
                        {"dense", options.dense},
                        {"derivative_symbols", options.derivative_symbols},
                        {"max_second_order_nodes", options.max_second_order_nodes},
                        {"derivatives_method",
                         options.derivatives_method == DerivativesMethod::ad ? "ad" : "analytical"},
                        {"cflags", p.cflags},
                        {"lower", p.lower_optimisation_for_large},
                        {"o1_above", p.o1_above},
                        {"o1_level", p.o1_level},
                        {"o0_above", p.o0_above},
                        {"o0_outputs", p.o0_outputs_above},
                        {"gcc_flags", p.gcc_flags},
                        {"march", p.march},
                        {"target_clones", p.target_clones},
                        {"target_clones_up_to", p.target_clones_up_to},
                        {"inline_trigonometry", p.inline_trigonometry},
                        {"clang_o2_above", p.clang_o2_above},
                        {"clang_o0_above", p.clang_o0_above},
                        {"default_set", options.functions.empty()},
                        {"matrix_limit", options.default_matrix_derivative_limit},
                        {"max_instructions", options.max_instructions},
                        {"prefix", options.prefix},
                        {"compiler_command", options.compiler},
                        {"seed", options.seed},
                        {"tolerance", options.check_tolerance}};
  return sha256_hex(fields.dump());
}

std::optional<GenerateResult> cached(const fs::path& dir, const std::string& key) {
  std::error_code ec;
  if (!fs::exists(dir / kCacheFile, ec)) return std::nullopt;
  try {
    const ojson cache = ojson::parse(read_file(dir / kCacheFile));
    GenerateResult result;
    result.cached = true;
    result.files = cache.at("files").get<std::vector<std::string>>();
    bool all = cache.at("key").get<std::string>() == key;
    for (const std::string& file : result.files) all = all && fs::exists(dir / file, ec);
    if (all) {
      const ojson manifest = ojson::parse(read_file(dir / "manifest.json"));
      for (const ojson& f : manifest.at("functions"))
        result.functions.push_back(
            {f.at("name").get<std::string>(), f.at("symbol").get<std::string>(),
             f.value("cflags", std::string()), f.at("n_nodes").get<long long>(),
             f.at("n_instructions").get<long long>(),
             f.value("derivative_symbols", std::vector<std::string>())});
      for (const ojson& m : manifest.value("left_out", ojson::array()))
        result.left_out.push_back(m.get<std::string>());
      return result;
    }
  } catch (const std::exception&) {  // a broken cache file or manifest: regenerate
  }
  fs::remove(dir / kCacheFile, ec);
  return std::nullopt;
}

void save_cache(const fs::path& dir, const std::string& key,
                const std::vector<std::string>& files) {
  write_atomically(dir, kCacheFile, ojson{{"key", key}, {"files", files}}.dump(2) + "\n");
}

}  // namespace casadyn::codegen
