#pragma once
// The viewer options every command that runs something adds in one call:
//   --rrd FILE | -      record to a file, or to stdout (`ptnav … --rrd - | rerun -`)
//   --serve [PORT]      serve the live viewer page on 127.0.0.1:PORT (default 9090; 0 = any free port)
//   --realtime [X]      pace the run to X × wall-clock time on sim_time (default 1), to watch it live
//   --serve-linger S    after the run keep serving for S seconds (default: until Ctrl-C)
//   --rrd-lz4           compress chunks with LZ4
// Usage in a command:
//   SinkOptions sinks; add_sink_options(cmd, &sinks);
//   ... in the callback:  auto session = RecordingSession::open(sinks, "study-ptc");
//   if (session) session->rec().log(...);   session->finish();
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "app/rerun/live_server.hpp"
#include "app/rerun/recording.hpp"

namespace ptnav::app::rerun {

// What the user asked for on the command line.
struct SinkOptions {
  std::string rrd_path;        // --rrd: file path, "-" for stdout, empty = none
  bool serve{false};           // --serve given
  int port{9090};              // --serve PORT
  std::string bind_address{"127.0.0.1"};  // --serve-bind
  double realtime_factor{0.0}; // --realtime; 0 = as fast as possible
  double linger_s{-1.0};       // --serve-linger; < 0 = until Ctrl-C
  bool lz4{false};             // --rrd-lz4
  bool operator==(const SinkOptions&) const = default;
};

// Adds the options above to `cmd`, filling *options.
void add_sink_options(CLI::App* cmd, SinkOptions* options);

// The application id of every ptnav recording.
inline constexpr std::string_view kApplicationId = "ptnav";

// A command's recording with its sinks (file/stdout and/or live page server).
class RecordingSession final {
 public:
  // Opens the sinks that `options` asks for; nullptr if none. `name` names the recording
  // (shown in the viewer) and starts its id. Sends the default blueprint, Z-up world and
  // RecordingInfo. Throws SinkError/ListenError on an unwritable path or a port in use.
  static std::unique_ptr<RecordingSession> open(const SinkOptions& options, const std::string& name);
  ~RecordingSession();
  RecordingSession(const RecordingSession&) = delete;
  RecordingSession& operator=(const RecordingSession&) = delete;

  RecordingStream& rec() { return *rec_; }
  // Closes the recording (the file appears under its name); if serving, keeps serving for
  // linger_s (or until SIGINT/SIGTERM) so late pages can still open the whole run.
  void finish();
  // The live server, or nullptr.
  LiveServer* server() { return server_.get(); }

 private:
  RecordingSession() = default;
  SinkOptions options_;
  std::unique_ptr<LiveServer> server_;
  std::unique_ptr<RecordingStream> rec_;
  bool finished_{false};
};

// Blocks until SIGINT/SIGTERM or `seconds` elapse (seconds < 0: only the signal).
void wait_for_interrupt(double seconds);

}  // namespace ptnav::app::rerun
