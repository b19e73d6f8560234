#pragma once
// Cameras of `ptnav render`: where the picture is taken from, and the matrix that maps W to clip space.
//
//   top   orthographic, looking down -z; the image spans the scenario bounds exactly: x to the
//         right, y up, so pixel column i (0 = left) covers x in [min.x + i·sx, min.x + (i+1)·sx]
//         with sx = (max.x - min.x) / width, and row j (0 = top) covers y in
//         [max.y - (j+1)·sy, max.y - j·sy] with sy = (max.y - min.y) / height.
//   iso   orthographic isometric view from the south-west (elevation 35.26°, azimuth 225°), framing
//         the bounds and everything drawn up to the scene's highest point (the default).
//   chase perspective, 2.5 m behind and 1.5 m above the robot, looking 1 m ahead of it.
//   x,y,z,tx,ty,tz   perspective from eye (x, y, z) towards (tx, ty, tz), 50° vertical field of view.
#include <string>

#include <Eigen/Core>

#include "app/render/scene.hpp"

namespace ptnav::app::render {

// A camera as named on the command line.
struct CameraSpec {
  enum class Kind { kTop, kIso, kChase, kLookAt };
  Kind kind{Kind::kIso};                       // which camera
  Eigen::Vector3d eye{0, 0, 10};               // kLookAt: eye position in W [m]
  Eigen::Vector3d target{0, 0, 0};             // kLookAt: point looked at in W [m]
  bool operator==(const CameraSpec&) const = default;
};

// Parses "top", "iso", "chase" or "x,y,z,tx,ty,tz". Throws std::invalid_argument naming the text.
CameraSpec parse_camera(const std::string& text);

// The world-to-clip matrix (OpenGL conventions, NDC z = -1 nearest) of `camera` for `scene` and an
// image of width × height pixels.
Eigen::Matrix4d view_projection(const CameraSpec& camera, const Scene& scene, int width, int height);

// Column and row (fractional, 0 at the left/top edge) of world point (x, y) in a top-camera image.
Eigen::Vector2d top_pixel(const Bounds& bounds, int width, int height, double x, double y);

}  // namespace ptnav::app::render
