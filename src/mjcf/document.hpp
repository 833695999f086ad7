// The MJCF element tree with <include> expanded (internal header): every element keeps its
// own file and line for diagnostics.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "casadyn/mjcf/mjcf.hpp"

namespace tinyxml2 {
class XMLDocument;
class XMLElement;
}  // namespace tinyxml2

namespace casadyn::mjcf::detail {

struct Node {
  const tinyxml2::XMLElement* xml = nullptr;
  int file = 0;  // index in Document::files
  // Children in document order, each <include> replaced by the children of its file's root.
  std::vector<Node> children;

  std::string tag() const;
  int line() const;
  const char* attribute(const char* name) const;  // null where absent
};

struct Document {
  std::vector<std::string> files;  // [0] the model, then the includes in reading order
  std::string directory;           // the model's, against which includes are resolved first
  std::vector<std::unique_ptr<tinyxml2::XMLDocument>> xml;
  Node root;  // <mujoco>
  Document();
  ~Document();
};

// Throws the ParseError for `message` at `line` of `file`.
[[noreturn]] void fail(const std::string& file, int line, std::string element, std::string message);

// Parses `text` (the model, called `file`) and the files it includes, as MuJoCo does: a
// relative include is looked for in the model's directory, then in the including file's; a
// file is included at most once (a cycle is an error). `file_is_path`: `file` is the model's
// path (so that including it again is found), not a name for text.
void load(Document& document, const std::string& text, const std::string& file,
          const std::string& directory, bool file_is_path);

// The whole file at `path`; throws where it is not a regular readable file.
std::string read_text(const std::string& path, const std::string& where_file, int where_line,
                      const std::string& element);

}  // namespace casadyn::mjcf::detail
