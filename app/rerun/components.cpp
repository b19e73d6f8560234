#include "app/rerun/components.hpp"

#include <cstring>

namespace ptnav::app::rerun {
namespace {

ArrowType prim(ArrowKind k) { return ArrowType{k, 0, {}}; }
ArrowType fsl(ArrowType inner, std::int32_t n) {
  return ArrowType{ArrowKind::kFixedSizeList, n, {ArrowField{"item", false, std::move(inner), {}}}};
}
ArrowType list(ArrowType inner) {
  return ArrowType{ArrowKind::kList, 0, {ArrowField{"item", false, std::move(inner), {}}}};
}

template <typename T>
ArrowArray flat(std::span<const T> v, std::size_t per = 1) {
  ArrowArray a;
  a.length = static_cast<std::int64_t>(v.size() * per);
  a.values.resize(v.size() * sizeof(T));
  if (!v.empty()) std::memcpy(a.values.data(), v.data(), a.values.size());
  return a;
}

// A FixedSizeList array over `n` values of `per` scalars each, from raw little-endian bytes.
ArrowArray fsl_array(const void* data, std::size_t n, std::size_t per, std::size_t scalar_bytes) {
  ArrowArray a;
  a.length = static_cast<std::int64_t>(n);
  ArrowArray child;
  child.length = static_cast<std::int64_t>(n * per);
  child.values.resize(n * per * scalar_bytes);
  if (n > 0) std::memcpy(child.values.data(), data, child.values.size());
  a.children.push_back(std::move(child));
  return a;
}

ComponentBatch batch(const ComponentDescriptor& d, const ArrowType& t, ArrowArray a) {
  return ComponentBatch{&d, &t, std::move(a)};
}

}  // namespace

namespace types {
const ArrowType& vec3() { static const ArrowType t = fsl(prim(ArrowKind::kFloat32), 3); return t; }
const ArrowType& quaternion() { static const ArrowType t = fsl(prim(ArrowKind::kFloat32), 4); return t; }
const ArrowType& float32() { static const ArrowType t = prim(ArrowKind::kFloat32); return t; }
const ArrowType& float64() { static const ArrowType t = prim(ArrowKind::kFloat64); return t; }
const ArrowType& uint8() { static const ArrowType t = prim(ArrowKind::kUInt8); return t; }
const ArrowType& uint32() { static const ArrowType t = prim(ArrowKind::kUInt32); return t; }
const ArrowType& int64() { static const ArrowType t = prim(ArrowKind::kInt64); return t; }
const ArrowType& utf8() { static const ArrowType t = prim(ArrowKind::kUtf8); return t; }
const ArrowType& boolean() { static const ArrowType t = prim(ArrowKind::kBool); return t; }
const ArrowType& uvec3() { static const ArrowType t = fsl(prim(ArrowKind::kUInt32), 3); return t; }
const ArrowType& uint8x3() { static const ArrowType t = fsl(prim(ArrowKind::kUInt8), 3); return t; }
const ArrowType& uuid() { static const ArrowType t = fsl(prim(ArrowKind::kUInt8), 16); return t; }
const ArrowType& line_strip3d() { static const ArrowType t = list(vec3()); return t; }
const ArrowType& blob() { static const ArrowType t = list(prim(ArrowKind::kUInt8)); return t; }
}  // namespace types

ComponentBatch make_vec3(const ComponentDescriptor& d, std::span<const Vec3f> v) {
  static_assert(sizeof(Vec3f) == 12);
  return batch(d, types::vec3(), fsl_array(v.data(), v.size(), 3, 4));
}
ComponentBatch make_quaternion(const ComponentDescriptor& d, std::span<const Quaternion> v) {
  static_assert(sizeof(Quaternion) == 16);
  return batch(d, types::quaternion(), fsl_array(v.data(), v.size(), 4, 4));
}
ComponentBatch make_float32(const ComponentDescriptor& d, std::span<const float> v) {
  return batch(d, types::float32(), flat(v));
}
ComponentBatch make_float64(const ComponentDescriptor& d, std::span<const double> v) {
  return batch(d, types::float64(), flat(v));
}
ComponentBatch make_uint8(const ComponentDescriptor& d, std::span<const std::uint8_t> v) {
  return batch(d, types::uint8(), flat(v));
}
ComponentBatch make_int64(const ComponentDescriptor& d, std::span<const std::int64_t> v) {
  return batch(d, types::int64(), flat(v));
}
ComponentBatch make_colors(const ComponentDescriptor& d, std::span<const Color> v) {
  std::vector<std::uint32_t> u(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) u[i] = v[i].rgba();
  return batch(d, types::uint32(), flat(std::span<const std::uint32_t>(u)));
}
ComponentBatch make_utf8(const ComponentDescriptor& d, std::span<const std::string> v) {
  ArrowArray a;
  a.length = static_cast<std::int64_t>(v.size());
  a.offsets.reserve(v.size() + 1);
  a.offsets.push_back(0);
  for (const std::string& s : v) {
    a.values.insert(a.values.end(), s.begin(), s.end());
    a.offsets.push_back(static_cast<std::int32_t>(a.values.size()));
  }
  return batch(d, types::utf8(), std::move(a));
}
ComponentBatch make_bool(const ComponentDescriptor& d, std::span<const bool> v) {
  ArrowArray a;
  a.length = static_cast<std::int64_t>(v.size());
  a.values.assign((v.size() + 7) / 8, 0);
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i]) a.values[i / 8] |= static_cast<std::uint8_t>(1u << (i % 8));
  }
  return batch(d, types::boolean(), std::move(a));
}
ComponentBatch make_uvec3(const ComponentDescriptor& d, std::span<const std::array<std::uint32_t, 3>> v) {
  return batch(d, types::uvec3(), fsl_array(v.data(), v.size(), 3, 4));
}
ComponentBatch make_uint8x3(const ComponentDescriptor& d, std::span<const std::array<std::uint8_t, 3>> v) {
  return batch(d, types::uint8x3(), fsl_array(v.data(), v.size(), 3, 1));
}
ComponentBatch make_uuid(const ComponentDescriptor& d, std::span<const std::array<std::uint8_t, 16>> v) {
  return batch(d, types::uuid(), fsl_array(v.data(), v.size(), 16, 1));
}
ComponentBatch make_line_strips(const ComponentDescriptor& d, std::span<const std::vector<Vec3f>> strips) {
  ArrowArray a;
  a.length = static_cast<std::int64_t>(strips.size());
  a.offsets.reserve(strips.size() + 1);
  a.offsets.push_back(0);
  std::size_t total = 0;
  for (const auto& s : strips) total += s.size();
  ArrowArray points;
  points.length = static_cast<std::int64_t>(total);
  ArrowArray floats;
  floats.length = static_cast<std::int64_t>(total * 3);
  floats.values.resize(total * 12);
  std::size_t at = 0;
  for (const auto& s : strips) {
    if (!s.empty()) std::memcpy(floats.values.data() + at * 12, s.data(), s.size() * 12);
    at += s.size();
    a.offsets.push_back(static_cast<std::int32_t>(at));
  }
  points.children.push_back(std::move(floats));
  a.children.push_back(std::move(points));
  return batch(d, types::line_strip3d(), std::move(a));
}
ComponentBatch make_blobs(const ComponentDescriptor& d, std::span<const std::vector<std::uint8_t>> blobs) {
  ArrowArray a;
  a.length = static_cast<std::int64_t>(blobs.size());
  a.offsets.push_back(0);
  ArrowArray bytes;
  for (const auto& b : blobs) {
    bytes.values.insert(bytes.values.end(), b.begin(), b.end());
    a.offsets.push_back(static_cast<std::int32_t>(bytes.values.size()));
  }
  bytes.length = static_cast<std::int64_t>(bytes.values.size());
  a.children.push_back(std::move(bytes));
  return batch(d, types::blob(), std::move(a));
}

}  // namespace ptnav::app::rerun
