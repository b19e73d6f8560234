#include "core/mapping/elevation_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace ptnav {
namespace {

constexpr double kTouch = 1e-9;  // overlaps thinner than this do not mark a cell

// True when the cell square (centre c, half-size h) and the rotated box footprint overlap (SAT).
bool box_overlaps_cell(const BoxObstacle& box, const Eigen::Vector2d& c, double h) {
  const double co = std::cos(box.yaw), si = std::sin(box.yaw);
  const Eigen::Vector2d u(co, si), w(-si, co);
  const double bx = 0.5 * box.size.x(), by = 0.5 * box.size.y();
  const Eigen::Vector2d d = box.center.head<2>() - c;
  const Eigen::Vector2d axes[4] = {Eigen::Vector2d::UnitX(), Eigen::Vector2d::UnitY(), u, w};
  for (const Eigen::Vector2d& l : axes) {
    const double ra = h * (std::abs(l.x()) + std::abs(l.y()));
    const double rb = bx * std::abs(u.dot(l)) + by * std::abs(w.dot(l));
    if (std::abs(d.dot(l)) >= ra + rb - kTouch) return false;
  }
  return true;
}

bool disc_overlaps_cell(const Eigen::Vector2d& center, double r, const Eigen::Vector2d& c, double h) {
  const Eigen::Vector2d lo = c - Eigen::Vector2d::Constant(h), hi = c + Eigen::Vector2d::Constant(h);
  const Eigen::Vector2d q = center.cwiseMax(lo).cwiseMin(hi);
  return (q - center).norm() < r - kTouch;
}

}  // namespace

std::vector<CellBox> cover_union(const std::vector<CellBox>& boxes, int grow, int nx, int ny, int tile) {
  std::vector<CellBox> out;
  if (nx <= 0 || ny <= 0 || tile <= 0) return out;
  const int tx = (nx + tile - 1) / tile, ty = (ny + tile - 1) / tile;
  std::vector<std::uint8_t> mark(static_cast<std::size_t>(tx) * static_cast<std::size_t>(ty), 0);
  for (const CellBox& b : boxes) {
    if (b.empty()) continue;
    const int i0 = std::max(0, b.i0 - grow), j0 = std::max(0, b.j0 - grow);
    const int i1 = std::min(nx - 1, b.i1 + grow), j1 = std::min(ny - 1, b.j1 + grow);
    if (i0 > i1 || j0 > j1) continue;
    for (int tj = j0 / tile; tj <= j1 / tile; ++tj)
      for (int ti = i0 / tile; ti <= i1 / tile; ++ti) mark[static_cast<std::size_t>(tj * tx + ti)] = 1;
  }
  for (int tj = 0; tj < ty; ++tj) {
    for (int ti = 0; ti < tx; ++ti) {
      if (!mark[static_cast<std::size_t>(tj * tx + ti)]) continue;
      int t1 = ti;
      while (t1 + 1 < tx && mark[static_cast<std::size_t>(tj * tx + t1 + 1)]) ++t1;
      out.push_back({ti * tile, tj * tile, std::min(nx - 1, (t1 + 1) * tile - 1), std::min(ny - 1, (tj + 1) * tile - 1)});
      ti = t1;
    }
  }
  return out;
}

ElevationMap::ElevationMap(const Eigen::Vector2d& min_corner, const Eigen::Vector2d& max_corner,
                           const MappingParams& params)
    : params_(params), origin_(min_corner), res_(params.resolution) {
  if (!(res_ > 0.0) || !std::isfinite(res_)) {
    throw std::invalid_argument("ElevationMap: resolution must be > 0 m, got " + std::to_string(res_));
  }
  if (!min_corner.allFinite() || !max_corner.allFinite() || !(max_corner.array() > min_corner.array()).all()) {
    throw std::invalid_argument("ElevationMap: max_corner must exceed min_corner on both axes");
  }
  nx_ = std::max(1, static_cast<int>(std::ceil((max_corner.x() - min_corner.x()) / res_ - 1e-9)));
  ny_ = std::max(1, static_cast<int>(std::ceil((max_corner.y() - min_corner.y()) / res_ - 1e-9)));
  const std::size_t n = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  ground_.assign(n, 0.0);
  surface_.assign(n, 0.0);
  slope_.assign(n, 0.0);
  step_.assign(n, 0.0);
  rough_.assign(n, 0.0);
  trav_.assign(n, 1.0);
  cost_.assign(n, 0.0);
  mask_.assign(n, 1);
  known_.assign(n, 0);
  span_.assign(n, 0.0);
}



Eigen::Vector2i ElevationMap::cell_of(const Eigen::Vector2d& p) const {
  return {static_cast<int>(std::floor((p.x() - origin_.x()) / res_)),
          static_cast<int>(std::floor((p.y() - origin_.y()) / res_))};
}

void ElevationMap::fill_from_scenario(const Scenario& scenario, const std::vector<TriangleMesh>& meshes) {
  const double h = 0.5 * res_;
  // Ground: the terrain features at each cell centre.
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      const Eigen::Vector2d c = center(i, j);
      const auto k = static_cast<std::size_t>(index(i, j));
      ground_[k] = terrain_height(scenario, c.x(), c.y());
      surface_[k] = ground_[k];
    }
  }
  std::fill(known_.begin(), known_.end(), std::uint8_t{1});
  // Obstacles raise the surface of every cell their footprint overlaps (conservative raster),
  // unless they float higher than body_height above the ground there (overhangs).
  auto raise = [&](int i, int j, double bottom, double top) {
    const auto k = static_cast<std::size_t>(index(i, j));
    if (bottom <= ground_[k] + params_.body_height) surface_[k] = std::max(surface_[k], top);
  };
  auto cells_in = [&](const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, auto f) {
    const Eigen::Vector2i a = cell_of(lo).cwiseMax(Eigen::Vector2i(0, 0));
    const Eigen::Vector2i b = cell_of(hi).cwiseMin(Eigen::Vector2i(nx_ - 1, ny_ - 1));
    for (int j = a.y(); j <= b.y(); ++j) {
      for (int i = a.x(); i <= b.x(); ++i) f(i, j);
    }
  };
  for (const Obstacle& obstacle : scenario.obstacles) {
    if (const auto* box = std::get_if<BoxObstacle>(&obstacle)) {
      const double r = 0.5 * box->size.head<2>().norm();
      const Eigen::Vector2d c = box->center.head<2>();
      const double bottom = box->center.z() - 0.5 * box->size.z(), top = box->center.z() + 0.5 * box->size.z();
      cells_in(c - Eigen::Vector2d::Constant(r), c + Eigen::Vector2d::Constant(r), [&](int i, int j) {
        if (box_overlaps_cell(*box, center(i, j), h)) raise(i, j, bottom, top);
      });
    } else if (const auto* cyl = std::get_if<CylinderObstacle>(&obstacle)) {
      cells_in(cyl->center - Eigen::Vector2d::Constant(cyl->radius), cyl->center + Eigen::Vector2d::Constant(cyl->radius), [&](int i, int j) {
        if (disc_overlaps_cell(cyl->center, cyl->radius, center(i, j), h)) raise(i, j, 0.0, cyl->height);
      });
    }
  }
  // Meshes: sample each triangle at a third of a cell; every sample raises its cell to its height.
  const double step = res_ / 3.0;
  for (const TriangleMesh& mesh : meshes) {
    for_each_surface_sample(mesh, step, [&](const Eigen::Vector3d& p) {
      const Eigen::Vector2i cell = cell_of(p.head<2>());
      if (contains(cell.x(), cell.y())) raise(cell.x(), cell.y(), p.z(), p.z());
    });
  }
  update_layers(all());
}

CellBox ElevationMap::insert_point_cloud(const std::vector<Eigen::Vector3d>& points, std::vector<CellBox>* regions) {
  // Pass 1: lowest point per hit cell; pass 2: highest point within body_height of it. (Per-cell
  // scratch arrays and the list of hit cells, reset after use: no hashing per point.)
  const std::size_t n = known_.size();
  if (hit_low_.size() != n) {
    hit_low_.assign(n, 0.0);
    hit_top_.assign(n, 0.0);
    hit_seen_.assign(n, 0);
  }
  hit_cells_.clear();
  point_cell_.resize(points.size());
  for (std::size_t q = 0; q < points.size(); ++q) {
    const Eigen::Vector3d& p = points[q];
    point_cell_[q] = -1;
    if (!p.allFinite()) continue;
    const Eigen::Vector2i c = cell_of(p.head<2>());
    if (!contains(c.x(), c.y())) continue;
    const int k = index(c.x(), c.y());
    point_cell_[q] = k;
    const auto u = static_cast<std::size_t>(k);
    if (!hit_seen_[u]) {
      hit_seen_[u] = 1;
      hit_cells_.push_back(k);
      hit_low_[u] = p.z();
      hit_top_[u] = -std::numeric_limits<double>::infinity();
    } else {
      hit_low_[u] = std::min(hit_low_[u], p.z());
    }
  }
  for (std::size_t q = 0; q < points.size(); ++q) {
    if (point_cell_[q] < 0) continue;
    const auto u = static_cast<std::size_t>(point_cell_[q]);
    const double z = points[q].z();
    if (z <= hit_low_[u] + params_.body_height) hit_top_[u] = std::max(hit_top_[u], z);
  }
  // Fuse; a cell is dirty only when something the layers read (ground, surface, span, known) changed.
  // (The order of the hit cells does not matter: every later stage works on cover_union's tiles.)
  bool any = false;
  std::vector<CellBox> fused;  // the cells whose heights, span or known flag changed
  for (const int k : hit_cells_) {
    const auto u = static_cast<std::size_t>(k);
    hit_seen_[u] = 0;
    const double low = hit_low_[u], top = hit_top_[u];
    const double z = known_[u] ? std::max(ground_[u], top) : top;
    const double span = std::max(span_[u], top - low);
    if (known_[u] && surface_[u] == z && ground_[u] == z && span_[u] == span) continue;
    surface_[u] = z;
    ground_[u] = z;
    known_[u] = 1;
    span_[u] = span;
    fused.push_back({k % nx_, k / nx_, k % nx_, k / nx_});
    any = true;
  }
  CellBox box{nx_, ny_, -1, -1};
  if (!any) return box;
  // Each stage over the union of the cells whose inputs changed, grown by what the stage reads
  // (disjoint kCoverTile-aligned boxes, so a cell is recomputed once): the terrain layers within
  // their window (2 cells) of a fused cell; h only around the cells whose traversability actually
  // changed (it reads nothing else); the collision grid's inputs (GridPlanningMap grows them by its
  // disc) are the fused cells and those whose traversable flag changed. The same layers as
  // update_layers(all()): every other cell's inputs are as they were.
  const std::vector<CellBox> terrain = cover_union(cover_union(fused, 0, nx_, ny_, kCoverTile), 2, nx_, ny_, kCoverTile);
  std::vector<double> trav_before;
  std::vector<std::uint8_t> mask_before;
  for (const CellBox& c : terrain)
    for (int j = c.j0; j <= c.j1; ++j)
      for (int i = c.i0; i <= c.i1; ++i) {
        trav_before.push_back(trav_[static_cast<std::size_t>(index(i, j))]);
        mask_before.push_back(mask_[static_cast<std::size_t>(index(i, j))]);
      }
  for (const CellBox& c : terrain) update_terrain(c);
  std::vector<CellBox> trav_changed, inputs = std::move(fused);
  std::size_t q = 0;
  for (const CellBox& c : terrain)
    for (int j = c.j0; j <= c.j1; ++j)
      for (int i = c.i0; i <= c.i1; ++i, ++q) {
        const auto k = static_cast<std::size_t>(index(i, j));
        if (trav_[k] != trav_before[q]) trav_changed.push_back({i, j, i, j});
        if (mask_[k] != mask_before[q]) inputs.push_back({i, j, i, j});
      }
  const int fr = static_cast<int>(std::floor(params_.footprint_radius / res_ + 1e-9));
  for (const CellBox& c : cover_union(cover_union(trav_changed, 0, nx_, ny_, kCoverTile), fr, nx_, ny_, kCoverTile)) {
    update_cost(c);
    box = {std::min(box.i0, c.i0), std::min(box.j0, c.j0), std::max(box.i1, c.i1), std::max(box.j1, c.j1)};
  }
  for (const CellBox& c : cover_union(inputs, 0, nx_, ny_, kCoverTile)) {
    if (regions) regions->push_back(c);
    box = {std::min(box.i0, c.i0), std::min(box.j0, c.j0), std::max(box.i1, c.i1), std::max(box.j1, c.j1)};
  }
  return box;
}

CellBox ElevationMap::update_layers(const CellBox& region) {
  if (region.empty()) return region;
  auto clip = [&](CellBox b, int grow) {
    return CellBox{std::max(0, b.i0 - grow), std::max(0, b.j0 - grow), std::min(nx_ - 1, b.i1 + grow),
                   std::min(ny_ - 1, b.j1 + grow)};
  };
  const CellBox r1 = clip(region, 2);
  update_terrain(r1);
  const int fr = static_cast<int>(std::floor(params_.footprint_radius / res_ + 1e-9));
  const CellBox r2 = clip(r1, fr);
  update_cost(r2);
  return r2;
}

void ElevationMap::update_terrain(const CellBox& r1) {
  // Slope and roughness from a least-squares plane over the known cells of the 3 x 3 window,
  // step from the 8-neighbour differences (see the header).
  // Gaps of one cell (a cell lower by more than step_critical than both cells opposite it across
  // it, in any of the four directions) are bridged: their height for the step test is the lower
  // of those two. A foot steps over 0.1 m; ANYbotics' step filter likewise passes gaps narrower
  // than max_gap_width (0.3 m, core/DESIGN.md D8). It also absorbs a cell that straddles a
  // plank's or ramp's side edge and was hit only on its floor part.
  const double crit = params_.step_critical;
  auto bridged = [&](int i, int j) {
    const double z = ground(i, j);
    double fill = z;
    static constexpr int kDir[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
    for (const auto& d : kDir) {
      const int ia = i + d[0], ja = j + d[1], ib = i - d[0], jb = j - d[1];
      if (!contains(ia, ja) || !contains(ib, jb) || !known(ia, ja) || !known(ib, jb)) continue;
      const double lo = std::min(ground(ia, ja), ground(ib, jb));
      if (lo > z + crit) fill = std::max(fill, lo);
    }
    return fill;
  };
  // The bridged height of every cell the windows read (box grown by one), computed once each.
  const CellBox rb{std::max(0, r1.i0 - 1), std::max(0, r1.j0 - 1), std::min(nx_ - 1, r1.i1 + 1), std::min(ny_ - 1, r1.j1 + 1)};
  const int bw = rb.i1 - rb.i0 + 1;
  std::vector<double> bridged_(static_cast<std::size_t>(bw) * static_cast<std::size_t>(rb.j1 - rb.j0 + 1));
  for (int j = rb.j0; j <= rb.j1; ++j)
    for (int i = rb.i0; i <= rb.i1; ++i)
      bridged_[static_cast<std::size_t>((j - rb.j0) * bw + (i - rb.i0))] = known(i, j) ? bridged(i, j) : 0.0;
  const auto bridged_at = [&](int i, int j) { return bridged_[static_cast<std::size_t>((j - rb.j0) * bw + (i - rb.i0))]; };
  for (int j = r1.j0; j <= r1.j1; ++j) {
    for (int i = r1.i0; i <= r1.i1; ++i) {
      const auto k = static_cast<std::size_t>(index(i, j));
      if (!known_[k]) {
        slope_[k] = step_[k] = rough_[k] = 0.0;
        trav_[k] = 1.0;
        mask_[k] = 1;
        continue;
      }
      const double zc = bridged_at(i, j);
      double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin, step = 0.0;
      int n = 0;
      double pts[9][3];
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          if (!contains(i + di, j + dj) || !known(i + di, j + dj)) continue;
          const double z = ground(i + di, j + dj);
          zmin = std::min(zmin, z);
          zmax = std::max(zmax, z);
          step = std::max(step, std::abs(bridged_at(i + di, j + dj) - zc));
          pts[n][0] = di * res_;
          pts[n][1] = dj * res_;
          pts[n][2] = z;
          ++n;
        }
      }
      // A flat window needs no fit (the common case: most of a map is level floor); fewer than
      // three known cells, or all in a line, define no plane (slope and roughness 0 then).
      Eigen::Vector3d coef(zc, 0.0, 0.0);
      if (zmax - zmin >= 1e-12 && n >= 3) {
        // Normal equations of the plane z = c0 + c1·x + c2·y over the window's known cells.
        Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
        Eigen::Vector3d atb = Eigen::Vector3d::Zero();
        for (int q = 0; q < n; ++q) {
          const Eigen::Vector3d row(1.0, pts[q][0], pts[q][1]);
          ata += row * row.transpose();
          atb += row * pts[q][2];
        }
        Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
        const Eigen::Vector3d c = ldlt.solve(atb);
        if (ldlt.info() == Eigen::Success && ldlt.isPositive() && ldlt.vectorD().minCoeff() > 1e-9 * n * res_ * res_ &&
            c.allFinite())
          coef = c;
      }
      double ss = 0.0;
      for (int q = 0; q < n; ++q) {
        const double r = pts[q][2] - (coef(0) + coef(1) * pts[q][0] + coef(2) * pts[q][1]);
        ss += r * r;
      }
      slope_[k] = std::atan(std::hypot(coef(1), coef(2)));
      step_[k] = std::max(step, span_[k]);
      rough_[k] = std::sqrt(ss / n);
      const double s_slope = std::clamp(1.0 - slope_[k] / params_.slope_critical, 0.0, 1.0);
      const double s_step = std::clamp(1.0 - step_[k] / params_.step_critical, 0.0, 1.0);
      const double s_rough = std::clamp(1.0 - rough_[k] / params_.roughness_critical, 0.0, 1.0);
      trav_[k] = (s_slope + s_step + s_rough) / 3.0;
      mask_[k] = (slope_[k] < params_.slope_critical && step_[k] < params_.step_critical) ? 1 : 0;
      if (!mask_[k]) trav_[k] = 0.0;
    }
  }
}

void ElevationMap::update_cost(const CellBox& r2) {
  // h = 1 - mean traversability over the footprint disc.
  const int fr = static_cast<int>(std::floor(params_.footprint_radius / res_ + 1e-9));
  for (int j = r2.j0; j <= r2.j1; ++j) {
    for (int i = r2.i0; i <= r2.i1; ++i) {
      double sum = 0.0;
      int n = 0;
      for (int dj = -fr; dj <= fr; ++dj) {
        for (int di = -fr; di <= fr; ++di) {
          if (di * di + dj * dj > fr * fr || !contains(i + di, j + dj)) continue;
          sum += traversability(i + di, j + dj);
          ++n;
        }
      }
      cost_[static_cast<std::size_t>(index(i, j))] = std::clamp(1.0 - sum / n, 0.0, 1.0);
    }
  }
}

}  // namespace ptnav
