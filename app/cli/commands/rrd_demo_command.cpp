// `ptnav rrd-demo`: a small synthetic run that exercises every archetype ptnav logs (obstacles,
// terrain mesh, a robot driving a circle, plan, map points, vector field, time series, log).
// Used to try the viewer sinks and by the viewer tests.
#include <cmath>
#include <numbers>

#include <spdlog/spdlog.h>

#include "app/cli/cli.hpp"
#include "app/rerun/entities.hpp"
#include "app/rerun/sink_options.hpp"

namespace ptnav::app {

namespace {

using namespace rerun;

// Logs the synthetic scene: `duration_s` of simulated time at `rate_hz`.
void log_demo(RecordingStream* rec, double duration_s, double rate_hz) {
  rec->log_static(entities::kAbout, TextDocument("# ptnav rrd-demo\nA synthetic run: a robot drives a circle "
                                                 "around a pillar. Click things in the 3D view to inspect them."));
  rec->log_static(entities::kObstacles, Boxes3D({{0.6f, 0.6f, 0.8f}, {0.3f, 1.2f, 0.4f}})
                                            .with_centers({{0.0f, 0.0f, 0.8f}, {3.2f, 0.0f, 0.4f}})
                                            .with_colors({colors::kObstacle})
                                            .with_fill_mode({FillMode::kSolid})
                                            .with_labels({"pillar", "wall"}));
  rec->log_static(entities::kTerrain, Mesh3D({{-4, -4, 0}, {4, -4, 0}, {4, 4, 0}, {-4, 4, 0}})
                                          .with_triangle_indices({{0, 1, 2}, {0, 2, 3}})
                                          .with_vertex_normals({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}})
                                          .with_albedo_factor({Color{90, 90, 80, 255}}));
  rec->log_static(entities::kGoals, Points3D({{2.0f, 2.0f, 0.05f}}).with_radii({0.15f}).with_colors({colors::kGoal}));
  rec->log_static(entities::kRobotBody, Boxes3D({{0.19f, 0.07f, 0.06f}}).with_colors({colors::kRobot})
                                            .with_fill_mode({FillMode::kSolid}));
  rec->log_static(entities::kRobotHeading, Arrows3D({{0.4f, 0.0f, 0.0f}}).with_colors({colors::kRobot}).with_radii({0.01f}));
  rec->log_static(entities::kPlotR, SeriesLines().with_colors({colors::kR}).with_names({"r [m]"}));
  rec->log_static(entities::kPlotDelta, SeriesLines().with_colors({colors::kDelta}).with_names({"delta [rad]"}));
  rec->log_static(entities::kPlotCmdVx, SeriesLines().with_colors({colors::kCmdVx}).with_names({"vx [m/s]"}));
  rec->log_static(entities::kPlotCmdWz, SeriesLines().with_colors({colors::kCmdWz}).with_names({"wz [rad/s]"}));
  rec->log_static(entities::kMapOccupied, Points3D([] {
                    std::vector<Vec3f> p;
                    for (int i = 0; i < 40; ++i) {
                      const float a = static_cast<float>(i) * 0.157f;
                      p.push_back({0.65f * std::cos(a), 0.65f * std::sin(a), 0.3f});
                    }
                    return p;
                  }()).with_radii({0.03f}).with_colors({colors::kMapOccupied}));

  const double radius = 2.0;
  const double omega = 0.5;  // [rad/s]
  const auto steps = static_cast<std::int64_t>(std::llround(duration_s * rate_hz));
  for (std::int64_t k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) / rate_hz;
    rec->set_time_sequence(timelines::kStep, k);
    rec->set_time_duration_secs(timelines::kSimTime, t);
    const double a = omega * t;
    const double yaw = a + std::numbers::pi / 2.0;
    const Vec3f p{static_cast<float>(radius * std::cos(a)), static_cast<float>(radius * std::sin(a)), 0.3f};
    rec->log(entities::kRobot, Transform3D(p, Quaternion{0.0f, 0.0f, static_cast<float>(std::sin(yaw / 2)),
                                                         static_cast<float>(std::cos(yaw / 2))}));
    rec->log(entities::kPlotR, Scalars(std::hypot(p[0] - 2.0, p[1] - 2.0)));
    rec->log(entities::kPlotDelta, Scalars(0.3 * std::sin(2.0 * t)));
    rec->log(entities::kPlotCmdVx, Scalars(radius * omega));
    rec->log(entities::kPlotCmdWz, Scalars(omega));
    if (k % static_cast<std::int64_t>(std::max(1.0, rate_hz / 2)) == 0) {
      std::vector<Vec3f> plan;
      for (int i = 0; i < 50; ++i) {
        const double b = a + 0.04 * i;
        plan.push_back({static_cast<float>(radius * std::cos(b)), static_cast<float>(radius * std::sin(b)), 0.05f});
      }
      rec->log(entities::kPlanTrajectory, LineStrips3D({plan}).with_colors({colors::kTrajectory}).with_radii({0.02f}));
      rec->log(entities::kPlanLocalTarget, Points3D({plan.back()}).with_colors({colors::kLocalTarget}).with_radii({0.06f}));
      std::vector<Vec3f> origins, vectors;
      for (int ix = -3; ix <= 3; ++ix) {
        for (int iy = -3; iy <= 3; ++iy) {
          origins.push_back({static_cast<float>(ix), static_cast<float>(iy), 0.02f});
          vectors.push_back({static_cast<float>(0.2 * -std::sin(a + ix)), static_cast<float>(0.2 * std::cos(a + iy)), 0.0f});
        }
      }
      rec->log(entities::kField, Arrows3D(vectors).with_origins(origins).with_colors({colors::kField}).with_radii({0.008f}));
      rec->log(entities::kLog, TextLog(fmt::format("t = {:.2f} s: replanned, {} points", t, plan.size()), "INFO"));
    }
  }
}

}  // namespace

void add_rrd_demo_command(CLI::App* app, CliContext* ctx) {
  struct Args {
    double duration_s{10.0};
    double rate_hz{50.0};
    rerun::SinkOptions sinks;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app->add_subcommand("rrd-demo", "log a small synthetic run for the Rerun viewer (try --serve)");
  cmd->add_option("--duration", args->duration_s, "simulated seconds (default 10)")->check(CLI::Range(0.0, 3600.0));
  cmd->add_option("--rate", args->rate_hz, "log rate [Hz] (default 50)")->check(CLI::Range(1.0, 1000.0));
  rerun::add_sink_options(cmd, &args->sinks);
  cmd->callback([ctx, args] {
    guarded(ctx, [&] {
      auto session = rerun::RecordingSession::open(args->sinks, "rrd-demo");
      if (!session) {
        spdlog::error("nothing to do: give --rrd FILE, --rrd - or --serve [PORT]");
        return kExitBadInput;
      }
      log_demo(&session->rec(), args->duration_s, args->rate_hz);
      session->finish();
      return kExitOk;
    });
  });
}

}  // namespace ptnav::app
