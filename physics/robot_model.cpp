#include "physics/robot_model.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "physics/input_error.hpp"

namespace ptnav::physics {
namespace {

// Collects urdfdom's console_bridge messages so the first error can be quoted in ours.
class CaptureHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) first_error = text;
  }
  std::string first_error;
};

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

bool finite(const Eigen::Isometry3d& X) { return X.matrix().allFinite(); }

// Converts one urdf geometry; meshes are loaded here.
// Meshes already loaded by this parse, by resolved path (a URDF often reuses one mesh per leg).
using MeshCache = std::map<std::string, TriangleMesh>;

Shape to_shape(const urdf::GeometrySharedPtr& g, const urdf::Pose& origin, const std::string& file,
               const std::string& field, const std::string& mesh_dir, MeshCache* cache) {
  if (!g) throw InputError(file, field + ".geometry", "missing");
  Shape s;
  s.X_LS = to_isometry(origin);
  if (!finite(s.X_LS)) throw InputError(file, field + ".origin", "must be finite");
  switch (g->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*g);
      s.kind = Shape::Kind::kBox;
      s.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(*g);
      s.kind = Shape::Kind::kCylinder;
      s.size = Eigen::Vector3d(c.radius, c.radius, c.length);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& c = static_cast<const urdf::Sphere&>(*g);
      s.kind = Shape::Kind::kSphere;
      s.size = Eigen::Vector3d::Constant(c.radius);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*g);
      s.kind = Shape::Kind::kMesh;
      std::string name = m.filename;
      const std::string pkg = "package://";
      if (name.rfind(pkg, 0) == 0) {
        name = name.substr(pkg.size());
        const auto slash = name.find('/');  // drop the package name
        if (slash != std::string::npos) name = name.substr(slash + 1);
      }
      const std::string file_prefix = "file://";
      if (name.rfind(file_prefix, 0) == 0) name = name.substr(file_prefix.size());
      const std::filesystem::path p(name);
      s.mesh_file = (p.is_absolute() ? p : std::filesystem::path(mesh_dir) / p).lexically_normal().string();
      s.mesh_scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
      if (!s.mesh_scale.allFinite() || !(s.mesh_scale.array() > 0.0).all()) {
        throw InputError(file, field + ".mesh.scale", "must be positive");
      }
      // The mesh file is named in the error, with the URDF field that referenced it.
      auto hit = cache->find(s.mesh_file);
      if (hit == cache->end()) hit = cache->emplace(s.mesh_file, load_mesh(s.mesh_file, file + ": " + field + ".mesh")).first;
      s.mesh = hit->second;
      break;
    }
  }
  if (s.kind != Shape::Kind::kMesh && (!s.size.allFinite() || !(s.size.array() > 0.0).all())) {
    throw InputError(file, field + ".geometry", "dimensions must be positive");
  }
  return s;
}

}  // namespace

int RobotModel::find_link(const std::string& link_name) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link_name) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::find_joint(const std::string& joint_name) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == joint_name) return static_cast<int>(i);
  }
  return -1;
}

double RobotModel::total_mass() const {
  double m = 0.0;
  for (const RobotLink& l : links) m += l.mass;
  return m;
}

RobotModel parse_robot_model(const std::string& urdf_xml, const std::string& file, const std::string& mesh_dir) {
  // Parse, capturing urdfdom's own diagnostics instead of letting them reach stderr.
  CaptureHandler capture;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr urdf;
  try {
    urdf = urdf::parseURDF(urdf_xml);
  } catch (const std::exception& e) {
    capture.first_error = e.what();
  }
  console_bridge::useOutputHandler(previous);
  if (!urdf) {
    throw InputError(file, "robot", "malformed URDF" + (capture.first_error.empty() ? std::string() : ": " + capture.first_error));
  }
  const urdf::LinkConstSharedPtr root = urdf->getRoot();
  if (!root) throw InputError(file, "robot", "no root link");

  RobotModel model;
  MeshCache cache;
  model.name = urdf->getName();
  model.source_file = file;
  // Breadth-first from the root so parents come first; children sorted by name for a stable order.
  std::vector<urdf::LinkConstSharedPtr> queue{root};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const urdf::LinkConstSharedPtr link = queue[head];
    const std::string lf = "link[" + link->name + "]";
    RobotLink out;
    out.name = link->name;
    if (head > 0) {
      const urdf::JointConstSharedPtr j = link->parent_joint;
      const std::string jf = "joint[" + j->name + "]";
      RobotJoint joint;
      joint.name = j->name;
      joint.parent = model.find_link(j->parent_link_name);
      joint.child = static_cast<int>(head);
      joint.X_PJ = to_isometry(j->parent_to_joint_origin_transform);
      if (!finite(joint.X_PJ)) throw InputError(file, jf + ".origin", "must be finite");
      if (j->type == urdf::Joint::FIXED) {
        joint.type = RobotJoint::Type::kFixed;
      } else if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS) {
        joint.type = RobotJoint::Type::kRevolute;
        joint.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
        if (!joint.axis.allFinite() || joint.axis.norm() < 1e-9) throw InputError(file, jf + ".axis", "must be a non-zero vector");
        joint.axis.normalize();
        if (j->type == urdf::Joint::REVOLUTE) {
          if (!j->limits) throw InputError(file, jf + ".limit", "a revolute joint needs <limit>");
          joint.lower = j->limits->lower;
          joint.upper = j->limits->upper;
          joint.effort = j->limits->effort;
          joint.velocity = j->limits->velocity;
          if (!std::isfinite(joint.lower) || !std::isfinite(joint.upper) || !(joint.upper >= joint.lower)) {
            throw InputError(file, jf + ".limit", "lower/upper must be finite with upper >= lower");
          }
          if (!(joint.effort > 0.0) || !std::isfinite(joint.effort)) throw InputError(file, jf + ".limit.effort", "must be positive");
          if (!(joint.velocity > 0.0) || !std::isfinite(joint.velocity)) throw InputError(file, jf + ".limit.velocity", "must be positive");
        } else {
          joint.lower = -1e9;
          joint.upper = 1e9;
          joint.effort = j->limits ? j->limits->effort : 0.0;
          joint.velocity = j->limits ? j->limits->velocity : 0.0;
        }
      } else {
        throw InputError(file, jf + ".type", "unsupported joint type (only revolute, continuous and fixed)");
      }
      out.parent = joint.parent;
      out.joint = static_cast<int>(model.joints.size());
      model.joints.push_back(joint);
    }
    // Inertial data: mass, COM and inertia about the COM in link axes.
    if (link->inertial) {
      const urdf::Inertial& in = *link->inertial;
      out.mass = in.mass;
      const Eigen::Isometry3d X = to_isometry(in.origin);
      Eigen::Matrix3d I;
      I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      out.com = X.translation();
      out.inertia = X.linear() * I * X.linear().transpose();
      if (!std::isfinite(out.mass) || out.mass < 0.0) throw InputError(file, lf + ".inertial.mass", "must be finite and >= 0");
      if (!out.inertia.allFinite() || !out.com.allFinite()) throw InputError(file, lf + ".inertial", "must be finite");
      if (out.inertia.diagonal().minCoeff() < 0.0) throw InputError(file, lf + ".inertial.inertia", "diagonal must be >= 0");
    }
    for (std::size_t i = 0; i < link->collision_array.size(); ++i) {
      const auto& c = link->collision_array[i];
      out.collisions.push_back(to_shape(c->geometry, c->origin, file, lf + ".collision[" + std::to_string(i) + "]", mesh_dir, &cache));
    }
    for (std::size_t i = 0; i < link->visual_array.size(); ++i) {
      const auto& v = link->visual_array[i];
      Shape s = to_shape(v->geometry, v->origin, file, lf + ".visual[" + std::to_string(i) + "]", mesh_dir, &cache);
      if (v->material) {
        const auto& c = v->material->color;
        s.rgba = Eigen::Vector4f(c.r, c.g, c.b, c.a);
      }
      out.visuals.push_back(std::move(s));
    }
    model.links.push_back(std::move(out));
    std::vector<urdf::LinkSharedPtr> children = link->child_links;
    std::sort(children.begin(), children.end(), [](const auto& a, const auto& b) { return a->name < b->name; });
    for (const auto& c : children) queue.push_back(c);
  }
  return model;
}

RobotModel load_robot_model(const std::string& urdf_path) {
  std::ifstream in(urdf_path, std::ios::binary);
  if (!in) {
    throw InputError(urdf_path, "file", std::filesystem::exists(urdf_path) ? "cannot be read" : "no such URDF file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_robot_model(text.str(), urdf_path, std::filesystem::path(urdf_path).parent_path().string());
}

std::vector<Eigen::Isometry3d> link_world_transforms(const RobotModel& model, const Eigen::Isometry3d& X_W0,
                                                     const std::vector<double>& joint_positions) {
  if (joint_positions.size() != model.joints.size()) {
    throw std::invalid_argument("link_world_transforms: " + std::to_string(joint_positions.size()) +
                                " joint positions given, the model has " + std::to_string(model.joints.size()));
  }
  std::vector<Eigen::Isometry3d> X(model.links.size(), X_W0);
  for (std::size_t i = 1; i < model.links.size(); ++i) {
    const RobotJoint& j = model.joints[model.links[i].joint];
    Eigen::Isometry3d X_PL = j.X_PJ;
    if (j.type == RobotJoint::Type::kRevolute) {
      X_PL = X_PL * Eigen::AngleAxisd(joint_positions[model.links[i].joint], j.axis);
    }
    X[i] = X[model.links[i].parent] * X_PL;
  }
  return X;
}

}  // namespace ptnav::physics
