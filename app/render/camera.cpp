#include "app/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace ptnav::app::render {

namespace {

using M4 = Eigen::Matrix4d;
using V3 = Eigen::Vector3d;

// glOrtho.
M4 ortho(double l, double r, double b, double t, double n, double f) {
  M4 m = M4::Identity();
  m(0, 0) = 2 / (r - l);
  m(1, 1) = 2 / (t - b);
  m(2, 2) = -2 / (f - n);
  m(0, 3) = -(r + l) / (r - l);
  m(1, 3) = -(t + b) / (t - b);
  m(2, 3) = -(f + n) / (f - n);
  return m;
}

// gluPerspective.
M4 perspective(double fovy, double aspect, double n, double f) {
  const double c = 1 / std::tan(fovy / 2);
  M4 m = M4::Zero();
  m(0, 0) = c / aspect;
  m(1, 1) = c;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2 * f * n / (n - f);
  m(3, 2) = -1;
  return m;
}

// gluLookAt (eye space: x right, y up, looking down -z).
M4 look_at(const V3& eye, const V3& target, V3 up) {
  const V3 f = (target - eye).normalized();
  if (std::abs(f.dot(up)) > 0.999) up = V3::UnitY();
  const V3 s = f.cross(up).normalized(), u = s.cross(f);
  M4 m = M4::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

// The corners of the scene's box (bounds × [-0.1, z_max]).
std::vector<V3> scene_corners(const Scene& s) {
  std::vector<V3> c;
  for (int i = 0; i < 8; ++i)
    c.emplace_back((i & 1) ? s.bounds.max.x() : s.bounds.min.x(), (i & 2) ? s.bounds.max.y() : s.bounds.min.y(),
                   (i & 4) ? s.z_max : -0.1);
  return c;
}

double scene_diagonal(const Scene& s) {
  return std::hypot((s.bounds.max - s.bounds.min).norm(), s.z_max + 1.0);
}

}  // namespace

CameraSpec parse_camera(const std::string& text) {
  CameraSpec c;
  if (text == "top") {
    c.kind = CameraSpec::Kind::kTop;
  } else if (text == "iso") {
    c.kind = CameraSpec::Kind::kIso;
  } else if (text == "chase") {
    c.kind = CameraSpec::Kind::kChase;
  } else {
    std::vector<double> v;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
      std::size_t used = 0;
      double x = 0;
      try {
        x = std::stod(item, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != item.size() || !std::isfinite(x))
        throw std::invalid_argument(fmt::format("--camera '{}': '{}' is not a number (expected top, iso, chase or x,y,z,tx,ty,tz)", text, item));
      v.push_back(x);
    }
    if (v.size() != 6)
      throw std::invalid_argument(fmt::format("--camera '{}': expected top, iso, chase or six numbers x,y,z,tx,ty,tz", text));
    c.kind = CameraSpec::Kind::kLookAt;
    c.eye = V3(v[0], v[1], v[2]);
    c.target = V3(v[3], v[4], v[5]);
    if ((c.eye - c.target).norm() < 1e-6)
      throw std::invalid_argument(fmt::format("--camera '{}': the eye and the target coincide", text));
  }
  return c;
}

Eigen::Matrix4d view_projection(const CameraSpec& cam, const Scene& s, int width, int height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("view_projection: the image size must be positive");
  const double aspect = static_cast<double>(width) / height;
  const double diag = scene_diagonal(s);
  switch (cam.kind) {
    case CameraSpec::Kind::kTop: {
      // eye space = W shifted down by z_top: x right, y up, looking down -z
      const double z_top = s.z_max + 1.0;
      M4 view = M4::Identity();
      view(2, 3) = -z_top;
      return ortho(s.bounds.min.x(), s.bounds.max.x(), s.bounds.min.y(), s.bounds.max.y(), 0.0, z_top + 2.0) * view;
    }
    case CameraSpec::Kind::kIso: {
      const V3 centre(0.5 * (s.bounds.min.x() + s.bounds.max.x()), 0.5 * (s.bounds.min.y() + s.bounds.max.y()), 0.0);
      const V3 eye = centre + V3(-1, -1, 1).normalized() * (2 * diag);
      const M4 view = look_at(eye, centre, V3::UnitZ());
      // fit the box's corners with a 3 % margin, keeping square pixels
      double l = 1e300, r = -1e300, b = 1e300, t = -1e300, n = 1e300, f = -1e300;
      for (const V3& p : scene_corners(s)) {
        const Eigen::Vector4d e = view * p.homogeneous();
        l = std::min(l, e.x()); r = std::max(r, e.x());
        b = std::min(b, e.y()); t = std::max(t, e.y());
        n = std::min(n, -e.z()); f = std::max(f, -e.z());
      }
      double w = (r - l) * 1.06, h = (t - b) * 1.06;
      if (w / h < aspect) w = h * aspect; else h = w / aspect;
      const double cx = 0.5 * (l + r), cy = 0.5 * (b + t);
      return ortho(cx - w / 2, cx + w / 2, cy - h / 2, cy + h / 2, std::max(0.01, n - 1.0), f + 1.0) * view;
    }
    case CameraSpec::Kind::kChase: {
      const Eigen::Isometry3d X = s.robot_pose.value_or(Eigen::Isometry3d::Identity());
      V3 fwd = X.linear().col(0);
      fwd.z() = 0;
      fwd = fwd.norm() > 1e-6 ? fwd.normalized() : V3::UnitX();
      const V3 p = X.translation();
      return perspective(50.0 * M_PI / 180, aspect, 0.05, 2 * diag) *
             look_at(p - 2.5 * fwd + V3(0, 0, 1.5), p + 1.0 * fwd, V3::UnitZ());
    }
    case CameraSpec::Kind::kLookAt:
      return perspective(50.0 * M_PI / 180, aspect, 0.05, 2 * diag + (cam.eye - cam.target).norm()) *
             look_at(cam.eye, cam.target, V3::UnitZ());
  }
  return M4::Identity();
}

Eigen::Vector2d top_pixel(const Bounds& b, int width, int height, double x, double y) {
  return {(x - b.min.x()) / (b.max.x() - b.min.x()) * width, (b.max.y() - y) / (b.max.y() - b.min.y()) * height};
}

}  // namespace ptnav::app::render
