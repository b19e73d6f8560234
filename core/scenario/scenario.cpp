#include "core/scenario/scenario.hpp"
#include "core/scenario/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace ptnav {
namespace {

// splitmix64: a tiny, fully specified generator so a rough patch is the same on every platform.
std::uint64_t splitmix64(std::uint64_t* state) {
  std::uint64_t z = (*state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
double uniform01(std::uint64_t* state) {
  return static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53;
}

// Local coordinates of p in the strip from a to b: along (0 at a) and across; false if degenerate.
bool strip_coords(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double x, double y, double* along,
                  double* across, double* length) {
  const Eigen::Vector2d d = b - a;
  *length = d.norm();
  if (*length <= 0.0) return false;
  const Eigen::Vector2d u = d / *length;
  const Eigen::Vector2d rel(x - a.x(), y - a.y());
  *along = rel.dot(u);
  *across = u.x() * rel.y() - u.y() * rel.x();
  return true;
}

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

double rough_height(const Rough& rough, double x, double y) {
  if (x < rough.min.x() || x > rough.max.x() || y < rough.min.y() || y > rough.max.y()) return 0.0;
  // Eight plane waves with wavelengths in [0.7, 1.4]·wavelength, random directions and phases.
  constexpr int kWaves = 8;
  std::uint64_t state = rough.seed * 0x2545F4914F6CDD1DULL + 1;
  double sum = 0.0;
  double weight = 0.0;
  for (int k = 0; k < kWaves; ++k) {
    const double lambda = rough.wavelength * (0.7 + 0.7 * uniform01(&state));
    const double angle = 2.0 * std::numbers::pi * uniform01(&state);
    const double phase = 2.0 * std::numbers::pi * uniform01(&state);
    const double a = 0.5 + 0.5 * uniform01(&state);
    const double kx = 2.0 * std::numbers::pi / lambda * std::cos(angle);
    const double ky = 2.0 * std::numbers::pi / lambda * std::sin(angle);
    sum += a * std::sin(kx * x + ky * y + phase);
    weight += a;
  }
  // Fade to zero over 0.25 m inside the patch edge so there is no step at its border.
  const double edge = std::min({x - rough.min.x(), rough.max.x() - x, y - rough.min.y(), rough.max.y() - y});
  const double s = std::clamp(edge / 0.25, 0.0, 1.0);
  const double fade = s * s * (3.0 - 2.0 * s);
  return rough.amplitude * fade * sum / weight;
}

double terrain_height(const Scenario& scenario, double x, double y) {
  double base = 0.0;
  double rough = 0.0;
  for (const TerrainFeature& feature : scenario.terrain) {
    if (const auto* ramp = std::get_if<Ramp>(&feature)) {
      double along = 0, across = 0, length = 0;
      if (strip_coords(ramp->start, ramp->end, x, y, &along, &across, &length) && along >= 0.0 &&
          along <= length && std::abs(across) <= 0.5 * ramp->width) {
        base = std::max(base, ramp->height * along / length);
      }
    } else if (const auto* plank = std::get_if<Plank>(&feature)) {
      double along = 0, across = 0, length = 0;
      if (strip_coords(plank->start, plank->end, x, y, &along, &across, &length) && along >= 0.0 &&
          along <= length && std::abs(across) <= 0.5 * plank->width) {
        base = std::max(base, plank->height);
      }
    } else if (const auto* patch = std::get_if<Rough>(&feature)) {
      rough += rough_height(*patch, x, y);
    }
  }
  return base + rough;
}

namespace {

// The sane range of every physical quantity in a scenario (listed in scenario.hpp at validate()).
// Generous for a quadruped the size of an A1, tight enough that no value makes a map allocation,
// a simulation step or a plan unbounded (e.g. a rough amplitude of 1e30 m).
struct ScenarioLimits {
  double coordinate{1.0e4};      // |x|, |y|, |z| of any position [m]
  double bounds_extent{200.0};   // each side of the planning area [m] (maps are allocated over it)
  double yaw{6.283185307179586}; // |yaw| of the start, goals and obstacles [rad] (2 pi)
  double size{100.0};            // box sides, cylinder height, ramp/plank width, rough wavelength [m]; cylinder radius: half
  double mesh_scale{1000.0};     // mesh scale factor
  double terrain_height{10.0};   // ramp and plank heights [m]
  double rough_amplitude{2.0};   // rough-ground amplitude [m]
  double time{1.0e5};            // disturbance times [s]
  double impulse{500.0};         // kick impulse magnitude [N*s]
  double force{5000.0};          // drag force magnitude [N]
};
constexpr ScenarioLimits kScenarioLimits{};

// "must be in [lo, hi] unit, got v" (or "(lo, hi]" for an open lower end).
std::string fmt_range(double v, double lo, double hi, const char* unit, bool open_lo) {
  std::ostringstream o;
  o << "must be in " << (open_lo ? "(" : "[") << lo << ", " << hi << "]" << (*unit ? " " : "") << unit << ", got " << v;
  return o.str();
}
std::string fmt_limit(const char* what, double limit, const char* unit) {
  std::ostringstream o;
  o << what << " " << limit << " " << unit;
  return o.str();
}

}  // namespace

std::string validate(const Scenario& s) {
  const ScenarioLimits& L = kScenarioLimits;
  std::ostringstream out;
  auto fail = [&](const std::string& field, const std::string& why) {
    out << field << ": " << why;
    return out.str();
  };
  // "must be in [lo, hi] unit, got v" for a scalar; for vectors every component is checked.
  auto range = [&](const std::string& field, double v, double lo, double hi, const char* unit, bool open_lo = false) {
    if (std::isfinite(v) && (open_lo ? v > lo : v >= lo) && v <= hi) return std::string();
    return fail(field, fmt_range(v, lo, hi, unit, open_lo));
  };
  auto coords = [&](const std::string& field, const auto& v) {
    for (int k = 0; k < v.size(); ++k) {
      if (!std::isfinite(v[k])) return fail(field, "must be finite");
      if (std::abs(v[k]) > L.coordinate) return fail(field, fmt_range(v[k], -L.coordinate, L.coordinate, "m", false));
    }
    return std::string();
  };
#define PTNAV_CHECK(expr) do { std::string e_ = (expr); if (!e_.empty()) return e_; } while (0)
  if (s.name.empty()) return fail("name", "must not be empty");
  PTNAV_CHECK(coords("bounds.min", s.bounds.min));
  PTNAV_CHECK(coords("bounds.max", s.bounds.max));
  if (!(s.bounds.max.array() > s.bounds.min.array()).all()) return fail("bounds", "max must exceed min on both axes");
  if (((s.bounds.max - s.bounds.min).array() > L.bounds_extent).any()) {
    return fail("bounds", fmt_limit("each side must be at most", L.bounds_extent, "m"));
  }
  PTNAV_CHECK(coords("robot.start", s.robot.start.head<2>()));
  PTNAV_CHECK(range("robot.start", s.robot.start.z(), -L.yaw, L.yaw, "rad (yaw)"));
  auto inside = [&](const Eigen::Vector2d& p) {
    return (p.array() >= s.bounds.min.array()).all() && (p.array() <= s.bounds.max.array()).all();
  };
  if (!inside(s.robot.start.head<2>())) return fail("robot.start", "outside the bounds");
  for (std::size_t i = 0; i < s.goals.size(); ++i) {
    const std::string f = "goals[" + std::to_string(i) + "]";
    PTNAV_CHECK(coords(f, s.goals[i].position));
    if (s.goals[i].yaw) PTNAV_CHECK(range(f, *s.goals[i].yaw, -L.yaw, L.yaw, "rad (yaw)"));
    if (!inside(s.goals[i].position)) return fail(f, "outside the bounds");
  }
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const std::string f = "obstacles[" + std::to_string(i) + "]";
    if (const auto* b = std::get_if<BoxObstacle>(&s.obstacles[i])) {
      PTNAV_CHECK(coords(f + ".box.center", b->center));
      for (int k = 0; k < 3; ++k) PTNAV_CHECK(range(f + ".box.size", b->size[k], 0.0, L.size, "m", true));
      PTNAV_CHECK(range(f + ".box.yaw", b->yaw, -L.yaw, L.yaw, "rad"));
      if (!inside(b->center.head<2>())) return fail(f + ".box.center", "outside the bounds");
    } else if (const auto* c = std::get_if<CylinderObstacle>(&s.obstacles[i])) {
      PTNAV_CHECK(coords(f + ".cylinder.center", c->center));
      PTNAV_CHECK(range(f + ".cylinder.radius", c->radius, 0.0, L.size / 2, "m", true));
      PTNAV_CHECK(range(f + ".cylinder.height", c->height, 0.0, L.size, "m", true));
      if (!inside(c->center)) return fail(f + ".cylinder.center", "outside the bounds");
    } else if (const auto* m = std::get_if<MeshObstacle>(&s.obstacles[i])) {
      if (m->file.empty()) return fail(f + ".mesh.file", "must not be empty");
      PTNAV_CHECK(coords(f + ".mesh.position", m->position));
      PTNAV_CHECK(range(f + ".mesh.yaw", m->yaw, -L.yaw, L.yaw, "rad"));
      PTNAV_CHECK(range(f + ".mesh.scale", m->scale, 0.0, L.mesh_scale, "", true));
      if (!inside(m->position.head<2>())) return fail(f + ".mesh.position", "outside the bounds");
    }
  }
  for (std::size_t g = 0; g < s.goals.size(); ++g) {
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      if (footprint_contains(s.obstacles[i], s.goals[g].position, 0.0)) {
        return fail("goals[" + std::to_string(g) + "]", "the goal is in collision with obstacles[" + std::to_string(i) + "]");
      }
    }
  }
  for (std::size_t i = 0; i < s.terrain.size(); ++i) {
    const std::string f = "terrain[" + std::to_string(i) + "]";
    if (const auto* r = std::get_if<Ramp>(&s.terrain[i])) {
      PTNAV_CHECK(coords(f + ".ramp.start", r->start));
      PTNAV_CHECK(coords(f + ".ramp.end", r->end));
      if ((r->end - r->start).norm() <= 0.0) return fail(f + ".ramp", "start and end must be finite and distinct");
      PTNAV_CHECK(range(f + ".ramp.width", r->width, 0.0, L.size, "m", true));
      PTNAV_CHECK(range(f + ".ramp.height", r->height, 0.0, L.terrain_height, "m"));
      if (!inside(r->start) || !inside(r->end)) return fail(f + ".ramp", "outside the bounds");
    } else if (const auto* p = std::get_if<Plank>(&s.terrain[i])) {
      PTNAV_CHECK(coords(f + ".plank.start", p->start));
      PTNAV_CHECK(coords(f + ".plank.end", p->end));
      if ((p->end - p->start).norm() <= 0.0) return fail(f + ".plank", "start and end must be finite and distinct");
      PTNAV_CHECK(range(f + ".plank.width", p->width, 0.0, L.size, "m", true));
      PTNAV_CHECK(range(f + ".plank.height", p->height, 0.0, L.terrain_height, "m", true));
      if (!inside(p->start) || !inside(p->end)) return fail(f + ".plank", "outside the bounds");
    } else if (const auto* g = std::get_if<Rough>(&s.terrain[i])) {
      PTNAV_CHECK(coords(f + ".rough.min", g->min));
      PTNAV_CHECK(coords(f + ".rough.max", g->max));
      if (!(g->max.array() > g->min.array()).all()) return fail(f + ".rough", "max must exceed min");
      PTNAV_CHECK(range(f + ".rough.amplitude", g->amplitude, 0.0, L.rough_amplitude, "m"));
      PTNAV_CHECK(range(f + ".rough.wavelength", g->wavelength, 0.0, L.size, "m", true));
      if (!inside(g->min) || !inside(g->max)) return fail(f + ".rough", "outside the bounds");
    }
  }
  for (std::size_t i = 0; i < s.disturbances.size(); ++i) {
    const std::string f = "disturbances[" + std::to_string(i) + "]";
    if (const auto* k = std::get_if<Kick>(&s.disturbances[i])) {
      PTNAV_CHECK(range(f + ".kick.time", k->time, 0.0, L.time, "s"));
      if (!finite(k->impulse)) return fail(f + ".kick.impulse", "must be finite");
      if (k->impulse.norm() > L.impulse) return fail(f + ".kick.impulse", fmt_limit("magnitude must be at most", L.impulse, "N*s"));
    } else if (const auto* d = std::get_if<Drag>(&s.disturbances[i])) {
      PTNAV_CHECK(range(f + ".drag.start", d->start, 0.0, L.time, "s"));
      PTNAV_CHECK(range(f + ".drag.end", d->end, 0.0, L.time, "s"));
      if (!(d->end > d->start)) return fail(f + ".drag.end", "must exceed start");
      if (!finite(d->force)) return fail(f + ".drag.force", "must be finite");
      if (d->force.norm() > L.force) return fail(f + ".drag.force", fmt_limit("magnitude must be at most", L.force, "N"));
    }
  }
#undef PTNAV_CHECK
  return {};
}

bool footprint_contains(const Obstacle& obstacle, const Eigen::Vector2d& p, double margin) {
  if (const auto* b = std::get_if<BoxObstacle>(&obstacle)) {
    if (b->center.z() - 0.5 * b->size.z() > kGoalClearHeight) return false;  // overhead
    const Eigen::Vector2d d = p - b->center.head<2>();
    const double c = std::cos(b->yaw), s = std::sin(b->yaw);
    const double lx = c * d.x() + s * d.y();
    const double ly = -s * d.x() + c * d.y();
    return std::abs(lx) <= 0.5 * b->size.x() + margin && std::abs(ly) <= 0.5 * b->size.y() + margin;
  }
  if (const auto* c = std::get_if<CylinderObstacle>(&obstacle)) return (p - c->center).norm() <= c->radius + margin;
  const auto& m = std::get<MeshObstacle>(obstacle);
  return (p - m.position.head<2>()).norm() <= margin;
}

}  // namespace ptnav
