#pragma once
#include <string>
namespace ptnav::app {
// "ptnav 0.1.0 (Bullet 3.24 (float), Eigen 3.4.0, …)" for --version.
std::string version_string();
}  // namespace ptnav::app
