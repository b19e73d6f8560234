// Tests app/nav/latest_worker.hpp: the planner handoff never blocks the poster, delivers the newest
// result, and wait() is the deterministic rendezvous of --fast mode.
#include "app/nav/latest_worker.hpp"

#include <atomic>
#include <chrono>

#include <gtest/gtest.h>

namespace ptnav::app {
namespace {

TEST(LatestWorker, PostDoesNotWaitAndWaitDelivers) {
  std::atomic<bool> release{false};
  LatestWorker<int, int> w([&](const int& x) {
    while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return 2 * x;
  });
  const auto t0 = std::chrono::steady_clock::now();
  const auto ticket = w.post(21);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.05);
  EXPECT_TRUE(w.busy());
  EXPECT_FALSE(w.poll().has_value());
  release = true;
  w.wait(ticket);
  auto done = w.poll();
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(done->ticket, ticket);
  EXPECT_EQ(done->result, 42);
  EXPECT_GE(done->compute_s, 0.0);
  EXPECT_FALSE(w.poll().has_value());  // taken once
}

TEST(LatestWorker, LatestPendingJobWins) {
  std::atomic<bool> release{false};
  std::atomic<int> runs{0};
  LatestWorker<int, int> w([&](const int& x) {
    ++runs;
    while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return x;
  });
  w.post(1);
  while (!w.busy() || runs == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  w.post(2);                      // queued behind the running job …
  const auto last = w.post(3);    // … and replaced by this one
  release = true;
  w.wait(last);
  auto done = w.poll();
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(done->result, 3);
  EXPECT_EQ(runs.load(), 2);      // job 2 never ran
}

}  // namespace
}  // namespace ptnav::app
