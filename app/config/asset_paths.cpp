#include "app/config/asset_paths.hpp"

#include <filesystem>
#include <system_error>
#include <vector>

#include "physics/input_error.hpp"

#ifndef PTNAV_SOURCE_DIR
#error "PTNAV_SOURCE_DIR must be defined for this file (app/config/CMakeLists.txt)"
#endif

namespace ptnav::app {

std::string source_dir() { return PTNAV_SOURCE_DIR; }

std::string source_path(const std::string& relative) { return source_dir() + "/" + relative; }

std::string resolve_scenario_file(const std::string& file, const std::string& scenario_file,
                                  const std::string& field) {
  namespace fs = std::filesystem;
  // The candidates, in the documented order.
  std::vector<fs::path> tried;
  const fs::path p(file);
  if (p.is_absolute()) {
    tried.push_back(p);
  } else {
    if (!scenario_file.empty()) tried.push_back(fs::path(scenario_file).parent_path() / p);
    tried.push_back(fs::path(source_dir()) / p);
    tried.push_back(p);
  }
  // The first regular file wins.
  std::string looked;
  for (const fs::path& t : tried) {
    std::error_code ec;
    if (fs::is_regular_file(t, ec)) return t.lexically_normal().string();
    looked += (looked.empty() ? "" : ", ") + t.lexically_normal().string();
  }
  throw physics::InputError(scenario_file.empty() ? std::string("<scenario>") : scenario_file, field,
                            "no such mesh file '" + file + "' (looked in " + looked + ")");
}

std::function<std::string(const std::string& file, const std::string& field)> scenario_file_resolver(
    const std::string& scenario_file) {
  return [scenario_file](const std::string& file, const std::string& field) {
    return resolve_scenario_file(file, scenario_file, field);
  };
}

}  // namespace ptnav::app
