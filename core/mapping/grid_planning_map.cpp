#include "core/mapping/grid_planning_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ptnav {
namespace {

constexpr double kNone = 1e20;      // "no site" in the distance transform
constexpr double kMaxClearance = 100.0;  // clearance reported when the map has no obstacle [m]
// Planners check motions at <= 0.9 cells; a point between two free checks lies within 0.45 cells
// of one, so the inflation carries that much extra.
constexpr double kSampleSlack = 0.45;

// Felzenszwalb–Huttenlocher 1-D squared distance transform of f (n samples), with the arg-min site.
void distance_transform_1d(const double* f, int n, double* d, int* arg, int* v, double* z) {
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s = 0.0;
    while (true) {
      const int vk = v[k];
      s = ((f[q] + static_cast<double>(q) * q) - (f[vk] + static_cast<double>(vk) * vk)) / (2.0 * q - 2.0 * vk);
      if (s <= z[k] && k > 0) {
        --k;
        continue;
      }
      break;
    }
    if (s <= z[k]) {  // k == 0 and the new parabola dominates everywhere
      v[0] = q;
      z[0] = -std::numeric_limits<double>::infinity();
      z[1] = std::numeric_limits<double>::infinity();
      continue;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = static_cast<double>(q - v[k]);
    d[q] = dq * dq + f[v[k]];
    arg[q] = v[k];
  }
}

}  // namespace

GridPlanningMap::GridPlanningMap(ElevationMap elevation)
    : elevation_(std::move(elevation)),
      origin_(elevation_.origin()),
      hi_(elevation_.max_corner()),
      inv_res_(1.0 / elevation_.resolution()),
      nx_(elevation_.nx()),
      ny_(elevation_.ny()) {
  const MappingParams& p = elevation_.params();
  const double res = elevation_.resolution();
  inflation_ = p.robot_radius + p.safety_margin + res * std::sqrt(2.0) + kSampleSlack * res;
  const int r = static_cast<int>(std::ceil(inflation_ / res));
  for (int dj = -r; dj <= r; ++dj) {
    for (int di = -r; di <= r; ++di) {
      if (std::hypot(di, dj) * res <= inflation_) disc_.emplace_back(di, dj);
    }
  }
  // The disc row by row: half-width of its span in row offset dj (-1: the row holds none).
  disc_r_ = r;
  disc_span_.assign(static_cast<std::size_t>(2 * r + 1), -1);
  for (const Eigen::Vector2i& d : disc_)
    disc_span_[static_cast<std::size_t>(d.y() + r)] = std::max(disc_span_[static_cast<std::size_t>(d.y() + r)], std::abs(d.x()));
  const std::size_t n = static_cast<std::size_t>(elevation_.nx()) * static_cast<std::size_t>(elevation_.ny());
  blocked_.assign(n, 0);
  obstacle_.assign(n, 0);
  update_collision(elevation_.all(), nullptr);
  rebuild_distances();
}

GridPlanningMap GridPlanningMap::from_scenario(const Scenario& scenario, const std::vector<TriangleMesh>& meshes,
                                               const MappingParams& params) {
  ElevationMap elevation(scenario.bounds.min, scenario.bounds.max, params);
  elevation.fill_from_scenario(scenario, meshes);
  return GridPlanningMap(std::move(elevation));
}

void GridPlanningMap::insert_point_cloud(const std::vector<Eigen::Vector3d>& points) {
  std::vector<CellBox> regions;
  const CellBox changed = elevation_.insert_point_cloud(points, &regions);
  if (!elevation_.params().incremental) {
    rebuild();
    return;
  }
  if (changed.empty()) return;
  // The collision grid around each region whose layers changed (unknown cells read known ones
  // within the inflation radius), then the distance fields only where O changed.
  // (The union of those regions grown by the disc, as disjoint tile-aligned boxes: each cell once.)
  std::vector<int> flipped;
  for (const CellBox& c : cover_union(regions, disc_r_, nx_, ny_, kCollisionTile)) update_collision(c, &flipped);
  update_distances(flipped);
}

void GridPlanningMap::rebuild() {
  (void)elevation_.update_layers(elevation_.all());
  update_collision(elevation_.all(), nullptr);
  rebuild_distances();
}

void GridPlanningMap::update_collision(const CellBox& region, std::vector<int>* flipped) {
  if (region.empty()) return;
  // Both disc tests are maxima over the inflation disc: the highest known surface (blocked: it
  // rises above g + step) and, for unknown cells, the highest known walkable ground (their g). A
  // disc is a stack of symmetric row spans, so each maximum is the largest of one row-span
  // maximum per disc row, and the row-span maxima of every half-width w come from those of w - 1
  // (span w at i = max(span w-1 at i-1, span w-1 at i+1) for w >= 2). Per cell: ~2·(2r+1) lookups instead of
  // two loops over the ~110 disc cells; max is exact, so the result is the disc loops' bit for bit.
  constexpr double kLow = -std::numeric_limits<double>::infinity();  // "no such cell"
  const double step = elevation_.params().step_critical;
  const int r = disc_r_;
  const int ia = region.i0 - r, ib = region.i1 + r;                  // columns read (may leave the map)
  const int ja = std::max(0, region.j0 - r), jb = std::min(ny_ - 1, region.j1 + r);  // rows read
  const int w_cols = ib - ia + 1, h_rows = jb - ja + 1;
  const std::size_t plane = static_cast<std::size_t>(w_cols) * static_cast<std::size_t>(h_rows);
  const std::size_t need = plane * static_cast<std::size_t>(r + 1);
  if (span_surface_.size() < need) {
    span_surface_.resize(need);
    span_ground_.resize(need);
  }
  const auto at = [&](int w, int row, int col) {
    return static_cast<std::size_t>(w) * plane + static_cast<std::size_t>(row) * static_cast<std::size_t>(w_cols) +
           static_cast<std::size_t>(col);
  };
  // Half-width 0: the layers themselves (known surface; known walkable ground).
  for (int j = ja; j <= jb; ++j) {
    for (int i = ia; i <= ib; ++i) {
      const std::size_t q = at(0, j - ja, i - ia);
      if (i < 0 || i >= nx_ || !elevation_.known(i, j)) {
        span_surface_[q] = span_ground_[q] = kLow;
        continue;
      }
      span_surface_[q] = elevation_.surface(i, j);
      span_ground_[q] = elevation_.traversable(i, j) ? elevation_.ground(i, j) : kLow;
    }
  }
  // Half-width 1: three cells; w >= 2: the spans w - 1 either side overlap and cover [i - w, i + w].
  for (int w = 1; w <= r; ++w) {
    for (int row = 0; row < h_rows; ++row) {
      for (int col = w; col <= w_cols - 1 - w; ++col) {
        double s = std::max(span_surface_[at(w - 1, row, col - 1)], span_surface_[at(w - 1, row, col + 1)]);
        double g = std::max(span_ground_[at(w - 1, row, col - 1)], span_ground_[at(w - 1, row, col + 1)]);
        if (w == 1) {
          s = std::max(s, span_surface_[at(0, row, col)]);
          g = std::max(g, span_ground_[at(0, row, col)]);
        }
        span_surface_[at(w, row, col)] = s;
        span_ground_[at(w, row, col)] = g;
      }
    }
  }
  for (int j = region.j0; j <= region.j1; ++j) {
    for (int i = region.i0; i <= region.i1; ++i) {
      const auto k = static_cast<std::size_t>(elevation_.index(i, j));
      double top = kLow, walk = kLow;
      for (int dj = -r; dj <= r; ++dj) {
        const int w = disc_span_[static_cast<std::size_t>(dj + r)], jj = j + dj;
        if (w < 0 || jj < 0 || jj >= ny_) continue;
        const std::size_t q = at(w, jj - ja, i - ia);
        top = std::max(top, span_surface_[q]);
        walk = std::max(walk, span_ground_[q]);
      }
      // The ground the robot centre would stand on here. Unknown cells (live maps): the highest
      // known walkable cell within the inflation radius, else the prior 0 (see the header).
      const bool known = elevation_.known(i, j);
      const double g = known ? elevation_.ground(i, j) : (walk == kLow ? 0.0 : walk);
      const std::uint8_t o = known && (elevation_.surface(i, j) - g > step || !elevation_.traversable(i, j)) ? 1 : 0;
      if (flipped && o != obstacle_[k]) flipped->push_back(static_cast<int>(k));
      obstacle_[k] = o;
      blocked_[k] = (!elevation_.traversable(i, j) || top > g + step) ? 1 : 0;
    }
  }
}

void GridPlanningMap::column_pass(bool value, int i, DistanceTransform* t, std::vector<std::uint8_t>* rows_changed) {
  const int nx = nx_, ny = ny_;
  Scratch& w = scratch_;
  for (int j = 0; j < ny; ++j)
    w.f[static_cast<std::size_t>(j)] = ((obstacle_[static_cast<std::size_t>(j * nx + i)] != 0) == value) ? 0.0 : kNone;
  distance_transform_1d(w.f.data(), ny, w.d.data(), w.arg.data(), w.v.data(), w.z.data());
  for (int j = 0; j < ny; ++j) {
    const auto k = static_cast<std::size_t>(j * nx + i);
    const double g = w.d[static_cast<std::size_t>(j)];
    const int a = w.arg[static_cast<std::size_t>(j)];
    if (rows_changed && (g != t->g[k] || a != t->argj[k])) (*rows_changed)[static_cast<std::size_t>(j)] = 1;
    t->g[k] = g;
    t->argj[k] = a;
  }
}

void GridPlanningMap::row_pass(int j, DistanceTransform* t) {
  const int nx = nx_;
  Scratch& w = scratch_;
  for (int i = 0; i < nx; ++i) w.f[static_cast<std::size_t>(i)] = t->g[static_cast<std::size_t>(j * nx + i)];
  distance_transform_1d(w.f.data(), nx, w.d.data(), w.arg.data(), w.v.data(), w.z.data());
  for (int i = 0; i < nx; ++i) {
    int site = -1;
    if (w.d[static_cast<std::size_t>(i)] < 0.5 * kNone) {
      const int si = w.arg[static_cast<std::size_t>(i)];
      site = t->argj[static_cast<std::size_t>(j * nx + si)] * nx + si;
    }
    t->nearest[static_cast<std::size_t>(j * nx + i)] = site;
  }
}

void GridPlanningMap::sdf_row(int j) {
  // Signed distance at each cell centre: to the nearest O cell square outside O, minus the
  // distance to the nearest free cell square inside it (the transforms' sites, centre to square).
  const int nx = nx_;
  const double res = elevation_.resolution();
  const auto centre_to_square = [&](int k, int site) {
    const double dx = std::max(0.0, std::abs(site % nx - k % nx) * res - 0.5 * res);
    const double dy = std::max(0.0, std::abs(site / nx - k / nx) * res - 0.5 * res);
    return std::sqrt(dx * dx + dy * dy);
  };
  for (int k = j * nx; k < (j + 1) * nx; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    const int to_free = to_free_.nearest[ks], to_obstacle = to_obstacle_.nearest[ks];
    if (obstacle_[ks] != 0) {
      sdf_[ks] = to_free < 0 ? static_cast<float>(-kMaxClearance) : static_cast<float>(-centre_to_square(k, to_free));
    } else {
      sdf_[ks] = to_obstacle < 0 ? static_cast<float>(kMaxClearance) : static_cast<float>(centre_to_square(k, to_obstacle));
    }
  }
}

void GridPlanningMap::update_summaries() {
  const int nx = nx_, ny = ny_;
  any_terrain_cost_ = false;
  for (int j = 0; j < ny && !any_terrain_cost_; ++j)
    for (int i = 0; i < nx && !any_terrain_cost_; ++i) any_terrain_cost_ = elevation_.terrain_cost(i, j) != 0.0;
  sat_.assign(static_cast<std::size_t>(nx + 1) * static_cast<std::size_t>(ny + 1), 0);
  for (int j = 0; j < ny; ++j) {
    std::int32_t row = 0;
    for (int i = 0; i < nx; ++i) {
      row += obstacle_[static_cast<std::size_t>(j * nx + i)];
      sat_[static_cast<std::size_t>((j + 1) * (nx + 1) + i + 1)] = sat_[static_cast<std::size_t>(j * (nx + 1) + i + 1)] + row;
    }
  }
}

void GridPlanningMap::rebuild_distances() {
  const std::size_t n = obstacle_.size(), m = static_cast<std::size_t>(std::max(nx_, ny_));
  scratch_.f.assign(m, 0.0);
  scratch_.d.assign(m, 0.0);
  scratch_.z.assign(m + 1, 0.0);
  scratch_.arg.assign(m, 0);
  scratch_.v.assign(m, 0);
  for (DistanceTransform* t : {&to_obstacle_, &to_free_}) {
    t->g.assign(n, kNone);
    t->argj.assign(n, 0);
    t->nearest.assign(n, -1);
  }
  sdf_.assign(n, static_cast<float>(kMaxClearance));
  for (int i = 0; i < nx_; ++i) {
    column_pass(true, i, &to_obstacle_, nullptr);
    column_pass(false, i, &to_free_, nullptr);
  }
  for (int j = 0; j < ny_; ++j) {
    row_pass(j, &to_obstacle_);
    row_pass(j, &to_free_);
    sdf_row(j);
  }
  update_summaries();
}

void GridPlanningMap::update_distances(const std::vector<int>& flipped) {
  // The separable transform redone only where its input changed: the column pass of each column
  // holding a flipped cell, then the row pass of each row whose column-pass result (value or
  // site) changed; every other row's inputs are as before, so its result is too. Exactly the
  // full transform's output (same passes on the same inputs), at a cost proportional to the change.
  if (!flipped.empty()) {
    std::vector<std::uint8_t> cols(static_cast<std::size_t>(nx_), 0);
    for (const int k : flipped) cols[static_cast<std::size_t>(k % nx_)] = 1;
    std::vector<std::uint8_t> rows_o(static_cast<std::size_t>(ny_), 0), rows_f(static_cast<std::size_t>(ny_), 0);
    for (int i = 0; i < nx_; ++i) {
      if (!cols[static_cast<std::size_t>(i)]) continue;
      column_pass(true, i, &to_obstacle_, &rows_o);
      column_pass(false, i, &to_free_, &rows_f);
    }
    for (const int k : flipped) rows_o[static_cast<std::size_t>(k / nx_)] = 1;  // its own sign flipped
    for (int j = 0; j < ny_; ++j) {
      if (rows_o[static_cast<std::size_t>(j)]) row_pass(j, &to_obstacle_);
      if (rows_f[static_cast<std::size_t>(j)]) row_pass(j, &to_free_);
      if (rows_o[static_cast<std::size_t>(j)] || rows_f[static_cast<std::size_t>(j)]) sdf_row(j);
    }
  }
  update_summaries();
}

bool GridPlanningMap::inside(const Eigen::Vector2d& p) const {
  // (NaN fails every comparison.)
  return p.x() >= origin_.x() && p.y() >= origin_.y() && p.x() < hi_.x() && p.y() < hi_.y();
}

bool GridPlanningMap::shadow_edge(int i, int j) const {
  const ElevationMap& e = elevation_;
  if (!e.contains(i, j) || e.known(i, j)) return false;
  double top = -std::numeric_limits<double>::infinity();
  for (int dj = -1; dj <= 1; ++dj) {
    for (int di = -1; di <= 1; ++di) {
      if (e.contains(i + di, j + dj) && e.known(i + di, j + dj)) top = std::max(top, e.ground(i + di, j + dj));
    }
  }
  if (!std::isfinite(top)) return false;
  const double step = e.params().step_critical;
  for (const Eigen::Vector2i& d : disc_) {
    const int ii = i + d.x(), jj = j + d.y();
    if (e.contains(ii, jj) && e.known(ii, jj) && e.ground(ii, jj) < top - step) return true;
  }
  return false;
}

bool GridPlanningMap::in_collision(const Eigen::Vector2d& p) const {
  if (!inside(p)) return true;
  const int i = column(p.x()), j = row(p.y());
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return true;
  return blocked_[static_cast<std::size_t>(j * nx_ + i)] != 0;
}

double GridPlanningMap::clearance(const Eigen::Vector2d& p) const {
  ObstaclePair pair;
  if (!nearest_obstacle(p, kMaxClearance, &pair)) return kMaxClearance;
  return std::max(0.0, pair.distance);
}

bool GridPlanningMap::nearest_obstacle(const Eigen::Vector2d& p, double max_range, ObstaclePair* pair) const {
  const Eigen::Vector2d q = p.cwiseMax(min_corner()).cwiseMin(max_corner() - Eigen::Vector2d::Constant(1e-9));
  const Eigen::Vector2i c = elevation_.cell_of(q);
  const double res = elevation_.resolution();
  const bool in_obstacle = obstacle(c.x(), c.y());
  const std::vector<int>& sites = in_obstacle ? to_free_.nearest : to_obstacle_.nearest;
  // The transform is exact for cell centres; p sits anywhere in its cell, so the sites of the
  // 3 x 3 neighbourhood are candidates and the closest cell square wins.
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d s = Eigen::Vector2d::Zero();
  for (int dj = -1; dj <= 1; ++dj) {
    for (int di = -1; di <= 1; ++di) {
      if (!elevation_.contains(c.x() + di, c.y() + dj)) continue;
      const int site = sites[static_cast<std::size_t>(elevation_.index(c.x() + di, c.y() + dj))];
      if (site < 0) continue;
      const Eigen::Vector2d lo = elevation_.origin() + res * Eigen::Vector2d(site % elevation_.nx(), site / elevation_.nx());
      const Eigen::Vector2d cand = p.cwiseMax(lo).cwiseMin(lo + Eigen::Vector2d::Constant(res));
      const double d = (p - cand).norm();
      if (d < best) {
        best = d;
        s = cand;
      }
    }
  }
  if (!std::isfinite(best) || best > max_range) return false;
  const Eigen::Vector2d d = p - s;
  pair->surface = s;
  if (best > 1e-12) {
    pair->direction = in_obstacle ? Eigen::Vector2d(-d / best) : Eigen::Vector2d(d / best);
  } else {
    pair->direction = Eigen::Vector2d::UnitX();
  }
  pair->distance = in_obstacle ? -best : best;
  return true;
}

bool GridPlanningMap::obstacle_distance(const Eigen::Vector2d& p, double max_range, double* distance,
                                        Eigen::Vector2d* gradient) const {
  const int nx = nx_, ny = ny_;
  const double u = (p.x() - origin_.x()) * inv_res_ - 0.5;
  const double v = (p.y() - origin_.y()) * inv_res_ - 0.5;
  if (!std::isfinite(u) || !std::isfinite(v)) return false;
  // Clamped to the grid: beyond the outer cell centres the field is held constant along that axis.
  const double uc = std::clamp(u, 0.0, nx - 1.0), vc = std::clamp(v, 0.0, ny - 1.0);
  const int i0 = std::min(static_cast<int>(uc), std::max(nx - 2, 0)), j0 = std::min(static_cast<int>(vc), std::max(ny - 2, 0));
  const int i1 = std::min(i0 + 1, nx - 1), j1 = std::min(j0 + 1, ny - 1);
  const double fx = uc - i0, fy = vc - j0;
  const auto at = [&](int i, int j) { return static_cast<double>(sdf_[static_cast<std::size_t>(j * nx + i)]); };
  const double d00 = at(i0, j0), d10 = at(i1, j0), d01 = at(i0, j1), d11 = at(i1, j1);
  const double d = (d00 * (1 - fx) + d10 * fx) * (1 - fy) + (d01 * (1 - fx) + d11 * fx) * fy;
  if (d > max_range) return false;
  *distance = d;
  *gradient = Eigen::Vector2d(u == uc ? ((d10 - d00) * (1 - fy) + (d11 - d01) * fy) * inv_res_ : 0.0,
                              v == vc ? ((d01 - d00) * (1 - fx) + (d11 - d10) * fx) * inv_res_ : 0.0);
  return true;
}

double GridPlanningMap::terrain_cost(const Eigen::Vector2d& p, Eigen::Vector2d* gradient) const {
  if (!any_terrain_cost_) {  // flat everywhere: h = 0 with a zero gradient, without the lookups
    if (gradient) gradient->setZero();
    return 0.0;
  }
  const double res = elevation_.resolution();
  const int nx = elevation_.nx(), ny = elevation_.ny();
  const double u = (p.x() - elevation_.origin().x()) / res - 0.5;
  const double v = (p.y() - elevation_.origin().y()) / res - 0.5;
  const int i0 = static_cast<int>(std::floor(u)), j0 = static_cast<int>(std::floor(v));
  const double fx = u - i0, fy = v - j0;
  auto h = [&](int i, int j) { return elevation_.terrain_cost(std::clamp(i, 0, nx - 1), std::clamp(j, 0, ny - 1)); };
  const double h00 = h(i0, j0), h10 = h(i0 + 1, j0), h01 = h(i0, j0 + 1), h11 = h(i0 + 1, j0 + 1);
  if (gradient) {
    *gradient = Eigen::Vector2d(((h10 - h00) * (1 - fy) + (h11 - h01) * fy) / res,
                                ((h01 - h00) * (1 - fx) + (h11 - h10) * fx) / res);
  }
  return (h00 * (1 - fx) + h10 * fx) * (1 - fy) + (h01 * (1 - fx) + h11 * fx) * fy;
}

double GridPlanningMap::obstacle_density(const Eigen::Vector2d& p, double d_s) const {
  // The disc of radius d_s is approximated by the square of half-side d_s (summed-area table: O(1)).
  const int nx = nx_, ny = ny_;
  const int r = std::max(0, static_cast<int>(std::lround(d_s * inv_res_)));
  const int ci = column(p.x()), cj = row(p.y());
  const int i0 = std::max(0, ci - r), j0 = std::max(0, cj - r);
  const int i1 = std::min(nx - 1, ci + r), j1 = std::min(ny - 1, cj + r);
  if (i0 > i1 || j0 > j1) return 1.0;
  auto at = [&](int i, int j) { return sat_[static_cast<std::size_t>(j * (nx + 1) + i)]; };
  const double count = at(i1 + 1, j1 + 1) - at(i0, j1 + 1) - at(i1 + 1, j0) + at(i0, j0);
  return count / (static_cast<double>(i1 - i0 + 1) * (j1 - j0 + 1));
}

}  // namespace ptnav
