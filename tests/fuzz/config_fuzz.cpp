// Fuzz target: the config reader (app/config/app_config.hpp, parse_app_config).
// Contract: a LoadError or a valid AppConfig; a valid one passes validate() and survives
// save -> load unchanged.
#include <cstdint>
#include <string>

#include "app/config/app_config.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ptnav;
  const std::string text(reinterpret_cast<const char*>(data), size);
  app::AppConfig c;
  try {
    c = app::parse_app_config(text, "fuzz.yaml");
  } catch (const app::LoadError&) {
    return 0;
  }
  const std::string problem = app::validate(c);
  if (!problem.empty()) fuzz::contract_broken("accepted an invalid config: " + problem);
  app::AppConfig again;
  try {
    again = app::parse_app_config(app::app_config_to_yaml(c), "fuzz-roundtrip.yaml");
  } catch (const app::LoadError& e) {
    fuzz::contract_broken(std::string("saved config does not load: ") + e.what());
  }
  if (!(again == c)) fuzz::contract_broken("save -> load changed the config");
  return 0;
}
