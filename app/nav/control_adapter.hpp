#pragma once
// LocalController over the reactive planner of core/control (reactive_controller.hpp): the PT law
// (7) with its extension (9) after T, or the CLF baseline (9) throughout.
#include <memory>
#include <string>

#include "app/nav/nav_ports.hpp"
#include "core/control/reactive_params.hpp"

namespace ptnav::app {

// The controller `kind` (the PT law or the CLF baseline) over `params` (whose own `controller` is ignored).
std::unique_ptr<LocalController> make_local_controller(ReactiveController kind, const ReactiveParams& params);

}  // namespace ptnav::app
