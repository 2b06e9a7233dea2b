#include "io/appendage_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "dsdsa_error.hpp"
#include "io/maneuver_reader.hpp"
#include "model/appendage_kind.hpp"
#include "model/bryant.hpp"
#include "model/units.hpp"
#include "number_text.hpp"

namespace dsdsa::io {
namespace {

using model::AppendageKindModel;
using model::kDeg;
using model::KeyType;
using model::ParameterKey;

const std::vector<std::string> kCommonKeys = {
    "name",    "type",   "mass_kg",    "length_m",        "deployed_m",
    "hinge_m", "z_axis", "y_axis",     "orientation_deg", "slew_x",
    "slew_y",  "slew_z", "deployment", "geometric_stiffening", "damping_ratio", "translation"};

void addUnique(std::vector<std::string>& list, const std::string& s) {
  if (std::ranges::find(list, s) == list.end()) list.push_back(s);
}

bool ownsKey(const AppendageKindModel& kind, const std::string& key) {
  return std::ranges::any_of(kind.keys(), [&](const ParameterKey& k) { return k.name == key; });
}

/// The kind for `type = "..."`: the first registered kind of that file type.
const AppendageKindModel& kindOfType(const Section& s) {
  std::vector<std::string> types;
  for (const AppendageKindModel* k : model::appendageKinds())
    addUnique(types, std::string(k->fileType()));
  const std::string type = s.choice("type", types);
  const AppendageKindModel* kind = nullptr;
  for (const AppendageKindModel* k : model::appendageKinds())
    if (!kind && k->fileType() == type) kind = k;
  // A key of another type is an error that names the type it belongs to.
  for (const AppendageKindModel* other : model::appendageKinds()) {
    if (other->fileType() == type) continue;
    for (const ParameterKey& k : other->keys())
      if (s.has(k.name) && !ownsKey(*kind, k.name))
        s.fail(k.name, "is a key of a " + std::string(other->fileType()) +
                           " (this appendage has type = \"" + type + "\")");
  }
  return *kind;
}

std::vector<model::PlateMode> readModePairs(const Section& s, const std::string& key) {
  std::vector<model::PlateMode> modes;
  const toml::node* n = s.node(key);
  if (!n) return modes;
  const toml::array* arr = n->as_array();
  if (!arr) s.fail(key, "expected an array of [j, k] pairs, got " + typeName(*n));
  for (const toml::node& e : *arr) {
    const toml::array* pair = e.as_array();
    if (!pair || pair->size() != 2 || !(*pair)[0].is_integer() || !(*pair)[1].is_integer())
      s.fail(key, "expected an array of [j, k] integer pairs, e.g. [[1, 0]]");
    modes.push_back({static_cast<int>(*(*pair)[0].value<int64_t>()),
                     static_cast<int>(*(*pair)[1].value<int64_t>())});
  }
  return modes;
}

/// One key of the kind into its field of the appendage (ParameterKey).
void readKindKey(const Section& s, const ParameterKey& k, model::Appendage& a) {
  if (k.required && !s.has(k.name)) {
    const char* what[] = {"a number", "an integer", "a string", "an array of [j, k] pairs"};
    s.fail(k.name, std::string("missing (") + what[static_cast<int>(k.type)] + " is required)");
  }
  switch (k.type) {
    case KeyType::Number:
      a.*std::get<double model::Appendage::*>(k.field) = s.number(k.name, k.default_value);
      return;
    case KeyType::Integer:
      a.*std::get<int model::Appendage::*>(k.field) =
          s.integer(k.name, static_cast<int>(k.default_value));
      return;
    case KeyType::Choice: {
      std::vector<std::string> texts;
      for (const auto& c : k.choices) texts.push_back(c.first);
      const std::string v = s.choice(k.name, texts, texts[static_cast<size_t>(k.default_value)]);
      const auto it = std::ranges::find(texts, v);
      a.*std::get<model::Planform model::Appendage::*>(k.field) =
          k.choices[static_cast<size_t>(it - texts.begin())].second;
      return;
    }
    case KeyType::ModePairs:
      a.*std::get<std::vector<model::PlateMode> model::Appendage::*>(k.field) =
          readModePairs(s, k.name);
      return;
  }
}

/// The nominal appendage frame C_i0 in body axes: z_axis and y_axis, or a Bryant rotation.
Eigen::Matrix3d readFrame(const Section& s) {
  const bool by_axes = s.has("z_axis") || s.has("y_axis");
  if (by_axes && s.has("orientation_deg"))
    s.fail("orientation_deg", "give either z_axis and y_axis or orientation_deg, not both");
  Eigen::Matrix3d C = Eigen::Matrix3d::Identity();
  if (by_axes) {
    const Eigen::Vector3d z = axisVector(s, "z_axis", s.string("z_axis"), "0");
    const Eigen::Vector3d y = axisVector(s, "y_axis", s.string("y_axis"), "0");
    if (std::abs(z.dot(y)) > 0.5)
      s.fail("y_axis", "must be normal to z_axis (both are along the same body axis)");
    C.col(0) = y.cross(z);
    C.col(1) = y;
    C.col(2) = z;
  } else if (s.has("orientation_deg")) {
    const auto o = s.numbers("orientation_deg", 3);
    C = model::bryantMatrix(o[0] * kDeg, o[1] * kDeg, o[2] * kDeg).transpose();
  } else {
    s.fail("z_axis", "missing (give z_axis and y_axis, or orientation_deg)");
  }
  return C;
}

/// "file:line: key: msg" for the value of key k (toml++ keeps each parsed node's line).
[[noreturn]] void failAt(const Section& s, std::string_view k, const toml::node& n,
                         const std::string& msg) {
  const auto line = n.source().begin.line;  // 0 when unknown (a document with overrides)
  throw InputError(s.source() + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                   s.key(k) + ": " + msg);
}

/// damping_ratio: one number for every mode or an array of one per mode, each finite and
/// >= 0 (docs/model.md section 3.7); empty when absent.
std::vector<double> readDamping(const Section& s, const model::Appendage& a) {
  const toml::node* n = s.node("damping_ratio");
  if (!n) return {};
  const size_t modes = model::kindModelOf(a, s.path()).modes(a).size();
  auto value = [&](const toml::node& e) {
    std::optional<double> v = e.value_exact<double>();
    if (!v)
      if (auto i = e.value_exact<int64_t>()) v = static_cast<double>(*i);
    if (!v) failAt(s, "damping_ratio", e, "expected a number, got " + typeName(e));
    if (!std::isfinite(*v) || *v < 0.0)
      failAt(s, "damping_ratio", e,
             numberText(*v) + " is not allowed (a finite number >= 0 is required)");
    return *v;
  };
  if (const toml::array* arr = n->as_array()) {
    if (arr->size() != modes)
      failAt(s, "damping_ratio", *n,
             "has " + std::to_string(arr->size()) + " entries; the appendage has " +
                 std::to_string(modes) + " modes (give one number, or one per mode)");
    std::vector<double> z;
    for (const toml::node& e : *arr) z.push_back(value(e));
    return z;
  }
  return std::vector<double>(modes, value(*n));
}

}  // namespace

model::Appendage readAppendage(const Section& s) {
  std::vector<std::string> allowed = kCommonKeys;
  for (const AppendageKindModel* k : model::appendageKinds())
    for (const ParameterKey& key : k->keys()) addUnique(allowed, key.name);
  s.allow(allowed);

  model::Appendage a;
  a.name = s.string("name", "");
  const AppendageKindModel& kind = kindOfType(s);
  a.kind = kind.kind();
  a.mass_kg = s.number("mass_kg");
  a.length_m = s.number("length_m");
  const auto hinge = s.numbers("hinge_m", 3);
  a.hinge_body_m = {hinge[0], hinge[1], hinge[2]};
  a.nominal_orientation = readFrame(s);
  for (const ParameterKey& k : kind.keys()) readKindKey(s, k, a);
  a.geometric_stiffening = s.boolean("geometric_stiffening", true);

  const char* axis[3] = {"slew_x", "slew_y", "slew_z"};
  for (int k = 0; k < 3; ++k)
    if (const toml::table* t = s.table(axis[k])) a.slew[k] = readSlew(s.sub(*t, axis[k]));

  if (const toml::table* t = s.table("deployment")) {
    if (s.has("deployed_m"))
      s.fail("deployed_m", "give either deployed_m (a fixed length) or a [deployment] table");
    a.length = readDeployment(s.sub(*t, "deployment"));
  } else {
    a.length = model::Profile::constant(s.number("deployed_m", a.length_m));
  }
  a.damping_ratio = readDamping(s, a);
  if (const toml::table* t = s.table("translation"))
    a.translation = readTranslation(s.sub(*t, "translation"), a, s.path());
  return a;
}

}  // namespace dsdsa::io
