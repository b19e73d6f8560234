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

bool finite(const Eigen::Vector2d& v) { return v.allFinite(); }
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

std::string validate(const Scenario& s) {
  std::ostringstream out;
  auto fail = [&](const std::string& field, const std::string& why) {
    out << field << ": " << why;
    return out.str();
  };
  if (s.name.empty()) return fail("name", "must not be empty");
  if (!finite(s.bounds.min) || !finite(s.bounds.max)) return fail("bounds", "must be finite");
  if (!(s.bounds.max.array() > s.bounds.min.array()).all()) return fail("bounds", "max must exceed min on both axes");
  if (!finite(s.robot.start)) return fail("robot.start", "must be finite");
  auto inside = [&](const Eigen::Vector2d& p) {
    return (p.array() >= s.bounds.min.array()).all() && (p.array() <= s.bounds.max.array()).all();
  };
  if (!inside(s.robot.start.head<2>())) return fail("robot.start", "outside the bounds");
  for (std::size_t i = 0; i < s.goals.size(); ++i) {
    const std::string f = "goals[" + std::to_string(i) + "]";
    if (!finite(s.goals[i].position) || (s.goals[i].yaw && !std::isfinite(*s.goals[i].yaw))) return fail(f, "must be finite");
    if (!inside(s.goals[i].position)) return fail(f, "outside the bounds");
  }
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const std::string f = "obstacles[" + std::to_string(i) + "]";
    if (const auto* b = std::get_if<BoxObstacle>(&s.obstacles[i])) {
      if (!finite(b->center) || !std::isfinite(b->yaw)) return fail(f + ".box", "must be finite");
      if (!finite(b->size) || !(b->size.array() > 0.0).all()) return fail(f + ".box.size", "must be positive");
      if (!inside(b->center.head<2>())) return fail(f + ".box.center", "outside the bounds");
    } else if (const auto* c = std::get_if<CylinderObstacle>(&s.obstacles[i])) {
      if (!finite(c->center)) return fail(f + ".cylinder.center", "must be finite");
      if (!(c->radius > 0.0) || !std::isfinite(c->radius)) return fail(f + ".cylinder.radius", "must be positive");
      if (!(c->height > 0.0) || !std::isfinite(c->height)) return fail(f + ".cylinder.height", "must be positive");
      if (!inside(c->center)) return fail(f + ".cylinder.center", "outside the bounds");
    } else if (const auto* m = std::get_if<MeshObstacle>(&s.obstacles[i])) {
      if (m->file.empty()) return fail(f + ".mesh.file", "must not be empty");
      if (!finite(m->position) || !std::isfinite(m->yaw)) return fail(f + ".mesh", "must be finite");
      if (!(m->scale > 0.0) || !std::isfinite(m->scale)) return fail(f + ".mesh.scale", "must be positive");
      if (!inside(m->position.head<2>())) return fail(f + ".mesh.position", "outside the bounds");
    }
  }
  for (std::size_t g = 0; g < s.goals.size(); ++g) {
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      if (footprint_contains(s.obstacles[i], s.goals[g].position, 0.0)) {
        return fail("goals[" + std::to_string(g) + "]", "inside obstacles[" + std::to_string(i) + "]");
      }
    }
  }
  for (std::size_t i = 0; i < s.terrain.size(); ++i) {
    const std::string f = "terrain[" + std::to_string(i) + "]";
    if (const auto* r = std::get_if<Ramp>(&s.terrain[i])) {
      if (!finite(r->start) || !finite(r->end) || (r->end - r->start).norm() <= 0.0) return fail(f + ".ramp", "start and end must be finite and distinct");
      if (!(r->width > 0.0) || !std::isfinite(r->width)) return fail(f + ".ramp.width", "must be positive");
      if (!std::isfinite(r->height) || r->height < 0.0) return fail(f + ".ramp.height", "must be finite and >= 0");
      if (!inside(r->start) || !inside(r->end)) return fail(f + ".ramp", "outside the bounds");
    } else if (const auto* p = std::get_if<Plank>(&s.terrain[i])) {
      if (!finite(p->start) || !finite(p->end) || (p->end - p->start).norm() <= 0.0) return fail(f + ".plank", "start and end must be finite and distinct");
      if (!(p->width > 0.0) || !std::isfinite(p->width)) return fail(f + ".plank.width", "must be positive");
      if (!(p->height > 0.0) || !std::isfinite(p->height)) return fail(f + ".plank.height", "must be positive");
      if (!inside(p->start) || !inside(p->end)) return fail(f + ".plank", "outside the bounds");
    } else if (const auto* g = std::get_if<Rough>(&s.terrain[i])) {
      if (!finite(g->min) || !finite(g->max) || !(g->max.array() > g->min.array()).all()) return fail(f + ".rough", "max must exceed min");
      if (!std::isfinite(g->amplitude) || g->amplitude < 0.0) return fail(f + ".rough.amplitude", "must be finite and >= 0");
      if (!(g->wavelength > 0.0) || !std::isfinite(g->wavelength)) return fail(f + ".rough.wavelength", "must be positive");
      if (!inside(g->min) || !inside(g->max)) return fail(f + ".rough", "outside the bounds");
    }
  }
  for (std::size_t i = 0; i < s.disturbances.size(); ++i) {
    const std::string f = "disturbances[" + std::to_string(i) + "]";
    if (const auto* k = std::get_if<Kick>(&s.disturbances[i])) {
      if (!std::isfinite(k->time) || k->time < 0.0) return fail(f + ".kick.time", "must be finite and >= 0");
      if (!finite(k->impulse)) return fail(f + ".kick.impulse", "must be finite");
    } else if (const auto* d = std::get_if<Drag>(&s.disturbances[i])) {
      if (!std::isfinite(d->start) || d->start < 0.0) return fail(f + ".drag.start", "must be finite and >= 0");
      if (!std::isfinite(d->end) || !(d->end > d->start)) return fail(f + ".drag.end", "must exceed start");
      if (!finite(d->force)) return fail(f + ".drag.force", "must be finite");
    }
  }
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
