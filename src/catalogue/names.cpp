#include "casadyn/catalogue/names.hpp"

#include <set>

namespace casadyn {

namespace {

bool is_letter(char ch) { return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z'); }

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

struct Suffix {
  DerivativeForm form;
  const char* plain;    // after the plain name
  const char* spelled;  // after KIND:FRAME
};
const Suffix kSuffixes[] = {{DerivativeForm::none, "", ""},
                            {DerivativeForm::tangent, "_derivatives", ":derivatives"},
                            {DerivativeForm::raw, "_derivatives_raw", ":derivatives_raw"}};

const Suffix& suffix_of(DerivativeForm form) {
  for (const Suffix& s : kSuffixes)
    if (s.form == form) return s;
  return kSuffixes[0];
}

std::string quoted_list(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

}  // namespace

std::string c_identifier(const std::string& name) {
  std::string id = name;
  for (char& ch : id) {
    const bool ok = is_letter(ch) || (ch >= '0' && ch <= '9') || ch == '_';
    if (!ok) ch = '_';
  }
  return id;
}

std::string robot_identifier(const std::string& robot_name) {
  const std::string id = c_identifier(robot_name);
  return !id.empty() && is_letter(id[0]) ? id : "robot_" + id;
}

FunctionNames::FunctionNames(const Model& model) : model_(&model) {
  // The first frame with an identifier keeps it; a later one takes the smallest _k (k >= 2)
  // that is no frame's own identifier and not taken yet.
  std::set<std::string> taken;
  for (const Frame& frame : model.frames) taken.insert(c_identifier(frame.name));
  std::set<std::string> assigned;
  for (const Frame& frame : model.frames) {
    std::string id = c_identifier(frame.name);
    if (assigned.count(id)) {
      const std::string stem = id;
      for (int k = 2;; ++k) {
        id = stem + "_" + std::to_string(k);
        if (!taken.count(id) && !assigned.count(id)) break;
      }
    }
    assigned.insert(id);
    frame_of_identifier_[id] = int(identifiers_.size());
    identifiers_.push_back(id);
  }
}

int FunctionNames::frame(const std::string& link) const {
  const int index = model_->frame_index(link);
  if (index < 0) throw FunctionNameError("no link named '" + link + "'");
  return index;
}

std::string FunctionNames::plain(const FunctionName& f) const {
  std::string name = f.spec().name;
  if (f.spec().per_frame) name += "_" + identifiers_.at(std::size_t(f.frame));
  return name + suffix_of(f.derivative).plain;
}

std::string FunctionNames::spelled(const FunctionName& f) const {
  std::string name = f.spec().name;
  if (f.spec().per_frame) name += ":" + model_->frames.at(std::size_t(f.frame)).name;
  return name + suffix_of(f.derivative).spelled;
}

FunctionName FunctionNames::parse(const std::string& text) const {
  const FunctionName f = parse_any(text);
  if (model_->mimic && !available_with_mimic(f.kind))
    throw FunctionNameError(std::string(f.spec().name) +
                            " is not available with --mimic (docs/design.md \"Reduced models\")");
  return f;
}

FunctionName FunctionNames::parse_any(const std::string& text) const {
  const std::size_t colon = text.find(':');
  if (colon != std::string::npos) {
    // KIND:FRAME[:FORM] or KIND[:FORM]. A link name may itself hold ':' (URDF allows it), so
    // the form is only taken from the end.
    const std::string kind_name = text.substr(0, colon);
    std::string rest = text.substr(colon + 1);
    for (const FunctionSpec& s : catalogue()) {
      if (kind_name != s.name) continue;
      FunctionName f{s.kind, -1, DerivativeForm::none};
      for (const Suffix& suffix : kSuffixes) {
        const std::string form = suffix.spelled;
        if (form.empty()) continue;
        if (s.per_frame ? ends_with(rest, form) && model_->frame_index(rest) < 0
                        : rest == form.substr(1)) {
          f.derivative = suffix.form;
          rest = s.per_frame ? rest.substr(0, rest.size() - form.size()) : "";
          break;
        }
      }
      if (!s.per_frame) {
        if (!rest.empty())
          throw FunctionNameError("'" + text + "': " + s.name +
                                  " takes no frame (forms: :derivatives, :derivatives_raw)");
        return f;
      }
      f.frame = model_->frame_index(rest);
      if (f.frame < 0) throw FunctionNameError("'" + text + "': no link named '" + rest + "'");
      return f;
    }
    throw FunctionNameError("unknown function kind '" + kind_name + "' in '" + text + "'");
  }

  // A plain name: every (kind, frame, form) whose plain name is the text.
  std::vector<FunctionName> readings;
  for (const FunctionSpec& s : catalogue()) {
    for (const Suffix& suffix : kSuffixes) {
      const std::string tail = suffix.plain;
      if (!ends_with(text, tail)) continue;
      const std::string stem = text.substr(0, text.size() - tail.size());
      if (!s.per_frame) {
        if (stem == s.name) readings.push_back({s.kind, -1, suffix.form});
        continue;
      }
      const std::string head = std::string(s.name) + "_";
      if (!starts_with(stem, head)) continue;
      const auto it = frame_of_identifier_.find(stem.substr(head.size()));
      if (it != frame_of_identifier_.end()) readings.push_back({s.kind, it->second, suffix.form});
    }
  }
  if (readings.size() == 1) return readings.front();
  if (readings.empty()) throw FunctionNameError("unknown function '" + text + "'");
  std::vector<std::string> spellings;
  for (const FunctionName& f : readings) spellings.push_back(spelled(f));
  throw FunctionNameError("function name '" + text + "' reads more than one way: " +
                              quoted_list(spellings) + "; name one of these instead",
                          spellings);
}

std::vector<FunctionName> FunctionNames::frame_functions(
    const std::vector<std::string>& links) const {
  std::vector<FunctionName> functions;
  for (const std::string& link : links) {
    const int index = frame(link);
    for (const FunctionSpec& s : catalogue())
      if (s.per_frame && s.in_default_set)
        functions.push_back({s.kind, index, DerivativeForm::none});
  }
  return functions;
}

}  // namespace casadyn
