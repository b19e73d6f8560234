#pragma once
// Runs the independent decoder (tests/web/rrd_decode.cjs: npm apache-arrow reads each chunk's
// IPC payload) on an .rrd file and returns its JSON. Fails the test if it cannot decode.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/test_support.hpp"

namespace ptnav::testing::rrd {

inline nlohmann::json independent_decode(const std::string& path) {
  const CommandResult r = run_command("node tests/web/rrd_decode.cjs '" + path + "'");
  if (r.status != 0) {
    ADD_FAILURE() << "independent decode of " << path << " failed (needs node and `npm ci` in assets/web):\n" << r.output;
    return nlohmann::json::object();
  }
  return nlohmann::json::parse(r.output);
}

// All ArrowMsg chunks of `doc` for entity `path` (with leading '/').
inline std::vector<nlohmann::json> chunks_of(const nlohmann::json& doc, const std::string& path) {
  std::vector<nlohmann::json> out;
  for (const auto& m : doc["messages"]) {
    if (m["kind"] == "ArrowMsg" && m["chunk"]["entity_path"] == path) out.push_back(m["chunk"]);
  }
  return out;
}

// The field description of column `name` in `chunk`, or null.
inline nlohmann::json field_of(const nlohmann::json& chunk, const std::string& name) {
  for (const auto& f : chunk["fields"]) if (f["name"] == name) return f;
  return nullptr;
}

}  // namespace ptnav::testing::rrd
