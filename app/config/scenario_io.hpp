#pragma once
// Reading and writing scenario YAML files (schema in README.md, "Scenario files").
// Loading is strict: unknown keys, wrong types, missing required fields and NaN are LoadErrors
// naming file, line and field. Saving is lossless: load -> save -> load gives an equal Scenario.
#include <string>

#include "app/config/yaml_io.hpp"
#include "core/scenario/scenario.hpp"

namespace ptnav::app {

// Parses a scenario from YAML text; `file` names it in errors.
Scenario parse_scenario(const std::string& text, const std::string& file);
// Loads a scenario file. Also validates it (validate() in core), reporting the failing field's line.
Scenario load_scenario(const std::string& path);
// The YAML text of a scenario, in the canonical layout (doubles in shortest round-trip form).
std::string scenario_to_yaml(const Scenario& scenario);
// Writes a scenario atomically: on failure the previous file is untouched.
void save_scenario(const Scenario& scenario, const std::string& path);

// 1-based line of a field path ("obstacles[2].mesh.file") in a scenario file, 0 if not found.
int scenario_field_line(const std::string& path, const std::string& field);

// Resolves a scenario argument: an existing path, or a built-in name from config/scenarios/
// ("indoor" -> <source>/config/scenarios/indoor.yaml). Throws LoadError listing the built-ins.
std::string resolve_scenario_path(const std::string& name_or_path);
// True when `path` is one of the shipped scenarios of config/scenarios/ (the editor opens those as
// unsaved copies, so that a Save never overwrites them).
bool is_builtin_scenario(const std::string& path);

}  // namespace ptnav::app
