#pragma once
// One editing session: the live document behind the control channel. Answers each message
// (app/net/control_protocol.hpp), pushes every accepted change to every page, and tells its
// listeners (the viewer logger, a running simulation) about it. Thread-safe.
#include <functional>
#include <mutex>
#include <vector>

#include "app/editor/scenario_document.hpp"
#include "app/net/control_channel.hpp"

namespace ptnav::app::editor {

// HTTP status of an edit outcome.
int http_status(EditStatus status);

class EditSession final {
 public:
  // Called after an accepted change, with the session's lock held (keep it short).
  using Listener = std::function<void(const ScenarioDocument& doc, const net::EditMessage& cause)>;
  // Handles run, stop and reset (nullptr: refused with 409).
  using RunControl = std::function<net::ControlReply(const net::EditMessage&)>;
  // Draws view-only state (select, measure) in the viewer, under the session's lock.
  using ViewControl = std::function<void(const ScenarioDocument& doc, const net::EditMessage&)>;

  explicit EditSession(ScenarioDocument document);

  // The channel's handlers (bind them to a ControlChannel).
  net::ControlHandlers handlers();
  void add_listener(Listener listener);
  void set_run_control(RunControl control);
  void set_view_control(ViewControl control);

  // Applies one message as the channel would (tests and in-process callers).
  net::ControlReply handle(const net::EditMessage& message);
  // The state as GET /api/scenario returns it.
  nlohmann::json snapshot() const;
  // Runs f on the document under the lock.
  void with_document(const std::function<void(ScenarioDocument*)>& f);

 private:
  mutable std::mutex m_;
  ScenarioDocument doc_;
  std::vector<Listener> listeners_;
  RunControl run_control_;
  ViewControl view_control_;
};

}  // namespace ptnav::app::editor
