// Internal pieces of the URDF reader, shared between its source files.
#pragma once

#include <string>

#include "casadyn/urdf/urdf.hpp"

namespace tinyxml2 {
class XMLDocument;
}

namespace casadyn::urdf::detail {

// Throws the ParseError for `message` at `line` of `file`.
[[noreturn]] void fail(const std::string& file, int line, std::string element, std::string message);

// Reads links and joints from a parsed document: every element-level check (names, numbers,
// required elements and attributes), nothing that needs the whole tree.
Robot read_document(const tinyxml2::XMLDocument& document, const std::string& file);

// Checks the tree as a whole: parent and child links exist, one parent per link, no cycle,
// one root (which it sets), mimics name another existing joint.
void check_tree(Robot& robot);

// Why `inertial` is not physical (an eigenvalue below zero, or principal moments breaking the
// triangle inequality) beyond a tolerance of 1e-9 max(1, trace); empty if it is fine.
std::string inertia_problem(const Inertial& inertial);

}  // namespace casadyn::urdf::detail
