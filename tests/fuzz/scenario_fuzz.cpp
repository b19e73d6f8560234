// Fuzz target: the scenario reader (app/config/scenario_io.hpp, parse_scenario).
// Contract: a LoadError or a valid Scenario; a valid one passes validate(), holds no NaN and
// survives save -> load unchanged.
#include <cstdint>
#include <string>

#include "app/config/scenario_io.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ptnav;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Scenario s;
  try {
    s = app::parse_scenario(text, "fuzz.yaml");
  } catch (const app::LoadError& e) {
    // Never a made-up line 0 ("fuzz.yaml:0: ..."): a line or none.
    if (std::string(e.what()).rfind("fuzz.yaml:0:", 0) == 0) {
      fuzz::contract_broken(std::string("line 0 in an error: ") + e.what());
    }
    return 0;
  }
  const std::string problem = validate(s);
  if (!problem.empty()) fuzz::contract_broken("accepted an invalid scenario: " + problem);
  Scenario again;
  try {
    again = app::parse_scenario(app::scenario_to_yaml(s), "fuzz-roundtrip.yaml");
  } catch (const app::LoadError& e) {
    fuzz::contract_broken(std::string("saved scenario does not load: ") + e.what());
  }
  if (!(again == s)) {
    fuzz::contract_broken("save -> load changed the scenario:\n--- saved\n" + app::scenario_to_yaml(s) +
                          "--- saved again after loading\n" + app::scenario_to_yaml(again));
  }
  return 0;
}
