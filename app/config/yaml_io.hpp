#pragma once
// Strict YAML reading shared by the config and scenario loaders: every error names the file, the
// line and the key ("config/ptnav.yaml:12: reactive.pt.k_r: expected a number, got 'abc'").
#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

namespace ptnav::app {

// A load failure, with where it happened. what() is "file:line: key: reason", or "file: key: reason"
// when the line is unknown (a missing file, a --set override): never a made-up line 0.
class LoadError : public std::runtime_error {
 public:
  LoadError(std::string file, int line, std::string key, std::string reason);
  const std::string& file() const { return file_; }      // file being read
  int line() const { return line_; }                     // 1-based line, 0 if unknown
  const std::string& key() const { return key_; }        // dotted key path, e.g. "obstacles[2].box.size"
  const std::string& reason() const { return reason_; }  // what is wrong
 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string reason_;
};

// The largest YAML text ptnav reads (scenario files and configs are a few kB; this bounds the
// time and memory a mistaken or hostile file can cost: yaml-cpp needs ~50x the text in memory).
inline constexpr std::size_t kMaxYamlBytes = 16'000'000;
// Throws LoadError when `path` is a directory or larger than kMaxYamlBytes (before reading it).
void check_yaml_file(const std::string& path);
// Reads and parses a YAML file; a missing file, a directory, a file over kMaxYamlBytes or a
// syntax error is a LoadError.
YAML::Node load_yaml_file(const std::string& path);
// Parses YAML text that claims to come from `file` (for tests and the editor).
YAML::Node load_yaml_string(const std::string& text, const std::string& file);

// A cursor on one YAML mapping: reads its keys by name and, at finish(), rejects any key that was
// never read (suggesting the nearest key that was), then reports the first missing required key:
// so a misspelt `centre:` is reported as unknown (did you mean `center`?) rather than `center`
// missing. A key given twice in the mapping is an error at construction. Keeps the file name and
// key path for error messages.
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string file, std::string path);
  bool has(const std::string& key) const;                // key present (and not null)
  YAML::Node child(const std::string& key);              // marks the key as read; null node if absent
  std::string key_path(const std::string& key) const;    // "path.key"
  int line_of(const std::string& key) const;             // 1-based line of the key's value, or of the map
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;
  void finish() const;                                   // throws on the first unknown key, then the first missing one
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }

  // Typed reads: `required` throws if the key is missing; the others leave *out as it is.
  void read(const std::string& key, double* out, bool required = false);
  void read(const std::string& key, int* out, bool required = false);
  void read(const std::string& key, bool* out, bool required = false);
  void read(const std::string& key, std::uint64_t* out, bool required = false);
  void read(const std::string& key, std::string* out, bool required = false);
  void read(const std::string& key, Eigen::Vector2d* out, bool required = false);
  void read(const std::string& key, Eigen::Vector3d* out, bool required = false);

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
  mutable std::set<std::string> read_;
  std::string missing_;  // first required key found missing, reported by finish()
};

// The candidate nearest to `name` by edit distance (letters swapped count once), if it is close
// enough to be a likely typo ("centre" -> "center", "obstacle" -> "obstacles"); "" otherwise.
std::string nearest_name(const std::string& name, const std::vector<std::string>& candidates);
// " (did you mean `x`?)" for the nearest candidate, or "" when none is close.
std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

// Converts one scalar node to a finite double; `where` is the key path for the error.
double as_double(const YAML::Node& node, const std::string& file, const std::string& where);
// Reads a numeric sequence whose length is one of `sizes`.
std::vector<double> as_doubles(const YAML::Node& node, const std::string& file, const std::string& where,
                               std::initializer_list<std::size_t> sizes);
// Index of the first byte of `text` that is not part of valid UTF-8, or std::string::npos.
std::size_t first_invalid_utf8(const std::string& text);
// 1-based line of a node, 0 if it has none.
int line_of(const YAML::Node& node);

// Writes a double so that reading it back gives exactly the same value (shortest round-trip form).
std::string format_double(double value);
// Emits a flow sequence [a, b, c] of doubles in round-trip form.
void emit_vector(YAML::Emitter* out, const double* values, std::size_t n);

// Writes `text` to `path` atomically (temp file + rename), so a failed save never destroys the
// previous file. Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace ptnav::app
