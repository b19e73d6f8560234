// Fuzz target: the config reader (app/config/app_config.hpp, parse_app_config).
// Contract: a LoadError or a valid AppConfig; a valid one passes validate() and survives
// save -> load unchanged.
#include <cstdint>
#include <string>

#include "app/config/app_config.hpp"
#include "tests/fuzz/config_contract.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ptnav;
  const std::string text(reinterpret_cast<const char*>(data), size);
  app::AppConfig c;
  try {
    c = app::parse_app_config(text, "fuzz.yaml");
  } catch (const app::LoadError&) {
    return 0;
  }
  fuzz::check_accepted_config(c, "accepted");
  return 0;
}
