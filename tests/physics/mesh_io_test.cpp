// Tests physics/mesh_io.hpp: load_mesh fills the one mesh type (core/mapping/triangle_mesh.hpp)
// with the file's own vertices, exactly as the file's float values (so converting back to float for
// Bullet changes nothing), valid triangle indices, and errors that name the file and the field.
#include "physics/mesh_io.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include "physics/input_error.hpp"

namespace ptnav::physics {
namespace {

using Key = std::tuple<float, float, float>;

// The `v x y z` lines of an OBJ file, read as float (what assimp stores).
std::set<Key> obj_vertices(const std::string& path) {
  std::ifstream in(path);
  std::set<Key> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("v ", 0) != 0) continue;
    std::istringstream s(line.substr(2));
    float x = 0, y = 0, z = 0;
    s >> x >> y >> z;
    out.emplace(x, y, z);
  }
  return out;
}

TEST(MeshIo, ObjVerticesArriveExactlyAsTheFileFloats) {
  for (const std::string path : {"assets/meshes/tree.obj", "assets/meshes/rock.obj"}) {
    const TriangleMesh m = load_mesh(path, "test");
    const std::set<Key> file = obj_vertices(path);
    ASSERT_FALSE(file.empty()) << path;
    std::set<Key> loaded;
    for (const Eigen::Vector3d& v : m.vertices) {
      const Eigen::Vector3f f = v.cast<float>();
      EXPECT_EQ(f.cast<double>(), v) << path << ": a vertex that is no float";
      loaded.emplace(f.x(), f.y(), f.z());
    }
    EXPECT_EQ(loaded, file) << path << ": the loaded vertices are the file's";
    ASSERT_FALSE(m.indices.empty()) << path;
    for (const Eigen::Vector3i& t : m.indices) {
      for (int k = 0; k < 3; ++k) {
        EXPECT_GE(t(k), 0) << path;
        EXPECT_LT(t(k), static_cast<int>(m.vertices.size())) << path;
      }
    }
  }
}

TEST(MeshIo, StlMeshesOfTheA1LoadWithValidTriangles) {
  for (const char* name : {"trunk", "hip", "thigh", "calf", "foot"}) {
    const std::string path = std::string("assets/a1/meshes/") + name + ".stl";
    const TriangleMesh m = load_mesh(path, "test");
    EXPECT_GT(m.indices.size(), 10u) << path;
    for (const Eigen::Vector3d& v : m.vertices) {
      EXPECT_TRUE(v.allFinite()) << path;
      EXPECT_EQ(v.cast<float>().cast<double>(), v) << path;
      EXPECT_LT(v.norm(), 1.0) << path << ": A1 parts are well under a metre";
    }
  }
}

TEST(MeshIo, AMissingFileNamesTheFileAndTheField) {
  try {
    (void)load_mesh("no/such/mesh.obj", "obstacles[3].mesh.file");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "no/such/mesh.obj");
    EXPECT_EQ(e.field(), "obstacles[3].mesh.file");
    EXPECT_EQ(e.reason(), "no such mesh file");
  }
}

TEST(MeshIo, AFileWithoutTrianglesIsAnError) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "ptnav_mesh_io_test_lines.obj";
  {
    std::ofstream out(path);
    out << "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n";
  }
  try {
    (void)load_mesh(path.string(), "f");
    FAIL() << "a file of lines only has no surface";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(e.field(), "f");
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace ptnav::physics
