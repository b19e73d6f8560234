#pragma once
// A worker thread with a request / latest-result handoff: the control thread posts a job and
// never waits for it (unless it chooses to, see wait()); the worker runs one job at a time; the
// control thread picks the finished result up when it next looks. This is how the high-level
// planner (mapping, replanning policy, kinodynamic search, optimisation) runs off the 500 Hz loop.
//
// Thread safety: post(), poll(), busy() and wait() are for one client thread; the job function
// runs on the worker thread and must not touch the client's state.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

namespace ptnav::app {

template <class Job, class Result>
class LatestWorker final {
 public:
  using Fn = std::function<Result(const Job&)>;
  // A finished job: its ticket, its result and its compute time on the worker [s, wall clock].
  struct Done {
    std::uint64_t ticket{0};
    Result result;
    double compute_s{0.0};
  };

  explicit LatestWorker(Fn fn) : fn_(std::move(fn)), thread_([this] { run(); }) {}
  ~LatestWorker() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  LatestWorker(const LatestWorker&) = delete;
  LatestWorker& operator=(const LatestWorker&) = delete;

  // Posts a job; a posted job that has not started yet is replaced (latest wins). Returns its ticket.
  std::uint64_t post(Job job) {
    std::uint64_t ticket = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ticket = ++last_ticket_;
      pending_ = std::make_pair(ticket, std::move(job));
    }
    cv_.notify_all();
    return ticket;
  }
  // True while a job is queued or running.
  bool busy() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return pending_.has_value() || running_;
  }
  // Takes the newest finished result, if there is one not yet taken.
  std::optional<Done> poll() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::optional<Done> out = std::move(done_);
    done_.reset();
    return out;
  }
  // Blocks until the job with `ticket` (or a later one) has finished.
  void wait(std::uint64_t ticket) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [&] { return finished_ticket_ >= ticket; });
  }

 private:
  void run() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      cv_.wait(lock, [&] { return quit_ || pending_.has_value(); });
      if (quit_) return;
      auto [ticket, job] = std::move(*pending_);
      pending_.reset();
      running_ = true;
      lock.unlock();
      const auto t0 = std::chrono::steady_clock::now();
      Result result = fn_(job);
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      lock.lock();
      running_ = false;
      done_ = Done{ticket, std::move(result), dt};
      finished_ticket_ = ticket;
      cv_.notify_all();
    }
  }

  Fn fn_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<std::pair<std::uint64_t, Job>> pending_;
  std::optional<Done> done_;
  std::uint64_t last_ticket_{0};
  std::uint64_t finished_ticket_{0};
  bool running_{false};
  bool quit_{false};
  std::thread thread_;  // last: starts after every member above is constructed
};

}  // namespace ptnav::app
