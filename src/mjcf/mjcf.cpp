// Entry points of the MJCF reader: a file or text to a Model.
#include "casadyn/mjcf/mjcf.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "document.hpp"
#include "reader.hpp"

namespace casadyn::mjcf {

const char* to_string(JointType type) {
  // in the order of the enum
  static const char* const names[] = {"hinge", "slide", "ball", "free"};
  const auto index = static_cast<std::size_t>(type);
  return index < sizeof names / sizeof names[0] ? names[index] : "unknown";
}

namespace {

Model compile(const detail::Document& document, const ReadOptions& options,
              const std::string& file) {
  detail::CompilerOptions compiler;
  std::vector<detail::BodyState> states;
  std::vector<detail::MeshAsset> meshes;
  Model model = detail::read_document(document, compiler, states, meshes);
  detail::compile_bodies(model, states, meshes, compiler, document.files);
  model.file = file;
  // the model and its includes, then the meshes the reader listed
  model.files.insert(model.files.begin(), document.files.begin(), document.files.end());
  std::stable_sort(
      model.warnings.begin(), model.warnings.end(),
      [](const urdf::Diagnostic& a, const urdf::Diagnostic& b) { return a.line < b.line; });
  if (options.strict && !model.warnings.empty()) throw urdf::ParseError(model.warnings.front());
  return model;
}

}  // namespace

bool is_mjcf_text(const std::string& text) {
  tinyxml2::XMLDocument document;
  if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) return false;
  const tinyxml2::XMLElement* root = document.RootElement();
  return root != nullptr && std::string(root->Name()) == "mujoco";
}

bool is_mjcf_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  try {
    return is_mjcf_text(detail::read_text(path, "", 0, ""));
  } catch (const urdf::ParseError&) {
    return false;
  }
}

Model read_string(const std::string& text, const ReadOptions& options, const std::string& file,
                  const std::string& directory) {
  detail::Document document;
  detail::load(document, text, file, directory, false);
  return compile(document, options, file);
}

Model read_file(const std::string& path, const ReadOptions& options) {
  const std::string text = detail::read_text(path, "", 0, "");
  std::string directory = std::filesystem::path(path).parent_path().string();
  if (directory.empty()) directory = ".";
  detail::Document document;
  detail::load(document, text, path, directory, true);
  return compile(document, options, path);
}

}  // namespace casadyn::mjcf
