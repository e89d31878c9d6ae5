#pragma once
// One document model for the JSON and YAML files: YAML is converted to nlohmann::json on reading and emitted
// from it on writing, so each schema is coded once. Internal: included by io .cpp files only.
#include <nlohmann/json.hpp>
#include <string>

namespace raves::io_detail {

/// JSON text, or YAML text converted (plain scalars become numbers, booleans or null where they read as such;
/// quoted scalars stay strings). Throws InputError naming `source` on a syntax error.
nlohmann::json parseJsonOrYaml(const std::string& text, const std::string& source);
/// Block-style YAML of a JSON document, keys in insertion order (strings quoted, so they read back as strings).
std::string toYaml(const nlohmann::ordered_json& document);

/// Whether the text's first non-blank character opens a JSON object.
bool looksLikeJson(const std::string& text);

}  // namespace raves::io_detail
