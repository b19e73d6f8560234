#include "app/config/yaml_io.hpp"

#include <algorithm>
#include <charconv>
#include <map>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace ptnav::app {

LoadError::LoadError(std::string file, int line, std::string key, std::string reason)
    : std::runtime_error(line > 0 ? fmt::format("{}:{}: {}{}{}", file, line, key, key.empty() ? "" : ": ", reason)
                                  : fmt::format("{}: {}{}{}", file, key, key.empty() ? "" : ": ", reason)),
      file_(std::move(file)), line_(line), key_(std::move(key)), reason_(std::move(reason)) {}

namespace {
std::string too_big(std::uintmax_t bytes) {
  return fmt::format("is {:.1f} MB; YAML input is limited to {} MB (a scenario or config is a few kB)",
                     static_cast<double>(bytes) / 1e6, kMaxYamlBytes / 1000000);
}
}  // namespace

std::size_t first_invalid_utf8(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    std::size_t len = 0;
    std::uint32_t cp = 0;
    if (c < 0x80) { ++i; continue; }
    if ((c & 0xE0) == 0xC0) { len = 2; cp = c & 0x1F; }
    else if ((c & 0xF0) == 0xE0) { len = 3; cp = c & 0x0F; }
    else if ((c & 0xF8) == 0xF0) { len = 4; cp = c & 0x07; }
    else return i;
    if (i + len > n) return i;
    for (std::size_t k = 1; k < len; ++k) {
      if ((s[i + k] & 0xC0) != 0x80) return i;
      cp = (cp << 6) | (s[i + k] & 0x3F);
    }
    // Overlong forms, UTF-16 surrogates and code points past U+10FFFF are not UTF-8.
    if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) || cp > 0x10FFFF ||
        (cp >= 0xD800 && cp <= 0xDFFF)) {
      return i;
    }
    i += len;
  }
  return std::string::npos;
}

void check_yaml_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw LoadError(path, 0, "", "is a directory, not a YAML file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxYamlBytes) throw LoadError(path, 0, "", too_big(size));
}

int line_of(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

YAML::Node load_yaml_string(const std::string& text, const std::string& file) {
  if (text.size() > kMaxYamlBytes) throw LoadError(file, 0, "", too_big(text.size()));
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw LoadError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "YAML syntax error: " + e.msg);
  }
}

YAML::Node load_yaml_file(const std::string& path) {
  check_yaml_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw LoadError(path, 0, "", std::filesystem::exists(path) ? "cannot be read" : "no such file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return load_yaml_string(text.str(), path);
}

MapReader::MapReader(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsDefined() || node_.IsNull()) {
    node_ = YAML::Node(YAML::NodeType::Map);
  } else if (!node_.IsMap()) {
    throw LoadError(file_, ptnav::app::line_of(node), path_.empty() ? "(top level)" : path_, "expected a mapping");
  }
  // Keys must be scalars and given once (YAML forbids duplicates; yaml-cpp would keep the first).
  std::map<std::string, int> seen;  // key -> its line
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) {
      throw LoadError(file_, ptnav::app::line_of(kv.first), path_.empty() ? "(top level)" : path_,
                      "keys must be plain names, not lists or mappings");
    }
    const std::string& key = kv.first.Scalar();
    const auto [it, fresh] = seen.emplace(key, ptnav::app::line_of(kv.first));
    if (!fresh) {
      throw LoadError(file_, ptnav::app::line_of(kv.first), key_path(key),
                      it->second > 0 ? fmt::format("duplicate key (first given on line {})", it->second) : "duplicate key");
    }
  }
}

bool MapReader::has(const std::string& key) const {
  const YAML::Node v = node_[key];
  return v.IsDefined() && !v.IsNull();
}

YAML::Node MapReader::child(const std::string& key) {
  read_.insert(key);
  if (!node_[key].IsDefined()) return YAML::Node();
  return node_[key];
}

std::string MapReader::key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

int MapReader::line_of(const std::string& key) const {
  const YAML::Node v = node_[key];
  const int line = ptnav::app::line_of(v);
  return line ? line : ptnav::app::line_of(node_);
}

void MapReader::fail(const std::string& key, const std::string& reason) const {
  throw LoadError(file_, line_of(key), key_path(key), reason);
}

void MapReader::finish() const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!read_.count(key)) {
      const std::vector<std::string> known(read_.begin(), read_.end());
      throw LoadError(file_, ptnav::app::line_of(kv.first), key_path(key), "unknown key" + did_you_mean(key, known));
    }
  }
  if (!missing_.empty()) throw LoadError(file_, ptnav::app::line_of(node_), key_path(missing_), "missing");
}

namespace {

// Optimal string alignment distance: insertions, deletions, substitutions and adjacent swaps.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

}  // namespace

std::string nearest_name(const std::string& name, const std::vector<std::string>& candidates) {
  if (name.size() > 200) return {};  // not a typo of any key; keeps the distance cheap
  std::string best;
  std::size_t best_d = 0;
  for (const std::string& c : candidates) {
    if (c.size() > 200) continue;
    const std::size_t d = edit_distance(name, c);
    if (best.empty() || d < best_d) {
      best = c;
      best_d = d;
    }
  }
  // Close enough: at most a third of the longer name, and at most 3 edits.
  const std::size_t longer = std::max(name.size(), best.size());
  if (best.empty() || best_d == 0 || best_d > 3 || best_d * 3 > longer) return {};
  return best;
}

std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates) {
  const std::string n = nearest_name(name, candidates);
  return n.empty() ? "" : fmt::format(" (did you mean `{}`?)", n);
}

double as_double(const YAML::Node& node, const std::string& file, const std::string& where) {
  if (!node.IsScalar()) throw LoadError(file, line_of(node), where, "expected a number");
  const std::string& s = node.Scalar();
  for (const char* special : {".nan", ".NaN", ".NAN", ".inf", ".Inf", ".INF", "-.inf", "-.Inf", "-.INF", "+.inf", "nan", "inf", "-inf"}) {
    if (s == special) throw LoadError(file, line_of(node), where, fmt::format("must be finite, got '{}'", s));
  }
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || ptr != s.data() + s.size()) {
    throw LoadError(file, line_of(node), where, fmt::format("expected a number, got '{}'", s));
  }
  if (!std::isfinite(value)) throw LoadError(file, line_of(node), where, fmt::format("must be finite, got '{}'", s));
  return value;
}

std::vector<double> as_doubles(const YAML::Node& node, const std::string& file, const std::string& where,
                               std::initializer_list<std::size_t> sizes) {
  std::string expected;
  for (std::size_t n : sizes) expected += (expected.empty() ? "" : " or ") + std::to_string(n);
  if (!node.IsSequence()) {
    throw LoadError(file, line_of(node), where, fmt::format("expected a list of {} numbers", expected));
  }
  bool ok = false;
  for (std::size_t n : sizes) ok = ok || node.size() == n;
  if (!ok) {
    throw LoadError(file, line_of(node), where,
                    fmt::format("expected a list of {} numbers, got {}", expected, node.size()));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    out.push_back(as_double(node[i], file, fmt::format("{}[{}]", where, i)));
  }
  return out;
}

void MapReader::read(const std::string& key, double* out, bool required) {
  const YAML::Node v = child(key);
  if (!v.IsDefined() || v.IsNull()) {
    if (required && missing_.empty()) missing_ = key;
    return;
  }
  *out = as_double(v, file_, key_path(key));
}

void MapReader::read(const std::string& key, int* out, bool required) {
  double d = 0;
  const bool present = has(key);
  read(key, &d, required);
  if (!present) return;
  if (d != std::floor(d) || std::abs(d) > 1e9) fail(key, fmt::format("expected an integer, got '{}'", node_[key].Scalar()));
  *out = static_cast<int>(d);
}

void MapReader::read(const std::string& key, std::uint64_t* out, bool required) {
  const YAML::Node v = child(key);
  if (!v.IsDefined() || v.IsNull()) {
    if (required && missing_.empty()) missing_ = key;
    return;
  }
  if (!v.IsScalar()) fail(key, "expected a non-negative integer");
  const std::string& s = v.Scalar();
  std::uint64_t value = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || ptr != s.data() + s.size()) fail(key, fmt::format("expected a non-negative integer, got '{}'", s));
  *out = value;
}

void MapReader::read(const std::string& key, bool* out, bool required) {
  const YAML::Node v = child(key);
  if (!v.IsDefined() || v.IsNull()) {
    if (required && missing_.empty()) missing_ = key;
    return;
  }
  if (!v.IsScalar() || (v.Scalar() != "true" && v.Scalar() != "false")) {
    fail(key, fmt::format("expected true or false, got '{}'", v.IsScalar() ? v.Scalar() : "a collection"));
  }
  *out = v.Scalar() == "true";
}

void MapReader::read(const std::string& key, std::string* out, bool required) {
  const YAML::Node v = child(key);
  if (!v.IsDefined() || v.IsNull()) {
    if (required && missing_.empty()) missing_ = key;
    return;
  }
  if (!v.IsScalar()) fail(key, "expected a string");
  // Text must be UTF-8, or saving it would not give it back (found by tests/fuzz/scenario_fuzz).
  if (const std::size_t bad = first_invalid_utf8(v.Scalar()); bad != std::string::npos) {
    fail(key, fmt::format("not valid UTF-8 text (byte {} of the value)", bad + 1));
  }
  *out = v.Scalar();
}

void MapReader::read(const std::string& key, Eigen::Vector2d* out, bool required) {
  const YAML::Node v = child(key);
  if (!v.IsDefined() || v.IsNull()) {
    if (required && missing_.empty()) missing_ = key;
    return;
  }
  const auto d = as_doubles(v, file_, key_path(key), {2});
  *out = Eigen::Vector2d(d[0], d[1]);
}

void MapReader::read(const std::string& key, Eigen::Vector3d* out, bool required) {
  const YAML::Node v = child(key);
  if (!v.IsDefined() || v.IsNull()) {
    if (required && missing_.empty()) missing_ = key;
    return;
  }
  const auto d = as_doubles(v, file_, key_path(key), {3});
  *out = Eigen::Vector3d(d[0], d[1], d[2]);
}

std::string format_double(double value) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), value);
  std::string s(buf, ptr);
  // Keep a decimal point or exponent so the value reads back as a float, not an integer.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

void emit_vector(YAML::Emitter* out, const double* values, std::size_t n) {
  *out << YAML::Flow << YAML::BeginSeq;
  for (std::size_t i = 0; i < n; ++i) *out << YAML::Value << format_double(values[i]);
  *out << YAML::EndSeq;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::filesystem::path target(path);
  // Something that is not a regular file (/dev/null, /dev/full, a FIFO) is written, never replaced.
  std::error_code status_ec;
  const auto status = std::filesystem::status(target, status_ec);
  const bool special = !status_ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status);
  if (special) {
    std::ofstream out(target, std::ios::binary);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("{}: write failed", path));
    return;
  }
  const std::filesystem::path tmp = target.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write (cannot create '{}')", path, tmp.string()));
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw std::runtime_error(fmt::format("{}: write failed", path));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(fmt::format("{}: cannot replace the file: {}", path, ec.message()));
  }
}

}  // namespace ptnav::app
