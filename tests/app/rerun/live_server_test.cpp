// Tests app/rerun/live_server.hpp: late joiners get the static world and recent history, memory
// stays bounded, and a page that stops reading never blocks the producer (drops are counted).
#include "app/rerun/live_server.hpp"

#include <arpa/inet.h>
#include <malloc.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "app/rerun/recording.hpp"
#include "tests/app/rerun/rrd_reader.hpp"
#include "tests/test_support.hpp"

namespace ptnav::app::rerun {
namespace {

int connect_get(int port, const std::string& path) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0) {
    ::close(fd);
    return -1;
  }
  const std::string req = "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  if (::send(fd, req.data(), req.size(), 0) < 0) return -1;
  return fd;
}

// Reads for `seconds` (or until the server closes); returns the body with chunked framing removed.
std::vector<std::uint8_t> read_chunked_body(int fd, double seconds) {
  std::string raw;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  timeval tv{0, 100000};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
  char buf[65536];
  while (std::chrono::steady_clock::now() < end) {
    const ssize_t n = ::recv(fd, buf, sizeof(buf), 0);
    if (n == 0) break;
    if (n > 0) raw.append(buf, static_cast<std::size_t>(n));
  }
  std::vector<std::uint8_t> body;
  std::size_t at = raw.find("\r\n\r\n");
  if (at == std::string::npos) return body;
  at += 4;
  while (at < raw.size()) {
    const std::size_t eol = raw.find("\r\n", at);
    if (eol == std::string::npos) break;
    const std::size_t len = std::stoul(raw.substr(at, eol - at), nullptr, 16);
    if (len == 0 || eol + 2 + len > raw.size()) break;
    body.insert(body.end(), raw.begin() + static_cast<long>(eol + 2), raw.begin() + static_cast<long>(eol + 2 + len));
    at = eol + 2 + len + 2;
  }
  return body;
}

template <typename F>
bool eventually(F f, double seconds = 5.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (f()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return f();
}

LiveServerOptions small_server() {
  LiveServerOptions o;
  o.port = 0;
  o.history_bytes = 2u << 20;
  o.page_queue_bytes = 1u << 20;
  return o;
}

TEST(LiveServer, StalledPageNeverBlocksTheProducerAndDropsAreCounted) {
  testing::AllowLogWarnings allow;  // the drops are logged as warnings
  LiveServer server(small_server());
  auto sink = server.make_sink();
  const int stalled = connect_get(server.port(), "/recording.rrd");
  ASSERT_GE(stalled, 0);
  ASSERT_TRUE(eventually([&] { return server.stats().pages_active == 1; }));
  // 200 MB of temporal chunks; the page reads nothing.
  EncodedMessage m;
  m.retention = Retention::kHistory;
  m.bytes.assign(1u << 20, 0xAB);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 200; ++i) sink->write(m);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 10.0);  // generous: it never waits for the page (typically a few ms)
  EXPECT_GT(server.stats().dropped_messages, 150);
  ::close(stalled);
  sink->close();
  EXPECT_TRUE(eventually([&] { return server.stats().pages_active == 0; }));
}

// Live heap of this process, all malloc arenas [bytes]. Not the resident size: glibc keeps freed
// memory in per-thread arenas (each civetweb connection thread gets one), so RSS grows with the pages
// served (+38 MB over these 100 in a release build) without any object being live; a leak shows here.
std::size_t heap_in_use() {
  const struct mallinfo2 mi = ::mallinfo2();
  return mi.uordblks + mi.hblkhd;
}

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;  // the sanitizer owns malloc: mallinfo2 says nothing
#else
constexpr bool kSanitized = false;
#endif

// A page that reconnects 100 times while the producer keeps writing (issue 15, soak): every stream
// is served and closed, the producer is never held up, and memory stays within the stated limits
// (history_bytes once, page_queue_bytes per open page), i.e. nothing is left behind per page.
TEST(LiveServer, PageReconnecting100TimesLeavesNothingBehind) {
  testing::AllowLogWarnings allow;  // a page that leaves mid-message may be logged
  LiveServer server(small_server());
  auto sink = server.make_sink();
  std::atomic<bool> stop{false};
  std::atomic<double> slowest_write_s{0.0};
  std::thread producer([&] {
    EncodedMessage m;
    m.retention = Retention::kHistory;
    m.bytes.assign(64u << 10, 0xCD);
    while (!stop) {
      const auto t0 = std::chrono::steady_clock::now();
      sink->write(m);
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (dt > slowest_write_s) slowest_write_s = dt;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });
  auto visit = [&] {
    const int fd = connect_get(server.port(), "/recording.rrd");
    ASSERT_GE(fd, 0);
    const auto body = read_chunked_body(fd, 0.03);  // a few chunks, then the page goes away
    ::close(fd);
  };
  for (int i = 0; i < 10; ++i) visit();  // warm-up: history full, allocator settled
  ASSERT_TRUE(eventually([&] { return server.stats().pages_active == 0; }));
  const std::size_t before = heap_in_use();
  for (int i = 0; i < 100; ++i) visit();
  EXPECT_TRUE(eventually([&] { return server.stats().pages_active == 0; }));
  const std::size_t after = heap_in_use();
  stop = true;
  producer.join();
  sink->close();
  EXPECT_GE(server.stats().pages_connected, 110);
  EXPECT_LT(slowest_write_s.load(), 2.0);  // generous: a write never waits for a page (typically < 1 ms)
  if (!kSanitized) {
    // 100 pages that each kept their queue (1 MiB) would add 100 MiB; the limits allow ~3 MiB
    EXPECT_LT(after, before + (8u << 20)) << "live heap grew by " << (after - before) / 1024 << " KiB";
  }
}

TEST(LiveServer, LateJoinerGetsHeaderStaticWorldAndRecentHistory) {
  LiveServer server(small_server());
  RecordingOptions ro;
  ro.flush_interval_s = 0.0;
  RecordingStream rec("app", "late", ro);
  rec.add_sink(server.make_sink());
  rec.log_static("world/obstacles", Boxes3D({{1, 1, 1}}));
  std::vector<Vec3f> cloud(2000, Vec3f{1, 2, 3});  // ~24 kB per row
  for (int i = 0; i < 400; ++i) {                   // ~10 MB of history, more than history_bytes
    rec.set_time_sequence("step", i);
    rec.log("world/map/occupied", Points3D(cloud));
  }
  rec.close();
  const int fd = connect_get(server.port(), "/recording.rrd");
  ASSERT_GE(fd, 0);
  const auto body = read_chunked_body(fd, 5.0);
  ::close(fd);
  const auto stream = testing::rrd::read_stream(body);  // throws on a framing error
  ASSERT_GE(stream.messages.size(), 2u);
  EXPECT_EQ(stream.messages[0].kind, 1u);  // SetStoreInfo first
  bool has_static = false;
  std::size_t temporal = 0;
  for (const auto& msg : stream.messages) {
    if (msg.kind != 2) continue;
    ptnav::rrd::ArrowMsg a;
    ASSERT_TRUE(a.ParseFromArray(msg.payload.data(), static_cast<int>(msg.payload.size())));
    if (a.is_static()) has_static = true; else ++temporal;
  }
  EXPECT_TRUE(has_static);
  EXPECT_GT(temporal, 10u);
  EXPECT_LT(temporal, 400u);  // bounded history: the oldest were dropped
  EXPECT_LE(body.size(), (2u << 20) + 200000u);
}

TEST(LiveServer, PortInUseIsAListenError) {
  LiveServer first(small_server());
  LiveServerOptions o = small_server();
  o.port = first.port();
  try {
    LiveServer second(o);
    FAIL() << "expected ListenError";
  } catch (const ListenError& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(first.port())), std::string::npos) << e.what();
  }
}

TEST(LiveServer, ServesThePageAndTheWasmWithTheRightTypes) {
  LiveServer server(small_server());
  auto head = [&](const std::string& path) {
    const int fd = connect_get(server.port(), path);
    std::string raw;
    timeval tv{0, 200000};
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
    char buf[4096];
    for (int i = 0; i < 20 && raw.find("\r\n\r\n") == std::string::npos; ++i) {
      const ssize_t n = ::recv(fd, buf, sizeof(buf), 0);
      if (n > 0) raw.append(buf, static_cast<std::size_t>(n));
      if (n == 0) break;
    }
    ::close(fd);
    return raw.substr(0, raw.find("\r\n\r\n"));
  };
  EXPECT_NE(head("/").find("200 OK"), std::string::npos);
  EXPECT_NE(head("/node_modules/@rerun-io/web-viewer/re_viewer_bg.wasm").find("application/wasm"), std::string::npos);
  EXPECT_NE(head("/node_modules/@rerun-io/web-viewer/re_viewer").find("text/javascript"), std::string::npos);
}

TEST(CheckRrdFile, RejectsOtherFilesNamingWhatWasFound) {
  EXPECT_NO_THROW(check_rrd_file("tests/app/rerun/testdata/minimal.rrd"));
  try {
    check_rrd_file("README.md");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not an .rrd recording"), std::string::npos) << e.what();
  }
  EXPECT_THROW(check_rrd_file("/nonexistent.rrd"), std::invalid_argument);  // bad input (exit 2)
}

}  // namespace
}  // namespace ptnav::app::rerun
