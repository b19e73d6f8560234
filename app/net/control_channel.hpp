#pragma once
// The control channel (protocol in app/net/PROTOCOL.md), served by the same civetweb server as
// the viewer page and its live stream:
//   GET  /api/scenario  the current state (handler's snapshot)
//   POST /api/edit      one message in, its answer out (Content-Type: application/json)
//   WS   /api/ws        messages in, answers out, and every change pushed to every page
// Requests from other hosts or from pages of another origin are refused (403); bodies above
// kMaxMessageBytes get 413. The handler is called from civetweb's threads, one call at a time
// (ops added with OpLane::kConcurrent do not take that turn).
// What goes to a WebSocket page (hello, answers, pushed events) is queued for that page and written
// by its own thread, so no caller ever waits for a socket (the control thread's run events, the
// supervision watchdog's telemetry): a page that stops reading holds up nobody. A page more than
// kPageQueueMessages or kPageQueueBytes behind is closed (close code 1008; our pages reconnect and
// get a fresh hello), so the memory held for pages stays below kPageQueueBytes (or one message, if
// larger) per open page, and civetweb's 16 worker threads bound the open pages.
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <map>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "app/net/control_protocol.hpp"

struct mg_connection;

namespace ptnav::app::rerun {
class LiveServer;
}

namespace ptnav::app::net {

// A WebSocket page's queue limits (see above): messages and bytes waiting to be written to it.
// The supervision telemetry (10 Hz) fills 512 messages in about 50 s of not reading.
inline constexpr std::size_t kPageQueueMessages = 512;
inline constexpr std::size_t kPageQueueBytes = 2u << 20;

// Counters of the channel's pages (stats()).
struct ChannelStats {
  int pages{0};                          // WebSocket pages connected now
  std::size_t queued_messages{0};        // waiting to be written, over all pages
  std::size_t queued_bytes{0};           // … their bytes
  std::int64_t pages_closed_behind{0};   // pages closed for being too far behind
  std::int64_t dropped_messages{0};      // messages not queued for such a page
};

// What the application answers to one message.
struct ControlReply {
  int http_status{200};                 // for POST /api/edit
  nlohmann::json answer;                // {"ok": …, …}; "v", "type" and "req" are added by the channel
  std::optional<nlohmann::json> event;  // pushed to every page when set (e.g. the new scenario)
};

// The application side of the channel: the editor protocol's operations (app/net/control_protocol.hpp).
// Either may be empty: then the editor's operations are refused (409) and the snapshot is {}.
struct ControlHandlers {
  std::function<ControlReply(const EditMessage&)> on_message;  // a parsed message
  std::function<nlohmann::json()> snapshot;                    // GET /api/scenario and the hello of a new page
};

// One more operation beside the editor's (e.g. a supervisor's "estop", "arm", "heartbeat"): the
// message object in (already checked: a JSON object within kMaxMessageBytes, "v" is
// kProtocolVersion, "op" is this op's name; the handler checks its own fields), the reply out.
// A kSerial op is called one message at a time, like ControlHandlers::on_message.
using OpHandler = std::function<ControlReply(const nlohmann::json& message)>;

// How an added op is called.
enum class OpLane {
  kSerial,      // one message at a time with the editor's operations (they share one lock)
  kConcurrent,  // at once, on the calling connection's thread, whatever else runs (an e-stop must
                // never wait behind a slow edit or save); the handler must be thread-safe
};

class ControlChannel final {
 public:
  // Adds the /api handlers to `server`, which must outlive the channel. The destructor stops the
  // server (no civetweb callback may outlive the channel).
  ControlChannel(rerun::LiveServer* server, ControlHandlers handlers);
  ~ControlChannel();
  ControlChannel(const ControlChannel&) = delete;
  ControlChannel& operator=(const ControlChannel&) = delete;

  // Registers `op` (answered by `handler` over both POST /api/edit and /api/ws). Another set of
  // operations is added beside the editor's this way without touching it; ops nobody registered
  // stay refused with "op: unknown operation …". Throws std::invalid_argument when `op` is one of
  // the editor protocol's ops or already registered. Thread-safe. `lane` says whether the op
  // waits for the editor's operations (kSerial) or not (kConcurrent).
  void add_op(const std::string& op, OpHandler handler, OpLane lane = OpLane::kSerial);
  // Sends `event` (gets "v" and "type" if missing) to every connected WebSocket page.
  void broadcast(nlohmann::json event);
  // WebSocket pages connected now.
  int pages() const;
  // The pages' queues and what was dropped.
  ChannelStats stats() const;

  struct Impl;  // civetweb callbacks' state (in the .cpp)
 private:
  std::shared_ptr<Impl> impl_;
  rerun::LiveServer* server_{nullptr};
};

}  // namespace ptnav::app::net
