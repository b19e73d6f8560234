#include "app/rerun/archetypes.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace ptnav::app::rerun {
namespace {

// A component descriptor of archetype `arch`, field `field`, component type `type`.
#define PTNAV_DESC(var, arch, field, type) \
  const ComponentDescriptor var{"rerun.archetypes." arch, arch ":" field, "rerun.components." type}

PTNAV_DESC(kPointsPositions, "Points3D", "positions", "Position3D");
PTNAV_DESC(kPointsRadii, "Points3D", "radii", "Radius");
PTNAV_DESC(kPointsColors, "Points3D", "colors", "Color");
PTNAV_DESC(kPointsLabels, "Points3D", "labels", "Text");
PTNAV_DESC(kStripsStrips, "LineStrips3D", "strips", "LineStrip3D");
PTNAV_DESC(kStripsRadii, "LineStrips3D", "radii", "Radius");
PTNAV_DESC(kStripsColors, "LineStrips3D", "colors", "Color");
PTNAV_DESC(kStripsLabels, "LineStrips3D", "labels", "Text");
PTNAV_DESC(kBoxesHalfSizes, "Boxes3D", "half_sizes", "HalfSize3D");
PTNAV_DESC(kBoxesCenters, "Boxes3D", "centers", "Translation3D");
PTNAV_DESC(kBoxesQuaternions, "Boxes3D", "quaternions", "RotationQuat");
PTNAV_DESC(kBoxesColors, "Boxes3D", "colors", "Color");
PTNAV_DESC(kBoxesRadii, "Boxes3D", "radii", "Radius");
PTNAV_DESC(kBoxesLabels, "Boxes3D", "labels", "Text");
PTNAV_DESC(kBoxesFillMode, "Boxes3D", "fill_mode", "FillMode");
PTNAV_DESC(kArrowsVectors, "Arrows3D", "vectors", "Vector3D");
PTNAV_DESC(kArrowsOrigins, "Arrows3D", "origins", "Position3D");
PTNAV_DESC(kArrowsRadii, "Arrows3D", "radii", "Radius");
PTNAV_DESC(kArrowsColors, "Arrows3D", "colors", "Color");
PTNAV_DESC(kArrowsLabels, "Arrows3D", "labels", "Text");
PTNAV_DESC(kMeshPositions, "Mesh3D", "vertex_positions", "Position3D");
PTNAV_DESC(kMeshIndices, "Mesh3D", "triangle_indices", "TriangleIndices");
PTNAV_DESC(kMeshNormals, "Mesh3D", "vertex_normals", "Vector3D");
PTNAV_DESC(kMeshColors, "Mesh3D", "vertex_colors", "Color");
PTNAV_DESC(kMeshAlbedo, "Mesh3D", "albedo_factor", "AlbedoFactor");
PTNAV_DESC(kAssetBlob, "Asset3D", "blob", "Blob");
PTNAV_DESC(kAssetMediaType, "Asset3D", "media_type", "MediaType");
PTNAV_DESC(kAssetAlbedo, "Asset3D", "albedo_factor", "AlbedoFactor");
PTNAV_DESC(kTransformTranslation, "Transform3D", "translation", "Translation3D");
PTNAV_DESC(kTransformQuaternion, "Transform3D", "quaternion", "RotationQuat");
PTNAV_DESC(kTransformScale, "Transform3D", "scale", "Scale3D");
PTNAV_DESC(kAxesLength, "TransformAxes3D", "axis_length", "AxisLength");
PTNAV_DESC(kViewCoordinates, "ViewCoordinates", "xyz", "ViewCoordinates");
PTNAV_DESC(kScalars, "Scalars", "scalars", "Scalar");
PTNAV_DESC(kSeriesColors, "SeriesLines", "colors", "Color");
PTNAV_DESC(kSeriesWidths, "SeriesLines", "widths", "StrokeWidth");
PTNAV_DESC(kSeriesNames, "SeriesLines", "names", "Name");
PTNAV_DESC(kTextLogText, "TextLog", "text", "Text");
PTNAV_DESC(kTextLogLevel, "TextLog", "level", "TextLogLevel");
PTNAV_DESC(kTextLogColor, "TextLog", "color", "Color");
PTNAV_DESC(kTextDocText, "TextDocument", "text", "Text");
PTNAV_DESC(kTextDocMedia, "TextDocument", "media_type", "MediaType");
PTNAV_DESC(kInfoName, "RecordingInfo", "name", "Name");
PTNAV_DESC(kInfoStart, "RecordingInfo", "start_time", "Timestamp");
#undef PTNAV_DESC

// Adds the batch when the field holds any value.
template <typename T, typename F>
void opt(std::vector<ComponentBatch>* out, const std::vector<T>& v, F make) {
  if (!v.empty()) out->push_back(make(std::span<const T>(v)));
}

}  // namespace

std::vector<ComponentBatch> Points3D::as_components() const {
  std::vector<ComponentBatch> out;
  out.push_back(make_vec3(kPointsPositions, positions));
  opt(&out, radii, [](auto s) { return make_float32(kPointsRadii, s); });
  opt(&out, colors, [](auto s) { return make_colors(kPointsColors, s); });
  opt(&out, labels, [](auto s) { return make_utf8(kPointsLabels, s); });
  return out;
}

std::vector<ComponentBatch> LineStrips3D::as_components() const {
  std::vector<ComponentBatch> out;
  out.push_back(make_line_strips(kStripsStrips, strips));
  opt(&out, radii, [](auto s) { return make_float32(kStripsRadii, s); });
  opt(&out, colors, [](auto s) { return make_colors(kStripsColors, s); });
  opt(&out, labels, [](auto s) { return make_utf8(kStripsLabels, s); });
  return out;
}

std::vector<ComponentBatch> Boxes3D::as_components() const {
  std::vector<ComponentBatch> out;
  out.push_back(make_vec3(kBoxesHalfSizes, half_sizes));
  if (half_sizes.empty()) {
    // No boxes: also empty the poses and colours a previous row of the entity may have logged
    // (the viewer repeats the last half size over extra poses).
    out.push_back(make_vec3(kBoxesCenters, {}));
    out.push_back(make_quaternion(kBoxesQuaternions, {}));
    out.push_back(make_colors(kBoxesColors, {}));
    return out;
  }
  opt(&out, centers, [](auto s) { return make_vec3(kBoxesCenters, s); });
  opt(&out, quaternions, [](auto s) { return make_quaternion(kBoxesQuaternions, s); });
  opt(&out, colors, [](auto s) { return make_colors(kBoxesColors, s); });
  opt(&out, radii, [](auto s) { return make_float32(kBoxesRadii, s); });
  opt(&out, labels, [](auto s) { return make_utf8(kBoxesLabels, s); });
  if (!fill_mode.empty()) {
    std::vector<std::uint8_t> m;
    for (FillMode f : fill_mode) m.push_back(static_cast<std::uint8_t>(f));
    out.push_back(make_uint8(kBoxesFillMode, m));
  }
  return out;
}

std::vector<ComponentBatch> Arrows3D::as_components() const {
  std::vector<ComponentBatch> out;
  out.push_back(make_vec3(kArrowsVectors, vectors));
  opt(&out, origins, [](auto s) { return make_vec3(kArrowsOrigins, s); });
  opt(&out, radii, [](auto s) { return make_float32(kArrowsRadii, s); });
  opt(&out, colors, [](auto s) { return make_colors(kArrowsColors, s); });
  opt(&out, labels, [](auto s) { return make_utf8(kArrowsLabels, s); });
  return out;
}

std::vector<ComponentBatch> Mesh3D::as_components() const {
  std::vector<ComponentBatch> out;
  out.push_back(make_vec3(kMeshPositions, vertex_positions));
  if (vertex_positions.empty()) {
    // An empty mesh also empties the per-vertex components a previous row of the entity may have
    // logged, so the viewer never pairs old indices with no vertices.
    out.push_back(make_uvec3(kMeshIndices, {}));
    out.push_back(make_vec3(kMeshNormals, {}));
    out.push_back(make_colors(kMeshColors, {}));
    opt(&out, albedo_factor, [](auto s) { return make_colors(kMeshAlbedo, s); });
    return out;
  }
  opt(&out, triangle_indices, [](auto s) { return make_uvec3(kMeshIndices, s); });
  opt(&out, vertex_normals, [](auto s) { return make_vec3(kMeshNormals, s); });
  opt(&out, vertex_colors, [](auto s) { return make_colors(kMeshColors, s); });
  opt(&out, albedo_factor, [](auto s) { return make_colors(kMeshAlbedo, s); });
  return out;
}

Asset3D Asset3D::from_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read asset file '" + path + "'");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::string media;
  if (ext == ".obj") media = "model/obj";
  else if (ext == ".stl") media = "model/stl";
  else if (ext == ".glb") media = "model/gltf-binary";
  else throw std::invalid_argument("asset '" + path + "': unknown extension '" + ext + "' (expected .obj, .stl or .glb)");
  return Asset3D(std::move(bytes), media);
}

std::vector<ComponentBatch> Asset3D::as_components() const {
  std::vector<ComponentBatch> out;
  const std::vector<std::uint8_t>* one = &blob;
  out.push_back(make_blobs(kAssetBlob, std::span<const std::vector<std::uint8_t>>(one, 1)));
  if (!media_type.empty()) out.push_back(make_utf8(kAssetMediaType, std::span<const std::string>(&media_type, 1)));
  opt(&out, albedo_factor, [](auto s) { return make_colors(kAssetAlbedo, s); });
  return out;
}

std::vector<ComponentBatch> Transform3D::as_components() const {
  std::vector<ComponentBatch> out;
  opt(&out, translation, [](auto s) { return make_vec3(kTransformTranslation, s); });
  opt(&out, quaternion, [](auto s) { return make_quaternion(kTransformQuaternion, s); });
  opt(&out, scale, [](auto s) { return make_vec3(kTransformScale, s); });
  return out;
}

std::vector<ComponentBatch> TransformAxes3D::as_components() const {
  return {make_float32(kAxesLength, std::span<const float>(&axis_length, 1))};
}

std::vector<ComponentBatch> ViewCoordinates::as_components() const {
  return {make_uint8x3(kViewCoordinates, std::span<const std::array<std::uint8_t, 3>>(&xyz, 1))};
}

std::vector<ComponentBatch> Scalars::as_components() const { return {make_float64(kScalars, scalars)}; }

std::vector<ComponentBatch> SeriesLines::as_components() const {
  std::vector<ComponentBatch> out;
  opt(&out, colors, [](auto s) { return make_colors(kSeriesColors, s); });
  opt(&out, widths, [](auto s) { return make_float32(kSeriesWidths, s); });
  opt(&out, names, [](auto s) { return make_utf8(kSeriesNames, s); });
  return out;
}

std::vector<ComponentBatch> TextLog::as_components() const {
  std::vector<ComponentBatch> out;
  out.push_back(make_utf8(kTextLogText, std::span<const std::string>(&text, 1)));
  if (!level.empty()) out.push_back(make_utf8(kTextLogLevel, std::span<const std::string>(&level, 1)));
  opt(&out, color, [](auto s) { return make_colors(kTextLogColor, s); });
  return out;
}

std::vector<ComponentBatch> TextDocument::as_components() const {
  return {make_utf8(kTextDocText, std::span<const std::string>(&text, 1)),
          make_utf8(kTextDocMedia, std::span<const std::string>(&media_type, 1))};
}

std::vector<ComponentBatch> RecordingInfo::as_components() const {
  std::vector<ComponentBatch> out;
  if (!name.empty()) out.push_back(make_utf8(kInfoName, std::span<const std::string>(&name, 1)));
  if (start_time_ns != 0) out.push_back(make_int64(kInfoStart, std::span<const std::int64_t>(&start_time_ns, 1)));
  return out;
}

}  // namespace ptnav::app::rerun
