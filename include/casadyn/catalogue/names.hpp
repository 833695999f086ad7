// Function names (docs/catalogue.md "Names"): the one parser of catalogue names, used by eval,
// generate, the bench, the tests and the Python package, and the C identifiers of frames.
//
// A plain name is KIND, KIND_<identifier> for frame kinds, then "_derivatives" or
// "_derivatives_raw". It may read several ways (links foo and local_foo: jacobian_local_foo);
// such a name is refused, listing every reading. The spelling KIND:FRAME[:derivatives|
// :derivatives_raw] (KIND[:derivatives|:derivatives_raw] without a frame), FRAME the raw link
// name, is never ambiguous.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "casadyn/catalogue/catalogue.hpp"

namespace casadyn {

// A name made into C identifier characters: characters other than letters, digits and '_'
// become '_'. Used after a prefix (pose_<link>), so it may start with a digit.
std::string c_identifier(const std::string& name);

// The robot's name as the C identifier of generated files and symbols: c_identifier, and
// "robot_" in front where that does not start with a letter (CasADi's rule for names).
std::string robot_identifier(const std::string& robot_name);

// A name that is no catalogue function of the model, or reads as more than one.
class FunctionNameError : public std::invalid_argument {
 public:
  FunctionNameError(const std::string& message, std::vector<std::string> readings = {})
      : std::invalid_argument(message), readings_(std::move(readings)) {}
  // Where the name is ambiguous: every reading, spelled KIND:FRAME[:derivatives].
  const std::vector<std::string>& readings() const { return readings_; }

 private:
  std::vector<std::string> readings_;
};

// The names of one model's functions.
class FunctionNames {
 public:
  explicit FunctionNames(const Model& model);

  // Throws FunctionNameError for an unknown or ambiguous name, or (--mimic) a kind that is
  // not available_with_mimic.
  FunctionName parse(const std::string& text) const;
  // "jacobian_local_tool0_derivatives": the plain name, also the function's name and (after a
  // prefix) its C symbol.
  std::string plain(const FunctionName& f) const;
  // "jacobian_local:tool0:derivatives": the spelling that reads one way only.
  std::string spelled(const FunctionName& f) const;

  // The C identifier of each frame, in Model::frames order: c_identifier(link name), and where
  // that collides with an earlier frame's, the smallest free suffix _k, k >= 2.
  const std::vector<std::string>& identifiers() const { return identifiers_; }

  // The frame functions of the default set (pose_, jacobian_, jacobian_local_) of each link.
  // Throws FunctionNameError for an unknown link name.
  std::vector<FunctionName> frame_functions(const std::vector<std::string>& links) const;
  // The frame index of a link name; throws FunctionNameError where there is none.
  int frame(const std::string& link) const;

 private:
  FunctionName parse_any(const std::string& text) const;  // parse, any kind

  const Model* model_;
  std::vector<std::string> identifiers_;
  std::map<std::string, int> frame_of_identifier_;
};

}  // namespace casadyn
