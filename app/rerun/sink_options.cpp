#include "app/rerun/sink_options.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <thread>

#include <spdlog/spdlog.h>

#include "app/rerun/entities.hpp"

namespace ptnav::app::rerun {
namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted.store(true); }

std::string make_recording_id(const std::string& name) {
  const auto now = std::chrono::system_clock::now();
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(now.time_since_epoch()).count();
  return name + "-" + fmt::format("{:x}", ns);
}

}  // namespace

void add_sink_options(CLI::App* cmd, SinkOptions* o) {
  cmd->add_option("--rrd", o->rrd_path, "record for the Rerun viewer to FILE.rrd, or '-' for stdout (| rerun -)");
  cmd->add_option_function<std::vector<std::string>>(
         "--serve",
         [o](const std::vector<std::string>& v) {
           o->serve = true;
           if (!v.empty() && !v[0].empty()) {
             try {
               o->port = std::stoi(v[0]);
             } catch (const std::exception&) {
               throw CLI::ValidationError("--serve", "port '" + v[0] + "' is not a number");
             }
             if (o->port < 0 || o->port > 65535) throw CLI::ValidationError("--serve", "port " + v[0] + " is not in 0..65535");
           }
         },
         "serve the live viewer page on http://127.0.0.1:PORT/ (default 9090; 0 = any free port)")
      ->expected(0, 1);
  cmd->add_option("--serve-bind", o->bind_address, "address the viewer page listens on (default 127.0.0.1)");
  cmd->add_option_function<std::vector<std::string>>(
         "--realtime",
         [o](const std::vector<std::string>& v) {
           o->realtime_factor = 1.0;
           if (!v.empty() && !v[0].empty()) o->realtime_factor = std::stod(v[0]);
           if (!(o->realtime_factor > 0.0)) throw CLI::ValidationError("--realtime", "factor must be > 0");
         },
         "pace the run to FACTOR x wall-clock time (default 1) to watch it live")
      ->expected(0, 1);
  cmd->add_option("--serve-linger", o->linger_s, "after the run keep serving the page S seconds (default: until Ctrl-C)");
  cmd->add_flag("--rrd-lz4", o->lz4, "compress recorded chunks with LZ4");
}

std::unique_ptr<RecordingSession> RecordingSession::open(const SinkOptions& options, const std::string& name) {
  if (options.rrd_path.empty() && !options.serve) return nullptr;
  std::unique_ptr<RecordingSession> s(new RecordingSession());
  s->options_ = options;
  RecordingOptions ro;
  ro.lz4 = options.lz4;
  ro.realtime_factor = options.realtime_factor;
  // Open the outputs first, so that a bad path or a busy port fails before any work is done.
  std::unique_ptr<RrdSink> file;
  if (options.rrd_path == "-") {
    file = std::make_unique<StdoutSink>(ro.lz4);
  } else if (!options.rrd_path.empty()) {
    file = std::make_unique<FileSink>(options.rrd_path, ro.lz4);
  }
  if (options.serve) {
    LiveServerOptions lo;
    lo.port = options.port;
    lo.bind_address = options.bind_address;
    s->server_ = std::make_unique<LiveServer>(lo);
    // Printed on stderr (stdout may carry the .rrd stream); tests read the port from this line.
    spdlog::info("viewer page: {}", s->server_->url());
  }
  s->rec_ = std::make_unique<RecordingStream>(std::string(kApplicationId), make_recording_id(name), ro);
  if (file) s->rec_->add_sink(std::move(file));
  if (s->server_) s->rec_->add_sink(s->server_->make_sink());
  s->rec_->send_default_blueprint();
  RecordingInfo info;
  info.name = "ptnav " + name;
  info.start_time_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                           std::chrono::system_clock::now().time_since_epoch()).count();
  s->rec_->log_static(entities::kProperties, info);
  s->rec_->log_static(entities::kWorld, ViewCoordinates::right_hand_z_up());
  return s;
}

RecordingSession::~RecordingSession() {
  if (!finished_ && rec_) rec_->close();
}

void RecordingSession::finish() {
  if (finished_) return;
  finished_ = true;
  rec_->close();
  if (server_) {
    const auto st = server_->stats();
    spdlog::info("run finished; {} page(s) connected, {} message(s) dropped for slow pages", st.pages_connected,
                 st.dropped_messages);
    if (options_.linger_s != 0.0) {
      if (options_.linger_s < 0.0) {
        spdlog::info("still serving {} - press Ctrl-C to stop", server_->url());
      }
      wait_for_interrupt(options_.linger_s);
    }
  }
}

void wait_for_interrupt(double seconds) {
  g_interrupted.store(false);
  auto old_int = std::signal(SIGINT, on_interrupt);
  auto old_term = std::signal(SIGTERM, on_interrupt);
  const auto start = std::chrono::steady_clock::now();
  while (!g_interrupted.load()) {
    if (seconds >= 0.0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >= seconds) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
}

}  // namespace ptnav::app::rerun
