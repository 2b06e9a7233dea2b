// The spacecraft file (TOML): reading, overrides, checks and conversion to the model's SI
// description. Every key is documented in docs/spacecraft-file.md.
#include "io/spacecraft_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "dsdsa_error.hpp"
#include "io/text_distance.hpp"
#include "model/bryant.hpp"
#include "model/units.hpp"

namespace dsdsa::io {
namespace {

using model::kDeg;
constexpr double kMin = 60.0;

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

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

/// Reads one TOML table against a declared set of keys; every error names the source and
/// the full dotted key.
class Section {
 public:
  Section(const toml::table& t, std::string path, const std::string& source)
      : t_(t), path_(std::move(path)), source_(source) {}

  const std::string& path() const { return path_; }
  std::string key(std::string_view k) const {
    return path_.empty() ? std::string(k) : path_ + "." + std::string(k);
  }

  [[noreturn]] void fail(std::string_view k, const std::string& msg) const {
    throw InputError(source_ + ": " + key(k) + ": " + msg);
  }

  /// Every key present must be one of `allowed`; otherwise names it and the nearest.
  void allow(const std::vector<std::string>& allowed) const {
    for (const auto& [k, v] : t_) {
      const std::string name(k.str());
      if (std::ranges::find(allowed, name) != allowed.end()) continue;
      std::string msg = source_ + ": unknown key '" + key(name) + "'";
      const std::string near = nearestName(name, allowed);
      if (!near.empty()) msg += " (did you mean '" + key(near) + "'?)";
      throw InputError(msg);
    }
  }

  bool has(std::string_view k) const { return t_.contains(k); }

  const toml::node* node(std::string_view k) const { return t_.get(k); }

  double number(std::string_view k) const {
    const toml::node* n = t_.get(k);
    if (!n) fail(k, "missing (a number is required)");
    if (auto v = n->value_exact<double>()) return *v;
    if (auto v = n->value_exact<int64_t>()) return static_cast<double>(*v);
    fail(k, "expected a number, got " + typeName(*n));
  }
  double number(std::string_view k, double fallback) const { return has(k) ? number(k) : fallback; }

  int integer(std::string_view k, int fallback) const {
    const toml::node* n = t_.get(k);
    if (!n) return fallback;
    if (auto v = n->value_exact<int64_t>()) {
      if (*v < -1000000 || *v > 1000000) fail(k, "integer " + std::to_string(*v) + " out of range");
      return static_cast<int>(*v);
    }
    fail(k, "expected an integer, got " + typeName(*n));
  }

  std::string string(std::string_view k) const {
    const toml::node* n = t_.get(k);
    if (!n) fail(k, "missing (a string is required)");
    if (auto v = n->value_exact<std::string>()) return *v;
    fail(k, "expected a string, got " + typeName(*n));
  }
  std::string string(std::string_view k, const std::string& fallback) const {
    return has(k) ? string(k) : fallback;
  }
  std::string choice(std::string_view k, const std::vector<std::string>& options,
                     const std::string& fallback = "") const {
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

  bool boolean(std::string_view k, bool fallback) const {
    const toml::node* n = t_.get(k);
    if (!n) return fallback;
    if (auto v = n->value_exact<bool>()) return *v;
    fail(k, "expected true or false, got " + typeName(*n));
  }

  std::vector<double> numbers(std::string_view k, size_t count) const {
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
        out.push_back(*v);
      else if (auto w = e.value_exact<int64_t>())
        out.push_back(static_cast<double>(*w));
      else
        fail(k, "expected numbers, found " + typeName(e));
    }
    return out;
  }

  std::vector<std::string> strings(std::string_view k, size_t count) const {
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

  /// A sub-table, or nullptr if absent; error if present but not a table.
  const toml::table* table(std::string_view k) const {
    const toml::node* n = t_.get(k);
    if (!n) return nullptr;
    if (const toml::table* t = n->as_table()) return t;
    fail(k, "expected a table ([" + key(k) + "]), got " + typeName(*n));
  }

  Section sub(const toml::table& t, std::string_view k) const {
    return Section(t, key(k), source_);
  }

  const toml::table& raw() const { return t_; }

 private:
  const toml::table& t_;
  std::string path_;
  const std::string& source_;
};

/// Axis names as unit vectors: body axes "+x0" .. "-z0" (suffix "0") or orbital axes
/// "+X" .. "-Z" (suffix "").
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

model::SlewAxis readSlew(const Section& s) {
  const std::string mode = s.choice("mode", {"held", "free", "prescribed"});
  model::SlewAxis ax;
  if (mode == "held") {
    s.allow({"mode", "angle_deg"});
    ax.mode = model::AxisMode::Held;
    ax.profile = model::Profile::constant(s.number("angle_deg", 0.0) * kDeg);
    return ax;
  }
  if (mode == "free") {
    s.allow({"mode"});
    ax.mode = model::AxisMode::Free;
    return ax;
  }
  ax.mode = model::AxisMode::Prescribed;
  const std::string profile = s.choice("profile", {"sinusoidal", "constant_rate", "rotation"});
  const bool failed = s.boolean("failed", false);
  if (profile == "rotation") {
    s.allow({"mode", "profile", "from_deg", "rate_deg_per_min", "start_min", "failed"});
    const double v0 = s.number("from_deg", 0.0) * kDeg;
    ax.profile = failed ? model::Profile::constant(0.0)
                        : model::Profile::rotation(v0, s.number("rate_deg_per_min") * kDeg / kMin,
                                                   s.number("start_min", 0.0) * kMin);
    return ax;
  }
  s.allow({"mode", "profile", "from_deg", "to_deg", "start_min", "duration_min", "failed"});
  const double v0 = s.number("from_deg") * kDeg, v1 = s.number("to_deg") * kDeg;
  const double t0 = s.number("start_min", 0.0) * kMin, T = s.number("duration_min") * kMin;
  if (failed) {
    // docs/model.md section 4 [choice]: a failed slew keeps the nominal orientation (angle 0).
    ax.profile = model::Profile::constant(0.0);
  } else if (profile == "sinusoidal") {
    ax.profile = model::Profile::sinusoidal(v0, v1, t0, T);
  } else {
    ax.profile = model::Profile::constantRate(v0, v1, t0, T);
  }
  return ax;
}

const std::vector<std::string> kBeamKeys = {"ei_x_nm2", "ei_y_nm2", "modes_x", "modes_y"};
const std::vector<std::string> kPlateKeys = {"width_m", "planform", "d_nm", "poisson",
                                             "plate_modes"};

model::Appendage readAppendage(const Section& s) {
  std::vector<std::string> allowed = {
      "name",    "type",   "mass_kg",   "length_m",        "deployed_m",
      "hinge_m", "z_axis", "y_axis",    "orientation_deg", "slew_x",
      "slew_y",  "slew_z", "deployment"};
  allowed.insert(allowed.end(), kBeamKeys.begin(), kBeamKeys.end());
  allowed.insert(allowed.end(), kPlateKeys.begin(), kPlateKeys.end());
  s.allow(allowed);

  model::Appendage a;
  a.name = s.string("name", "");
  const std::string type = s.choice("type", {"beam", "plate"});
  const bool plate = type == "plate";
  for (const auto& k : plate ? kBeamKeys : kPlateKeys)
    if (s.has(k))
      s.fail(k, std::string("is a key of a ") + (plate ? "beam" : "plate") +
                    " (this appendage has type = \"" + type + "\")");
  a.kind = plate ? model::AppendageKind::Plate : model::AppendageKind::Beam;
  a.mass_kg = s.number("mass_kg");
  a.length_m = s.number("length_m");
  const auto hinge = s.numbers("hinge_m", 3);
  a.hinge_body_m = {hinge[0], hinge[1], hinge[2]};

  // The appendage frame in body axes: z_axis and y_axis, or a Bryant rotation.
  const bool by_axes = s.has("z_axis") || s.has("y_axis");
  if (by_axes && s.has("orientation_deg"))
    s.fail("orientation_deg", "give either z_axis and y_axis or orientation_deg, not both");
  if (by_axes) {
    const Eigen::Vector3d z = axisVector(s, "z_axis", s.string("z_axis"), "0");
    const Eigen::Vector3d y = axisVector(s, "y_axis", s.string("y_axis"), "0");
    if (std::abs(z.dot(y)) > 0.5)
      s.fail("y_axis", "must be normal to z_axis (both are along the same body axis)");
    a.nominal_orientation.col(0) = y.cross(z);
    a.nominal_orientation.col(1) = y;
    a.nominal_orientation.col(2) = z;
  } else if (s.has("orientation_deg")) {
    const auto o = s.numbers("orientation_deg", 3);
    a.nominal_orientation = model::bryantMatrix(o[0] * kDeg, o[1] * kDeg, o[2] * kDeg).transpose();
  } else {
    s.fail("z_axis", "missing (give z_axis and y_axis, or orientation_deg)");
  }

  if (plate) {
    a.width_m = s.number("width_m");
    a.planform = s.choice("planform", {"rectangle", "diamond"}, "rectangle") == "diamond"
                     ? model::Planform::Diamond
                     : model::Planform::Rectangle;
    a.d_nm = s.number("d_nm", 0.0);
    a.poisson = s.number("poisson", 0.3);
    if (const toml::node* n = s.node("plate_modes")) {
      const toml::array* arr = n->as_array();
      if (!arr) s.fail("plate_modes", "expected an array of [j, k] pairs, got " + typeName(*n));
      for (const toml::node& e : *arr) {
        const toml::array* pair = e.as_array();
        if (!pair || pair->size() != 2 || !(*pair)[0].is_integer() || !(*pair)[1].is_integer())
          s.fail("plate_modes", "expected an array of [j, k] integer pairs, e.g. [[1, 0]]");
        a.plate_modes.push_back({static_cast<int>(*(*pair)[0].value<int64_t>()),
                                 static_cast<int>(*(*pair)[1].value<int64_t>())});
      }
    }
  } else {
    a.ei_x_nm2 = s.number("ei_x_nm2", 0.0);
    a.ei_y_nm2 = s.number("ei_y_nm2", 0.0);
    a.modes_x = s.integer("modes_x", 0);
    a.modes_y = s.integer("modes_y", 0);
  }

  const char* axis[3] = {"slew_x", "slew_y", "slew_z"};
  for (int k = 0; k < 3; ++k)
    if (const toml::table* t = s.table(axis[k])) a.slew[k] = readSlew(s.sub(*t, axis[k]));

  if (const toml::table* t = s.table("deployment")) {
    if (s.has("deployed_m"))
      s.fail("deployed_m", "give either deployed_m (a fixed length) or a [deployment] table");
    const Section d = s.sub(*t, "deployment");
    d.allow({"from_m", "to_m", "start_min", "duration_min", "failed"});
    const double l0 = d.number("from_m");
    if (d.boolean("failed", false)) {
      // docs/model.md section 4 [choice]: a failed deployment keeps its initial length.
      for (const char* k : {"to_m", "duration_min"}) (void)d.number(k);
      a.length = model::Profile::constant(l0);
    } else {
      a.length = model::Profile::constantRate(
          l0, d.number("to_m"), d.number("start_min", 0.0) * kMin, d.number("duration_min") * kMin);
    }
  } else {
    a.length = model::Profile::constant(s.number("deployed_m", a.length_m));
  }
  return a;
}

RunSettings readRun(const Section& s) {
  s.allow({"theta_end_deg", "orbits", "step_deg", "rtol", "atol", "method", "angle_limit_deg",
           "atol_angle", "atol_modal_m"});
  RunSettings r;
  if (s.has("theta_end_deg") && s.has("orbits"))
    s.fail("orbits", "give either theta_end_deg or orbits, not both");
  if (s.has("theta_end_deg")) r.theta_end_deg = s.number("theta_end_deg");
  if (s.has("orbits")) r.theta_end_deg = 360.0 * s.number("orbits");
  r.step_deg = s.number("step_deg", r.step_deg);
  r.rtol = s.number("rtol", r.rtol);
  r.atol = s.number("atol", r.atol);
  r.method = s.choice("method", {"auto", "bdf", "erk8", "dopri5", "rkf78", "rosenbrock4"},
                      r.method);
  r.atol_angle = s.number("atol_angle", r.atol_angle);
  r.atol_modal_m = s.number("atol_modal_m", r.atol_modal_m);
  if (!(r.atol_angle >= 0) || !std::isfinite(r.atol_angle))
    s.fail("atol_angle", num(r.atol_angle) + " is not allowed (must be >= 0; 0: atol)");
  if (!(r.atol_modal_m > 0) || !std::isfinite(r.atol_modal_m))
    s.fail("atol_modal_m", num(r.atol_modal_m) + " is not allowed (must be > 0)");
  r.angle_limit_deg = s.number("angle_limit_deg", r.angle_limit_deg);
  if (!(r.theta_end_deg > 0) || !std::isfinite(r.theta_end_deg))
    s.fail(s.has("orbits") ? "orbits" : "theta_end_deg",
           num(r.theta_end_deg) + " deg is not allowed (must be > 0)");
  if (!(r.step_deg > 0) || !std::isfinite(r.step_deg))
    s.fail("step_deg", num(r.step_deg) + " is not allowed (must be > 0)");
  if (!(r.rtol > 0) || r.rtol >= 1)
    s.fail("rtol", num(r.rtol) + " is not allowed (must be in (0, 1))");
  if (!(r.atol > 0) || !std::isfinite(r.atol))
    s.fail("atol", num(r.atol) + " is not allowed (must be > 0)");
  if (!(r.angle_limit_deg >= 0) || !std::isfinite(r.angle_limit_deg))
    s.fail("angle_limit_deg",
           num(r.angle_limit_deg) + " is not allowed (must be >= 0; 0: no limit)");
  return r;
}

/// Splits "a.b[2].c" into segments {"a", "b", "[2]", "c"}-like pairs (name, index or -1).
struct PathPart {
  std::string name;
  int index = -1;  ///< 1-based array element, -1 for none
};

std::vector<PathPart> splitPath(const std::string& path, const std::string& what) {
  std::vector<PathPart> parts;
  std::istringstream in(path);
  for (std::string seg; std::getline(in, seg, '.');) {
    PathPart p;
    const auto br = seg.find('[');
    if (br != std::string::npos) {
      if (seg.back() != ']') throw InputError(what + ": bad key path '" + path + "'");
      try {
        size_t used = 0;
        const std::string idx = seg.substr(br + 1, seg.size() - br - 2);
        p.index = std::stoi(idx, &used);
        if (used != idx.size() || p.index < 1) throw std::invalid_argument("index");
      } catch (const std::exception&) {
        throw InputError(what + ": bad index in '" + seg +
                         "' (appendages count from 1, e.g. appendage[1])");
      }
      seg = seg.substr(0, br);
    }
    if (seg.empty()) throw InputError(what + ": bad key path '" + path + "'");
    p.name = seg;
    parts.push_back(p);
  }
  if (parts.empty()) throw InputError(what + ": empty key path");
  return parts;
}

/// Applies "key.path=value" (value in TOML syntax) to the document.
void applyOverride(toml::table& doc, const std::string& text) {
  const std::string what = "--set " + text;
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw InputError(what + ": expected key.path=value");
  std::string path = text.substr(0, eq), value = text.substr(eq + 1);
  auto trim = [](std::string& s) {
    s.erase(0, s.find_first_not_of(" \t"));
    s.erase(s.find_last_not_of(" \t") + 1);
  };
  trim(path);
  trim(value);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value, std::string_view("--set"));
  } catch (const toml::parse_error& e) {
    throw InputError(what + ": the value is not TOML (" + std::string(e.description()) +
                     "; strings need quotes, e.g. method=\"rkf78\")");
  }
  const toml::node* v = parsed.get("v");
  if (!v) throw InputError(what + ": no value");

  const auto parts = splitPath(path, what);
  toml::table* t = &doc;
  for (size_t i = 0; i < parts.size(); ++i) {
    const PathPart& p = parts[i];
    const bool last = i + 1 == parts.size();
    toml::node* n = t->get(p.name);
    if (p.index > 0) {
      toml::array* arr = n ? n->as_array() : nullptr;
      if (!arr) throw InputError(what + ": '" + p.name + "' is not an array of tables in the file");
      if (static_cast<size_t>(p.index) > arr->size())
        throw InputError(what + ": " + p.name + "[" + std::to_string(p.index) +
                         "] does not exist (the file has " + std::to_string(arr->size()) + ")");
      toml::node& e = (*arr)[static_cast<size_t>(p.index - 1)];
      if (last) {
        throw InputError(what + ": cannot replace a whole array element; set one of its keys");
      }
      t = e.as_table();
      if (!t)
        throw InputError(what + ": " + p.name + "[" + std::to_string(p.index) + "] is not a table");
      continue;
    }
    if (last) {
      t->insert_or_assign(p.name, *v);
      return;
    }
    if (!n) {
      t->insert(p.name, toml::table{});
      n = t->get(p.name);
    }
    if (n->is_array_of_tables())
      throw InputError(what + ": '" + p.name + "' is an array; name the element, e.g. " + p.name +
                       "[1]");
    t = n->as_table();
    if (!t) throw InputError(what + ": '" + p.name + "' is not a table");
  }
}

}  // namespace

std::string fnv1a64Hex(std::string_view text) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

namespace {

/// One "[initial]" key as written: the coordinate it names and its unit class.
struct InitialKey {
  std::string key, coordinate;
  bool angle = false, rate = false;
};

/// "[initial]" keys: <coordinate>_deg / _m and their rates _rate_deg_per_deg / _rate_m_per_rad.
std::vector<InitialKey> readInitial(const Section& s, SpacecraftFile& f) {
  std::vector<InitialKey> keys;
  for (const auto& [k, v] : s.raw()) {
    const std::string key(k.str());
    InitialKey ik{key, "", false, false};
    auto ends = [&](const std::string& suffix) {
      if (key.size() > suffix.size() &&
          key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0) {
        ik.coordinate = key.substr(0, key.size() - suffix.size());
        return true;
      }
      return false;
    };
    if (ends("_rate_deg_per_deg")) {
      ik.angle = ik.rate = true;
      f.initial_qd[ik.coordinate] = s.number(key) * kDeg / kDeg;  // deg per deg = rad per rad
    } else if (ends("_rate_m_per_rad")) {
      ik.rate = true;
      f.initial_qd[ik.coordinate] = s.number(key);
    } else if (ends("_deg")) {
      ik.angle = true;
      f.initial_q[ik.coordinate] = s.number(key) * kDeg;
    } else if (ends("_m")) {
      f.initial_q[ik.coordinate] = s.number(key);
    } else {
      ik.coordinate = key;  // no unit suffix: reported with the valid names by checkInitialNames
    }
    keys.push_back(ik);
  }
  return keys;
}

/// Every initial key must name a coordinate of the layout, with the unit of its kind.
void checkInitialNames(const std::string& source, const std::vector<InitialKey>& keys,
                       const model::CoordinateLayout& layout) {
  std::vector<std::string> valid;
  for (int i = 0; i < layout.size; ++i) {
    const std::string& n = layout.names[static_cast<size_t>(i)];
    valid.push_back(layout.columnName(i));
    valid.push_back(n + (layout.isAngle(i) ? "_rate_deg_per_deg" : "_rate_m_per_rad"));
  }
  for (const InitialKey& k : keys) {
    if (std::ranges::find(valid, k.key) != valid.end()) continue;
    const int index = layout.indexOf(k.coordinate);
    const bool known = index >= 0 && k.coordinate != k.key;
    std::string msg = source + ": ";
    if (known) {
      msg += "initial." + k.key + ": '" + k.coordinate + "' is " +
             (layout.isAngle(index) ? "an angle: use _deg (rates _rate_deg_per_deg)"
                                    : "a modal coordinate: use _m (rates _rate_m_per_rad)");
    } else {
      msg += "unknown key 'initial." + k.key + "'";
      msg += k.coordinate == k.key ? std::string(
                                         " (an initial value is <coordinate>_deg or _m, rates "
                                         "_rate_deg_per_deg or _rate_m_per_rad)")
                                   : ": this spacecraft has no coordinate '" + k.coordinate + "'";
      const std::string near = nearestName(k.key, valid);
      if (!near.empty()) msg += " (did you mean 'initial." + near + "'?)";
    }
    throw InputError(msg);
  }
}

}  // namespace

SpacecraftFile parseSpacecraftFile(std::string_view text, const std::string& source,
                                   const std::vector<std::string>& overrides) {
  SpacecraftFile f;
  f.source = source;
  f.content_hash = fnv1a64Hex(text);
  toml::table doc;
  try {
    doc = toml::parse(text, std::string_view(source));
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(source + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) + ": " +
                     std::string(e.description()));
  }
  for (const std::string& o : overrides) applyOverride(doc, o);

  const Section top(doc, "", f.source);
  top.allow({"title", "gravity_gradient", "orbit", "central_body", "appendage", "initial", "run"});
  f.title = top.string("title", "");
  model::SpacecraftDescription& d = f.description;
  d.gravity_gradient = top.boolean("gravity_gradient", true);

  const toml::table* orbit = top.table("orbit");
  if (!orbit) throw InputError(f.source + ": [orbit]: missing table (eccentricity, period_min)");
  {
    const Section s = top.sub(*orbit, "orbit");
    s.allow({"eccentricity", "period_min", "true_anomaly_deg"});
    d.orbit.eccentricity = s.number("eccentricity");
    d.orbit.period_s = s.number("period_min") * kMin;
    d.orbit.initial_true_anomaly_rad = s.number("true_anomaly_deg", 0.0) * kDeg;
  }

  const toml::table* body = top.table("central_body");
  if (!body)
    throw InputError(f.source +
                     ": [central_body]: missing table (mass_kg, j1_kgm2, j2_kgm2, j3_kgm2)");
  {
    const Section s = top.sub(*body, "central_body");
    s.allow({"mass_kg", "j1_kgm2", "j2_kgm2", "j3_kgm2", "length_m", "reference", "reference_deg"});
    d.body.mass_kg = s.number("mass_kg");
    d.body.J_body_kgm2 = {s.number("j1_kgm2"), s.number("j2_kgm2"), s.number("j3_kgm2")};
    d.body.length_m = s.number("length_m", 0.0);
    if (s.has("reference") && s.has("reference_deg"))
      s.fail("reference_deg", "give either reference (axes) or reference_deg (angles), not both");
    if (s.has("reference")) {
      const auto axes = s.strings("reference", 3);
      for (int i = 0; i < 3; ++i)
        d.body.reference_orientation.row(i) = axisVector(s, "reference", axes[i], "").transpose();
      if (std::abs(d.body.reference_orientation.determinant() - 1.0) > 1e-12)
        s.fail("reference",
               "[\"" + axes[0] + "\", \"" + axes[1] + "\", \"" + axes[2] +
                   "\"] is not a right-handed set of distinct axes (x0 x y0 must be z0)");
    } else if (s.has("reference_deg")) {
      const auto a = s.numbers("reference_deg", 3);
      d.body.reference_orientation = model::bryantMatrix(a[0] * kDeg, a[1] * kDeg, a[2] * kDeg);
    }
  }

  if (const toml::node* n = top.node("appendage")) {
    const toml::array* arr = n->as_array();
    if (!arr || !n->is_array_of_tables())
      top.fail("appendage", "expected [[appendage]] tables, got " + typeName(*n));
    for (size_t i = 0; i < arr->size(); ++i)
      d.appendages.push_back(readAppendage(
          Section(*(*arr)[i].as_table(), "appendage[" + std::to_string(i + 1) + "]", f.source)));
  }

  std::vector<InitialKey> initial_keys;
  if (const toml::table* t = top.table("initial"))
    initial_keys = readInitial(top.sub(*t, "initial"), f);
  if (const toml::table* t = top.table("run")) f.run = readRun(top.sub(*t, "run"));

  // The model's checks, named by file and key; then the initial coordinates' names.
  try {
    const model::Spacecraft sc(d);
    checkInitialNames(f.source, initial_keys, sc.layout());
  } catch (const InputError& e) {
    const std::string msg = e.what();
    if (msg.rfind(f.source + ":", 0) == 0) throw;
    throw InputError(f.source + ": " + msg);
  }
  return f;
}

SpacecraftFile loadSpacecraftFile(const std::string& path,
                                  const std::vector<std::string>& overrides) {
  std::string text;
  if (path == "-") {
    text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
    return parseSpacecraftFile(text, "-", overrides);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file");
  text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path + ": cannot read the file");
  return parseSpacecraftFile(text, path, overrides);
}

model::State initialState(const model::Spacecraft& sc, const SpacecraftFile& f) {
  model::State s;
  s.theta = sc.orbit().initial_true_anomaly_rad;
  const int n = sc.dof();
  s.q = Eigen::VectorXd::Zero(n);
  s.qd = Eigen::VectorXd::Zero(n);
  const auto& names = sc.layout().names;
  auto index = [&](const std::string& name) {
    const auto it = std::ranges::find(names, name);
    if (it == names.end())
      throw InputError(f.source + ": initial: this spacecraft has no coordinate '" + name + "'");
    return static_cast<int>(it - names.begin());
  };
  for (const auto& [name, v] : f.initial_q) s.q[index(name)] = v;
  for (const auto& [name, v] : f.initial_qd) s.qd[index(name)] = v;
  return s;
}

}  // namespace dsdsa::io
