// Fuzz target: the control channel's message parser (app/net/control_protocol.hpp,
// parse_edit_message), which reads every byte a page sends over POST /api/edit and /api/ws.
// Contract: never throws; a rejected message has an error that starts with the field at fault
// ("field: reason"); an accepted one holds only finite numbers, only the fields its op takes, and
// its op and kind have wire names.
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "app/net/control_protocol.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

using ptnav::app::net::Op;

// True when every number inside `j` is finite (iteratively: the parser accepts deep nesting).
bool all_finite(const nlohmann::json& root) {
  std::vector<const nlohmann::json*> todo{&root};
  while (!todo.empty()) {
    const nlohmann::json* j = todo.back();
    todo.pop_back();
    if (j->is_number_float() && !std::isfinite(j->get<double>())) return false;
    if (j->is_structured()) {
      for (const auto& child : *j) todo.push_back(&child);
    }
  }
  return true;
}

bool finite(const std::optional<double>& v) { return !v || std::isfinite(*v); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ptnav;
  using namespace ptnav::app::net;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  ParseResult r;
  try {
    r = parse_edit_message(text);
  } catch (const std::exception& e) {
    fuzz::contract_broken(std::string("parse_edit_message threw: ") + e.what());
  }
  if (r.status != ParseStatus::kOk) {
    // "field: reason", the field a name or path (no empty field, no bare reason)
    const std::size_t colon = r.error.find(": ");
    if (r.error.empty() || colon == 0 || colon == std::string::npos) {
      fuzz::contract_broken("an error without its field: '" + r.error + "'");
    }
    return 0;
  }
  const EditMessage& m = r.message;
  if (op_name(m.op) == "?") fuzz::contract_broken("an accepted message with an op that has no name");
  if (m.kind && kind_name(*m.kind) == "?") fuzz::contract_broken("an accepted kind that has no name");
  if ((m.op == Op::kAdd) != m.kind.has_value()) fuzz::contract_broken("kind set on an op other than add, or add without it");
  if (!finite(m.x) || !finite(m.y) || !finite(m.yaw)) fuzz::contract_broken("a non-finite position or yaw");
  for (const auto* end : {&m.from, &m.to}) {
    if (*end) {
      for (double c : **end) {
        if (!std::isfinite(c)) fuzz::contract_broken("a non-finite measure end");
      }
    }
  }
  if (m.from.has_value() != m.to.has_value()) fuzz::contract_broken("measure with one end only");
  if (!all_finite(m.value)) fuzz::contract_broken("a non-finite number inside value");
  const bool takes_value = m.op == Op::kAdd || m.op == Op::kUpdate;
  if (!takes_value && !m.value.is_null()) fuzz::contract_broken("value set on an op that takes none");
  const bool takes_id = m.op == Op::kUpdate || m.op == Op::kMove || m.op == Op::kRotate || m.op == Op::kRemove ||
                        m.op == Op::kReorderGoal || m.op == Op::kSelect;
  if (!takes_id && !m.id.empty()) fuzz::contract_broken("id set on an op that takes none");
  if ((m.op == Op::kMove || m.op == Op::kSetStart) != (m.x.has_value() && m.y.has_value())) {
    fuzz::contract_broken("a position on an op that takes none, or move/set_start without one");
  }
  if (m.req != r.req) fuzz::contract_broken("the request number is not the one echoed");
  return 0;
}
