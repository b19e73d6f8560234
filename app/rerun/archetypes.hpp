#pragma once
// The Rerun archetypes ptnav logs (app/rerun/README.md §7.2), as value structs in the
// spirit of Rerun's C++ SDK: `Points3D(positions).with_radii({0.05f}).with_colors({c})`.
// Empty optional fields are not logged; a one-element radii/colors list applies to every instance.
// Each archetype's `as_components()` gives the component batches of one log call (one row).
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "app/rerun/components.hpp"

namespace ptnav::app::rerun {

// Triangle indices into Mesh3D::vertex_positions.
using TriangleIndices = std::array<std::uint32_t, 3>;

// Defines a chainable setter `with_<name>(value)` for the field `name`.
#define PTNAV_RERUN_WITH(Type, name)      \
  auto with_##name(Type v)&& {            \
    name = std::move(v);                  \
    return std::move(*this);              \
  }                                       \
  auto with_##name(Type v) const& {       \
    auto copy = *this;                    \
    copy.name = std::move(v);             \
    return copy;                          \
  }

// A point cloud.
struct Points3D {
  std::vector<Vec3f> positions;    // [m]
  std::vector<float> radii;        // [m] (negative: UI points)
  std::vector<Color> colors;
  std::vector<std::string> labels;
  Points3D() = default;
  explicit Points3D(std::vector<Vec3f> p) : positions(std::move(p)) {}
  PTNAV_RERUN_WITH(std::vector<float>, radii)
  PTNAV_RERUN_WITH(std::vector<Color>, colors)
  PTNAV_RERUN_WITH(std::vector<std::string>, labels)
  std::vector<ComponentBatch> as_components() const;
};

// Poly-lines: each strip is a sequence of points.
struct LineStrips3D {
  std::vector<std::vector<Vec3f>> strips;  // [m]
  std::vector<float> radii;                // [m] line half-width
  std::vector<Color> colors;
  std::vector<std::string> labels;
  LineStrips3D() = default;
  explicit LineStrips3D(std::vector<std::vector<Vec3f>> s) : strips(std::move(s)) {}
  PTNAV_RERUN_WITH(std::vector<float>, radii)
  PTNAV_RERUN_WITH(std::vector<Color>, colors)
  PTNAV_RERUN_WITH(std::vector<std::string>, labels)
  std::vector<ComponentBatch> as_components() const;
};

// How Boxes3D are drawn (Rerun's FillMode enum).
enum class FillMode : std::uint8_t { kMajorWireframe = 1, kDenseWireframe = 2, kSolid = 3 };

// Oriented boxes; a single half size applies to every centre. Boxes3D() with no half sizes also
// logs empty centres, rotations and colours (it clears the entity's boxes).
struct Boxes3D {
  std::vector<Vec3f> half_sizes;         // [m]
  std::vector<Vec3f> centers;            // [m]
  std::vector<Quaternion> quaternions;   // box orientation, xyzw
  std::vector<Color> colors;
  std::vector<float> radii;              // edge line radius [m]
  std::vector<std::string> labels;
  std::vector<FillMode> fill_mode;       // at most one
  Boxes3D() = default;
  explicit Boxes3D(std::vector<Vec3f> h) : half_sizes(std::move(h)) {}
  PTNAV_RERUN_WITH(std::vector<Vec3f>, centers)
  PTNAV_RERUN_WITH(std::vector<Quaternion>, quaternions)
  PTNAV_RERUN_WITH(std::vector<Color>, colors)
  PTNAV_RERUN_WITH(std::vector<float>, radii)
  PTNAV_RERUN_WITH(std::vector<std::string>, labels)
  PTNAV_RERUN_WITH(std::vector<FillMode>, fill_mode)
  std::vector<ComponentBatch> as_components() const;
};

// Arrows from origins along vectors.
struct Arrows3D {
  std::vector<Vec3f> vectors;   // [m]
  std::vector<Vec3f> origins;   // [m]
  std::vector<float> radii;     // shaft radius [m]
  std::vector<Color> colors;
  std::vector<std::string> labels;
  Arrows3D() = default;
  explicit Arrows3D(std::vector<Vec3f> v) : vectors(std::move(v)) {}
  PTNAV_RERUN_WITH(std::vector<Vec3f>, origins)
  PTNAV_RERUN_WITH(std::vector<float>, radii)
  PTNAV_RERUN_WITH(std::vector<Color>, colors)
  PTNAV_RERUN_WITH(std::vector<std::string>, labels)
  std::vector<ComponentBatch> as_components() const;
};

// A triangle mesh. One with no vertices also logs empty indices, normals and colours (it clears
// the entity's mesh).
struct Mesh3D {
  std::vector<Vec3f> vertex_positions;                     // [m]
  std::vector<TriangleIndices> triangle_indices;  // 0-based
  std::vector<Vec3f> vertex_normals;
  std::vector<Color> vertex_colors;
  std::vector<Color> albedo_factor;                       // at most one
  Mesh3D() = default;
  explicit Mesh3D(std::vector<Vec3f> v) : vertex_positions(std::move(v)) {}
  PTNAV_RERUN_WITH(std::vector<TriangleIndices>, triangle_indices)
  PTNAV_RERUN_WITH(std::vector<Vec3f>, vertex_normals)
  PTNAV_RERUN_WITH(std::vector<Color>, vertex_colors)
  PTNAV_RERUN_WITH(std::vector<Color>, albedo_factor)
  std::vector<ComponentBatch> as_components() const;
};

// A whole 3D model file (OBJ, STL, GLB) given as bytes.
struct Asset3D {
  std::vector<std::uint8_t> blob;  // the file's bytes
  std::string media_type;          // model/obj, model/stl, model/gltf-binary; empty = guessed
  std::vector<Color> albedo_factor;
  Asset3D() = default;
  Asset3D(std::vector<std::uint8_t> bytes, std::string media) : blob(std::move(bytes)), media_type(std::move(media)) {}
  // Reads `path` and picks the media type from its extension (.obj, .stl, .glb). Throws
  // std::runtime_error naming the file if it cannot be read, std::invalid_argument for an
  // unknown extension.
  static Asset3D from_file(const std::string& path);
  PTNAV_RERUN_WITH(std::vector<Color>, albedo_factor)
  std::vector<ComponentBatch> as_components() const;
};

// The pose of an entity relative to its parent: p_parent = translation · quaternion · scale · p.
// Translation and rotation always go in one row (a row resets the components it lacks, §7.3).
struct Transform3D {
  std::vector<Vec3f> translation;       // at most one [m]
  std::vector<Quaternion> quaternion;   // at most one, xyzw
  std::vector<Vec3f> scale;             // at most one
  Transform3D() = default;
  Transform3D(Vec3f t, Quaternion q) : translation{t}, quaternion{q} {}
  static Transform3D from_translation(Vec3f t) { Transform3D x; x.translation = {t}; return x; }
  PTNAV_RERUN_WITH(std::vector<Vec3f>, scale)
  std::vector<ComponentBatch> as_components() const;
};

// Axes lines drawn at an entity's frame.
struct TransformAxes3D {
  float axis_length{0.3f};  // [m]
  explicit TransformAxes3D(float len) : axis_length(len) {}
  std::vector<ComponentBatch> as_components() const;
};

// Semantic axes of an entity's frame (set on /world for the 3D view's up axis).
struct ViewCoordinates {
  std::array<std::uint8_t, 3> xyz{3, 5, 1};  // 1 Up 2 Down 3 Right 4 Left 5 Forward 6 Back
  static ViewCoordinates right_hand_z_up() { return ViewCoordinates{{3, 5, 1}}; }
  std::vector<ComponentBatch> as_components() const;
};

// One or more scalar series values at the current time.
struct Scalars {
  std::vector<double> scalars;
  Scalars() = default;
  explicit Scalars(std::vector<double> v) : scalars(std::move(v)) {}
  explicit Scalars(double v) : scalars{v} {}
  std::vector<ComponentBatch> as_components() const;
};

// Styling of a scalar series (log it static, on the same entity as the Scalars).
struct SeriesLines {
  std::vector<Color> colors;
  std::vector<float> widths;        // [UI points]
  std::vector<std::string> names;   // legend names, one per series
  SeriesLines() = default;
  PTNAV_RERUN_WITH(std::vector<Color>, colors)
  PTNAV_RERUN_WITH(std::vector<float>, widths)
  PTNAV_RERUN_WITH(std::vector<std::string>, names)
  std::vector<ComponentBatch> as_components() const;
};

// A log line with a level (CRITICAL, ERROR, WARN, INFO, DEBUG, TRACE).
struct TextLog {
  std::string text;
  std::string level;  // empty = not logged
  std::vector<Color> color;
  TextLog() = default;
  explicit TextLog(std::string t, std::string lvl = "INFO") : text(std::move(t)), level(std::move(lvl)) {}
  std::vector<ComponentBatch> as_components() const;
};

// A text document (plain or markdown).
struct TextDocument {
  std::string text;
  std::string media_type{"text/markdown"};  // or text/plain
  TextDocument() = default;
  explicit TextDocument(std::string t, std::string media = "text/markdown")
      : text(std::move(t)), media_type(std::move(media)) {}
  std::vector<ComponentBatch> as_components() const;
};

// The recording's display name and start time (log static at /__properties).
struct RecordingInfo {
  std::string name;
  std::int64_t start_time_ns{0};  // ns since the Unix epoch; 0 = not logged
  std::vector<ComponentBatch> as_components() const;
};

#undef PTNAV_RERUN_WITH

}  // namespace ptnav::app::rerun
