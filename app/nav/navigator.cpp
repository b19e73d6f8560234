#include "app/nav/navigator.hpp"

#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/nav/latest_worker.hpp"
#include "app/nav/nav_step.hpp"
#include "app/nav/nav_viewer.hpp"

namespace ptnav::app {

std::string to_string(RunOutcome outcome) {
  switch (outcome) {
    case RunOutcome::kAllGoalsReached: return "all goals reached";
    case RunOutcome::kRobotFault: return "robot fault";
    case RunOutcome::kPlannerFault: return "planner fault";
    case RunOutcome::kControllerFault: return "controller fault";
    case RunOutcome::kTimeout: return "timeout";
    case RunOutcome::kStopped: return "stopped";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;
using Worker = LatestWorker<HighLevelJob, HighLevelResult>;

}  // namespace

struct Navigator::Impl {
  Impl(const Scenario& sc, const NavigatorParams& pa, RobotBackend* b, std::unique_ptr<HighLevelPlanner> pl,
       std::unique_ptr<LocalController> c, NavViewer* v)
      : params(pa), backend(b), planner(std::move(pl)), controller(std::move(c)),
        step(sc, pa, planner.get(), controller.get(), v), viewer(v) {}
  NavigatorParams params;
  RobotBackend* backend;
  std::unique_ptr<HighLevelPlanner> planner;
  std::unique_ptr<LocalController> controller;
  NavStep step;
  NavViewer* viewer;
  TickHook hook;
  std::unique_ptr<Worker> worker;
};

Navigator::Navigator(const Scenario& scenario, const NavigatorParams& params, RobotBackend* backend,
                     std::unique_ptr<HighLevelPlanner> planner, std::unique_ptr<LocalController> controller,
                     NavViewer* viewer) {
  if (!backend) throw std::invalid_argument("Navigator: backend is null");
  if (!planner || !controller) throw std::invalid_argument("Navigator: planner or controller is null");
  if (scenario.goals.empty()) throw std::invalid_argument("Navigator: scenario '" + scenario.name + "' has no goals");
  if (!(params.control_rate_hz > 0) || !(params.planning_rate_hz > 0))
    throw std::invalid_argument(fmt::format("Navigator: rates must be positive (control {} Hz, planning {} Hz)",
                                            params.control_rate_hz, params.planning_rate_hz));
  impl_ = std::make_unique<Impl>(scenario, params, backend, std::move(planner), std::move(controller), viewer);
  HighLevelPlanner* p = impl_->planner.get();
  impl_->worker = std::make_unique<Worker>([p](const HighLevelJob& job) { return p->cycle(job, true); });
}

Navigator::~Navigator() = default;

void Navigator::set_tick_hook(TickHook hook) { impl_->hook = std::move(hook); }

RunResult Navigator::run(const RunOptions& options, const std::function<bool()>& stop_flag) {
  Impl& m = *impl_;
  NavStep& step = m.step;
  const double dt = 1.0 / m.params.control_rate_hz;
  const auto wall0 = Clock::now();
  auto tick_deadline = wall0;
  auto last_tick_wall = wall0;
  std::optional<std::uint64_t> ticket;  // the job posted and not handed to the step yet
  step.begin(m.backend->state(), m.backend->capabilities().name, options);

  for (std::int64_t tick = 0;; ++tick) {
    // the clock: the real-time loop period
    const auto tick_start = Clock::now();
    if (tick > 0 && !options.fast) {
      const double period = std::chrono::duration<double>(tick_start - last_tick_wall).count();
      step.result().loop_period_s.add(period);
      if (period > 1.5 * dt) ++step.result().loop_misses;
    }
    last_tick_wall = tick_start;
    // external events at the tick boundary
    if (m.hook) m.hook(m.backend->state().time, &step);
    const BackendState& s = m.backend->state();

    // a finished planning cycle for the step (fast mode: exactly at its t + L, waiting for it if needed)
    std::optional<HighLevelResult> finished;
    if (ticket) {
      std::optional<Worker::Done> done;
      if (options.fast) {
        if (s.time + 1e-9 >= step.adopt_at()) {
          m.worker->wait(*ticket);
          done = m.worker->poll();
        }
      } else {
        done = m.worker->poll();
      }
      if (done) {
        ticket.reset();
        finished = std::move(done->result);
      }
    }

    // the step, then its job and its command
    TickOutput out = step.tick(tick, s, std::move(finished), stop_flag);
    if (out.job) ticket = m.worker->post(std::move(*out.job));
    if (out.send) m.backend->send(out.command);
    if (out.done) break;

    // advance the robot, then the arrival bookkeeping at the new time; sleep to the next tick
    m.backend->advance(dt);
    step.after_advance(m.backend->state());
    step.result().tick_compute_s.add(std::chrono::duration<double>(Clock::now() - tick_start).count());
    if (!options.fast) {
      tick_deadline += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt));
      std::this_thread::sleep_until(tick_deadline);
    }
  }

  // Every exit path: the robot is commanded to stop and held for a moment so the stop shows.
  m.backend->stop();
  if (step.result().outcome != RunOutcome::kAllGoalsReached) {
    const double t_end = m.backend->state().time + 0.5;
    while (m.backend->state().time < t_end) {
      m.backend->send(VelocityCommand{});
      m.backend->advance(dt);
      if (!options.fast) std::this_thread::sleep_for(std::chrono::duration<double>(dt));
    }
  }
  // Let a job still running finish before the worker is destroyed with the navigator.
  if (ticket) m.worker->wait(*ticket);
  step.result().wall_time = std::chrono::duration<double>(Clock::now() - wall0).count();
  step.finish(m.backend->state());
  if (m.viewer) m.viewer->finish();
  return step.result();
}

}  // namespace ptnav::app
