#pragma once
// The generic reader of one TOML table of the spacecraft file: typed keys with defaults,
// the set of allowed keys with "did you mean" suggestions, and errors that name the file and
// the full dotted key (docs/spacecraft-file.md, "Errors"). Numbers must be finite.
#include <toml++/toml.h>

#include <Eigen/Dense>
#include <string>
#include <string_view>
#include <vector>

namespace dsdsa::io {

/// "a table", "an integer", ... for messages.
std::string typeName(const toml::node& n);

/// Reads one TOML table against a declared set of keys; every error names the source and
/// the full dotted key.
class Section {
 public:
  Section(const toml::table& t, std::string path, const std::string& source)
      : t_(t), path_(std::move(path)), source_(source) {}

  const std::string& path() const { return path_; }
  const std::string& source() const { return source_; }
  /// The full dotted key of k, e.g. "appendage[1].mass_kg".
  std::string key(std::string_view k) const;

  [[noreturn]] void fail(std::string_view k, const std::string& msg) const;

  /// Every key present must be one of `allowed`; otherwise names it and the nearest.
  void allow(const std::vector<std::string>& allowed) const;

  bool has(std::string_view k) const { return t_.contains(k); }
  const toml::node* node(std::string_view k) const { return t_.get(k); }

  /// A finite number (integer or floating point); InputError if missing, not a number, nan
  /// or infinite.
  double number(std::string_view k) const;
  double number(std::string_view k, double fallback) const { return has(k) ? number(k) : fallback; }
  /// A time in minutes, number(k) within +-model::kMaxTime_min (a larger one overflows in
  /// seconds), returned in seconds.
  double seconds(std::string_view k) const;
  double seconds(std::string_view k, double fallback_s) const {
    return has(k) ? seconds(k) : fallback_s;
  }
  int integer(std::string_view k, int fallback) const;
  std::string string(std::string_view k) const;
  std::string string(std::string_view k, const std::string& fallback) const {
    return has(k) ? string(k) : fallback;
  }
  /// One of `options` (the nearest suggested otherwise); `fallback` when absent, if given.
  std::string choice(std::string_view k, const std::vector<std::string>& options,
                     const std::string& fallback = "") const;
  bool boolean(std::string_view k, bool fallback) const;
  /// An array of exactly `count` finite numbers.
  std::vector<double> numbers(std::string_view k, size_t count) const;
  std::vector<std::string> strings(std::string_view k, size_t count) const;

  /// A sub-table, or nullptr if absent; error if present but not a table.
  const toml::table* table(std::string_view k) const;
  Section sub(const toml::table& t, std::string_view k) const {
    return Section(t, key(k), source_);
  }
  const toml::table& raw() const { return t_; }

 private:
  double finite(std::string_view k, double v) const;

  const toml::table& t_;
  std::string path_;
  const std::string& source_;
};

/// Axis names as unit vectors: body axes "+x0" .. "-z0" (suffix "0") or orbital axes
/// "+X" .. "-Z" (suffix ""); an error on key k of s otherwise.
Eigen::Vector3d axisVector(const Section& s, std::string_view k, const std::string& text,
                           const std::string& suffix);

}  // namespace dsdsa::io
