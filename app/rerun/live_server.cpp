#include "app/rerun/live_server.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>

#include <civetweb.h>
#include <spdlog/spdlog.h>

#include "app/config/asset_paths.hpp"

namespace ptnav::app::rerun {
namespace {

using Bytes = std::vector<std::uint8_t>;
using SharedBytes = std::shared_ptr<const Bytes>;

// One connected page's queue.
struct Page {
  std::mutex m;
  std::condition_variable cv;
  std::deque<SharedBytes> queue;
  std::size_t queued_bytes{0};
  bool finished{false};  // the producer closed the stream: send what is queued, then end
  std::int64_t dropped{0};
  int id{0};
};

}  // namespace

struct LiveServer::Hub {
  LiveServerOptions options;
  mutable std::mutex m;
  std::vector<SharedBytes> always;  // store info, blueprint, static chunks (in order)
  std::size_t always_size{0};
  bool always_full_warned{false};
  std::deque<SharedBytes> history;  // recent temporal chunks
  std::size_t history_size{0};
  std::vector<std::shared_ptr<Page>> pages;
  bool finished{false};
  std::string file_path;  // view mode: the file served at /recording.rrd
  std::atomic<bool> stopping{false};
  LiveServerStats stats;
  int next_page_id{1};

  void publish(const EncodedMessage& msg) {
    auto bytes = std::make_shared<const Bytes>(msg.bytes);
    std::lock_guard lock(m);
    if (msg.retention == Retention::kAlways) {
      if (always_size + bytes->size() <= options.always_bytes) {
        always.push_back(bytes);
        always_size += bytes->size();
      } else if (!always_full_warned) {
        always_full_warned = true;
        spdlog::warn("live viewer: more than {} MiB of static data; pages that connect later miss the rest",
                     options.always_bytes >> 20);
      }
    } else {
      history.push_back(bytes);
      history_size += bytes->size();
      while (history_size > options.history_bytes && !history.empty()) {
        history_size -= history.front()->size();
        history.pop_front();
      }
    }
    for (const auto& p : pages) {
      std::lock_guard pl(p->m);
      if (msg.retention == Retention::kHistory && p->queued_bytes + bytes->size() > options.page_queue_bytes) {
        ++p->dropped;
        ++stats.dropped_messages;
        if (p->dropped == 1 || p->dropped % 1000 == 0) {
          spdlog::warn("live viewer: page {} is too slow, {} messages dropped for it so far", p->id, p->dropped);
        }
        continue;
      }
      p->queue.push_back(bytes);
      p->queued_bytes += bytes->size();
      p->cv.notify_one();
    }
  }

  void finish() {
    std::lock_guard lock(m);
    finished = true;
    for (const auto& p : pages) {
      std::lock_guard pl(p->m);
      p->finished = true;
      p->cv.notify_one();
    }
  }

  // Registers a page with the backlog already queued.
  std::shared_ptr<Page> join() {
    auto p = std::make_shared<Page>();
    std::lock_guard lock(m);
    p->id = next_page_id++;
    const auto h = stream_header(false);
    p->queue.push_back(std::make_shared<const Bytes>(h.begin(), h.end()));
    for (const auto& b : always) p->queue.push_back(b);
    for (const auto& b : history) p->queue.push_back(b);
    for (const auto& b : p->queue) p->queued_bytes += b->size();
    p->finished = finished;
    pages.push_back(p);
    ++stats.pages_connected;
    ++stats.pages_active;
    return p;
  }

  void leave(const std::shared_ptr<Page>& p) {
    std::lock_guard lock(m);
    std::erase(pages, p);
    --stats.pages_active;
  }
};

namespace {

// A sink that publishes into the hub; close() ends the streams of all pages.
class LiveSink final : public RrdSink {
 public:
  explicit LiveSink(std::shared_ptr<LiveServer::Hub> hub) : hub_(std::move(hub)) {}
  void write(const EncodedMessage& m) override { hub_->publish(m); }
  void close() override { hub_->finish(); }
 private:
  std::shared_ptr<LiveServer::Hub> hub_;
};

int stream_handler(struct mg_connection* conn, void* cbdata) {
  auto* hub = static_cast<LiveServer::Hub*>(cbdata);
  std::string file;
  {
    std::lock_guard lock(hub->m);
    file = hub->file_path;
  }
  const mg_request_info* info = mg_get_request_info(conn);
  if (info == nullptr || info->local_uri == nullptr || std::strcmp(info->local_uri, "/recording.rrd") != 0) return 0;
  if (!file.empty()) {
    mg_send_mime_file(conn, file.c_str(), "application/octet-stream");
    return 200;
  }
  mg_printf(conn,
            "HTTP/1.1 200 OK\r\nContent-Type: application/octet-stream\r\nCache-Control: no-store\r\n"
            "Transfer-Encoding: chunked\r\nConnection: close\r\n\r\n");
  const std::shared_ptr<Page> page = hub->join();
  spdlog::info("live viewer: page {} connected", page->id);
  // Queued messages go out coalesced, at most every kSendInterval: the viewer handles each HTTP
  // read as one piece of work per frame, so thousands of tiny chunks would make it crawl.
  constexpr auto kSendInterval = std::chrono::milliseconds(200);
  constexpr std::size_t kMaxChunk = 4u << 20;
  bool ok = true;
  std::vector<SharedBytes> batch;
  Bytes out;
  while (ok && !hub->stopping.load()) {
    bool done = false;
    const auto woke = std::chrono::steady_clock::now();
    {
      std::unique_lock lock(page->m);
      page->cv.wait_for(lock, std::chrono::milliseconds(200),
                        [&] { return !page->queue.empty() || page->finished || hub->stopping.load(); });
      batch.assign(page->queue.begin(), page->queue.end());
      page->queue.clear();
      page->queued_bytes = 0;
      done = page->finished;
    }
    for (std::size_t i = 0; i < batch.size() && ok; ++i) {
      out.insert(out.end(), batch[i]->begin(), batch[i]->end());
      if (out.size() >= kMaxChunk || i + 1 == batch.size()) {
        ok = mg_send_chunk(conn, reinterpret_cast<const char*>(out.data()), static_cast<unsigned>(out.size())) >= 0;
        out.clear();
      }
    }
    batch.clear();
    if (done) break;
    std::this_thread::sleep_until(woke + kSendInterval);
  }
  if (ok) mg_send_chunk(conn, "", 0);  // end of the chunked response: the viewer sees the source finish
  hub->leave(page);
  spdlog::info("live viewer: page {} {}", page->id, ok ? "done" : "disconnected");
  return 200;
}

// The web viewer imports "./re_viewer" without extension (README.md §8.1).
int re_viewer_js_handler(struct mg_connection* conn, void* cbdata) {
  const auto* root = static_cast<const std::string*>(cbdata);
  // civetweb matches handlers by prefix: leave re_viewer.js, re_viewer_bg.wasm … to the file server.
  const mg_request_info* info = mg_get_request_info(conn);
  if (info == nullptr || info->local_uri == nullptr ||
      std::strcmp(info->local_uri, "/node_modules/@rerun-io/web-viewer/re_viewer") != 0) {
    return 0;
  }
  const std::string path = *root + "/node_modules/@rerun-io/web-viewer/re_viewer.js";
  mg_send_mime_file(conn, path.c_str(), "text/javascript");
  return 200;
}

int log_message(const struct mg_connection*, const char* message) {
  spdlog::debug("civetweb: {}", message);
  return 1;
}

}  // namespace

std::string default_web_root() {
  if (const char* env = std::getenv("PTNAV_WEB_ROOT"); env != nullptr && *env != '\0') return env;
  return source_path("assets/web");
}

void check_rrd_file(const std::string& path) {
  // A missing or unreadable file is bad input (exit 2), like any other wrong argument.
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw std::invalid_argument("'" + path + "': no such file");
  if (std::filesystem::is_directory(path, ec)) throw std::invalid_argument("'" + path + "' is a directory, not an .rrd recording");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read '" + path + "'");
  char head[12] = {};
  in.read(head, sizeof(head));
  const auto n = in.gcount();
  if (n < 12 || std::memcmp(head, "RRF2", 4) != 0) {
    std::string found;
    for (std::streamsize i = 0; i < std::min<std::streamsize>(n, 4); ++i) {
      const char c = head[i];
      found += (c >= 32 && c < 127) ? std::string(1, c) : fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
    }
    throw std::invalid_argument("'" + path + "' is not an .rrd recording (expected the header \"RRF2\", found \"" +
                                found + "\")");
  }
  if (head[9] != 2) {
    throw std::invalid_argument("'" + path + "': unsupported .rrd serializer " + std::to_string(head[9]) +
                                " (expected 2 = protobuf, Rerun >= 0.23)");
  }
}

LiveServer::LiveServer(LiveServerOptions options) : options_(std::move(options)), hub_(std::make_shared<Hub>()) {
  if (options_.web_root.empty()) options_.web_root = default_web_root();
  const std::string wasm = options_.web_root + "/node_modules/@rerun-io/web-viewer/re_viewer_bg.wasm";
  if (!std::filesystem::exists(options_.web_root + "/index.html") || !std::filesystem::exists(wasm)) {
    throw SinkError("the viewer page is not installed in '" + options_.web_root +
                    "' (missing index.html or node_modules); run `bash app/setup.sh deps` (npm ci in assets/web)");
  }
  if (options_.port < 0 || options_.port > 65535) {
    throw std::invalid_argument("port " + std::to_string(options_.port) + " is out of range 0..65535");
  }
  hub_->options = options_;
  mg_init_library(0);
  const std::string listen = options_.bind_address + ":" + std::to_string(options_.port);
  const char* cfg[] = {"listening_ports", listen.c_str(),
                       "document_root", options_.web_root.c_str(),
                       "num_threads", "16",
                       "enable_directory_listing", "no",
                       "extra_mime_types", ".wasm=application/wasm,.js=text/javascript,.mjs=text/javascript",
                       "enable_keep_alive", "yes",
                       nullptr};
  mg_callbacks callbacks{};
  callbacks.log_message = log_message;
  mg_init_data init{};
  init.callbacks = &callbacks;
  init.user_data = nullptr;
  init.configuration_options = cfg;
  char error_text[256] = {};
  unsigned error_code = 0;
  mg_error_data error{};
  error.code = &error_code;
  error.text = error_text;
  error.text_buffer_size = sizeof(error_text);
  ctx_ = mg_start2(&init, &error);
  if (ctx_ == nullptr) {
    throw ListenError("cannot serve the viewer on " + listen + ": " +
                      (error_text[0] != '\0' ? std::string(error_text) : std::string("unknown error")) +
                      " (is the port in use? try another with --serve PORT / --port PORT)");
  }
  mg_server_port ports[4] = {};
  const int n = mg_get_server_ports(ctx_, 4, ports);
  port_ = n > 0 ? ports[0].port : options_.port;
  mg_set_request_handler(ctx_, "/recording.rrd", stream_handler, hub_.get());
  mg_set_request_handler(ctx_, "/node_modules/@rerun-io/web-viewer/re_viewer", re_viewer_js_handler, &options_.web_root);
}

LiveServer::~LiveServer() { stop(); }

void LiveServer::stop() {
  hub_->stopping.store(true);
  hub_->finish();
  if (ctx_ != nullptr) mg_stop(ctx_);
  ctx_ = nullptr;
}

std::string LiveServer::url() const { return "http://" + options_.bind_address + ":" + std::to_string(port_) + "/"; }

void LiveServer::serve_file(const std::string& path) {
  std::lock_guard lock(hub_->m);
  hub_->file_path = std::filesystem::absolute(path).string();
}

std::unique_ptr<RrdSink> LiveServer::make_sink() { return std::make_unique<LiveSink>(hub_); }

LiveServerStats LiveServer::stats() const {
  std::lock_guard lock(hub_->m);
  return hub_->stats;
}

}  // namespace ptnav::app::rerun
