#pragma once
// The control channel's message format, protocol version 1 (app/net/PROTOCOL.md): one JSON object
// per message, the same over `POST /api/edit` and the WebSocket `/api/ws`. Parsing is a pure
// function (no sockets, no state) so a fuzz target can drive it directly.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace ptnav::app::net {

// The protocol version every message carries as "v".
inline constexpr int kProtocolVersion = 1;
// Largest message accepted [bytes] (HTTP body or WebSocket message).
inline constexpr std::size_t kMaxMessageBytes = 1u << 20;
// Deepest nesting of arrays and objects accepted (a scenario item needs 4). Deeper messages are
// refused before parsing: the JSON library copies and frees values recursively, so 1 MiB of '['
// would overflow the stack of the server thread.
inline constexpr int kMaxNestingDepth = 32;

// What a message asks for.
enum class Op {
  kGet,          // the scenario as JSON (also GET /api/scenario)
  kAdd,          // kind + value: a new goal, obstacle, terrain item or disturbance
  kUpdate,       // id + value: replace an item's fields (same kind)
  kMove,         // id + position [x, y]
  kRotate,       // id + yaw
  kRemove,       // id
  kSetStart,     // pose [x, y, yaw]
  kReorderGoal,  // id + index: move a goal to that place in the visiting order
  kUndo,
  kRedo,
  kSave,         // optional path, relative to the scenario's folder; optional force (see ScenarioDocument)
  kLoad,         // path, relative to the scenario's folder
  kNew,          // an empty scenario
  kRun,          // start a simulated run of the scenario as edited (edit mode)
  kStop,         // stop the run
  kReset,        // stop and put the robot back to the start pose
  kSelect,       // optional id: draw the selection overlay around it (absent or "": none); not an edit
  kMeasure,      // optional from, to [x, y, z]: draw the measuring line (absent: none); not an edit
};

// Item kinds of `add`.
enum class ItemKind { kGoal, kBox, kCylinder, kMesh, kRamp, kPlank, kRough, kKick, kDrag };

// One parsed request. Only the fields its op allows are set.
struct EditMessage {
  Op op{Op::kGet};
  std::optional<std::int64_t> req;       // echoed in the answer
  std::optional<ItemKind> kind;          // add
  std::string id;                        // update, move, rotate, remove, reorder_goal
  nlohmann::json value;                  // add, update: the item's fields as in the YAML (null if absent)
  std::optional<double> x, y;            // move: position [m]; set_start: pose x, y [m]
  std::optional<double> yaw;             // rotate, set_start [rad]
  std::optional<std::int64_t> index;     // reorder_goal: new 0-based place
  std::string path;                      // save (optional), load
  bool force{false};                     // save: overwrite a file changed on disk since it was opened or saved
  std::optional<std::array<double, 3>> from, to;  // measure: the line's ends in W [m]
};

// Outcome of parsing.
enum class ParseStatus { kOk, kMalformed, kTooLarge, kBadField };

struct ParseResult {
  ParseStatus status{ParseStatus::kOk};
  std::string error;     // "field: reason" when status != kOk
  EditMessage message;   // valid when status == kOk
  std::optional<std::int64_t> req;  // the request number, when one could be read (to echo even on errors)
};

// Parses one message. Rejects: non-JSON or non-object text, more than kMaxMessageBytes, nesting
// deeper than kMaxNestingDepth, a missing
// or wrong "v", an unknown "op", fields the op does not take, wrong types, non-finite numbers.
// Never throws.
[[nodiscard]] ParseResult parse_edit_message(std::string_view text);

// Names used on the wire.
std::string_view op_name(Op op);
std::string_view kind_name(ItemKind kind);

}  // namespace ptnav::app::net
