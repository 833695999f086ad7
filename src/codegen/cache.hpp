// generate's cache (docs/generate.md): a key over everything that shapes the output, kept in
// DIR/.casadyn-cache beside the list of files written, and written last.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "casadyn/codegen/codegen.hpp"

namespace casadyn::codegen {

// The key: the URDF's content, the model options, every generate option and the versions.
std::string cache_key(const Model& model, const GenerateOptions& options,
                      const std::vector<std::string>& function_names,
                      const std::string& urdf_sha256, const std::string& compiler_version);

// The result of the run that wrote dir, where its key matches and all its files are there.
// Otherwise removes a stale key file (no stale key may survive a half-done run) and returns none.
std::optional<GenerateResult> cached(const std::filesystem::path& dir, const std::string& key);

// Records the key and the files of a finished run.
void save_cache(const std::filesystem::path& dir, const std::string& key,
                const std::vector<std::string>& files);

}  // namespace casadyn::codegen
