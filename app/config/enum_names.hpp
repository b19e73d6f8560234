#pragma once
// The one place where the enumerations that users spell as words (on the command line, in
// config/*.yaml, in `--set`, in the run report) are named and parsed: the controller (ptc | clf),
// the map source (exact | sensed) and the backend (sim | kinematic). Each has one table, EnumTable<E>;
// parse_enum, enum_name, enum_spellings and enum_expected read it.
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/control/reactive_params.hpp"

namespace ptnav::app {

// Where the planner's maps come from (`--map`).
enum class MapSource {
  kExact,   // the scenario geometry
  kSensed,  // LiDAR sweeps into the occupancy and elevation maps
};

// Which robot the navigator drives (`--backend`).
enum class BackendKind {
  kSim,        // the Bullet-simulated A1 (app/backends/sim/)
  kKinematic,  // the ideal kinematic robot (app/backends/kinematic/)
  kA1,         // a live Unitree A1 over the high-level UDP protocol (app/backends/a1/)
};

// One spelling of an enumerator.
template <class E> struct EnumName {
  std::string_view name;  // as the user writes it
  E value;
};

// The table of an enumeration (specialised below, one per enumeration).
template <class E> struct EnumTable;
template <> struct EnumTable<ReactiveController> {
  static constexpr std::array<EnumName<ReactiveController>, 2> names{
      {{"ptc", ReactiveController::kPtc}, {"clf", ReactiveController::kClf}}};
};
template <> struct EnumTable<MapSource> {
  static constexpr std::array<EnumName<MapSource>, 2> names{{{"exact", MapSource::kExact}, {"sensed", MapSource::kSensed}}};
};
template <> struct EnumTable<BackendKind> {
  static constexpr std::array<EnumName<BackendKind>, 3> names{
      {{"sim", BackendKind::kSim}, {"kinematic", BackendKind::kKinematic}, {"a1", BackendKind::kA1}}};
};

// The enumerator spelled `text` (exact, case-sensitive), or nullopt.
template <class E> std::optional<E> parse_enum(std::string_view text) {
  for (const EnumName<E>& n : EnumTable<E>::names)
    if (n.name == text) return n.value;
  return std::nullopt;
}

// The spelling of `value` ("?" for a value outside the table).
template <class E> std::string_view enum_name(E value) {
  for (const EnumName<E>& n : EnumTable<E>::names)
    if (n.value == value) return n.name;
  return "?";
}

// Every spelling, in table order (for CLI::IsMember and help texts).
template <class E> std::vector<std::string> enum_spellings() {
  std::vector<std::string> out;
  for (const EnumName<E>& n : EnumTable<E>::names) out.emplace_back(n.name);
  return out;
}

// The spellings for an error message: "a or b", "a, b or c".
template <class E> std::string enum_expected() {
  const std::vector<std::string> s = enum_spellings<E>();
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) out += (i == 0 ? "" : i + 1 == s.size() ? " or " : ", ") + s[i];
  return out;
}

// parse_enum, or std::invalid_argument("<option> '<text>': expected a or b").
template <class E> E parse_enum_option(std::string_view text, std::string_view option) {
  if (const std::optional<E> v = parse_enum<E>(text)) return *v;
  throw std::invalid_argument(std::string(option) + " '" + std::string(text) + "': expected " + enum_expected<E>());
}

}  // namespace ptnav::app
