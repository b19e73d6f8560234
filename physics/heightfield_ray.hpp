#pragma once
// Ray casts against one Bullet heightfield that give Bullet's own answer, faster (the simulated
// LiDAR's terrain; physics-internal: this header speaks Bullet).
//
//   HeightfieldRay hf(*shape, *object);              // after the shape's scaling is set
//   btScalar f = 1;                                  // the closest hit fraction so far
//   if (hf.cast(from_W, to_W, flags, &f)) { ... }   // a closer hit on the terrain: f is its fraction
//
// Exactness: Bullet's btCollisionWorld::rayTest transforms the ray into the heightfield's frame and
// tests the two triangles of each grid cell under the ray with btTriangleRaycastCallback, keeping the
// smallest fraction. This class transforms the ray the same way and passes the same triangles (the
// same vertices, in the same order) to the same callback, so every hit it computes is bit for bit
// Bullet's. What differs is only which cells it visits: the cells whose xy the ray's projection
// crosses (with a small widening, so a cell the ray grazes is never missed), restricted to the part of
// the ray inside the terrain's height band, skipping cells whose four corners all lie below (or above)
// the ray over that cell, and stopping after the first cell with a hit. Those skipped cells cannot
// contain a hit, so the smallest fraction is the same. (Bullet's own traversal visits every cell under
// a ray that runs low over the terrain, two triangle tests each: 75 % of a grassland run's CPU.)
// Valid for an upright heightfield (up axis z, no rotation in its body's transform, no diamond or
// zigzag subdivision, edges not flipped), the only kind the simulation builds.
#include <atomic>
#include <vector>

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <LinearMath/btVector3.h>

namespace ptnav::physics {

class HeightfieldRay {
 public:
  // `nx` x `ny` height samples (the shape's stick width and length). Both objects must outlive this.
  // Throws std::invalid_argument for a shape this class does not handle (see above).
  HeightfieldRay(const btHeightfieldTerrainShape& shape, const btCollisionObject& object, int nx, int ny);

  // Casts the world ray from -> to. `*fraction` is the closest hit fraction found so far (1 for none);
  // a triangle hit strictly below it replaces it (as Bullet's closest-hit callback does). Returns true
  // when it did. `flags` are btTriangleRaycastCallback's flags (the ray result callback's m_flags).
  bool cast(const btVector3& from_W, const btVector3& to_W, unsigned flags, btScalar* fraction) const;

  // Cells whose triangles were tested by the last cast() (for tests and benchmarks).
  // Cast from several threads at once, it counts one of them.
  long cells_tested() const { return cells_tested_.load(std::memory_order_relaxed); }

 private:
  const btHeightfieldTerrainShape& shape_;
  const btCollisionObject& object_;
  int nx_, ny_;               // samples; cells are (nx-1) x (ny-1)
  double sx_, sy_;            // cell size (the shape's local scaling) [m]
  double zmin_, zmax_;        // local z range of all vertices
  std::vector<btVector3> v_;  // getVertex(i, j) at i + j * nx
  std::vector<float> cmin_, cmax_;  // per cell: local z range of its four corners
  mutable std::atomic<long> cells_tested_{0};
};

}  // namespace ptnav::physics
