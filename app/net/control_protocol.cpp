#include "app/net/control_protocol.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <set>

#include <fmt/format.h>

namespace ptnav::app::net {
namespace {

struct OpInfo {
  Op op;
  std::string_view name;
  std::set<std::string_view> fields;  // besides v, op, req
};

const std::array<OpInfo, 18>& ops() {
  static const std::array<OpInfo, 18> table{{
      {Op::kGet, "get", {}},
      {Op::kAdd, "add", {"kind", "value"}},
      {Op::kUpdate, "update", {"id", "value"}},
      {Op::kMove, "move", {"id", "position"}},
      {Op::kRotate, "rotate", {"id", "yaw"}},
      {Op::kRemove, "remove", {"id"}},
      {Op::kSetStart, "set_start", {"pose"}},
      {Op::kReorderGoal, "reorder_goal", {"id", "index"}},
      {Op::kUndo, "undo", {}},
      {Op::kRedo, "redo", {}},
      {Op::kSave, "save", {"path", "force"}},
      {Op::kLoad, "load", {"path"}},
      {Op::kNew, "new", {}},
      {Op::kRun, "run", {}},
      {Op::kStop, "stop", {}},
      {Op::kReset, "reset", {}},
      {Op::kSelect, "select", {"id"}},
      {Op::kMeasure, "measure", {"from", "to"}},
  }};
  return table;
}

constexpr std::array<std::pair<ItemKind, std::string_view>, 9> kKinds{{
    {ItemKind::kGoal, "goal"}, {ItemKind::kBox, "box"}, {ItemKind::kCylinder, "cylinder"},
    {ItemKind::kMesh, "mesh"}, {ItemKind::kRamp, "ramp"}, {ItemKind::kPlank, "plank"},
    {ItemKind::kRough, "rough"}, {ItemKind::kKick, "kick"}, {ItemKind::kDrag, "drag"},
}};

// First non-finite number inside a JSON value, as a path suffix; nullopt when all are finite.
std::optional<std::string> non_finite(const nlohmann::json& j, const std::string& path) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) return path;
  if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (auto p = non_finite(j[i], fmt::format("{}[{}]", path, i))) return p;
    }
  }
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) {
      if (auto p = non_finite(v, path + "." + k)) return p;
    }
  }
  return std::nullopt;
}

// Deepest nesting of [ and { in `text`, outside strings (the text need not be valid JSON).
int nesting_depth(std::string_view text) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

// A key as the error names it: as it is when it is a plain name, else as a JSON string (an empty
// key, or one with ": " in it, would otherwise not read as "field: reason").
std::string field_name(const std::string& key) {
  const bool plain = !key.empty() && std::all_of(key.begin(), key.end(), [](unsigned char c) {
    return std::isalnum(c) != 0 || c == '_' || c == '-' || c == '.';
  });
  return plain ? key : nlohmann::json(key).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

struct Fail {
  ParseStatus status;
  std::string error;
};

double number(const nlohmann::json& j, const std::string& field) {
  if (!j.is_number()) throw Fail{ParseStatus::kBadField, field + ": expected a number"};
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw Fail{ParseStatus::kBadField, field + ": must be finite"};
  return v;
}

std::int64_t integer(const nlohmann::json& j, const std::string& field) {
  if (!j.is_number_integer()) throw Fail{ParseStatus::kBadField, field + ": expected an integer"};
  return j.get<std::int64_t>();
}

std::string text_of(const nlohmann::json& j, const std::string& field) {
  if (!j.is_string()) throw Fail{ParseStatus::kBadField, field + ": expected a string"};
  return j.get<std::string>();
}

std::vector<double> numbers(const nlohmann::json& j, const std::string& field, std::size_t n) {
  if (!j.is_array() || j.size() != n) throw Fail{ParseStatus::kBadField, fmt::format("{}: expected {} numbers", field, n)};
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(number(j[i], fmt::format("{}[{}]", field, i)));
  return out;
}

}  // namespace

std::string_view op_name(Op op) {
  for (const auto& o : ops()) {
    if (o.op == op) return o.name;
  }
  return "?";
}

std::string_view kind_name(ItemKind kind) {
  for (const auto& [k, n] : kKinds) {
    if (k == kind) return n;
  }
  return "?";
}

ParseResult parse_edit_message(std::string_view text) {
  ParseResult result;
  if (text.size() > kMaxMessageBytes) {
    result.status = ParseStatus::kTooLarge;
    result.error = fmt::format("message: {} bytes, more than the limit of {} bytes", text.size(), kMaxMessageBytes);
    return result;
  }
  if (const int depth = nesting_depth(text); depth > kMaxNestingDepth) {
    result.status = ParseStatus::kMalformed;
    result.error = fmt::format("message: nested {} levels deep, more than the limit of {}", depth, kMaxNestingDepth);
    return result;
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {
    result.status = ParseStatus::kMalformed;
    result.error = fmt::format("message: not valid JSON ({})", e.what());
    return result;
  }
  try {
    if (!j.is_object()) throw Fail{ParseStatus::kMalformed, "message: expected a JSON object"};
    if (j.contains("req")) result.req = integer(j["req"], "req");
    EditMessage& m = result.message;
    m.req = result.req;
    if (!j.contains("v")) throw Fail{ParseStatus::kBadField, "v: required (the protocol version, 1)"};
    if (!j["v"].is_number_integer() || j["v"].get<std::int64_t>() != kProtocolVersion) {
      throw Fail{ParseStatus::kBadField, fmt::format("v: unsupported protocol version {} (this server speaks 1)", j["v"].dump())};
    }
    if (!j.contains("op")) throw Fail{ParseStatus::kBadField, "op: required"};
    const std::string op = text_of(j["op"], "op");
    const OpInfo* info = nullptr;
    for (const auto& o : ops()) {
      if (o.name == op) info = &o;
    }
    if (info == nullptr) {
      std::string names;
      for (const auto& o : ops()) names += (names.empty() ? "" : ", ") + std::string(o.name);
      throw Fail{ParseStatus::kBadField, fmt::format("op: unknown operation '{}' (expected one of {})", op, names)};
    }
    m.op = info->op;
    for (const auto& [key, value] : j.items()) {
      if (key == "v" || key == "op" || key == "req") continue;
      if (!info->fields.contains(key)) {
        // an empty key is named as "" so the error still starts with the field at fault
        throw Fail{ParseStatus::kBadField, fmt::format("{}: unknown field for op '{}'", field_name(key), op)};
      }
    }
    auto required = [&](const char* key) -> const nlohmann::json& {
      if (!j.contains(key)) throw Fail{ParseStatus::kBadField, fmt::format("{}: required for op '{}'", key, op)};
      return j[key];
    };
    if (info->fields.contains("kind")) {
      const std::string kind = text_of(required("kind"), "kind");
      for (const auto& [k, n] : kKinds) {
        if (n == kind) m.kind = k;
      }
      if (!m.kind) {
        throw Fail{ParseStatus::kBadField, fmt::format("kind: unknown kind '{}' (expected goal, box, cylinder, mesh, "
                                                       "ramp, plank, rough, kick or drag)", kind)};
      }
    }
    if (m.op == Op::kSelect) {
      if (j.contains("id")) m.id = text_of(j["id"], "id");
    } else if (info->fields.contains("id")) {
      m.id = text_of(required("id"), "id");
    }
    if (m.op == Op::kMeasure && (j.contains("from") || j.contains("to"))) {
      const auto a = numbers(required("from"), "from", 3);
      const auto b = numbers(required("to"), "to", 3);
      m.from = std::array<double, 3>{a[0], a[1], a[2]};
      m.to = std::array<double, 3>{b[0], b[1], b[2]};
    }
    if (info->fields.contains("value")) {
      m.value = required("value");
      if (auto p = non_finite(m.value, "value")) throw Fail{ParseStatus::kBadField, *p + ": must be finite"};
    }
    if (info->fields.contains("position")) {
      const auto p = numbers(required("position"), "position", 2);
      m.x = p[0];
      m.y = p[1];
    }
    if (info->fields.contains("yaw")) m.yaw = number(required("yaw"), "yaw");
    if (info->fields.contains("pose")) {
      const auto p = numbers(required("pose"), "pose", 3);
      m.x = p[0];
      m.y = p[1];
      m.yaw = p[2];
    }
    if (info->fields.contains("index")) m.index = integer(required("index"), "index");
    if (info->fields.contains("path")) {
      if (m.op == Op::kLoad) m.path = text_of(required("path"), "path");
      else if (j.contains("path")) m.path = text_of(j["path"], "path");
    }
    if (info->fields.contains("force") && j.contains("force")) {
      if (!j["force"].is_boolean()) throw Fail{ParseStatus::kBadField, "force: expected true or false"};
      m.force = j["force"].get<bool>();
    }
  } catch (const Fail& f) {
    result.status = f.status;
    result.error = f.error;
  } catch (const nlohmann::json::exception& e) {
    result.status = ParseStatus::kBadField;
    result.error = fmt::format("message: {}", e.what());
  }
  return result;
}

}  // namespace ptnav::app::net
