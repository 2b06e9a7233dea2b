// The spacecraft file (TOML): reading, overrides, checks and conversion to the model's SI
// description. Every key is documented in docs/spacecraft-file.md. The parts it reads are
// in their own files: io/toml_section (the generic section reader), io/appendage_reader,
// io/maneuver_reader, io/initial_reader and io/toml_override.
#include "io/spacecraft_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "analysis/lqr.hpp"
#include "dsdsa_error.hpp"
#include "dynamics/initial_inertia.hpp"
#include "dynamics/integrate.hpp"
#include "io/appendage_reader.hpp"
#include "io/control_reader.hpp"
#include "io/initial_reader.hpp"
#include "io/input_file.hpp"
#include "io/toml_override.hpp"
#include "io/toml_section.hpp"
#include "model/bryant.hpp"
#include "model/initial_state_check.hpp"
#include "model/units.hpp"
#include "number_text.hpp"

namespace dsdsa::io {
namespace {

using model::kDeg;

std::string num(double v) { return numberText(v); }

/// run.minutes and run.step_min: a span in time, exclusive of the span in true anomaly.
void readTimeSpan(const Section& s, RunSettings& r) {
  if (s.has("minutes") && (s.has("theta_end_deg") || s.has("orbits")))
    s.fail("minutes", std::string("give either minutes or ") +
                          (s.has("orbits") ? "orbits" : "theta_end_deg") + ", not both");
  if (s.has("step_min") && s.has("step_deg"))
    s.fail("step_min", "give either step_min or step_deg, not both");
  if (s.has("minutes") != s.has("step_min"))
    s.fail(s.has("minutes") ? "minutes" : "step_min",
           "a span in time is sampled in time: give minutes and step_min together");
  if (!s.has("minutes")) return;
  r.minutes = s.number("minutes");
  r.step_min = s.number("step_min");
  if (!(r.minutes > 0) || !std::isfinite(r.minutes))
    s.fail("minutes", num(r.minutes) + " is not allowed (must be > 0)");
  if (!(r.step_min > 0) || !std::isfinite(r.step_min))
    s.fail("step_min", num(r.step_min) + " is not allowed (must be > 0)");
}

RunSettings readRun(const Section& s) {
  s.allow({"theta_end_deg", "orbits", "step_deg", "rtol", "atol", "method", "angle_limit_deg",
           "atol_angle", "atol_modal_m", "minutes", "step_min", "fast_modes", "fast_mode_ratio"});
  RunSettings r;
  readTimeSpan(s, r);
  if (s.has("theta_end_deg") && s.has("orbits"))
    s.fail("orbits", "give either theta_end_deg or orbits, not both");
  if (s.has("theta_end_deg")) r.theta_end_deg = s.number("theta_end_deg");
  if (s.has("orbits")) r.theta_end_deg = 360.0 * s.number("orbits");
  r.step_deg = s.number("step_deg", r.step_deg);
  r.rtol = s.number("rtol", r.rtol);
  r.atol = s.number("atol", r.atol);
  r.method = s.choice("method", dynamics::methodNames(), r.method);
  r.atol_angle = s.number("atol_angle", r.atol_angle);
  r.atol_modal_m = s.number("atol_modal_m", r.atol_modal_m);
  if (!(r.atol_angle >= 0) || !std::isfinite(r.atol_angle))
    s.fail("atol_angle", num(r.atol_angle) + " is not allowed (must be >= 0; 0: atol)");
  if (!(r.atol_modal_m >= 0) || !std::isfinite(r.atol_modal_m))
    s.fail("atol_modal_m", num(r.atol_modal_m) + " is not allowed (must be >= 0; 0: atol)");
  r.angle_limit_deg = s.number("angle_limit_deg", r.angle_limit_deg);
  r.fast_modes = s.choice("fast_modes", {"auto", "resolved", "quasi-static"}, r.fast_modes);
  r.fast_mode_ratio = s.number("fast_mode_ratio", r.fast_mode_ratio);
  if (!(r.fast_mode_ratio > 0) || !std::isfinite(r.fast_mode_ratio))
    s.fail("fast_mode_ratio", num(r.fast_mode_ratio) + " is not allowed (must be > 0)");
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

void readOrbit(const Section& top, model::Orbit& o) {
  const toml::table* orbit = top.table("orbit");
  if (!orbit)
    throw InputError(top.source() + ": [orbit]: missing table (eccentricity, period_min)");
  const Section s = top.sub(*orbit, "orbit");
  s.allow({"eccentricity", "period_min", "true_anomaly_deg"});
  o.eccentricity = s.number("eccentricity");
  o.period_s = s.seconds("period_min");
  o.initial_true_anomaly_rad = s.number("true_anomaly_deg", 0.0) * kDeg;
}

void readBody(const Section& top, model::CentralBody& b) {
  const toml::table* body = top.table("central_body");
  if (!body)
    throw InputError(top.source() +
                     ": [central_body]: missing table (mass_kg, j1_kgm2, j2_kgm2, j3_kgm2)");
  const Section s = top.sub(*body, "central_body");
  s.allow({"mass_kg", "j1_kgm2", "j2_kgm2", "j3_kgm2", "length_m", "reference", "reference_deg"});
  b.mass_kg = s.number("mass_kg");
  b.J_body_kgm2 = {s.number("j1_kgm2"), s.number("j2_kgm2"), s.number("j3_kgm2")};
  b.length_m = s.number("length_m", 0.0);
  if (s.has("reference") && s.has("reference_deg"))
    s.fail("reference_deg", "give either reference (axes) or reference_deg (angles), not both");
  if (s.has("reference")) {
    const auto axes = s.strings("reference", 3);
    for (int i = 0; i < 3; ++i)
      b.reference_orientation.row(i) = axisVector(s, "reference", axes[i], "").transpose();
    if (std::abs(b.reference_orientation.determinant() - 1.0) > 1e-12)
      s.fail("reference",
             "[\"" + axes[0] + "\", \"" + axes[1] + "\", \"" + axes[2] +
                 "\"] is not a right-handed set of distinct axes (x0 x y0 must be z0)");
  } else if (s.has("reference_deg")) {
    const auto a = s.numbers("reference_deg", 3);
    b.reference_orientation = model::bryantMatrix(a[0] * kDeg, a[1] * kDeg, a[2] * kDeg);
  }
}

void readAppendages(const Section& top, std::vector<model::Appendage>& out) {
  const toml::node* n = top.node("appendage");
  if (!n) return;
  const toml::array* arr = n->as_array();
  if (!arr || !n->is_array_of_tables())
    top.fail("appendage", "expected [[appendage]] tables, got " + typeName(*n));
  for (size_t i = 0; i < arr->size(); ++i)
    out.push_back(readAppendage(
        Section(*(*arr)[i].as_table(), "appendage[" + std::to_string(i + 1) + "]", top.source())));
}

/// The model's checks (model::Spacecraft), the initial coordinates' names and the initial
/// state (model::validateInitialState), each InputError named by file and key.
void checkLoaded(SpacecraftFile& f, const std::vector<InitialKey>& initial_keys) {
  try {
    auto sc = std::make_shared<const model::Spacecraft>(f.description);
    checkInitialNames(f.source, initial_keys, sc->layout());
    const model::State s0 = initialState(*sc, f);
    model::validateInitialState(*sc, s0);    // the known cases, with the keys to blame
    dynamics::checkInitialInertia(*sc, s0);  // M positive definite: every coordinate has inertia
    f.spacecraft = std::move(sc);
  } catch (const EvaluationError& e) {  // the equations at the initial state: bad input
    throw InputError(f.source + ": the initial state: " + e.what());
  } catch (const InputError& e) {
    const std::string msg = e.what();
    if (msg.rfind(f.source + ":", 0) == 0) throw;
    throw InputError(f.source + ": " + msg);
  }
}

/// law = "lqr": the gain from the open-loop spacecraft's linearization about the reference
/// (analysis::fillLqrGain), before the checks evaluate the equations with it.
void designLqr(SpacecraftFile& f, const std::vector<InitialKey>& initial_keys) {
  model::SpacecraftDescription open = f.description;
  open.control.reset();
  SpacecraftFile copy = f;
  copy.description = open;
  checkLoaded(copy, initial_keys);  // the file's errors first, named as without control
  try {
    analysis::fillLqrGain(f.description, initialState(*copy.spacecraft, copy));
  } catch (const EvaluationError& e) {
    throw InputError(f.source + ": control: lqr: the linearization failed: " + e.what());
  } catch (const InputError& e) {
    const std::string msg = e.what();
    if (msg.rfind(f.source + ":", 0) == 0) throw;
    throw InputError(f.source + ": " + msg);
  }
}

}  // namespace

struct SpacecraftDocument::Parsed {
  toml::table doc;
};

SpacecraftDocument::SpacecraftDocument(std::string_view text, std::string source)
    : source_(std::move(source)), content_hash_(fnv1a64Hex(text)) {
  auto parsed = std::make_shared<Parsed>();
  try {
    parsed->doc = toml::parse(text, std::string_view(source_));
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(source_ + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                     ": " + std::string(e.description()));
  }
  parsed_ = std::move(parsed);
}

SpacecraftFile SpacecraftDocument::interpret(const std::vector<std::string>& overrides) const {
  SpacecraftFile f;
  f.source = source_;
  f.content_hash = content_hash_;
  // With overrides, a copy that they change (toml++ does not copy the source lines); without,
  // the parsed document itself, whose nodes keep their lines for the messages.
  toml::table copy;
  if (!overrides.empty()) copy = parsed_->doc;
  for (const std::string& o : overrides) applyOverride(copy, o);
  const toml::table& doc = overrides.empty() ? parsed_->doc : copy;

  const Section top(doc, "", f.source);
  top.allow({"title", "gravity_gradient", "orbit", "central_body", "appendage", "initial", "run",
             "control"});
  f.title = top.string("title", "");
  model::SpacecraftDescription& d = f.description;
  d.gravity_gradient = top.boolean("gravity_gradient", true);
  readOrbit(top, d.orbit);
  readBody(top, d.body);
  readAppendages(top, d.appendages);
  if (const toml::table* t = top.table("control")) d.control = readControl(top.sub(*t, "control"));
  std::vector<InitialKey> initial_keys;
  if (const toml::table* t = top.table("initial"))
    initial_keys = readInitial(top.sub(*t, "initial"), f.initial_q, f.initial_qd);
  if (const toml::table* t = top.table("run")) f.run = readRun(top.sub(*t, "run"));
  if (d.control && d.control->law == model::ControlLaw::Lqr) designLqr(f, initial_keys);
  checkLoaded(f, initial_keys);
  return f;
}

SpacecraftFile parseSpacecraftFile(std::string_view text, const std::string& source,
                                   const std::vector<std::string>& overrides) {
  return SpacecraftDocument(text, source).interpret(overrides);
}

std::string readSpacecraftText(const std::string& path) {
  return InputFile(path, kMaxSpacecraftFileBytes, "a spacecraft file").readAll();
}

SpacecraftFile loadSpacecraftFile(const std::string& path,
                                  const std::vector<std::string>& overrides) {
  return parseSpacecraftFile(readSpacecraftText(path), path, overrides);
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
