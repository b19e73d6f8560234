#pragma once
// The scenario as a live document for the editor: every goal, obstacle, terrain item and
// disturbance carries a stable string id ("box-3") that survives other edits; `revision` counts
// accepted changes; undo/redo keep the last kUndoDepth states. Validation is the scenario
// reader's (parse_*_item for types and keys, validate() for values): a rejected edit changes
// nothing. Not thread-safe: the owner serialises calls.
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "app/net/control_protocol.hpp"
#include "core/scenario/footprint.hpp"
#include "core/scenario/scenario.hpp"

namespace ptnav::app::editor {

// Undo steps kept.
inline constexpr std::size_t kUndoDepth = 200;

// Outcome class of an edit (maps to an HTTP status in app/net).
enum class EditStatus {
  kOk,          // accepted (or, for get/save, done)
  kBadRequest,  // invalid value or field (400)
  kNotFound,    // no item with that id (404)
  kConflict,    // nothing to undo/redo, run-time rule (409)
  kForbidden,   // save/load path outside the scenario's folder (403)
  kIoError,     // the file could not be written or read (500)
};

struct EditResult {
  EditStatus status{EditStatus::kOk};
  std::string error;            // "field: reason" when not ok
  std::int64_t revision{0};     // the document's revision after the edit
  std::string id;               // add: the new item's id; others: the id acted on
  bool changed{false};          // the scenario changed (revision moved)
  bool saved{false};            // a save/load/new changed the file state (dirty, path)
};

// The ids of the four item lists, parallel to the Scenario's lists.
struct ItemIds {
  std::vector<std::string> goals, obstacles, terrain, disturbances;
  bool operator==(const ItemIds&) const = default;
};

class ScenarioDocument final {
 public:
  // A document over `scenario` (already valid), read from `path` ("" = not saved yet). `folder`
  // is the only directory save and load may touch (default: the file's folder).
  ScenarioDocument(Scenario scenario, std::string path, std::string folder);
  // Loads a file (LoadError on a bad file).
  static ScenarioDocument open(const std::string& path);
  // Loads a file as an unsaved copy whose saves go to `folder` (a built-in scenario: its shipped
  // file is never written; saving needs a path).
  static ScenarioDocument open_copy(const std::string& path, const std::string& folder);
  // An empty scenario ("untitled", bounds ±10 m) whose files go to `folder`.
  static ScenarioDocument empty(const std::string& folder);

  // Applies one edit operation (get, run, stop, reset are not edits: kBadRequest).
  [[nodiscard]] EditResult apply(const net::EditMessage& message);

  // While a robot is on the ground: obstacles added, moved or changed may not touch the circle
  // of `radius` [m] around `xy` (W [m]). nullopt lifts the rule.
  void set_robot(std::optional<Eigen::Vector2d> xy, double radius);

  // The scenario as JSON in the YAML schema's field names, each item with its "id", plus
  // "revision", "dirty" and "path".
  nlohmann::json to_json() const;

  const Scenario& scenario() const { return state_.scenario; }
  const ItemIds& ids() const { return state_.ids; }
  std::int64_t revision() const { return revision_; }
  bool dirty() const { return !(state_ == saved_); }
  const std::string& path() const { return path_; }      // "" when never saved
  const std::string& folder() const { return folder_; }
  std::size_t undo_depth() const { return undo_.size(); }

 private:
  struct State {
    Scenario scenario;
    ItemIds ids;
    bool operator==(const State&) const = default;
  };
  EditResult edit(const net::EditMessage& m);
  EditResult commit(State next, std::string id);
  EditResult fail(EditStatus status, std::string error) const;
  std::string new_id(std::string_view kind);
  // Resolves a save/load path inside folder_; sets *error and returns "" when refused.
  std::string resolve(const std::string& rel, EditStatus* status, std::string* error) const;

  State state_;
  State saved_;
  std::deque<State> undo_;
  std::deque<State> redo_;
  std::int64_t revision_{0};
  std::int64_t next_id_{1};
  std::string path_;
  std::string folder_;
  // The bytes of path_ as this document last read or wrote them (nullopt: no file yet). A save
  // over a file whose bytes differ (changed on disk by another program) is refused unless forced.
  std::optional<std::string> disk_bytes_;
  std::optional<Eigen::Vector2d> robot_xy_;
  double robot_radius_{0.0};
};

// An item's JSON (YAML field names plus "id").
nlohmann::json goal_json(const Goal& goal, const std::string& id);
nlohmann::json obstacle_json(const Obstacle& obstacle, const std::string& id);
nlohmann::json terrain_json(const TerrainFeature& item, const std::string& id);
nlohmann::json disturbance_json(const Disturbance& item, const std::string& id);

}  // namespace ptnav::app::editor
