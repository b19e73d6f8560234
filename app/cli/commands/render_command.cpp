// `ptnav render`: a scenario, or moments of a headless simulated run, drawn off-screen to PNG
// (app/render/: EGL surfaceless, OpenGL 3.3 core, libpng). No window, display server or browser.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/backends/sim/sim_backend.hpp"
#include "app/cli/cli.hpp"
#include "app/config/scenario_io.hpp"
#include "app/config/scenario_meshes.hpp"
#include "app/cli/nav_session.hpp"
#include "app/render/camera.hpp"
#include "app/render/offscreen_renderer.hpp"
#include "app/render/run_capture.hpp"
#include "app/render/scene.hpp"

namespace ptnav::app {

namespace {

struct RenderOptions {
  std::string scenario;
  std::string out;                 // --out FILE.png | -
  std::string size{"640x480"};     // --size WxH
  std::string camera{"iso"};       // --camera
  int msaa{0};                     // --msaa N
  bool no_robot{false};            // --no-robot
  // runs
  bool run{false};                 // --run
  std::optional<double> time;      // --time T
  std::optional<double> every;     // --every S
  std::string out_dir;             // --out-dir DIR
  bool fast{false};                // --fast
  std::uint64_t seed{1};           // --seed
  std::string map{"sensed"};       // --map
  double timeout_s{300.0};         // --timeout
};

render::RenderTarget parse_size(const std::string& s, int msaa) {
  render::RenderTarget t;
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 1 || h < 1 ||
      w > 8192 || h > 8192)
    throw std::invalid_argument(fmt::format("--size '{}': expected WxH, each 1..8192 pixels (e.g. 640x480)", s));
  t.width = w;
  t.height = h;
  if (msaa < 0 || msaa > 32) throw std::invalid_argument(fmt::format("--msaa {}: expected 0..32 samples", msaa));
  t.msaa = msaa;
  return t;
}

// Renders one picture of `scene` and writes it.
void draw_to(render::OffscreenRenderer* r, const render::Scene& scene, const render::CameraSpec& cam,
             const render::RenderTarget& target, const std::string& out) {
  const render::Image img = r->render(scene, render::view_projection(cam, scene, target.width, target.height), target);
  try {
    render::write_png(img, out);
  } catch (const std::runtime_error& e) {
    throw rerun::SinkError(e.what());
  }
}

int run_render(CliContext* ctx, const RenderOptions& o) {
  // options
  const render::RenderTarget target = parse_size(o.size, o.msaa);
  const render::CameraSpec cam = render::parse_camera(o.camera);
  if (!o.run && (o.time || o.every || !o.out_dir.empty()))
    throw std::invalid_argument("--time, --every and --out-dir need --run");
  if (o.time && o.every) throw std::invalid_argument("--time and --every exclude each other");
  if (o.every && !(*o.every > 0)) throw std::invalid_argument(fmt::format("--every {}: must be positive", *o.every));
  if (o.time && !(*o.time >= 0)) throw std::invalid_argument(fmt::format("--time {}: must be >= 0", *o.time));
  if (o.every && o.out_dir.empty()) throw std::invalid_argument("--every needs --out-dir DIR");
  if (!o.every && o.out.empty()) throw std::invalid_argument("--out FILE.png (or - for standard output) is required");

  // the world
  const std::string path = resolve_scenario_path(o.scenario);
  const Scenario scenario = load_scenario(path);
  const std::vector<TriangleMesh> meshes = load_scenario_meshes(scenario, path);  // InputError: bad input
  const physics::RobotModel* robot = o.no_robot ? nullptr : &render::a1_model();

  // the renderer (its own exit status when there is no display or context)
  std::unique_ptr<render::OffscreenRenderer> renderer;
  try {
    renderer = std::make_unique<render::OffscreenRenderer>();
  } catch (const render::RenderError& e) {
    spdlog::error("off-screen rendering is unavailable: {}", e.what());
    return kExitRenderError;
  }
  spdlog::debug("render: {} / {}", renderer->gl_renderer(), renderer->gl_version());

  if (!o.run) {
    const render::Scene scene = render::build_scene(scenario, meshes, robot);
    draw_to(renderer.get(), scene, cam, target, o.out);
    if (o.out != "-") spdlog::info("render: {} ({}x{}, {} triangles)", o.out, target.width, target.height, scene.triangles());
    return kExitOk;
  }

  // a run: headless, simulated; moments captured on the control thread
  if (o.every) std::filesystem::create_directories(o.out_dir);
  RunRequest req;
  req.scenario = o.scenario;
  req.fast = o.fast;
  req.headless = true;
  req.seed = o.seed;
  req.map = o.map;
  req.timeout_s = o.timeout_s;
  int written = 0;
  bool done = false;
  req.observer = [&](RobotBackend* backend) -> std::unique_ptr<NavViewer> {
    render::CaptureTimes times{o.time.value_or(0.0), o.every.value_or(0.0)};
    return std::make_unique<render::RunCapture>(
        times, link_pose_source(backend), [&](double t, const render::RunOverlay& overlay) {
          const render::Scene scene = render::build_scene(scenario, meshes, robot, {}, &overlay);
          const std::string out = o.every ? (std::filesystem::path(o.out_dir) / fmt::format("t{:08.2f}.png", t)).string() : o.out;
          draw_to(renderer.get(), scene, cam, target, out);
          ++written;
          if (out != "-") spdlog::info("render: t = {:.2f} s -> {}", t, out);
          if (!o.every) done = true;  // one moment: the rest of the run is not needed
        });
  };
  const RunOutput run = run_navigation(req, ctx->config(), {}, [&] { return done; });
  if (o.time && !done) spdlog::warn("render: the run ended at t = {:.2f} s, before --time {}; drew its last frame", run.result.sim_time, *o.time);
  spdlog::info("render: {} picture(s) of the run", written);
  return written > 0 ? kExitOk : kExitFailure;
}

}  // namespace

void add_render_command(CLI::App* app, CliContext* ctx) {
  static RenderOptions o;
  CLI::App* cmd = app->add_subcommand(
      "render", "draw a scenario, or moments of a headless simulated run, to PNG off-screen (no window, no browser)");
  cmd->footer(
      "Cameras: top = orthographic, looking down -z; the image spans the scenario bounds exactly, x to the right, "
      "y up, so a pixel maps linearly to world x, y (column i covers x in [min.x + i*sx, min.x + (i+1)*sx], "
      "sx = (max.x - min.x)/width; row j, 0 at the top, covers y in [max.y - (j+1)*sy, max.y - j*sy]). "
      "iso (default) = isometric view from the south-west framing the bounds. chase = behind the robot. "
      "x,y,z,tx,ty,tz = perspective from the eye (x,y,z) towards (tx,ty,tz).\n"
      "Exit status 9: no EGL display or OpenGL 3.3 context could be made (the message names the EGL/GL error).");
  cmd->add_option("SCENARIO", o.scenario, "built-in name (indoor, disturbances, bridge, bridge-detour, grassland) or file")
      ->required();
  cmd->add_option("--out", o.out, "PNG file to write (- = standard output)");
  cmd->add_option("--size", o.size, "image size WxH in pixels (default 640x480)");
  cmd->add_option("--camera", o.camera, "top | iso | chase | x,y,z,tx,ty,tz (default iso; see below)");
  cmd->add_option("--msaa", o.msaa, "multisample anti-aliasing samples (0 = off; 4 is typical)");
  cmd->add_flag("--no-robot", o.no_robot, "do not draw the A1");
  cmd->add_flag("--run", o.run, "render moments of a headless simulated run (same seed, same images with --fast)");
  cmd->add_option("--time", o.time, "--run: the moment to draw [s of sim time] (default 0), written to --out");
  cmd->add_option("--every", o.every, "--run: draw every S seconds of sim time into --out-dir (tSSSSS.SS.png)");
  cmd->add_option("--out-dir", o.out_dir, "--run --every: folder for the pictures");
  cmd->add_flag("--fast", o.fast, "--run: as fast as the machine allows (deterministic), not real time");
  cmd->add_option("--seed", o.seed, "--run: seed of the simulation's noise and the rough terrain");
  cmd->add_option("--map", o.map, "--run: exact or sensed (default sensed)")->check(CLI::IsMember({"exact", "sensed"}));
  cmd->add_option("--timeout", o.timeout_s, "--run: give up after S seconds of sim time");
  cmd->callback([ctx] { guarded(ctx, [ctx] { return run_render(ctx, o); }); });
}

}  // namespace ptnav::app
