#include "raves/io/json_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>

#include "raves/core/error.hpp"
#include "raves/io/text_tokens.hpp"

namespace raves::io_detail {

namespace {

nlohmann::json scalarToJson(const YAML::Node& node) {
  const std::string& s = node.Scalar();
  if (node.Tag() == "!") return s;  // quoted: a string whatever it looks like
  if (s == "~" || s == "null" || s == "Null" || s == "NULL" || s.empty()) return nullptr;
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return std::numeric_limits<double>::quiet_NaN();
  if (s == ".inf" || s == "+.inf") return std::numeric_limits<double>::infinity();
  if (s == "-.inf") return -std::numeric_limits<double>::infinity();
  if (const auto i = parseUnsigned(s, std::numeric_limits<std::int64_t>::max())) return std::int64_t(*i);
  if (s.front() == '-')
    if (const auto i = parseUnsigned(s.substr(1), std::numeric_limits<std::int64_t>::max()))
      return -std::int64_t(*i);
  if (const auto d = parseDouble(s); d && s != "nan" && s != "inf" && s != "-inf") return *d;
  return s;
}

nlohmann::json yamlToJson(const YAML::Node& node, int depth) {
  if (depth > 64) throw std::runtime_error("nesting is too deep");
  switch (node.Type()) {
    case YAML::NodeType::Scalar: return scalarToJson(node);
    case YAML::NodeType::Sequence: {
      nlohmann::json array = nlohmann::json::array();
      for (const auto& item : node) array.push_back(yamlToJson(item, depth + 1));
      return array;
    }
    case YAML::NodeType::Map: {
      nlohmann::json object = nlohmann::json::object();
      for (const auto& kv : node) object[kv.first.as<std::string>()] = yamlToJson(kv.second, depth + 1);
      return object;
    }
    default: return nullptr;
  }
}

void emit(YAML::Emitter& out, const nlohmann::ordered_json& j) {
  if (j.is_object()) {
    out << YAML::BeginMap;
    for (const auto& [key, value] : j.items()) {
      out << YAML::Key << key << YAML::Value;
      emit(out, value);
    }
    out << YAML::EndMap;
  } else if (j.is_array()) {
    // Short numeric rows read best on one line ([r00, r01, r02, t0]).
    const bool flow = std::all_of(j.begin(), j.end(), [](const auto& v) { return v.is_number(); });
    if (flow) out << YAML::Flow;
    out << YAML::BeginSeq;
    for (const auto& value : j) emit(out, value);
    out << YAML::EndSeq;
  } else if (j.is_string()) {
    out << YAML::DoubleQuoted << j.get<std::string>();
  } else if (j.is_boolean()) {
    out << j.get<bool>();
  } else if (j.is_number_integer()) {
    out << j.get<std::int64_t>();
  } else if (j.is_number()) {
    out << YAML::Precision(17) << j.get<double>();
  } else {
    out << YAML::Null;
  }
}

}  // namespace

bool looksLikeJson(const std::string& text) {
  const auto t = trim(text);
  return !t.empty() && t.front() == '{';
}

nlohmann::json parseJsonOrYaml(const std::string& text, const std::string& source) {
  if (looksLikeJson(text)) {
    try {
      return nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(source, std::string("invalid JSON: ") + e.what());
    }
  }
  try {
    return yamlToJson(YAML::Load(text), 0);
  } catch (const std::exception& e) {  // YAML::Exception and the depth guard
    throw InputError(source, std::string("invalid YAML: ") + e.what());
  }
}

std::string toYaml(const nlohmann::ordered_json& document) {
  YAML::Emitter out;
  emit(out, document);
  return std::string(out.c_str()) + "\n";
}

}  // namespace raves::io_detail
