// Loads an MJCF file and its includes into one element tree.
#include "document.hpp"

#include <tinyxml2.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <system_error>

namespace casadyn::mjcf::detail {
namespace {

namespace fs = std::filesystem;

// Elements nested deeper than this, counted across included files, are refused: the tree is
// walked recursively, and tinyxml2 only limits each file on its own.
constexpr int kMaxDepth = 1000;

std::string quote(const std::string& text) { return "'" + text + "'"; }

std::string describe_xml_error(const tinyxml2::XMLDocument& xml) {
  return std::string("malformed XML (") + tinyxml2::XMLDocument::ErrorIDToName(xml.ErrorID()) + ")";
}

class Loader {
 public:
  explicit Loader(Document& document) : document_(document) {}

  void load_root(const std::string& text, const std::string& file, bool file_is_path) {
    const tinyxml2::XMLElement* root = parse(text, file, "", 0, "<mujoco>");
    if (root == nullptr) fail(file, 0, "<mujoco>", "no root element");
    if (std::string(root->Name()) != "mujoco") {
      fail(file, root->GetLineNum(), std::string("<") + root->Name() + ">",
           std::string("root element is <") + root->Name() + ">, expected <mujoco>");
    }
    if (file_is_path) {
      std::error_code ec;
      const fs::path path = fs::weakly_canonical(file, ec);
      included_.insert(ec ? file : path.string());
    }
    document_.root = build(root, 0, 0, document_.directory);
  }

 private:
  // Parses `text` into a new tinyxml2 document kept by `document_`, file index `file_index`.
  const tinyxml2::XMLElement* parse(const std::string& text, const std::string& file,
                                    const std::string& where_file, int where_line,
                                    const std::string& element) {
    auto xml = std::make_unique<tinyxml2::XMLDocument>();
    if (xml->Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
      // An included file's XML error is at its own line; say which include brought it in.
      std::string message = describe_xml_error(*xml);
      if (!where_file.empty()) {
        message += " (included from " + where_file + ":" + std::to_string(where_line) + ")";
      }
      fail(file, xml->ErrorLineNum(), element, message);
    }
    document_.xml.push_back(std::move(xml));
    document_.files.push_back(file);
    return document_.xml.back()->RootElement();
  }

  Node build(const tinyxml2::XMLElement* e, int file, int depth, const std::string& directory) {
    if (depth > kMaxDepth) {
      fail(document_.files[static_cast<std::size_t>(file)], e->GetLineNum(),
           std::string("<") + e->Name() + ">",
           "elements nested too deeply (more than " + std::to_string(kMaxDepth) + " levels)");
    }
    Node node;
    node.xml = e;
    node.file = file;
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (std::string(c->Name()) == "include") {
        include(c, file, depth + 1, directory, node.children);
      } else {
        node.children.push_back(build(c, file, depth + 1, directory));
      }
    }
    return node;
  }

  // Appends the children of the root of the file that <include> `e` names to `out`.
  void include(const tinyxml2::XMLElement* e, int file, int depth, const std::string& directory,
               std::vector<Node>& out) {
    const std::string& where = document_.files[static_cast<std::size_t>(file)];
    const int line = e->GetLineNum();
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      if (std::string(a->Name()) != "file") {
        fail(where, line, "<include>",
             std::string("<include>: unrecognized attribute '") + a->Name() + "' (expected file)");
      }
    }
    if (!e->NoChildren()) fail(where, line, "<include>", "<include>: cannot have children");
    const char* name = e->Attribute("file");
    if (name == nullptr || *name == '\0') {
      fail(where, line, "<include>", "<include>: missing attribute 'file'");
    }
    // MuJoCo looks in the model's directory first, then in the including file's.
    std::vector<fs::path> candidates;
    const fs::path given(name);
    if (given.is_absolute()) {
      candidates.push_back(given);
    } else {
      candidates.push_back(fs::path(document_.directory) / given);
      if (fs::path(directory) != fs::path(document_.directory)) {
        candidates.push_back(fs::path(directory) / given);
      }
    }
    fs::path found;
    for (const fs::path& candidate : candidates) {
      std::error_code ec;
      if (fs::exists(candidate, ec)) {
        found = candidate;
        break;
      }
    }
    if (found.empty()) {
      std::string looked;
      for (const fs::path& candidate : candidates) {
        looked += (looked.empty() ? "" : " and ") + quote(candidate.lexically_normal().string());
      }
      fail(where, line, "<include>",
           "<include>: file " + quote(name) + " not found (looked for " + looked + ")");
    }
    std::error_code ec;
    const std::string key = fs::weakly_canonical(found, ec).string();
    if (!included_.insert(ec ? found.string() : key).second) {
      fail(where, line, "<include>",
           "<include>: file " + quote(name) +
               " is already included (MuJoCo includes a file at most once: an include cycle, "
               "or the same file twice)");
    }
    const std::string path = found.lexically_normal().string();
    const std::string text = read_text(path, where, line, "<include>");
    const tinyxml2::XMLElement* root = parse(text, path, where, line, "<include>");
    const int index = static_cast<int>(document_.files.size()) - 1;
    if (root == nullptr || root->FirstChildElement() == nullptr) {
      fail(where, line, "<include>", "<include>: file " + quote(name) + " has no elements");
    }
    const std::string inner = found.parent_path().string();
    for (const tinyxml2::XMLElement* c = root->FirstChildElement(); c;
         c = c->NextSiblingElement()) {
      if (std::string(c->Name()) == "include") {
        include(c, index, depth + 1, inner, out);
      } else {
        out.push_back(build(c, index, depth + 1, inner));
      }
    }
  }

  Document& document_;
  std::set<std::string> included_;
};

}  // namespace

Document::Document() = default;
Document::~Document() = default;

std::string Node::tag() const { return xml->Name(); }
int Node::line() const { return xml->GetLineNum(); }
const char* Node::attribute(const char* name) const { return xml->Attribute(name); }

void fail(const std::string& file, int line, std::string element, std::string message) {
  throw urdf::ParseError(urdf::Diagnostic{file, line, std::move(element), std::move(message)});
}

std::string read_text(const std::string& path, const std::string& where_file, int where_line,
                      const std::string& element) {
  // Errors point at the include that names the file, or at the file itself (line 0).
  const std::string& file = where_file.empty() ? path : where_file;
  const std::string prefix = where_file.empty() ? "" : element + ": " + quote(path) + ": ";
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (!fs::exists(status)) fail(file, where_line, element, prefix + "file not found");
  // A FIFO or device could block forever; MJCF files and their includes are regular files.
  if (!fs::is_regular_file(status)) fail(file, where_line, element, prefix + "not a regular file");
  std::ifstream stream(path, std::ios::binary);
  if (!stream) fail(file, where_line, element, prefix + "cannot open file for reading");
  std::string text((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  if (stream.bad()) fail(file, where_line, element, prefix + "cannot read file");
  return text;
}

void load(Document& document, const std::string& text, const std::string& file,
          const std::string& directory, bool file_is_path) {
  document.directory = directory.empty() ? "." : directory;
  Loader(document).load_root(text, file, file_is_path);
}

}  // namespace casadyn::mjcf::detail
