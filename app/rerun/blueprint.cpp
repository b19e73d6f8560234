#include "app/rerun/blueprint.hpp"
#include "app/rerun/editor_blueprint.hpp"

#include <fmt/format.h>

#include "app/rerun/components.hpp"
#include "app/rerun/entities.hpp"

namespace ptnav::app::rerun {
namespace {

#define PTNAV_BP(var, arch, field, type) \
  const ComponentDescriptor var{"rerun.blueprint.archetypes." arch, arch ":" field, type}
PTNAV_BP(kRootContainer, "ViewportBlueprint", "root_container", "rerun.blueprint.components.RootContainer");
PTNAV_BP(kAutoLayout, "ViewportBlueprint", "auto_layout", "rerun.blueprint.components.AutoLayout");
PTNAV_BP(kAutoViews, "ViewportBlueprint", "auto_views", "rerun.blueprint.components.AutoViews");
PTNAV_BP(kContainerKind, "ContainerBlueprint", "container_kind", "rerun.blueprint.components.ContainerKind");
PTNAV_BP(kContents, "ContainerBlueprint", "contents", "rerun.blueprint.components.IncludedContent");
PTNAV_BP(kColShares, "ContainerBlueprint", "col_shares", "rerun.blueprint.components.ColumnShare");
PTNAV_BP(kRowShares, "ContainerBlueprint", "row_shares", "rerun.blueprint.components.RowShare");
PTNAV_BP(kViewClass, "ViewBlueprint", "class_identifier", "rerun.blueprint.components.ViewClass");
PTNAV_BP(kViewName, "ViewBlueprint", "display_name", "rerun.components.Name");
PTNAV_BP(kViewOrigin, "ViewBlueprint", "space_origin", "rerun.blueprint.components.ViewOrigin");
PTNAV_BP(kViewQuery, "ViewContents", "query", "rerun.blueprint.components.QueryExpression");
#undef PTNAV_BP

enum ContainerKind : std::uint8_t { kTabs = 1, kHorizontal = 2, kVertical = 3 };

// A blueprint chunk with one row at blueprint = 0.
ChunkBuilder bp_chunk(TuidGenerator* ids, const std::string& path, std::vector<ComponentBatch> batches) {
  ChunkBuilder c(path, {Timeline{"blueprint", TimelineKind::kSequence}});
  c.add_row(ids->next(), {0}, batches);
  return c;
}

std::vector<std::string> one(std::string s) { return {std::move(s)}; }

}  // namespace

std::array<std::uint8_t, 16> blueprint_uuid(const std::string& seed, const std::string& name) {
  std::array<std::uint8_t, 16> out{};
  for (int half = 0; half < 2; ++half) {
    std::uint64_t h = 1469598103934665603ull ^ static_cast<std::uint64_t>(half);
    for (char c : seed + "/" + name) h = (h ^ static_cast<std::uint8_t>(c)) * 1099511628211ull;
    for (int i = 0; i < 8; ++i) out[static_cast<std::size_t>(half * 8 + i)] = static_cast<std::uint8_t>(h >> (8 * i));
  }
  out[6] = static_cast<std::uint8_t>((out[6] & 0x0F) | 0x40);  // version 4
  out[8] = static_cast<std::uint8_t>((out[8] & 0x3F) | 0x80);  // RFC 4122 variant
  return out;
}

std::string uuid_string(const std::array<std::uint8_t, 16>& u) {
  std::string s;
  for (std::size_t i = 0; i < 16; ++i) {
    if (i == 4 || i == 6 || i == 8 || i == 10) s += '-';
    s += fmt::format("{:02x}", u[i]);
  }
  return s;
}

std::vector<ChunkBuilder> default_blueprint_chunks(const std::string& seed, TuidGenerator* ids) {
  const auto root = blueprint_uuid(seed, "root");
  const auto right = blueprint_uuid(seed, "right");
  const auto tabs = blueprint_uuid(seed, "tabs");
  const auto v3d = blueprint_uuid(seed, "view-3d");
  const auto signals = blueprint_uuid(seed, "signals");
  const auto vr = blueprint_uuid(seed, "view-r");
  const auto vdelta = blueprint_uuid(seed, "view-delta");
  const auto vcmd = blueprint_uuid(seed, "view-cmd");
  const auto vlog = blueprint_uuid(seed, "view-log");
  const auto vdoc = blueprint_uuid(seed, "view-about");
  auto cpath = [](const auto& u) { return "/container/" + uuid_string(u); };
  auto vpath = [](const auto& u) { return "/view/" + uuid_string(u); };
  const std::array<std::uint8_t, 16> root_arr = root;
  const bool no = false;

  std::vector<ChunkBuilder> out;
  out.push_back(bp_chunk(ids, "/viewport", {make_uuid(kRootContainer, std::span(&root_arr, 1)),
                                       make_bool(kAutoLayout, std::span(&no, 1)),
                                       make_bool(kAutoViews, std::span(&no, 1))}));
  auto container = [&](const std::array<std::uint8_t, 16>& id, std::uint8_t kind, std::vector<std::string> contents,
                       const ComponentDescriptor* shares_desc, std::vector<float> shares) {
    std::vector<ComponentBatch> b{make_uint8(kContainerKind, std::span(&kind, 1)), make_utf8(kContents, contents)};
    if (shares_desc != nullptr) b.push_back(make_float32(*shares_desc, shares));
    out.push_back(bp_chunk(ids, cpath(id), std::move(b)));
  };
  container(root, kHorizontal, {vpath(v3d), cpath(right)}, &kColShares, {0.62f, 0.38f});
  container(right, kVertical, {cpath(signals), cpath(tabs)}, &kRowShares, {0.7f, 0.3f});
  container(signals, kVertical, {vpath(vr), vpath(vdelta), vpath(vcmd)}, nullptr, {});
  container(tabs, kTabs, {vpath(vlog), vpath(vdoc)}, nullptr, {});
  auto view = [&](const std::array<std::uint8_t, 16>& id, const char* cls, const char* name, std::string_view origin,
                  std::vector<std::string> query = {"+ $origin/**"}) {
    out.push_back(bp_chunk(ids, vpath(id), {make_utf8(kViewClass, one(cls)), make_utf8(kViewName, one(name)),
                                       make_utf8(kViewOrigin, one("/" + std::string(origin)))}));
    out.push_back(bp_chunk(ids, vpath(id) + "/ViewContents", {make_utf8(kViewQuery, query)}));
  };
  view(v3d, "3D", "World", entities::kWorld);
  view(vr, "TimeSeries", "r [m]", entities::kPlotR);
  view(vdelta, "TimeSeries", "delta [rad]", entities::kPlotDelta);
  // the commands with the achieved speed, so that a user sees the robot follow them
  view(vcmd, "TimeSeries", "commands, speed [m/s, rad/s]", entities::kPlotCmd,
       {"+ $origin/**", "+ /" + std::string(entities::kPlotSpeed)});
  view(vlog, "TextLog", "Log", entities::kLog);
  view(vdoc, "TextDocument", "About", entities::kAbout);
  return out;
}

std::vector<ChunkBuilder> editor_blueprint_chunks(const std::string& seed, TuidGenerator* ids) {
  const auto root = blueprint_uuid(seed, "editor-root");
  const auto v3d = blueprint_uuid(seed, "editor-view-3d");
  const std::array<std::uint8_t, 16> root_arr = root;
  const bool no = false;
  const std::uint8_t kind = kHorizontal;
  const std::string view = "/view/" + uuid_string(v3d);
  std::vector<ChunkBuilder> out;
  out.push_back(bp_chunk(ids, "/viewport", {make_uuid(kRootContainer, std::span(&root_arr, 1)),
                                            make_bool(kAutoLayout, std::span(&no, 1)),
                                            make_bool(kAutoViews, std::span(&no, 1))}));
  out.push_back(bp_chunk(ids, "/container/" + uuid_string(root),
                         {make_uint8(kContainerKind, std::span(&kind, 1)), make_utf8(kContents, one(view))}));
  out.push_back(bp_chunk(ids, view, {make_utf8(kViewClass, one("3D")), make_utf8(kViewName, one("World")),
                                     make_utf8(kViewOrigin, one("/" + std::string(entities::kWorld)))}));
  out.push_back(bp_chunk(ids, view + "/ViewContents", {make_utf8(kViewQuery, one("+ $origin/**"))}));
  return out;
}

}  // namespace ptnav::app::rerun
