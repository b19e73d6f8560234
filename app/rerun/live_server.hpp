#pragma once
// The live viewer page: a local web server (civetweb) that serves assets/web/ (our page with
// @rerun-io/web-viewer 0.33.0) and the recording at /recording.rrd, either a file (`ptnav view`)
// or the live stream of a running command (a growing HTTP response with chunked transfer that the
// page opens with follow_if_http, README.md §8.2).
//
// Late joiners get the stream header, store info, blueprint and all static chunks, then the
// most recent temporal chunks (bounded by history_bytes). Each page has a bounded queue: when a
// page is too slow (or gone), its temporal messages are dropped, counted and logged; the producer
// never waits for a page.
#include <cstdint>
#include <memory>
#include <string>

#include "app/rerun/sinks.hpp"

struct mg_context;  // civetweb

namespace ptnav::app::rerun {

// Cannot listen on the requested address/port (in use, no permission).
class ListenError : public SinkError {
 public:
  using SinkError::SinkError;
};

// Settings of the viewer page server.
struct LiveServerOptions {
  std::string bind_address{"127.0.0.1"};      // local only by default
  int port{9090};                             // 0 = any free port
  std::string web_root;                       // empty = default_web_root()
  std::size_t history_bytes{64u << 20};       // temporal messages kept for late joiners
  std::size_t always_bytes{256u << 20};       // static/store messages kept for late joiners
  std::size_t page_queue_bytes{32u << 20};    // per-page backlog before its messages are dropped
};

// Counters of the live stream.
struct LiveServerStats {
  std::int64_t pages_connected{0};   // stream requests served so far
  std::int64_t pages_active{0};      // streams open now
  std::int64_t dropped_messages{0};  // temporal messages not sent to a too-slow page
};

// The directory of the viewer page: $PTNAV_WEB_ROOT, else <source>/assets/web.
std::string default_web_root();

// Checks that `path` starts like an .rrd stream (the "RRF2" header); throws std::invalid_argument
// naming the file and what was found otherwise, std::runtime_error if it cannot be read.
void check_rrd_file(const std::string& path);

// A running server. Non-copyable; stopping (destructor) ends every open stream.
class LiveServer final {
 public:
  // Starts listening; throws ListenError (port in use …) or SinkError (page not installed).
  explicit LiveServer(LiveServerOptions options);
  ~LiveServer();
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;

  // The port actually bound (useful with port 0).
  int port() const { return port_; }
  // The page's address, e.g. http://127.0.0.1:9090/
  std::string url() const;
  // Serves the file `path` at /recording.rrd (view mode).
  void serve_file(const std::string& path);
  // A sink whose messages are streamed at /recording.rrd to every connected page (live mode).
  std::unique_ptr<RrdSink> make_sink();
  LiveServerStats stats() const;
  // Ends every stream and stops serving (idempotent; the destructor calls it).
  void stop();
  // The civetweb server (nullptr once stopped), for app/net to add its own handlers (/api/...) beside the stream.
  ::mg_context* civetweb_context() const { return ctx_; }

  struct Hub;  // shared state of the stream (defined in the .cpp)
 private:
  LiveServerOptions options_;
  std::shared_ptr<Hub> hub_;
  ::mg_context* ctx_{nullptr};
  int port_{0};
};

}  // namespace ptnav::app::rerun
