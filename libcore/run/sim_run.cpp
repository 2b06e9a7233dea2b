#include "run/sim_run.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <iomanip>
#include <limits>
#include <sstream>

#include "dsdsa_error.hpp"
#include "dynamics/generalized_forces.hpp"
#include "dynamics/integrate.hpp"
#include "dynamics/orbit_time.hpp"
#include "dynamics/system_properties.hpp"
#include "io/table.hpp"
#include "model/units.hpp"
#include "run/metadata.hpp"
#include "run/settings.hpp"

namespace dsdsa::run {
using model::kDeg;

std::vector<std::string> simColumns(const model::Spacecraft& sc) {
  std::vector<std::string> c = {"theta_deg", "orbit", "t_min"};
  for (int i = 0; i < sc.dof(); ++i) c.push_back(sc.layout().columnName(i));
  for (size_t i = 0; i < sc.appendages().size(); ++i)
    c.push_back("l" + std::to_string(i + 1) + "_m");
  if (sc.description().control)  // docs/dsdsa-sim.md: only with a [control] table
    for (const char* k : {"torque_x_nm", "torque_y_nm", "torque_z_nm", "impulse_x_nms",
                          "impulse_y_nms", "impulse_z_nms"})
      c.push_back(k);
  c.push_back("jacobi_rel");
  return c;
}

bool jacobiConserved(const model::Spacecraft& sc) {
  return sc.orbit().eccentricity == 0.0 && !sc.hasPrescribedMotion() &&
         !dynamics::hasGeneralizedForces(sc);  // the hook, modal or hinge damping, control
}

namespace {

/// What SimStreaming::row threw, carried through the integrator unchanged.
struct SinkFailure {
  std::exception_ptr error;
};

/// The control columns: the torque at a sample and its time integral, the angular impulse
/// (trapezoidal rule over the output samples, docs/dsdsa-sim.md).
struct ControlColumns {
  bool first = true;
  double t_prev = 0.0;
  Eigen::Vector3d tau_prev = Eigen::Vector3d::Zero(), impulse = Eigen::Vector3d::Zero();

  void append(const model::Spacecraft& sc, const model::State& s, double t_s,
              std::vector<double>& row) {
    const Eigen::Vector3d tau = dynamics::equationsOfMotion(sc, s).control_torque_nm;
    if (!first) impulse += 0.5 * (tau + tau_prev) * (t_s - t_prev);
    first = false;
    t_prev = t_s;
    tau_prev = tau;
    for (int k = 0; k < 3; ++k) row.push_back(tau[k]);
    for (int k = 0; k < 3; ++k) row.push_back(impulse[k]);
  }
};

/// The linear modal model (docs/model.md section 2: small deflections, linear strain) no
/// longer describes an appendage whose modal coordinate passes this fraction of its deployed
/// length (a first mode's tip deflection is twice the coordinate: 20% of the length), nor a
/// beam twisted by more than kLinearTwist_rad.
constexpr double kLinearModalFraction = 0.1;
constexpr double kLinearTwist_rad = 0.5;

/// The first sample at which a modal coordinate leaves the linear modal model: one warning
/// for the run (SimResult::warning).
struct LinearModelWatch {
  std::vector<int> appendage_of;  ///< per coordinate: its appendage, -1 for an angle

  explicit LinearModelWatch(const model::Spacecraft& sc)
      : appendage_of(static_cast<size_t>(sc.dof()), -1) {
    for (size_t i = 0; i < sc.appendages().size(); ++i) {
      const model::AppendageCoordinates& c = sc.layout().appendages[i];
      for (int k = 0; k < c.modal_count; ++k)
        appendage_of[static_cast<size_t>(c.modal_offset + k)] = static_cast<int>(i);
      for (int k = 0; k < c.torsion_count; ++k)
        appendage_of[static_cast<size_t>(c.torsion_offset + k)] = static_cast<int>(i);
    }
  }
  /// Empty, or the warning for this sample (time t [s]).
  std::string check(const model::Spacecraft& sc, const model::State& s, double t) const {
    for (int i = 0; i < sc.dof(); ++i) {
      const int a = appendage_of[static_cast<size_t>(i)];
      if (a < 0) continue;
      const double l = sc.appendages()[static_cast<size_t>(a)].length.value(t);
      const bool twist = sc.layout().isTwist(i);
      const double bound = twist ? kLinearTwist_rad : kLinearModalFraction * l;
      if (!(std::abs(s.q[i]) > bound)) continue;
      std::ostringstream os;
      os << sc.layout().columnName(i) << " = " << io::formatNumber(s.q[i])
         << (twist ? " rad" : " m") << " at theta = " << io::formatNumber(s.theta / kDeg)
         << " deg passes " << (twist ? "" : "10% of the deployed length, ")
         << io::formatNumber(bound) << (twist ? " rad" : " m")
         << ": beyond the linear modal model (small deflections) from there on";
      return os.str();
    }
    return {};
  }
};

}  // namespace

SimResult simulateStreaming(const model::Spacecraft& sc, const model::State& s0,
                            const io::RunSettings& run, const SimStreaming& stream) {
  checkRunSettings(run);
  // A sample within rounding of a break point (a maneuver ending on a sample, e.g. 12 min
  // = 48 deg) is handled by dynamics::integrate, which puts it on the break point.
  const dynamics::SampleTimes thetas = sampleThetas(sc, run, s0.theta);  // a rule: in angle or time
  dynamics::IntegratorOptions opt = integratorOptions(run);
  opt.keep_samples = false;  // the rows go to stream.row as they come
  opt.interrupt = stream.interrupt;

  SimResult r;
  r.columns = simColumns(sc);
  r.jacobi_conserved = jacobiConserved(sc);
  const double H0 = r.jacobi_conserved ? dynamics::jacobiIntegral(sc, s0) : 0.0;
  const double e = sc.orbit().eccentricity, n = sc.meanMotion();
  const double t0 = dynamics::timeSincePerigee(e, n, s0.theta);
  const double span = thetas.back() - thetas.front();
  ControlColumns control;
  const LinearModelWatch linear(sc);

  std::vector<double>& v = r.last_row;  // one row's storage, reused
  v.reserve(r.columns.size());
  auto row = [&](const model::State& s) {
    v.clear();
    const double dth = s.theta - s0.theta;
    const double t = dynamics::timeSincePerigee(e, n, s.theta) - t0;
    v.push_back(dth / kDeg);
    v.push_back(dth / (2.0 * M_PI));
    v.push_back(t / 60.0);
    for (int i = 0; i < sc.dof(); ++i) v.push_back(sc.layout().toColumnUnit(i, s.q[i]));
    for (const auto& a : sc.appendages()) v.push_back(a.length.value(t));
    if (sc.description().control) control.append(sc, s, t, v);
    if (r.warning.empty()) r.warning = linear.check(sc, s, t);
    if (r.jacobi_conserved) {
      const double H = dynamics::jacobiIntegral(sc, s);
      v.push_back(H0 != 0.0 ? (H - H0) / std::abs(H0) : H - H0);
    } else {
      v.push_back(std::numeric_limits<double>::quiet_NaN());
    }
    ++r.row_count;
    if (stream.row) try {
        stream.row(v);
      } catch (...) {
        throw SinkFailure{std::current_exception()};
      }
    if (stream.progress && span > 0) stream.progress((s.theta - thetas.front()) / span);
  };
  try {
    const dynamics::IntegrationResult res = dynamics::integrate(sc, s0, thetas, opt, row);
    r.stopped = res.stopped;
    r.interrupted = res.interrupted;
    r.stop_reason = res.stop_reason;
    r.rhs_evaluations = res.rhs_evaluations;
    r.method_report = res.method_report;
    r.fast_modes_report = res.fast_modes_report;
    for (int c : res.quasi_static_coordinates)
      r.quasi_static_modes.push_back(sc.layout().names[static_cast<size_t>(c)]);
  } catch (const InputError&) {
    throw;
  } catch (const SinkFailure& f) {  // e.g. a failed write: the caller's, unchanged
    std::rethrow_exception(f.error);
  } catch (const std::exception& ex) {  // e.g. odeint's step-size underflow
    r.stopped = true;
    const double last = r.last_row.empty() ? 0.0 : r.last_row[0];
    r.stop_reason = std::string("the integrator gave up: ") + ex.what() +
                    " (last sample at theta_deg = " + io::formatNumber(last) + ")";
  }
  return r;
}

SimResult simulate(const model::Spacecraft& sc, const model::State& s0, const io::RunSettings& run,
                   const std::function<void(double fraction)>& progress,
                   const volatile std::sig_atomic_t* interrupt) {
  std::vector<std::vector<double>> rows;
  SimResult r = simulateStreaming(
      sc, s0, run,
      {[&](const std::vector<double>& row) { rows.push_back(row); }, progress, interrupt});
  r.rows = std::move(rows);
  return r;
}

SimResult simulate(const io::SpacecraftFile& f, const io::RunSettings& run,
                   const std::function<void(double fraction)>& progress,
                   const volatile std::sig_atomic_t* interrupt) {
  if (!f.spacecraft) {  // a file made by hand, not by the reader
    const model::Spacecraft sc(f.description);
    return simulate(sc, io::initialState(sc, f), run, progress, interrupt);
  }
  const model::Spacecraft& sc = *f.spacecraft;  // built once, by the reader
  return simulate(sc, io::initialState(sc, f), run, progress, interrupt);
}

namespace {

/// A mode the output step aliases.
struct AliasedMode {
  std::string name;  ///< coordinate name, e.g. u1_x1
  size_t appendage = 0;
  double period = 0.0;  ///< at the final length, in the step's unit (StepUnit)
  double length_m = 0.0;
};

/// The output step in its unit: deg of true anomaly, or min for a span in time.
struct StepUnit {
  double step;
  const char* unit;    ///< "deg" or "min"
  const char* period;  ///< how a period in that unit reads
  const char* option;  ///< the option that sets the step
  explicit StepUnit(const io::RunSettings& run)
      : step(spanInTime(run) ? run.step_min : run.step_deg),
        unit(spanInTime(run) ? "min" : "deg"),
        period(spanInTime(run) ? "min" : "deg of true anomaly"),
        option(spanInTime(run) ? "--step-min" : "--step") {}
};

std::vector<AliasedMode> aliasedModes(const model::Spacecraft& sc, const io::RunSettings& run,
                                      const SimResult& res) {
  std::vector<AliasedMode> out;
  const StepUnit step(run);
  // The last row: kept by a streamed run, else the last of the rows.
  const std::vector<double>& last =
      res.last_row.empty() && !res.rows.empty() ? res.rows.back() : res.last_row;
  if (last.empty() || step.step <= 0.0) return out;
  const double theta = last[0] * kDeg;
  // d theta / dt = n nu: a period of w [rad/s] spans 360 n nu / w deg of true anomaly.
  const double rate = sc.meanMotion() * dynamics::orbitalRateRatio(sc.orbit().eccentricity, theta);
  for (size_t i = 0; i < sc.appendages().size(); ++i) {
    const model::AppendageCoordinates& c = sc.layout().appendages[i];
    if (c.modal_count == 0 && c.torsion_count == 0) continue;
    const std::string lname = "l" + std::to_string(i + 1) + "_m";
    double length = sc.appendages()[i].length_m;
    for (size_t k = 0; k < res.columns.size(); ++k)
      if (res.columns[k] == lname) length = last[k];
    const Eigen::VectorXd w = dynamics::clampedModalFrequencies(sc, i, length);
    const Eigen::VectorXd wt = dynamics::clampedTwistFrequencies(sc, i, length);
    // The bending modes, then the torsion modes (docs/model.md section 2.5).
    for (int m = 0; m < c.modal_count + c.torsion_count; ++m) {
      const bool twist = m >= c.modal_count;
      const int index = twist ? c.torsion_offset + (m - c.modal_count) : c.modal_offset + m;
      const double wm = twist ? wt[m - c.modal_count] : w[m];
      const std::string& name = sc.layout().names[static_cast<size_t>(index)];
      if (std::find(res.quasi_static_modes.begin(), res.quasi_static_modes.end(), name) !=
          res.quasi_static_modes.end())
        continue;  // no vibration to alias: the column is the static deflection
      const double period = spanInTime(run) ? 2.0 * M_PI / wm / 60.0 : 360.0 * rate / wm;
      if (step.step <= 0.5 * period) continue;
      out.push_back({name, i, period, length});
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> samplingNotes(const model::Spacecraft& sc, const io::RunSettings& run,
                                       const SimResult& res) {
  std::vector<std::string> notes;
  const StepUnit step(run);
  for (const AliasedMode& a : aliasedModes(sc, run, res)) {
    // Three significant digits: a readable note, not a table cell.
    std::ostringstream os;
    os << "the output step " << io::formatNumber(step.step) << " " << step.unit
       << " is longer than half the period of mode " << a.name << " (appendage " << a.appendage + 1
       << " \"" << io::escapeText(sc.appendages()[a.appendage].name) << "\", "
       << std::setprecision(3) << a.period << " " << step.period << " at l = " << a.length_m
       << " m): that column is aliased; " << step.option << " " << a.period / 8.0 << " resolves it";
    notes.push_back(os.str());
  }
  return notes;
}

std::string samplingSummary(const model::Spacecraft& sc, const io::RunSettings& run,
                            const SimResult& res) {
  const std::vector<AliasedMode> modes = aliasedModes(sc, run, res);
  if (modes.empty()) return {};
  double shortest = modes.front().period;
  for (const AliasedMode& a : modes) shortest = std::min(shortest, a.period);
  const StepUnit step(run);
  std::ostringstream os;
  os << modes.size() << " modal column" << (modes.size() == 1 ? " is" : "s are")
     << " aliased by the output step " << io::formatNumber(step.step) << " " << step.unit << "; "
     << step.option << " " << std::setprecision(3) << shortest / 8.0 << " resolves "
     << (modes.size() == 1 ? "it" : "them all");
  return os.str();
}

std::vector<std::string> simMetadata(const io::SpacecraftFile& f, const io::RunSettings& r,
                                     const std::vector<std::string>& sets, bool jacobi_conserved) {
  std::vector<std::string> meta = metadataHeader("dsdsa-sim", f);
  for (const auto& s : sets) meta.push_back("set: " + io::escapeText(s));
  const std::string span = spanInTime(r) ? "minutes=" + io::formatNumber(r.minutes) +
                                               " step_min=" + io::formatNumber(r.step_min)
                                         : "theta_end_deg=" + io::formatNumber(r.theta_end_deg) +
                                               " step_deg=" + io::formatNumber(r.step_deg);
  meta.push_back("options: " + span + " method=" + r.method +
                 " angle_limit_deg=" + io::formatNumber(r.angle_limit_deg));
  // Every tolerance in force, per kind (an angle's rate per rad of true anomaly has its
  // angle's, a modal rate its coordinate's; how a method departs from that, e.g. auto's Adams
  // at rtol/100, is in the trailing method_used line).
  const dynamics::IntegratorOptions opt = integratorOptions(r);
  meta.push_back("tolerances: rtol=" + io::formatNumber(r.rtol) + " atol=" +
                 io::formatNumber(r.atol) + " atol_angle=" +
                 io::formatNumber(dynamics::angleTolerance(opt)) +
                 " atol_modal_m=" + io::formatNumber(dynamics::modalTolerance(opt)));
  meta.push_back(jacobi_conserved
                     ? "jacobi_rel: (H - H0)/|H0|, Jacobi integral H = T2 - T0 + V"
                     : "jacobi_rel: empty (H is not conserved: elliptic orbit, prescribed motion "
                       "or a force)");
  return meta;
}

std::vector<std::string> simTrailer(const SimResult& res) {
  std::vector<std::string> lines = {"rhs_evaluations: " + std::to_string(res.rhs_evaluations)};
  if (!res.method_report.empty())
    lines.push_back("method_used: " + io::escapeText(res.method_report));
  if (!res.fast_modes_report.empty())
    lines.push_back("fast_modes: " + io::escapeText(res.fast_modes_report));
  if (!res.warning.empty()) lines.push_back("warning: " + io::escapeText(res.warning));
  if (res.stopped) lines.push_back("stopped: " + io::escapeText(res.stop_reason));
  return lines;
}

void writeSimTable(std::ostream& out, const std::vector<std::string>& meta, const SimResult& res) {
  io::TableWriter w(out, meta, res.columns);
  for (const auto& row : res.rows) w.row(row);
  for (const std::string& line : simTrailer(res)) w.comment(line);
}

}  // namespace dsdsa::run
