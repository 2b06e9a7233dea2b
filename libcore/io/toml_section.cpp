#include "io/toml_section.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "dsdsa_error.hpp"
#include "io/text_distance.hpp"
#include "model/limits.hpp"
#include "number_text.hpp"

namespace dsdsa::io {

std::string typeName(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

std::string Section::key(std::string_view k) const {
  return path_.empty() ? std::string(k) : path_ + "." + std::string(k);
}

void Section::fail(std::string_view k, const std::string& msg) const {
  throw InputError(source_ + ": " + key(k) + ": " + msg);
}

void Section::allow(const std::vector<std::string>& allowed) const {
  for (const auto& [k, v] : t_) {
    const std::string name(k.str());
    if (std::ranges::find(allowed, name) != allowed.end()) continue;
    std::string msg = source_ + ": unknown key '" + key(name) + "'";
    const std::string near = nearestName(name, allowed);
    if (!near.empty()) msg += " (did you mean '" + key(near) + "'?)";
    throw InputError(msg);
  }
}

double Section::finite(std::string_view k, double v) const {
  if (std::isfinite(v)) return v;
  fail(k, numberText(v) + " is not allowed (a finite number is required)");
}

double Section::number(std::string_view k) const {
  const toml::node* n = t_.get(k);
  if (!n) fail(k, "missing (a number is required)");
  if (auto v = n->value_exact<double>()) return finite(k, *v);
  if (auto v = n->value_exact<int64_t>()) return static_cast<double>(*v);
  fail(k, "expected a number, got " + typeName(*n));
}

double Section::seconds(std::string_view k) const {
  const double minutes = number(k);
  if (std::abs(minutes) > model::kMaxTime_min)
    fail(k, numberText(minutes) + " min is beyond the allowed range (at most " +
                numberText(model::kMaxTime_min) + " min)");
  return minutes * model::kMin;
}

int Section::integer(std::string_view k, int fallback) const {
  const toml::node* n = t_.get(k);
  if (!n) return fallback;
  if (auto v = n->value_exact<int64_t>()) {
    if (*v < -1000000 || *v > 1000000) fail(k, "integer " + std::to_string(*v) + " out of range");
    return static_cast<int>(*v);
  }
  fail(k, "expected an integer, got " + typeName(*n));
}

std::string Section::string(std::string_view k) const {
  const toml::node* n = t_.get(k);
  if (!n) fail(k, "missing (a string is required)");
  if (auto v = n->value_exact<std::string>()) return *v;
  fail(k, "expected a string, got " + typeName(*n));
}

std::string Section::choice(std::string_view k, const std::vector<std::string>& options,
                            const std::string& fallback) const {
  if (!has(k) && !fallback.empty()) return fallback;
  std::string v = string(k);
  if (std::ranges::find(options, v) != options.end()) return v;
  std::string list;
  for (const auto& o : options) list += (list.empty() ? "\"" : ", \"") + o + "\"";
  std::string msg = "\"" + v + "\" is not one of " + list;
  const std::string near = nearestName(v, options);
  if (!near.empty()) msg += " (did you mean \"" + near + "\"?)";
  fail(k, msg);
}

bool Section::boolean(std::string_view k, bool fallback) const {
  const toml::node* n = t_.get(k);
  if (!n) return fallback;
  if (auto v = n->value_exact<bool>()) return *v;
  fail(k, "expected true or false, got " + typeName(*n));
}

std::vector<double> Section::numbers(std::string_view k, size_t count) const {
  const toml::node* n = t_.get(k);
  if (!n) fail(k, "missing (an array of " + std::to_string(count) + " numbers is required)");
  const toml::array* a = n->as_array();
  if (!a)
    fail(k, "expected an array of " + std::to_string(count) + " numbers, got " + typeName(*n));
  if (a->size() != count)
    fail(k, "expected " + std::to_string(count) + " numbers, got " + std::to_string(a->size()));
  std::vector<double> out;
  for (const toml::node& e : *a) {
    if (auto v = e.value_exact<double>())
      out.push_back(finite(k, *v));
    else if (auto w = e.value_exact<int64_t>())
      out.push_back(static_cast<double>(*w));
    else
      fail(k, "expected numbers, found " + typeName(e));
  }
  return out;
}

std::vector<std::string> Section::strings(std::string_view k, size_t count) const {
  const toml::node* n = t_.get(k);
  if (!n) fail(k, "missing (an array of " + std::to_string(count) + " strings is required)");
  const toml::array* a = n->as_array();
  if (!a)
    fail(k, "expected an array of " + std::to_string(count) + " strings, got " + typeName(*n));
  if (a->size() != count)
    fail(k, "expected " + std::to_string(count) + " strings, got " + std::to_string(a->size()));
  std::vector<std::string> out;
  for (const toml::node& e : *a) {
    if (auto v = e.value_exact<std::string>())
      out.push_back(*v);
    else
      fail(k, "expected strings, found " + typeName(e));
  }
  return out;
}

const toml::table* Section::table(std::string_view k) const {
  const toml::node* n = t_.get(k);
  if (!n) return nullptr;
  if (const toml::table* t = n->as_table()) return t;
  fail(k, "expected a table ([" + key(k) + "]), got " + typeName(*n));
}

Eigen::Vector3d axisVector(const Section& s, std::string_view k, const std::string& text,
                           const std::string& suffix) {
  const std::string letters = suffix.empty() ? "XYZ" : "xyz";
  if (text.size() == 2 + suffix.size() && (text[0] == '+' || text[0] == '-') &&
      text.substr(2) == suffix) {
    const auto pos = letters.find(text[1]);
    if (pos != std::string::npos) {
      Eigen::Vector3d v = Eigen::Vector3d::Zero();
      v[static_cast<int>(pos)] = text[0] == '+' ? 1.0 : -1.0;
      return v;
    }
  }
  const std::string expect = suffix.empty()
                                 ? "\"+X\", \"-X\", \"+Y\", \"-Y\", \"+Z\" or \"-Z\""
                                 : "\"+x0\", \"-x0\", \"+y0\", \"-y0\", \"+z0\" or \"-z0\"";
  s.fail(k, "\"" + text + "\" is not an axis (expected " + expect + ")");
}

}  // namespace dsdsa::io
