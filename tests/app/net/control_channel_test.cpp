// The control channel over real HTTP and WebSocket on 127.0.0.1: the answers, the status codes,
// the limits, the origin rule, and every page getting every change.
#include "app/net/control_channel.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <malloc.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <thread>

#include <civetweb.h>
#include <gtest/gtest.h>

#include "app/backends/a1/fake_a1.hpp"
#include "app/backends/sim/sim_backend.hpp"
#include "app/editor/edit_session.hpp"
#include "app/rerun/live_server.hpp"
#include "app/supervision/supervision_session.hpp"
#include "tests/test_support.hpp"

namespace ptnav::app::net {
namespace {

struct Response {
  int status{0};
  std::string body;
  nlohmann::json json() const { return nlohmann::json::parse(body); }
};

// One HTTP/1.1 request on a fresh socket; reads until the server closes.
Response http(int port, const std::string& method, const std::string& path, const std::string& body = "",
              const std::string& extra_headers = "Content-Type: application/json\r\n") {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0) {
    ::close(fd);
    return {};
  }
  const std::string req = method + " " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n" +
                          extra_headers + "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  std::size_t sent = 0;
  while (sent < req.size()) {
    const ssize_t n = ::send(fd, req.data() + sent, req.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;
    sent += static_cast<std::size_t>(n);
  }
  std::string raw;
  char buf[65536];
  timeval tv{5, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
  for (;;) {
    const ssize_t n = ::recv(fd, buf, sizeof(buf), 0);
    if (n <= 0) break;
    raw.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  Response r;
  if (raw.size() > 12) r.status = std::stoi(raw.substr(9, 3));
  const std::size_t at = raw.find("\r\n\r\n");
  if (at != std::string::npos) r.body = raw.substr(at + 4);
  return r;
}

// A WebSocket page: collects what the server sends.
struct WsPage {
  std::mutex m;
  std::condition_variable cv;
  std::deque<nlohmann::json> got;
  mg_connection* conn{nullptr};

  static int on_data(mg_connection*, int flags, char* data, size_t len, void* self) {
    auto* p = static_cast<WsPage*>(self);
    if ((flags & 0x0f) == MG_WEBSOCKET_OPCODE_TEXT) {
      std::lock_guard lock(p->m);
      p->got.push_back(nlohmann::json::parse(std::string(data, len)));
      p->cv.notify_all();
    }
    return 1;
  }
  static void on_close(const mg_connection*, void*) {}

  bool open(int port, const char* origin = nullptr) {
    char err[256] = {};
    conn = mg_connect_websocket_client("127.0.0.1", port, 0, err, sizeof(err), "/api/ws", origin, on_data, on_close, this);
    return conn != nullptr;
  }
  void send(const std::string& text) { mg_websocket_client_write(conn, MG_WEBSOCKET_OPCODE_TEXT, text.data(), text.size()); }
  // The next message whose "type" is `type`.
  std::optional<nlohmann::json> next(const std::string& type, double seconds = 5.0) {
    std::unique_lock lock(m);
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
      for (auto it = got.begin(); it != got.end(); ++it) {
        if ((*it)["type"] == type) {
          nlohmann::json j = *it;
          got.erase(it);
          return j;
        }
      }
      if (cv.wait_until(lock, end) == std::cv_status::timeout) return std::nullopt;
    }
  }
  ~WsPage() {
    if (conn != nullptr) mg_close_connection(conn);
  }
};

class ControlChannelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("ptnav_channel_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    rerun::LiveServerOptions o;
    o.port = 0;
    server_ = std::make_unique<rerun::LiveServer>(o);
    session_ = std::make_unique<editor::EditSession>(editor::ScenarioDocument::empty(dir_.string()));
    channel_ = std::make_unique<ControlChannel>(server_.get(), session_->handlers());
    port_ = server_->port();
  }
  void TearDown() override {
    channel_.reset();
    session_.reset();
    server_.reset();
  }
  Response edit(const std::string& body) { return http(port_, "POST", "/api/edit", body); }
  std::int64_t revision() { return http(port_, "GET", "/api/scenario").json()["revision"]; }

  std::filesystem::path dir_;
  std::unique_ptr<rerun::LiveServer> server_;
  std::unique_ptr<editor::EditSession> session_;
  std::unique_ptr<ControlChannel> channel_;
  int port_{0};
};

TEST_F(ControlChannelTest, CurlWalkthroughOverHttp) {
  Response r = edit(R"({"v":1,"req":1,"op":"add","kind":"box","value":{"center":[1,2,0.5],"size":[1,1,1]}})");
  ASSERT_EQ(r.status, 200) << r.body;
  nlohmann::json j = r.json();
  EXPECT_EQ(j["ok"], true);
  EXPECT_EQ(j["revision"], 1);
  EXPECT_EQ(j["req"], 1);
  EXPECT_EQ(j["v"], 1);
  const std::string id = j["id"];
  ASSERT_EQ(edit(R"({"v":1,"op":"move","id":")" + id + R"(","position":[3,3]})").status, 200);
  ASSERT_EQ(edit(R"({"v":1,"op":"undo"})").status, 200);
  ASSERT_EQ(edit(R"({"v":1,"op":"redo"})").status, 200);
  ASSERT_EQ(edit(R"({"v":1,"op":"add","kind":"goal","value":{"position":[6,-2],"yaw":0.5}})").status, 200);
  r = edit(R"({"v":1,"op":"save","path":"walk.yaml"})");
  ASSERT_EQ(r.status, 200) << r.body;
  const nlohmann::json s = http(port_, "GET", "/api/scenario").json();
  EXPECT_EQ(s["revision"], 5);
  EXPECT_EQ(s["dirty"], false);
  EXPECT_EQ(s["scenario"]["obstacles"][0]["id"], id);
  EXPECT_EQ(s["scenario"]["obstacles"][0]["box"]["center"], nlohmann::json::array({3.0, 3.0, 0.5}));
  EXPECT_EQ(s["scenario"]["goals"][0]["yaw"], 0.5);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "walk.yaml"));
}

TEST_F(ControlChannelTest, BadRequestsGet4xxAndLeaveTheRevision) {
  ASSERT_EQ(edit(R"({"v":1,"op":"add","kind":"goal","value":[1,1]})").status, 200);
  struct Case {
    std::string body;
    int status;
    std::string headers;
  };
  const std::string json = "Content-Type: application/json\r\n";
  const std::vector<Case> cases{
      {"{not json", 400, json},
      {R"({"v":1,"op":"explode"})", 400, json},
      {R"({"v":1,"op":"add","kind":"box","value":{"center":[1,1,0.5],"size":[NaN,1,1]}})", 400, json},
      {R"({"v":1,"op":"add","kind":"box","value":{"center":[1,1,0.5],"size":[-1,1,1]}})", 400, json},
      {R"({"v":1,"op":"add","kind":"box","value":{"center":[1,1,0.5],"size":[1,1,1]},"extra":true})", 400, json},
      {R"({"v":1,"op":"move","id":"nope-1","position":[1,1]})", 404, json},
      {R"({"v":1,"op":"save","path":"../../etc/x.yaml"})", 403, json},
      {R"({"v":1,"op":"load","path":"/etc/passwd.yaml"})", 403, json},
      {R"({"v":1,"op":"redo"})", 409, json},
      {R"({"v":1,"op":"undo"})", 415, "Content-Type: text/plain\r\n"},
      {R"({"v":1,"op":"undo"})", 403, json + "Origin: http://evil.example\r\n"},
      {R"({"v":1,"op":"new","pad":")" + std::string(kMaxMessageBytes + 10, 'x') + "\"}", 413, json},
  };
  for (const Case& c : cases) {
    const Response r = http(port_, "POST", "/api/edit", c.body, c.headers);
    EXPECT_EQ(r.status, c.status) << c.body.substr(0, 80) << " -> " << r.body.substr(0, 200);
    if (r.status != 0 && !r.body.empty()) {
      const nlohmann::json j = r.json();
      EXPECT_EQ(j["ok"], false);
      EXPECT_FALSE(j["error"].get<std::string>().empty());
    }
    EXPECT_EQ(revision(), 1) << c.body.substr(0, 80);
  }
  EXPECT_EQ(http(port_, "GET", "/api/edit").status, 405);
}

TEST_F(ControlChannelTest, EveryPageGetsEveryChange) {
  WsPage a, b;
  ASSERT_TRUE(a.open(port_));
  ASSERT_TRUE(b.open(port_, nullptr));
  ASSERT_TRUE(a.next("hello"));
  ASSERT_TRUE(b.next("hello"));
  a.send(R"({"v":1,"req":5,"op":"add","kind":"box","value":{"center":[1,2,0.5],"size":[1,1,1]}})");
  const auto answer = a.next("answer");
  ASSERT_TRUE(answer);
  EXPECT_EQ((*answer)["req"], 5);
  EXPECT_EQ((*answer)["ok"], true);
  for (WsPage* p : {&a, &b}) {
    const auto ev = p->next("scenario");
    ASSERT_TRUE(ev);
    EXPECT_EQ((*ev)["revision"], 1);
    EXPECT_EQ((*ev)["scenario"]["obstacles"].size(), 1u);
  }
  // an edit over HTTP reaches the WebSocket pages too; an error answers only its sender
  ASSERT_EQ(edit(R"({"v":1,"op":"undo"})").status, 200);
  EXPECT_EQ((*b.next("scenario"))["revision"], 2);
  b.send(R"({"v":1,"req":6,"op":"remove","id":"x"})");
  const auto err = b.next("answer");
  ASSERT_TRUE(err);
  EXPECT_EQ((*err)["ok"], false);
  EXPECT_EQ((*err)["req"], 6);
  EXPECT_NE((*err)["error"].get<std::string>().find("id"), std::string::npos);
  EXPECT_EQ(channel_->pages(), 2);
}

TEST_F(ControlChannelTest, AWebSocketFromAnotherOriginIsRefused) {
  testing::AllowLogWarnings allow;  // the refusal is logged
  WsPage evil;
  EXPECT_FALSE(evil.open(port_, "http://evil.example"));
}

// A second set of operations (a supervisor's) is added beside the editor's without touching it:
// its ops are answered by its handler, the editor's still work, unknown ops are still refused.
TEST_F(ControlChannelTest, AddedOperationsSitBesideTheEditors) {
  int estops = 0;
  channel_->add_op("estop", [&](const nlohmann::json& m) {
    ControlReply r;
    ++estops;
    r.answer = {{"ok", true}, {"stopped", true}, {"reason", m.value("reason", "")}};
    r.event = nlohmann::json{{"type", "estop"}};
    return r;
  });
  Response r = edit(R"({"v":1,"req":4,"op":"estop","reason":"test"})");
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.json()["stopped"], true);
  EXPECT_EQ(r.json()["reason"], "test");
  EXPECT_EQ(r.json()["req"], 4);
  EXPECT_EQ(r.json()["type"], "answer");
  EXPECT_EQ(estops, 1);
  // the editor's ops are untouched
  EXPECT_EQ(edit(R"({"v":1,"op":"add","kind":"box","value":{"center":[1,2,0.5],"size":[1,1,1]}})").status, 200);
  // a wrong version does not reach the handler; an unknown op is refused as before
  EXPECT_EQ(edit(R"({"v":2,"op":"estop"})").status, 400);
  EXPECT_EQ(estops, 1);
  r = edit(R"({"v":1,"op":"arm"})");
  EXPECT_EQ(r.status, 400);
  EXPECT_NE(r.json()["error"].get<std::string>().find("op: unknown operation 'arm'"), std::string::npos) << r.body;
  // an editor op or a second registration is misuse
  EXPECT_THROW(channel_->add_op("undo", [](const nlohmann::json&) { return ControlReply{}; }), std::invalid_argument);
  EXPECT_THROW(channel_->add_op("estop", [](const nlohmann::json&) { return ControlReply{}; }), std::invalid_argument);
}

// An editor operation that takes as long as the test wants (a save to a slow disk, say): it
// blocks until release() and says when it started.
struct SlowEditor {
  std::mutex m;
  std::condition_variable cv;
  bool running{false}, released{false};
  ControlHandlers handlers() {
    ControlHandlers h;
    h.on_message = [this](const EditMessage&) {
      std::unique_lock lock(m);
      running = true;
      cv.notify_all();
      cv.wait_for(lock, std::chrono::seconds(20), [this] { return released; });
      ControlReply r;
      r.answer = {{"ok", true}};
      return r;
    };
    return h;
  }
  bool wait_running() {
    std::unique_lock lock(m);
    return cv.wait_for(lock, std::chrono::seconds(10), [this] { return running; });
  }
  void release() {
    std::lock_guard lock(m);
    released = true;
    cv.notify_all();
  }
};

TEST(ControlChannelLanes, AConcurrentOpIsAnsweredWhileAnEditRunsASerialOneWaits) {
  rerun::LiveServerOptions o;
  o.port = 0;
  rerun::LiveServer server(o);
  SlowEditor slow;
  ControlChannel channel(&server, slow.handlers());
  std::atomic<int> stops{0}, serials{0};
  channel.add_op("estop", [&](const nlohmann::json&) { ++stops; return ControlReply{200, {{"ok", true}}, {}}; },
                 OpLane::kConcurrent);
  channel.add_op("note", [&](const nlohmann::json&) { ++serials; return ControlReply{200, {{"ok", true}}, {}}; });
  const int port = server.port();
  std::thread save([&] { http(port, "POST", "/api/edit", R"({"v":1,"op":"save"})"); });
  ASSERT_TRUE(slow.wait_running());
  // the save is still running: the stop is answered anyway
  const Response r = http(port, "POST", "/api/edit", R"({"v":1,"req":7,"op":"estop"})");
  EXPECT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(stops.load(), 1);
  // a serial op waits for its turn (it does not answer while the save runs)
  std::atomic<bool> noted{false};
  std::thread note([&] { http(port, "POST", "/api/edit", R"({"v":1,"op":"note"})"); noted = true; });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_FALSE(noted.load());
  EXPECT_EQ(serials.load(), 0);
  slow.release();
  save.join();
  note.join();
  EXPECT_EQ(serials.load(), 1);
}

// The run's wiring (SupervisionSession::add_ops_to) over a real channel: an e-stop sent while an
// edit is still being handled latches at once (the robot's gate reads STOP before the edit ends).
TEST(ControlChannelLanes, AnEstopDuringASlowEditLatchesAtOnce) {
  rerun::LiveServerOptions o;
  o.port = 0;
  rerun::LiveServer server(o);
  SlowEditor slow;
  ControlChannel channel(&server, slow.handlers());
  AppConfig cfg;
  cfg.sim.lidar.enabled = false;
  std::unique_ptr<RobotBackend> backend = make_sim_backend(a1::fake_a1_default_world(), "", cfg, 1);
  supervision::SupervisionSession sup(supervision::OperatorParams{}, backend.get(), [&](nlohmann::json e) {
    channel.broadcast(std::move(e));
  });
  sup.add_ops_to(channel);
  const int port = server.port();
  const nlohmann::json take = http(port, "POST", "/api/edit", R"({"v":1,"op":"lease_take","page":"tab-a"})").json();
  ASSERT_EQ(take["ok"], true) << take.dump();
  const std::string arm = nlohmann::json{{"v", 1}, {"op", "arm"}, {"lease", take["lease"]}}.dump();
  ASSERT_EQ(http(port, "POST", "/api/edit", arm).json()["gate"], "walk");
  std::thread edit([&] { http(port, "POST", "/api/edit", R"({"v":1,"op":"save"})"); });
  ASSERT_TRUE(slow.wait_running());
  const Response r = http(port, "POST", "/api/edit", R"({"v":1,"op":"estop"})");
  EXPECT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(sup.gate_level(), GateLevel::kStop) << "the stop waited for the edit";
  {
    std::lock_guard lock(slow.m);
    EXPECT_FALSE(slow.released) << "the edit had ended before the stop was answered";
  }
  slow.release();
  edit.join();
  sup.shutdown();
}

// ---- soak (issue 15, item 3): a page that stops reading, and one that reconnects 100 times ----

template <typename F>
bool eventually(F f, double seconds = 10.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (f()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return f();
}

// A WebSocket page that completes the handshake and then never reads (a small receive buffer, so
// that the server's socket fills soon). Returns the socket, or -1.
int stalled_websocket(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  const int small = 4096;
  ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof(small));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0) {
    ::close(fd);
    return -1;
  }
  const std::string req =
      "GET /api/ws HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
      "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n";
  if (::send(fd, req.data(), req.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(req.size())) {
    ::close(fd);
    return -1;
  }
  std::string head;  // the 101 answer (and perhaps the start of the hello); then nothing more is read
  char c = 0;
  timeval tv{5, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
  while (head.find("\r\n\r\n") == std::string::npos && ::recv(fd, &c, 1, 0) == 1) head += c;
  if (head.rfind("HTTP/1.1 101", 0) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

std::size_t heap_in_use() {
  const struct mallinfo2 mi = ::mallinfo2();
  return mi.uordblks + mi.hblkhd;
}
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;  // the sanitizer owns malloc: mallinfo2 says nothing
#else
constexpr bool kSanitized = false;
#endif

// A page that stops reading while the run pushes events (here: 20 MB in 8 kB events, the way the
// control thread and the supervision watchdog push them): no push ever waits for it (before the
// per-page queues, a push blocked on its full socket, up to civetweb's 30 s request timeout, with
// the supervision lock held: the control loop stood still), the page that reads gets every event,
// the memory queued stays within the stated limits, and the stalled page is closed.
TEST_F(ControlChannelTest, APageThatStopsReadingHoldsUpNobody) {
  testing::AllowLogWarnings allow;  // the stalled page's closing is logged
  WsPage reader;
  ASSERT_TRUE(reader.open(port_));
  ASSERT_TRUE(reader.next("hello"));
  const int stalled = stalled_websocket(port_);
  ASSERT_GE(stalled, 0);
  ASSERT_TRUE(eventually([&] { return channel_->pages() == 2; }));
  const std::string pad(8000, 'x');
  constexpr int kEvents = 2500;
  double slowest = 0.0;
  std::size_t most_queued = 0;
  for (int i = 0; i < kEvents; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    channel_->broadcast({{"type", "soak"}, {"i", i}, {"pad", pad}});
    slowest = std::max(slowest, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    most_queued = std::max(most_queued, channel_->stats().queued_bytes);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));  // the reading page keeps up
  }
  EXPECT_LT(slowest, 1.0) << "a push waited for a page (typically < 1 ms)";
  // two pages, each at most kPageQueueBytes (+ one message) queued
  EXPECT_LE(most_queued, 2 * (kPageQueueBytes + pad.size() + 100));
  const ChannelStats st = channel_->stats();
  EXPECT_GT(st.dropped_messages, 0) << "20 MB cannot all wait for the stalled page";
  int got = 0;
  for (int i = 0; i < kEvents; ++i) {
    const auto e = reader.next("soak", 10.0);
    ASSERT_TRUE(e) << "the reading page lost event " << i;
    ASSERT_EQ((*e)["i"], i) << "in order";
    ++got;
  }
  EXPECT_EQ(got, kEvents);
  ::close(stalled);  // the stalled page goes away: its connection and writer end
  EXPECT_TRUE(eventually([&] { return channel_->pages() == 1; }));
  // The stalled page ends either as "behind" (its queue overflowed first) or through a failed write
  // (civetweb's write timed out first): which comes first depends on the timing, so only at most one.
  EXPECT_LE(channel_->stats().pages_closed_behind, 1);
  EXPECT_EQ(channel_->stats().queued_bytes, 0u);
}

// Threads of this process now.
std::size_t threads_now() {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator("/proc/self/task")) ++n;
  return n;
}

// A page that reconnects 100 times while events are pushed at 100 Hz: each connection gets its
// hello, every page and its writer thread end when it closes (no thread and no queue left behind),
// no push waits, and the live heap stays flat.
TEST_F(ControlChannelTest, APageReconnecting100TimesLeavesNothingBehind) {
  std::atomic<bool> stop{false};
  std::atomic<double> slowest{0.0};
  std::thread pusher([&] {
    int i = 0;
    while (!stop) {
      const auto t0 = std::chrono::steady_clock::now();
      channel_->broadcast({{"type", "telemetry"}, {"i", i++}, {"pad", std::string(2000, 'y')}});
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (dt > slowest) slowest = dt;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  const auto visit = [&] {
    WsPage p;
    ASSERT_TRUE(p.open(port_));
    ASSERT_TRUE(p.next("hello"));
    ASSERT_TRUE(p.next("telemetry"));
  };
  for (int i = 0; i < 10; ++i) visit();  // warm-up: the allocator settles
  ASSERT_TRUE(eventually([&] { return channel_->pages() == 0; }));
  const std::size_t heap0 = heap_in_use();
  const std::size_t threads0 = threads_now();
  for (int i = 0; i < 100; ++i) visit();
  EXPECT_TRUE(eventually([&] { return channel_->pages() == 0; }));
  EXPECT_TRUE(eventually([&] { return threads_now() <= threads0; })) << threads_now() << " threads, " << threads0 << " before";
  const std::size_t heap1 = heap_in_use();
  stop = true;
  pusher.join();
  EXPECT_EQ(channel_->stats().queued_bytes, 0u);
  EXPECT_EQ(channel_->stats().pages_closed_behind, 0);
  EXPECT_LT(slowest.load(), 1.0);
  if (!kSanitized) EXPECT_LT(heap1, heap0 + (4u << 20)) << "live heap grew by " << (heap1 - heap0) / 1024 << " KiB";
}

}  // namespace
}  // namespace ptnav::app::net
