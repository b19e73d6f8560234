// Fuzz target: `--set KEY=VALUE` (app/config/app_config.hpp, apply_override). The input is split
// at newlines into several overrides applied in order, as repeated --set options are.
// Contract: each override is a LoadError that leaves the config untouched, or gives a valid config
// that survives save -> load unchanged.
#include <cstdint>
#include <string>

#include "app/config/app_config.hpp"
#include "tests/fuzz/config_contract.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ptnav;
  const std::string text(reinterpret_cast<const char*>(data), size);
  app::AppConfig c;
  std::size_t pos = 0;
  // At most 16 overrides per input: each costs a YAML round trip of the whole config, and inputs of
  // hundreds of lines brought the rate down to a few inputs per second (no user passes that many).
  int applied = 0;
  while (pos <= text.size() && applied++ < 16) {
    const std::size_t nl = text.find('\n', pos);
    const std::string assignment = text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    const app::AppConfig before = c;
    try {
      app::apply_override(&c, assignment);
    } catch (const app::LoadError&) {
      if (!(c == before)) fuzz::contract_broken("a rejected override changed the config");
    }
    if (nl == std::string::npos) break;
    pos = nl + 1;
  }
  fuzz::check_accepted_config(c, "overrides gave");
  return 0;
}
