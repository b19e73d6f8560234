#include "physics/heightfield_ray.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>

namespace ptnav::physics {

namespace {

// Widening of the visited cells in grid units (4e-5 m at 4 cm cells): far above float rounding of
// the grid coordinates (~1e-6 m) and above the tolerance of Bullet's inside-the-triangle test
// (a hit may lie ~1e-4 x |normal| / |edge| ≈ 4e-6 m outside a triangle's edge).
constexpr double kWiden = 1e-3;
// Height margin of the band and per-cell culling [m] (heights are float, rounding ~1e-8 m).
constexpr double kZMargin = 1e-3;

// The triangle callback: keeps the closest fraction, exactly as Bullet's closest-hit bridge does.
struct ClosestFraction final : btTriangleRaycastCallback {
  ClosestFraction(const btVector3& from, const btVector3& to, unsigned flags, btScalar start)
      : btTriangleRaycastCallback(from, to, flags) {
    m_hitFraction = start;
  }
  btScalar reportHit(const btVector3&, btScalar hit_fraction, int, int) override { return hit_fraction; }
};

// Restricts [*t0, *t1] to where p0 + t d lies in [lo, hi]; false when nothing is left.
bool clip(double p0, double d, double lo, double hi, double* t0, double* t1) {
  if (d == 0.0) return p0 >= lo && p0 <= hi && *t0 <= *t1;
  double a = (lo - p0) / d, b = (hi - p0) / d;
  if (a > b) std::swap(a, b);
  *t0 = std::max(*t0, a);
  *t1 = std::min(*t1, b);
  return *t0 <= *t1;
}

int floor_int(double x) { return static_cast<int>(std::floor(x)); }

}  // namespace

HeightfieldRay::HeightfieldRay(const btHeightfieldTerrainShape& shape, const btCollisionObject& object, int nx, int ny)
    : shape_(shape), object_(object), nx_(nx), ny_(ny) {
  if (nx < 2 || ny < 2) throw std::invalid_argument("HeightfieldRay: needs at least 2 x 2 samples");
  if (shape.getUpAxis() != 2) throw std::invalid_argument("HeightfieldRay: the up axis must be z");
  const btMatrix3x3& R = object.getWorldTransform().getBasis();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (R[r][c] != (r == c ? 1.0f : 0.0f)) throw std::invalid_argument("HeightfieldRay: the heightfield must not be rotated");
  const btVector3& s = shape.getLocalScaling();
  sx_ = s.x();
  sy_ = s.y();
  v_.resize(static_cast<std::size_t>(nx) * ny);
  zmin_ = 1e30;
  zmax_ = -1e30;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      btVector3& v = v_[static_cast<std::size_t>(j) * nx + i];
      shape.getVertex(i, j, v);
      zmin_ = std::min(zmin_, static_cast<double>(v.z()));
      zmax_ = std::max(zmax_, static_cast<double>(v.z()));
    }
  }
  // The vertices must sit on the grid this class walks (i - (nx-1)/2) * sx: a check that the shape
  // is the plain kind (it would fail for a different layout).
  const btVector3& c0 = v_.front();
  const btVector3& c1 = v_.back();
  if (std::abs(c0.x() + 0.5 * (nx - 1) * sx_) > 1e-4 || std::abs(c1.y() - 0.5 * (ny - 1) * sy_) > 1e-4)
    throw std::invalid_argument("HeightfieldRay: unexpected vertex layout");
  const int cx = nx - 1, cy = ny - 1;
  cmin_.resize(static_cast<std::size_t>(cx) * cy);
  cmax_.resize(cmin_.size());
  for (int j = 0; j < cy; ++j) {
    for (int i = 0; i < cx; ++i) {
      const auto z = [&](int di, int dj) { return v_[static_cast<std::size_t>(j + dj) * nx + i + di].z(); };
      const std::size_t k = static_cast<std::size_t>(j) * cx + i;
      cmin_[k] = std::min({z(0, 0), z(1, 0), z(0, 1), z(1, 1)});
      cmax_[k] = std::max({z(0, 0), z(1, 0), z(0, 1), z(1, 1)});
    }
  }
}

bool HeightfieldRay::cast(const btVector3& from_W, const btVector3& to_W, unsigned flags, btScalar* fraction) const {
  cells_tested_.store(0, std::memory_order_relaxed);
  long tested = 0;  // counted here, published on the way out (one shared counter would bounce between threads)
  // The ray in the heightfield's frame, computed as btCollisionWorld::rayTestSingle does.
  const btTransform to_local = object_.getWorldTransform().inverse();
  const btVector3 a = to_local * from_W;
  const btVector3 b = to_local * to_W;
  ClosestFraction cb(a, b, flags, *fraction);
  const btScalar start = *fraction;

  // Grid coordinates along the ray: cell (i, j) spans [i, i+1] x [j, j+1].
  const int cells_x = nx_ - 1, cells_y = ny_ - 1;
  const double gx = a.x() / sx_ + 0.5 * cells_x, gy = a.y() / sy_ + 0.5 * cells_y, gz = a.z();
  const double dx = (b.x() - a.x()) / sx_, dy = (b.y() - a.y()) / sy_, dz = static_cast<double>(b.z()) - a.z();
  double t0 = 0.0, t1 = std::min(1.0, static_cast<double>(start));
  if (!clip(gz, dz, zmin_ - kZMargin, zmax_ + kZMargin, &t0, &t1)) return false;
  if (!clip(gx, dx, -kWiden, cells_x + kWiden, &t0, &t1)) return false;
  if (!clip(gy, dy, -kWiden, cells_y + kWiden, &t0, &t1)) return false;

  // Walk the major axis u one cell at a time in the ray's direction; in each slab, the minor-axis
  // cells w the ray covers (one or two, plus the widening).
  const bool major_x = std::abs(dx) >= std::abs(dy);
  const double u0 = major_x ? gx : gy, du = major_x ? dx : dy;
  const double w0 = major_x ? gy : gx, dw = major_x ? dy : dx;
  const int nu = major_x ? cells_x : cells_y, nw = major_x ? cells_y : cells_x;
  const int step = du >= 0.0 ? 1 : -1;
  const double ua = u0 + du * t0, ub = u0 + du * t1;
  int iu = step > 0 ? floor_int(ua - kWiden) : floor_int(ua + kWiden);
  const int iu_end = step > 0 ? floor_int(ub + kWiden) : floor_int(ub - kWiden);
  btVector3 tri[3];
  for (;; iu += step) {
    if (step > 0 ? iu > iu_end : iu < iu_end) break;
    if (iu < 0 || iu >= nu) continue;
    double s0 = t0, s1 = t1;
    if (du != 0.0) {
      double a0 = (iu - kWiden - u0) / du, a1 = (iu + 1 + kWiden - u0) / du;
      if (a0 > a1) std::swap(a0, a1);
      s0 = std::max(s0, a0);
      s1 = std::min(s1, a1);
    }
    if (s0 > s1) continue;
    if (s0 > static_cast<double>(cb.m_hitFraction)) break;  // every later cell lies beyond the hit
    const double wa = w0 + dw * s0, wb = w0 + dw * s1;
    const int jw0 = std::max(0, floor_int(std::min(wa, wb) - kWiden));
    const int jw1 = std::min(nw - 1, floor_int(std::max(wa, wb) + kWiden));
    const double za = gz + dz * s0, zb = gz + dz * s1;
    const double zlo = std::min(za, zb) - kZMargin, zhi = std::max(za, zb) + kZMargin;
    for (int iw = jw0; iw <= jw1; ++iw) {
      const int i = major_x ? iu : iw, j = major_x ? iw : iu;
      const std::size_t k = static_cast<std::size_t>(j) * cells_x + i;
      if (zlo > cmax_[k] || zhi < cmin_[k]) continue;  // the ray passes above (or below) all four corners
      ++tested;
      // Bullet's two triangles of cell (i, j), vertices in its order (btHeightfieldTerrainShape's
      // ray traversal, edges not flipped).
      const btVector3* row0 = &v_[static_cast<std::size_t>(j) * nx_];
      const btVector3* row1 = row0 + nx_;
      tri[0] = row0[i];
      tri[1] = row1[i];
      tri[2] = row0[i + 1];
      cb.processTriangle(tri, i, j);
      tri[0] = row0[i + 1];
      tri[1] = row1[i];
      tri[2] = row1[i + 1];
      cb.processTriangle(tri, i, j);
    }
  }
  cells_tested_.store(tested, std::memory_order_relaxed);
  if (cb.m_hitFraction < start) {
    *fraction = cb.m_hitFraction;
    return true;
  }
  return false;
}

}  // namespace ptnav::physics
