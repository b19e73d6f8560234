#pragma once
// A validator for the subset of JSON Schema (draft 2020-12) that ptnav's report schemas use
// (app/nav/run_report.schema.json, app/cli/commands/plan.schema.json, walk.schema.json):
// type, enum, const, minimum, maximum, properties, required, additionalProperties (bool),
// items, prefixItems, minItems, maxItems, oneOf, $ref to "#/$defs/NAME"; annotations ($schema, $id,
// title, description, $defs) are ignored. Any other keyword is reported as an error, so a schema
// cannot rely on something this validator would silently skip.
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ptnav::testing {

// Loads a schema file (relative to the repository root, the tests' working directory).
inline nlohmann::json load_schema(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the schema " + path);
  return nlohmann::json::parse(in);
}

namespace detail {

inline bool has_type(const nlohmann::json& v, const std::string& t) {
  if (t == "null") return v.is_null();
  if (t == "boolean") return v.is_boolean();
  if (t == "integer") return v.is_number_integer();
  if (t == "number") return v.is_number();
  if (t == "string") return v.is_string();
  if (t == "array") return v.is_array();
  if (t == "object") return v.is_object();
  throw std::runtime_error("schema: unknown type '" + t + "'");
}

inline void validate(const nlohmann::json& root, const nlohmann::json& schema, const nlohmann::json& v,
                     const std::string& where, std::vector<std::string>* errors) {
  static const std::set<std::string> kKnown = {
      "$schema", "$id", "title", "description", "$defs", "type", "enum", "const", "minimum", "maximum", "properties",
      "required", "additionalProperties", "items", "prefixItems", "minItems", "maxItems", "oneOf", "$ref"};
  const std::string at = where.empty() ? "(root)" : where;
  for (const auto& [k, _] : schema.items())
    if (!kKnown.count(k)) errors->push_back(at + ": schema keyword '" + k + "' is not supported by the test validator");
  if (schema.contains("$ref")) {
    const std::string ref = schema["$ref"].get<std::string>();
    const std::string prefix = "#/$defs/";
    if (ref.rfind(prefix, 0) != 0 || !root["$defs"].contains(ref.substr(prefix.size()))) {
      errors->push_back(at + ": unresolvable $ref " + ref);
      return;
    }
    validate(root, root["$defs"][ref.substr(prefix.size())], v, where, errors);
  }
  if (schema.contains("type")) {
    const nlohmann::json& t = schema["type"];
    bool ok = false;
    if (t.is_string()) ok = has_type(v, t.get<std::string>());
    for (const auto& x : t.is_array() ? t : nlohmann::json::array()) ok = ok || has_type(v, x.get<std::string>());
    if (!ok) {
      errors->push_back(at + ": " + v.dump().substr(0, 60) + " is not of type " + t.dump());
      return;
    }
  }
  if (schema.contains("enum")) {
    bool ok = false;
    for (const auto& e : schema["enum"]) ok = ok || e == v;
    if (!ok) errors->push_back(at + ": " + v.dump() + " is not one of " + schema["enum"].dump());
  }
  if (schema.contains("const") && schema["const"] != v)
    errors->push_back(at + ": " + v.dump().substr(0, 60) + " is not " + schema["const"].dump());
  if (v.is_number()) {
    if (schema.contains("minimum") && v.get<double>() < schema["minimum"].get<double>())
      errors->push_back(at + ": " + v.dump() + " < minimum " + schema["minimum"].dump());
    if (schema.contains("maximum") && v.get<double>() > schema["maximum"].get<double>())
      errors->push_back(at + ": " + v.dump() + " > maximum " + schema["maximum"].dump());
  }
  if (v.is_object()) {
    for (const auto& r : schema.value("required", nlohmann::json::array()))
      if (!v.contains(r.get<std::string>())) errors->push_back(at + ": required key '" + r.get<std::string>() + "' missing");
    const nlohmann::json props = schema.value("properties", nlohmann::json::object());
    for (const auto& [k, x] : v.items()) {
      if (props.contains(k))
        validate(root, props[k], x, where + "/" + k, errors);
      else if (schema.contains("additionalProperties") && !schema["additionalProperties"].get<bool>())
        errors->push_back(at + ": key '" + k + "' is not in the schema");
    }
  }
  if (v.is_array()) {
    if (schema.contains("minItems") && v.size() < schema["minItems"].get<std::size_t>())
      errors->push_back(at + ": " + std::to_string(v.size()) + " items < minItems " + schema["minItems"].dump());
    if (schema.contains("maxItems") && v.size() > schema["maxItems"].get<std::size_t>())
      errors->push_back(at + ": " + std::to_string(v.size()) + " items > maxItems " + schema["maxItems"].dump());
    const std::size_t n_prefix = schema.contains("prefixItems") ? schema["prefixItems"].size() : 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string wi = where + "/" + std::to_string(i);
      if (i < n_prefix)
        validate(root, schema["prefixItems"][i], v[i], wi, errors);
      else if (schema.contains("items"))
        validate(root, schema["items"], v[i], wi, errors);
    }
  }
  if (schema.contains("oneOf")) {
    int matches = 0;
    for (const auto& alt : schema["oneOf"]) {
      std::vector<std::string> e;
      validate(root, alt, v, where, &e);
      matches += e.empty() ? 1 : 0;
    }
    if (matches != 1) errors->push_back(at + ": matches " + std::to_string(matches) + " of the oneOf alternatives, not 1");
  }
}

}  // namespace detail

// Every way `doc` breaks `schema` ("/goals/0/time_s: \"x\" is not of type [\"number\",\"null\"]"); empty = valid.
inline std::vector<std::string> schema_errors(const nlohmann::json& schema, const nlohmann::json& doc) {
  std::vector<std::string> errors;
  detail::validate(schema, schema, doc, "", &errors);
  return errors;
}

// The errors as one message for a test's failure output ("" when valid).
inline std::string schema_report(const nlohmann::json& schema, const nlohmann::json& doc) {
  std::ostringstream s;
  for (const std::string& e : schema_errors(schema, doc)) s << e << "\n";
  return s.str();
}

}  // namespace ptnav::testing
