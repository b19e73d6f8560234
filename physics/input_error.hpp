#pragma once
// The error physics throws for bad input files (URDF, meshes, scenario geometry): it names the
// file and the field. Derives from std::invalid_argument so the CLI maps it to "bad input".
#include <stdexcept>
#include <string>

namespace ptnav::physics {

// A bad input file; what() is "file: field: reason".
class InputError : public std::invalid_argument {
 public:
  InputError(std::string file, std::string field, std::string reason)
      : std::invalid_argument(file + ": " + field + ": " + reason),
        file_(std::move(file)), field_(std::move(field)), reason_(std::move(reason)) {}
  const std::string& file() const { return file_; }      // the file at fault
  const std::string& field() const { return field_; }    // e.g. "link[FR_calf].visual[0].mesh"
  const std::string& reason() const { return reason_; }  // what is wrong
 private:
  std::string file_;
  std::string field_;
  std::string reason_;
};

}  // namespace ptnav::physics
