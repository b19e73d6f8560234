// The ptnav executable: a thin main over ptnav_app.
#include "app/cli/cli.hpp"

int main(int argc, char** argv) { return ptnav::app::run_cli(argc, argv); }
