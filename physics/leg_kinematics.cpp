#include "physics/leg_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "physics/input_error.hpp"

namespace ptnav::physics {

LegGeometry a1_leg_geometry(const RobotModel& model) {
  LegGeometry g;
  const char* parts[3] = {"hip", "thigh", "calf"};
  for (int leg = 0; leg < kLegs; ++leg) {
    for (int k = 0; k < 3; ++k) {
      const std::string name = std::string(kLegNames[leg]) + "_" + parts[k] + "_joint";
      const int j = model.find_joint(name);
      if (j < 0) throw InputError(model.source_file, "joint[" + name + "]", "missing (an A1 needs it)");
      if (model.joints[j].type != RobotJoint::Type::kRevolute) {
        throw InputError(model.source_file, "joint[" + name + "].type", "must be revolute");
      }
      const Eigen::Vector3d want = k == 0 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
      if ((model.joints[j].axis - want).norm() > 1e-6) {
        throw InputError(model.source_file, "joint[" + name + "].axis", k == 0 ? "must be (1 0 0)" : "must be (0 1 0)");
      }
      g.joint_index[leg * 3 + k] = j;
    }
    const RobotJoint& hip = model.joints[g.joint_index[leg * 3]];
    const RobotJoint& thigh = model.joints[g.joint_index[leg * 3 + 1]];
    const RobotJoint& calf = model.joints[g.joint_index[leg * 3 + 2]];
    if (hip.parent != 0) throw InputError(model.source_file, "joint[" + hip.name + "].parent", "must be the root link");
    g.hip[leg] = hip.X_PJ.translation();
    g.side[leg] = g.hip[leg].y() > 0.0 ? 1.0 : -1.0;
    g.l_abad = std::abs(thigh.X_PJ.translation().y());
    g.l_thigh = -calf.X_PJ.translation().z();
    const std::string foot = std::string(kLegNames[leg]) + "_foot";
    int f = model.find_link(foot);
    double l_calf = 0.2;
    if (f >= 0) {
      l_calf = -model.joints[model.links[f].joint].X_PJ.translation().z();
      for (const Shape& s : model.links[f].collisions) {
        if (s.kind == Shape::Kind::kSphere) g.foot_radius = s.size.x();
      }
    } else {
      throw InputError(model.source_file, "link[" + foot + "]", "missing (an A1 needs a foot link)");
    }
    g.l_calf = l_calf;
    g.foot_link[leg] = f;
    if (!(g.l_thigh > 0.0) || !(g.l_calf > 0.0)) {
      throw InputError(model.source_file, "joint[" + calf.name + "].origin", "leg segments must point down (-z)");
    }
  }
  return g;
}

Eigen::Vector3d foot_position(const LegGeometry& g, int leg, const Eigen::Vector3d& q) {
  const double s1 = std::sin(q[1]), c1 = std::cos(q[1]);
  const double s12 = std::sin(q[1] + q[2]), c12 = std::cos(q[1] + q[2]);
  const double x = -g.l_thigh * s1 - g.l_calf * s12;
  const double zp = -g.l_thigh * c1 - g.l_calf * c12;
  const double yp = g.side[leg] * g.l_abad;
  const double s0 = std::sin(q[0]), c0 = std::cos(q[0]);
  return g.hip[leg] + Eigen::Vector3d(x, yp * c0 - zp * s0, yp * s0 + zp * c0);
}

Eigen::Matrix3d foot_jacobian(const LegGeometry& g, int leg, const Eigen::Vector3d& q) {
  const double s1 = std::sin(q[1]), c1 = std::cos(q[1]);
  const double s12 = std::sin(q[1] + q[2]), c12 = std::cos(q[1] + q[2]);
  const double s0 = std::sin(q[0]), c0 = std::cos(q[0]);
  const double x = -g.l_thigh * s1 - g.l_calf * s12;
  const double zp = -g.l_thigh * c1 - g.l_calf * c12;
  const double yp = g.side[leg] * g.l_abad;
  // Partial derivatives of (x, zp) in the sagittal plane.
  const double dx1 = -g.l_thigh * c1 - g.l_calf * c12, dx2 = -g.l_calf * c12;
  const double dz1 = g.l_thigh * s1 + g.l_calf * s12, dz2 = g.l_calf * s12;
  Eigen::Matrix3d J;
  J(0, 0) = 0.0;
  J(1, 0) = -yp * s0 - zp * c0;
  J(2, 0) = yp * c0 - zp * s0;
  J(0, 1) = dx1;
  J(1, 1) = -dz1 * s0;
  J(2, 1) = dz1 * c0;
  J(0, 2) = dx2;
  J(1, 2) = -dz2 * s0;
  J(2, 2) = dz2 * c0;
  (void)x;
  return J;
}

bool leg_inverse_kinematics(const LegGeometry& g, int leg, const Eigen::Vector3d& p_B, Eigen::Vector3d* q) {
  bool reachable = true;
  const Eigen::Vector3d p = p_B - g.hip[leg];
  const double yp = g.side[leg] * g.l_abad;
  // Abduction: the foot lies at (yp, zp) rotated by q0 in the y-z plane, zp < 0.
  double r2 = p.y() * p.y() + p.z() * p.z();
  if (r2 < yp * yp + 1e-6) {
    r2 = yp * yp + 1e-6;
    reachable = false;
  }
  const double zp = -std::sqrt(r2 - yp * yp);
  (*q)[0] = std::atan2(p.z(), p.y()) - std::atan2(zp, yp);
  (*q)[0] = std::remainder((*q)[0], 2.0 * M_PI);
  // Sagittal plane: two-link arm with the knee behind.
  const double lmax = g.l_thigh + g.l_calf - 1e-6;
  const double lmin = std::abs(g.l_thigh - g.l_calf) + 1e-3;
  double x = p.x();
  double z = zp;
  double d = std::hypot(x, z);
  if (d > lmax || d < lmin) {
    const double dd = std::clamp(d, lmin, lmax);
    x *= dd / std::max(d, 1e-9);
    z *= dd / std::max(d, 1e-9);
    d = dd;
    reachable = false;
  }
  const double c2 = std::clamp((d * d - g.l_thigh * g.l_thigh - g.l_calf * g.l_calf) / (2.0 * g.l_thigh * g.l_calf), -1.0, 1.0);
  (*q)[2] = -std::acos(c2);
  const double a = g.l_thigh + g.l_calf * std::cos((*q)[2]);
  const double b = g.l_calf * std::sin((*q)[2]);
  (*q)[1] = std::atan2(-x, -z) - std::atan2(b, a);
  return reachable;
}

}  // namespace ptnav::physics
