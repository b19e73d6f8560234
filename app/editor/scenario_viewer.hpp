#pragma once
// The editable scenario in the viewer: every item at a path that carries its id, so that a click
// on it in the 3D view names it (selection_change), plus a pickable ground over the bounds (a
// click on empty background gives no 3D position in Rerun 0.33), the start pose, our own
// selection overlay and the measuring line. Items are static data; an item that goes away is
// replaced by an empty batch of its archetype (static data shadows any temporal Clear).
//   world/scenario/ground              Mesh3D quad over the bounds (z = 0)
//   world/scenario/bounds              LineStrips3D
//   world/scenario/start               Arrows3D + label
//   world/scenario/goals/<id>          Points3D with its label ("goal 2")
//   world/scenario/obstacles/<id>      Mesh3D (boxes, cylinders; meshes as their 1 m placeholder box)
//   world/scenario/terrain/<id>        Mesh3D (ramp wedge, plank block, rough patch plate)
//   world/scenario/selection           Boxes3D wireframe around the selected item
//   world/scenario/measure             LineStrips3D of the measuring tool
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "app/editor/scenario_document.hpp"
#include "app/rerun/recording.hpp"
#include "app/rerun/sinks.hpp"

namespace ptnav::app::editor {

// Entity paths.
inline constexpr std::string_view kScenarioRoot = "world/scenario";
inline constexpr std::string_view kGround = "world/scenario/ground";
inline constexpr std::string_view kSelection = "world/scenario/selection";
inline constexpr std::string_view kMeasure = "world/scenario/measure";

// Where an item is drawn: "world/scenario/obstacles/box-3".
std::string item_entity(const ItemIds& ids, const std::string& id);

// An axis-aligned box around an item in W [m] (centre, half size), for the selection overlay.
std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> item_bounds(const ScenarioDocument& doc, const std::string& id);

class ScenarioViewer final {
 public:
  // Logs into `rec` (not owned; the run's recording during `run --edit`).
  explicit ScenarioViewer(rerun::RecordingStream* rec);
  // Makes its own recording on `sink` (the editor page's stream) with the editor layout.
  explicit ScenarioViewer(std::unique_ptr<rerun::RrdSink> sink);

  // Shows the document: logs items that changed, empties those that went away. Thread-safe.
  void show(const ScenarioDocument& doc);
  // Draws the selection overlay around `id` ("" clears it).
  void select(const ScenarioDocument& doc, const std::string& id);
  // Draws the measuring line from a to b ([m] in W); nullopt clears it.
  void measure(std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> line);
  rerun::RecordingStream* recording() { return rec_; }

 private:
  enum class Kind { kPoints, kMesh };
  std::mutex m_;
  std::unique_ptr<rerun::RecordingStream> own_;
  rerun::RecordingStream* rec_;
  std::map<std::string, std::pair<Kind, std::string>> shown_;  // path -> archetype, item JSON last logged
  std::string shown_frame_;                                    // bounds + start last logged
};

}  // namespace ptnav::app::editor
