#include "app/net/control_channel.hpp"

#include <algorithm>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include <civetweb.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/rerun/live_server.hpp"

namespace ptnav::app::net {

namespace {

// One WebSocket page: what is queued for it and the thread that writes it. Nothing else writes to
// the connection, so a page that stops reading holds up only its own writer: every other caller
// (the control thread's run events, the supervision watchdog's telemetry, other pages' answers)
// only queues, never waits for a socket.
struct Page {
  explicit Page(mg_connection* c) : conn(c) {}
  mg_connection* conn;
  std::mutex m;
  std::condition_variable cv;
  std::deque<std::string> queue;  // guarded by m
  std::size_t bytes{0};           // in `queue`
  bool behind{false};             // a message did not fit: close the page (it reconnects, gets a fresh hello)
  bool closing{false};            // civetweb closed the connection: the writer ends
  bool failed{false};             // a write failed: nothing more is queued
  std::thread writer;

  // Queues `text`; false when the page is too far behind (the message is dropped).
  bool push(std::string text) {
    std::lock_guard lock(m);
    if (behind || closing || failed) return false;
    // one message always fits into an empty queue (a hello with a big scenario)
    if (!queue.empty() && (queue.size() >= kPageQueueMessages || bytes + text.size() > kPageQueueBytes)) {
      behind = true;
      queue.clear();
      bytes = 0;
      cv.notify_one();
      return false;
    }
    bytes += text.size();
    queue.push_back(std::move(text));
    cv.notify_one();
    return true;
  }

  void write_loop() {
    for (;;) {
      std::string text;
      {
        std::unique_lock lock(m);
        cv.wait(lock, [&] { return closing || behind || !queue.empty(); });
        if (closing) return;
        if (behind) break;
        text = std::move(queue.front());
        queue.pop_front();
        bytes -= text.size();
      }
      mg_lock_connection(conn);
      const int n = mg_websocket_write(conn, MG_WEBSOCKET_OPCODE_TEXT, text.data(), text.size());
      mg_unlock_connection(conn);
      if (n <= 0) {  // the connection is failing (or timed out): civetweb closes it (ws_close)
        std::unique_lock lock(m);
        failed = true;
        queue.clear();
        bytes = 0;
        cv.wait(lock, [&] { return closing; });
        return;
      }
    }
    {
      std::lock_guard lock(m);
      if (closing) return;
      queue.clear();
      bytes = 0;
    }
    spdlog::warn("control channel: closing a page that stopped reading (more than {} messages or {} MiB unread); "
                 "it may reconnect", kPageQueueMessages, kPageQueueBytes >> 20);
    // 1008 (policy violation): the page did not read what it was sent; it reconnects
    const char close_frame[] = "\x03\xf0too far behind";
    mg_lock_connection(conn);
    mg_websocket_write(conn, MG_WEBSOCKET_OPCODE_CONNECTION_CLOSE, close_frame, sizeof(close_frame) - 1);
    mg_unlock_connection(conn);
    std::unique_lock lock(m);
    cv.wait(lock, [&] { return closing; });
  }
};

}  // namespace

struct ControlChannel::Impl {
  ControlHandlers handlers;
  struct ExtraOp {
    OpHandler handler;
    OpLane lane{OpLane::kSerial};
  };
  std::map<std::string, std::shared_ptr<const ExtraOp>, std::less<>> extra_ops;  // add_op(); guarded by ops_m
  int port{0};
  std::mutex ops_m;                   // extra_ops (held only to look one up)
  std::mutex handler_m;               // one message at a time (the editor's ops and kSerial ops)
  mutable std::mutex pages_m;         // the page map and the counters
  std::map<const mg_connection*, std::shared_ptr<Page>> pages;
  std::int64_t pages_closed_behind{0};
  std::int64_t dropped_messages{0};
  bool closed{false};

  // The request comes from this machine and, if a browser says so, from our own page.
  bool allowed(const mg_connection* conn, std::string* why) const {
    const mg_request_info* info = mg_get_request_info(conn);
    const std::string remote = info != nullptr ? info->remote_addr : "";
    if (remote != "127.0.0.1" && remote != "::1") {
      *why = "only local clients may use the control channel";
      return false;
    }
    const char* origin = mg_get_header(conn, "Origin");
    if (origin != nullptr && std::strcmp(origin, "null") != 0) {
      const std::string o(origin);
      if (o != fmt::format("http://127.0.0.1:{}", port) && o != fmt::format("http://localhost:{}", port)) {
        *why = fmt::format("Origin '{}' is not this server's page", o);
        return false;
      }
    }
    return true;
  }

  // Handles one message text; the answer carries v, type and req.
  std::pair<int, nlohmann::json> handle(std::string_view text) {
    if (auto extra = handle_extra(text)) return *extra;
    const ParseResult parsed = parse_edit_message(text);
    ControlReply reply;
    if (parsed.status == ParseStatus::kOk && !handlers.on_message) {
      reply.http_status = 409;
      reply.answer = {{"ok", false}, {"error", fmt::format("op: '{}' is not available here (no editor in this session)",
                                                           op_name(parsed.message.op))}};
    } else if (parsed.status != ParseStatus::kOk) {
      reply.http_status = parsed.status == ParseStatus::kTooLarge ? 413 : 400;
      reply.answer = {{"ok", false}, {"error", parsed.error}};
      std::lock_guard lock(handler_m);
      if (handlers.snapshot) reply.answer["revision"] = handlers.snapshot().value("revision", 0);
    } else {
      std::lock_guard lock(handler_m);
      reply = handlers.on_message(parsed.message);
    }
    reply.answer["v"] = kProtocolVersion;
    reply.answer["type"] = "answer";
    if (parsed.req) reply.answer["req"] = *parsed.req;
    if (reply.event) broadcast(*reply.event);
    return {reply.http_status, reply.answer};
  }

  // A message whose op was registered with add_op: its handler's answer; nullopt for every other
  // text (the editor's parser answers those, including the errors).
  std::optional<std::pair<int, nlohmann::json>> handle_extra(std::string_view text) {
    if (text.size() > kMaxMessageBytes) return std::nullopt;
    nlohmann::json message = nlohmann::json::parse(text, nullptr, false);
    if (message.is_discarded() || !message.is_object()) return std::nullopt;
    const auto op = message.find("op");
    if (op == message.end() || !op->is_string()) return std::nullopt;
    const auto v = message.find("v");
    if (v == message.end() || !v->is_number_integer() || v->get<std::int64_t>() != kProtocolVersion) return std::nullopt;
    std::shared_ptr<const ExtraOp> extra;
    {
      std::lock_guard lock(ops_m);
      const auto it = extra_ops.find(op->get<std::string>());
      if (it == extra_ops.end()) return std::nullopt;
      extra = it->second;
    }
    ControlReply reply;
    if (extra->lane == OpLane::kConcurrent) {
      reply = extra->handler(message);  // no turn to wait for (a stop never queues behind a save)
    } else {
      std::lock_guard lock(handler_m);
      reply = extra->handler(message);
    }
    reply.answer["v"] = kProtocolVersion;
    reply.answer["type"] = "answer";
    if (const auto req = message.find("req"); req != message.end() && req->is_number_integer()) reply.answer["req"] = *req;
    if (reply.event) broadcast(*reply.event);
    return std::pair{reply.http_status, reply.answer};
  }

  // Queues `text` for one page (pages_m held).
  void queue_locked(Page* page, std::string text) {
    if (!page->push(std::move(text))) ++dropped_messages;
  }

  // Queues `text` for the page on `conn` (its answer); nothing if it is gone.
  void send(const mg_connection* conn, std::string text) {
    std::lock_guard lock(pages_m);
    if (const auto it = pages.find(conn); it != pages.end()) queue_locked(it->second.get(), std::move(text));
  }

  void broadcast(nlohmann::json event) {
    if (!event.contains("v")) event["v"] = kProtocolVersion;
    if (!event.contains("type")) event["type"] = "event";
    const std::string text = event.dump();
    std::lock_guard lock(pages_m);
    for (auto& [conn, page] : pages) queue_locked(page.get(), text);
  }

  ChannelStats stats() const {
    std::lock_guard lock(pages_m);
    ChannelStats st;
    st.pages = static_cast<int>(pages.size());
    st.pages_closed_behind = pages_closed_behind;
    st.dropped_messages = dropped_messages;
    for (const auto& [conn, page] : pages) {
      std::lock_guard plock(page->m);
      st.queued_bytes += page->bytes;
      st.queued_messages += page->queue.size();
    }
    return st;
  }
};

namespace {

using Impl = ControlChannel::Impl;

void reply_text(mg_connection* conn, int status, const std::string& text) {
  const char* reason = status == 200 ? "OK" : status == 400 ? "Bad Request" : status == 403 ? "Forbidden"
                       : status == 404 ? "Not Found" : status == 405 ? "Method Not Allowed" : status == 409 ? "Conflict"
                       : status == 413 ? "Payload Too Large" : status == 415 ? "Unsupported Media Type" : "Error";
  mg_printf(conn,
            "HTTP/1.1 %d %s\r\nContent-Type: application/json\r\nCache-Control: no-store\r\nContent-Length: %zu\r\n"
            "Connection: close\r\n\r\n",
            status, reason, text.size());
  mg_write(conn, text.data(), text.size());
}

void reply_json(mg_connection* conn, int status, const nlohmann::json& body) { reply_text(conn, status, body.dump()); }

nlohmann::json error_body(const std::string& error) {
  return {{"v", kProtocolVersion}, {"type", "answer"}, {"ok", false}, {"error", error}};
}

// civetweb runs the handlers on its worker threads, whose stack size is fixed when the library is
// built (Debian's: 102 400 bytes, read with pthread_getattr_np in a handler). What the handlers do — a whole scenario to and from YAML and JSON —
// goes deeper than that under AddressSanitizer (an edit overflowed it: `bash app/setup.sh
// asan-all`, control_channel_test, 2026-12-22), and a larger scenario could in a release build. So
// that work runs on a thread with the default stack (8 MB) while the worker waits; a thread start
// costs ~40 µs (start + join measured on this machine), against messages at human rates and an e-stop
// budget of milliseconds.
template <class F>
auto on_full_stack(F&& f) -> decltype(f()) {
  std::optional<decltype(f())> out;
  std::exception_ptr error;
  std::thread([&] {
    try {
      out.emplace(f());
    } catch (...) {
      error = std::current_exception();
    }
  }).join();
  if (error) std::rethrow_exception(error);
  return std::move(*out);
}

nlohmann::json snapshot_of(Impl* impl) {
  std::lock_guard lock(impl->handler_m);
  return impl->handlers.snapshot ? impl->handlers.snapshot() : nlohmann::json::object();
}

int scenario_handler(mg_connection* conn, void* cbdata) {
  auto* impl = static_cast<Impl*>(cbdata);
  const mg_request_info* info = mg_get_request_info(conn);
  if (std::strcmp(info->local_uri, "/api/scenario") != 0) return 0;  // civetweb matches by prefix
  std::string why;
  if (!impl->allowed(conn, &why)) return reply_json(conn, 403, error_body(why)), 403;
  if (std::strcmp(info->request_method, "GET") != 0) {
    return reply_json(conn, 405, error_body("method: use GET /api/scenario")), 405;
  }
  const std::string text = on_full_stack([&] {
    nlohmann::json body = snapshot_of(impl);
    body["v"] = kProtocolVersion;
    body["type"] = "scenario";
    return body.dump();
  });
  reply_text(conn, 200, text);
  return 200;
}

int edit_handler(mg_connection* conn, void* cbdata) {
  auto* impl = static_cast<Impl*>(cbdata);
  const mg_request_info* info = mg_get_request_info(conn);
  if (std::strcmp(info->local_uri, "/api/edit") != 0) return 0;
  std::string why;
  if (!impl->allowed(conn, &why)) return reply_json(conn, 403, error_body(why)), 403;
  if (std::strcmp(info->request_method, "POST") != 0) {
    return reply_json(conn, 405, error_body("method: use POST /api/edit with a JSON body")), 405;
  }
  // A JSON content type keeps other sites' pages out: browsers must ask first (CORS), and we never agree.
  const char* type = mg_get_header(conn, "Content-Type");
  if (type == nullptr || std::strncmp(type, "application/json", 16) != 0) {
    return reply_json(conn, 415, error_body("Content-Type: must be application/json")), 415;
  }
  if (info->content_length > static_cast<long long>(kMaxMessageBytes)) {
    // Read (and drop) what the client sends, up to a bound, so that it sees the answer rather
    // than a reset connection.
    char sink[16384];
    for (long long left = std::min<long long>(info->content_length, 16ll << 20); left > 0;) {
      const int n = mg_read(conn, sink, sizeof(sink));
      if (n <= 0) break;
      left -= n;
    }
    return reply_json(conn, 413, error_body(fmt::format("body: {} bytes, more than the limit of {} bytes",
                                                        info->content_length, kMaxMessageBytes))), 413;
  }
  std::string body;
  char buf[16384];
  while (body.size() <= kMaxMessageBytes) {
    const int n = mg_read(conn, buf, sizeof(buf));
    if (n <= 0) break;
    body.append(buf, static_cast<std::size_t>(n));
  }
  if (body.size() > kMaxMessageBytes) {
    return reply_json(conn, 413, error_body(fmt::format("body: more than the limit of {} bytes", kMaxMessageBytes))), 413;
  }
  const auto [status, answer] = on_full_stack([&] {
    auto [code, json] = impl->handle(body);
    return std::pair<int, std::string>(code, json.dump());
  });
  reply_text(conn, status, answer);
  return status;
}

int ws_connect(const mg_connection* conn, void* cbdata) {
  auto* impl = static_cast<Impl*>(cbdata);
  std::string why;
  if (!impl->allowed(conn, &why)) {
    spdlog::warn("control channel: WebSocket refused: {}", why);
    return 1;  // non-zero: civetweb closes the connection
  }
  return 0;
}

void ws_ready(mg_connection* conn, void* cbdata) {
  auto* impl = static_cast<Impl*>(cbdata);
  const std::string hello = on_full_stack([&] {
    nlohmann::json h = snapshot_of(impl);
    h["v"] = kProtocolVersion;
    h["type"] = "hello";
    return h.dump();
  });
  auto page = std::make_shared<Page>(conn);
  page->push(hello);
  page->writer = std::thread([p = page.get()] { p->write_loop(); });
  std::lock_guard lock(impl->pages_m);
  impl->pages.emplace(conn, std::move(page));
}

int ws_data(mg_connection* conn, int flags, char* data, size_t len, void* cbdata) {
  auto* impl = static_cast<Impl*>(cbdata);
  const int opcode = flags & 0x0f;
  if (opcode == MG_WEBSOCKET_OPCODE_CONNECTION_CLOSE) return 0;
  if (opcode != MG_WEBSOCKET_OPCODE_TEXT) return 1;  // pings are answered by civetweb; binary ignored
  const std::string answer = on_full_stack([&] { return impl->handle(std::string_view(data, len)).second.dump(); });
  impl->send(conn, answer);
  return 1;
}

void ws_close(const mg_connection* conn, void* cbdata) {
  auto* impl = static_cast<Impl*>(cbdata);
  std::shared_ptr<Page> page;
  {
    std::lock_guard lock(impl->pages_m);
    const auto it = impl->pages.find(conn);
    if (it == impl->pages.end()) return;
    page = std::move(it->second);
    impl->pages.erase(it);
  }
  bool behind = false;
  {
    std::lock_guard lock(page->m);
    behind = page->behind;
    page->closing = true;
    page->queue.clear();
    page->bytes = 0;
  }
  page->cv.notify_one();
  page->writer.join();  // the connection is not used after this callback returns
  if (behind) {
    std::lock_guard lock(impl->pages_m);
    ++impl->pages_closed_behind;
  }
}

}  // namespace

ControlChannel::ControlChannel(rerun::LiveServer* server, ControlHandlers handlers) : impl_(std::make_shared<Impl>()) {
  impl_->handlers = std::move(handlers);
  impl_->port = server->port();
  mg_context* ctx = server->civetweb_context();
  mg_set_request_handler(ctx, "/api/scenario", scenario_handler, impl_.get());
  mg_set_request_handler(ctx, "/api/edit", edit_handler, impl_.get());
  mg_set_websocket_handler(ctx, "/api/ws", ws_connect, ws_ready, ws_data, ws_close, impl_.get());
  server_ = server;
}

// civetweb calls into impl_ from its threads until it stops: stopping it first is the only way
// to be sure no callback is still running.
ControlChannel::~ControlChannel() { server_->stop(); }

void ControlChannel::add_op(const std::string& op, OpHandler handler, OpLane lane) {
  const std::string probe = nlohmann::json{{"v", kProtocolVersion}, {"op", op}}.dump();
  const ParseResult parsed = parse_edit_message(probe);
  if (parsed.status == ParseStatus::kOk || parsed.error.rfind("op: unknown", 0) != 0)
    throw std::invalid_argument(fmt::format("ControlChannel::add_op: '{}' is an editor operation", op));
  if (!handler) throw std::invalid_argument(fmt::format("ControlChannel::add_op: '{}' has no handler", op));
  std::lock_guard lock(impl_->ops_m);
  if (!impl_->extra_ops.emplace(op, std::make_shared<const Impl::ExtraOp>(Impl::ExtraOp{std::move(handler), lane})).second)
    throw std::invalid_argument(fmt::format("ControlChannel::add_op: '{}' is registered already", op));
}

void ControlChannel::broadcast(nlohmann::json event) { impl_->broadcast(std::move(event)); }

int ControlChannel::pages() const {
  std::lock_guard lock(impl_->pages_m);
  return static_cast<int>(impl_->pages.size());
}

ChannelStats ControlChannel::stats() const { return impl_->stats(); }

}  // namespace ptnav::app::net
