#pragma once
// The check config_fuzz and set_override_fuzz share: an AppConfig a reader accepted passes
// validate() and survives save -> load unchanged.
#include <string>

#include "app/config/app_config.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace ptnav::fuzz {

// Aborts (contract_broken) unless `c` is valid and app_config_to_yaml -> parse_app_config gives it back.
// `how` names what produced it ("accepted", "overrides gave").
inline void check_accepted_config(const app::AppConfig& c, const std::string& how) {
  const std::string problem = app::validate(c);
  if (!problem.empty()) contract_broken(how + " an invalid config: " + problem);
  app::AppConfig again;
  try {
    again = app::parse_app_config(app::app_config_to_yaml(c), "fuzz-roundtrip.yaml");
  } catch (const app::LoadError& e) {
    contract_broken(std::string("saved config does not load: ") + e.what());
  }
  if (!(again == c)) contract_broken("save -> load changed the config");
}

}  // namespace ptnav::fuzz
