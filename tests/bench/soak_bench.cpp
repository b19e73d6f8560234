// Soak run (issue 15, item 3): 30 minutes of simulated time in one `run indoor --fast` (kinematic
// backend with the exact map by default; `--backend sim` for Bullet with the sensed map) whose four
// corner goals are visited in a loop, with the recording written to a file, as `ptnav run` does.
// Every simulated minute it samples the resident memory (/proc/self/statm), the live heap, the wall
// time that minute took and the mean and longest wall time between two viewer frames (each a fixed
// stretch of sim time: the loop's timing); at the end it prints the table and the run's loop figures, and fails (exit 1) when
// the resident memory leaves a band of +-10 % around its median from the first minute boundary
// after the first tour on, or it or the live heap grows by more than 10 % from the first five of
// those minutes to the last five (the first tour: every goal of indoor reached once; until then the maps, the
// OctoMap above all, grow with every part of the hall the LiDAR sees for the first time, which is
// the map's content, not a leak; the band from minute 1 is printed beside it), or when the last
// five minutes took more than twice the wall time of minutes 2-6 (drift).
// Not run by ctest (minutes of wall time); run by hand:
//   ./build/release/tests/soak_bench [--backend kinematic|sim] [--minutes 30] [--rrd FILE]
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/nav_session.hpp"
#include "app/config/app_config.hpp"
#include "app/config/scenario_io.hpp"
#include "app/nav/nav_viewer.hpp"
#include "app/nav/run_report.hpp"

namespace ptnav::app {
namespace {

double rss_mb() {
  std::ifstream in("/proc/self/statm");
  long pages = 0, resident = 0;
  in >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// Bytes the allocator holds in use (live heap objects) [MB].
double heap_mb() { return static_cast<double>(mallinfo2().uordblks + mallinfo2().hblkhd) / (1024.0 * 1024.0); }

struct Sample {
  int minute{0};
  double rss_mb{0.0};
  double heap_mb{0.0};  // live heap (mallinfo2)
  double wall_s{0.0};  // wall time this simulated minute took
  double frame_mean_ms{0.0};  // wall time between two viewer frames (a fixed stretch of sim time), mean
  double frame_max_ms{0.0};   // … and the longest, this minute
};

// Samples at every simulated-minute boundary, from the control thread's frames.
class MinuteSampler final : public NavViewer {
 public:
  MinuteSampler(std::vector<Sample>* out, std::size_t tour, double* tour_done_t)
      : out_(out), tour_(tour), tour_done_t_(tour_done_t), last_(std::chrono::steady_clock::now()) {}
  void begin(const Scenario&) override {}
  void frame(const NavFrame& f) override {
    const auto now = std::chrono::steady_clock::now();
    if (frames_ > 0) {
      const double dt = std::chrono::duration<double, std::milli>(now - last_frame_).count();
      sum_ms_ += dt;
      max_ms_ = std::max(max_ms_, dt);
      ++intervals_;
    }
    ++frames_;
    last_frame_ = now;
    if (f.t < 60.0 * (next_ + 1)) return;
    ++next_;
    out_->push_back({next_, rss_mb(), heap_mb(), std::chrono::duration<double>(now - last_).count(),
                     intervals_ ? sum_ms_ / static_cast<double>(intervals_) : 0.0, max_ms_});
    last_ = now;
    sum_ms_ = max_ms_ = 0.0;
    intervals_ = 0;
  }
  void plan(double, const HighLevelResult&) override {}
  void map(double, const HighLevelResult&) override {}
  // "goal N of M reached at …" (app/nav/nav_step.cpp): the first tour ends with goal `tour_`.
  void event(double t, const std::string&, const std::string& text) override {
    if (*tour_done_t_ >= 0.0) return;
    if (text.rfind("goal " + std::to_string(tour_) + " of ", 0) == 0 && text.find(" reached at ") != std::string::npos)
      *tour_done_t_ = t;
  }
  void finish() override {}

 private:
  std::vector<Sample>* out_;
  std::size_t tour_;
  double* tour_done_t_;
  int next_{0};
  std::chrono::steady_clock::time_point last_;
  std::chrono::steady_clock::time_point last_frame_;
  std::int64_t frames_{0}, intervals_{0};
  double sum_ms_{0.0}, max_ms_{0.0};
};

}  // namespace
}  // namespace ptnav::app

int main(int argc, char** argv) {
  using namespace ptnav;
  using namespace ptnav::app;
  std::string backend = "kinematic";
  int minutes = 30;
  std::string rrd = (std::filesystem::temp_directory_path() / "ptnav_soak.rrd").string();
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--backend") backend = argv[i + 1];
    else if (a == "--minutes") minutes = std::stoi(argv[i + 1]);
    else if (a == "--rrd") rrd = argv[i + 1];
  }
  // indoor's goals are a closed tour of the hall's corners: repeat it more often than 30 min need
  Scenario s = load_scenario(resolve_scenario_path("indoor"));
  const auto tour = s.goals;
  for (int k = 0; k < 60; ++k) s.goals.insert(s.goals.end(), tour.begin(), tour.end());
  const auto dir = std::filesystem::temp_directory_path() / ("ptnav_soak_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "indoor_loop.yaml";
  std::ofstream(file) << scenario_to_yaml(s);

  std::vector<Sample> samples;
  RunRequest req;
  req.scenario = file.string();
  req.fast = true;
  req.headless = true;
  req.backend = backend;
  req.map = backend == "kinematic" ? "exact" : "sensed";  // the ideal robot has no LiDAR
  req.timeout_s = 60.0 * minutes + 1.0;
  req.sinks.rrd_path = rrd;
  double tour_done_t = -1.0;  // sim time the first tour ended [s]
  req.observer = [&](RobotBackend*) { return std::make_unique<MinuteSampler>(&samples, tour.size(), &tour_done_t); };
  const double rss0 = rss_mb();
  const RunOutput out = run_navigation(req, load_app_config(default_config_path()));
  const RunResult& r = out.result;
  std::filesystem::remove_all(dir);

  std::printf("soak: backend %s, %.0f s simulated in %.0f s wall (x%.1f), %zu replans, rrd %s (%.0f MB)\n",
              backend.c_str(), r.sim_time, r.wall_time, r.real_time_factor(), static_cast<std::size_t>(r.replans),
              rrd.c_str(), std::filesystem::exists(rrd) ? std::filesystem::file_size(rrd) / 1e6 : 0.0);
  std::printf("RSS before the run: %.1f MB\nminute  RSS[MB]  heap[MB]  wall[s]  frame mean[ms]  frame max[ms]\n", rss0);
  for (const Sample& m : samples)
    std::printf("%6d  %7.1f  %8.1f  %7.2f  %14.3f  %13.2f\n", m.minute, m.rss_mb, m.heap_mb, m.wall_s, m.frame_mean_ms,
                m.frame_max_ms);
  std::printf("report trajectory: %zu rows (bound %zu + the final pose)\n", r.trajectory.size(), kMaxTrajectorySamples);
  std::printf("tick compute: mean %.1f us, max %.1f us over %lld ticks; loop period mean %.1f us\n",
              1e6 * r.tick_compute_s.mean(), r.tick_compute_s.count ? 1e6 * r.tick_compute_s.max : 0.0,
              static_cast<long long>(r.ticks), 1e6 * r.loop_period_s.mean());
  if (samples.size() < 7) {
    std::printf("FAIL: only %zu minutes sampled\n", samples.size());
    return 1;
  }
  int failures = 0;
  // The band of one column from sample `from` on, relative to its median there (one sample is a
  // moment: plans and recorded chunks in flight move the live heap by +-8 % minute to minute on
  // the kinematic backend), and the trend: the mean of the last five minutes against the mean of
  // the first five from `from`.
  // rule 2: band and trend; 1: the trend only (the live heap: the recording's chunks in flight move it
  // by up to 3 MB between two samples of the kinematic run, which records 300 x faster than real time).
  auto band = [&](const char* what, double Sample::*field, std::size_t from, int rule) {
    std::vector<double> v;
    for (std::size_t i = from; i < samples.size(); ++i) v.push_back(samples[i].*field);
    std::vector<double> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted[sorted.size() / 2];
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    double first = 0.0, last = 0.0;
    for (std::size_t i = 0; i < 5; ++i) first += v[i] / 5.0, last += v[v.size() - 5 + i] / 5.0;
    std::printf("%s from minute %d: %.1f .. %.1f MB (median %.1f MB, %+.1f %% .. %+.1f %%); mean of its first five "
                "minutes %.1f MB, of the last five %.1f MB (%+.1f %%)\n",
                what, samples[from].minute, *lo, *hi, median, 100.0 * (*lo / median - 1.0), 100.0 * (*hi / median - 1.0),
                first, last, 100.0 * (last / first - 1.0));
    if ((rule == 2 && (*hi > 1.10 * median || *lo < 0.90 * median)) || (rule >= 1 && last > 1.10 * first)) {
      std::printf("FAIL: %s not flat within 10 %% after the first tour\n", what);
      ++failures;
    }
  };
  band("RSS", &Sample::rss_mb, 0, 0);
  band("heap", &Sample::heap_mb, 0, 0);
  if (tour_done_t < 0.0) {
    std::printf("FAIL: the first tour of %zu goals did not end\n", tour.size());
    return 1;
  }
  // The first minute boundary at or after the tour's end (minute k is sampled at 60 k s).
  std::size_t from = 0;
  while (from + 1 < samples.size() && 60.0 * samples[from].minute < tour_done_t) ++from;
  std::printf("first tour (%zu goals) ended at %.1f s\n", tour.size(), tour_done_t);
  if (samples.size() - from < 5) {
    std::printf("FAIL: fewer than 5 minutes sampled after the first tour\n");
    return 1;
  }
  band("RSS", &Sample::rss_mb, from, 2);
  band("heap", &Sample::heap_mb, from, 1);
  double early = 0.0, late = 0.0;
  for (std::size_t i = 1; i < 6; ++i) early += samples[i].wall_s;
  for (std::size_t i = samples.size() - 5; i < samples.size(); ++i) late += samples[i].wall_s;
  std::printf("wall per simulated minute: minutes 2-6 %.2f s, last five %.2f s\n", early / 5, late / 5);
  if (late > 2.0 * early) {
    std::printf("FAIL: the loop slowed down over the run\n");
    ++failures;
  }
  return failures ? 1 : 0;
}
