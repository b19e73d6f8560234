#pragma once
// Rerun component datatypes as Arrow types (app/rerun/README.md §7.1) and builders
// that turn C++ values into ComponentBatches. Every nested field is named "item" and is not
// nullable: the viewer compares types exactly (§6.5).
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "app/rerun/chunk.hpp"

namespace ptnav::app::rerun {

using Vec3f = std::array<float, 3>;  // x, y, z [m] in the entity's frame

// An sRGB colour with linear alpha; sent as the u32 value 0xRRGGBBAA (§7.1, pitfall 8).
struct Color {
  std::uint8_t r{255};
  std::uint8_t g{255};
  std::uint8_t b{255};
  std::uint8_t a{255};
  constexpr std::uint32_t rgba() const {
    return (std::uint32_t{r} << 24) | (std::uint32_t{g} << 16) | (std::uint32_t{b} << 8) | std::uint32_t{a};
  }
  bool operator==(const Color&) const = default;
};

// A rotation quaternion in Rerun's order x, y, z, w (scalar last; Eigen's coeffs() order).
struct Quaternion {
  float x{0.0f};
  float y{0.0f};
  float z{0.0f};
  float w{1.0f};
  bool operator==(const Quaternion&) const = default;
};

// The Arrow types of the datatypes ptnav uses (static lifetime).
namespace types {
const ArrowType& vec3();           // FixedSizeList<Float32, 3>
const ArrowType& quaternion();     // FixedSizeList<Float32, 4>
const ArrowType& float32();        // Float32 (radius, stroke width, axis length)
const ArrowType& float64();        // Float64 (scalar)
const ArrowType& uint8();          // UInt8 (enums)
const ArrowType& uint32();         // UInt32 (colour)
const ArrowType& int64();          // Int64 (timestamp component)
const ArrowType& utf8();           // Utf8 (text, names, media types)
const ArrowType& boolean();        // Bool
const ArrowType& uvec3();          // FixedSizeList<UInt32, 3> (triangle indices)
const ArrowType& uint8x3();        // FixedSizeList<UInt8, 3> (ViewCoordinates)
const ArrowType& uuid();           // FixedSizeList<UInt8, 16>
const ArrowType& line_strip3d();   // List<Vec3>
const ArrowType& blob();           // List<UInt8>
}  // namespace types

// Builders: one ComponentBatch of `values.size()` instances of component `d`.
ComponentBatch make_vec3(const ComponentDescriptor& d, std::span<const Vec3f> values);
ComponentBatch make_quaternion(const ComponentDescriptor& d, std::span<const Quaternion> values);
ComponentBatch make_float32(const ComponentDescriptor& d, std::span<const float> values);
ComponentBatch make_float64(const ComponentDescriptor& d, std::span<const double> values);
ComponentBatch make_uint8(const ComponentDescriptor& d, std::span<const std::uint8_t> values);
ComponentBatch make_int64(const ComponentDescriptor& d, std::span<const std::int64_t> values);
ComponentBatch make_colors(const ComponentDescriptor& d, std::span<const Color> values);
ComponentBatch make_utf8(const ComponentDescriptor& d, std::span<const std::string> values);
ComponentBatch make_bool(const ComponentDescriptor& d, std::span<const bool> values);
ComponentBatch make_uvec3(const ComponentDescriptor& d, std::span<const std::array<std::uint32_t, 3>> values);
ComponentBatch make_uint8x3(const ComponentDescriptor& d, std::span<const std::array<std::uint8_t, 3>> values);
ComponentBatch make_uuid(const ComponentDescriptor& d, std::span<const std::array<std::uint8_t, 16>> values);
ComponentBatch make_line_strips(const ComponentDescriptor& d, std::span<const std::vector<Vec3f>> strips);
ComponentBatch make_blobs(const ComponentDescriptor& d, std::span<const std::vector<std::uint8_t>> blobs);

}  // namespace ptnav::app::rerun
