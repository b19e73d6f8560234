#pragma once
// `ptnav edit` (registered by run_cli in cli.cpp).
#include "app/cli/cli.hpp"

namespace ptnav::app {

void add_edit_command(CLI::App* app, CliContext* ctx);

}  // namespace ptnav::app
