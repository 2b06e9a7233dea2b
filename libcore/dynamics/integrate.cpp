#include "dynamics/integrate.hpp"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <optional>
#include <sstream>

#include "dsdsa_error.hpp"
#include "dynamics/arkode_cvode.hpp"
#include "dynamics/fast_modes.hpp"
#include "dynamics/method_choice.hpp"
#include "dynamics/odeint_retry.hpp"
#include "dynamics/orbit_time.hpp"
#include "dynamics/stiff_stepper.hpp"
#include "number_text.hpp"

namespace dsdsa::dynamics {
namespace {

namespace odeint = boost::numeric::odeint;
using Vec = std::vector<double>;

/// Thrown by the observer to end a run that diverged.
struct Diverged {
  std::string reason;
};

/// Thrown when IntegratorOptions::interrupt is set.
struct InterruptedRun {};

State toState(const Vec& x, double theta, int n) {
  State s;
  s.theta = theta;
  s.q = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
  s.qd = Eigen::Map<const Eigen::VectorXd>(x.data() + n, n);
  return s;
}

Vec toVec(const State& s) {
  Vec x(s.q.data(), s.q.data() + s.q.size());
  x.insert(x.end(), s.qd.data(), s.qd.data() + s.qd.size());
  return x;
}

/// One absolute tolerance per component of x = (q, q'), by the kind of coordinate; a rate
/// gets its coordinate's tolerance (as Odeint's methods, which take the one atol for every
/// component). BDF (`bdf`), which does not follow a vibration below the modal tolerance,
/// weighs a modal rate by the mode's frequency per rad of true anomaly (`modal_rates`: the
/// rate amplitude of a vibration at the tolerance), and widens the angle rates' tolerance by
/// sqrt(omega_max): the attitude's reaction to the paddles' vibration (rates of omega times
/// its amplitude) must not set the steps. Measured on Figure 6-11 (omega_max 1e5 per rad):
/// factor 1 takes 60k evaluations to 90 deg, sqrt(omega_max) 30k to 180 deg with pitch within
/// 4.4e-4 deg of the resolved run, omega_max itself 2.8k but 1e-2 deg. For Adams and erk8 that
/// weighting let the phase of a followed vibration drift: Figure 6-12(b)'s 1 m paddles ended
/// 3e-2 of their peak off at rtol 1e-12 (1.4e-4 without it).
Vec atolPerComponent(const model::Spacecraft& sc, const IntegratorOptions& opt,
                     const Eigen::VectorXd& modal_rates, bool bdf) {
  const double max_rate = modal_rates.size() > 0 ? modal_rates.maxCoeff() : 0.0;
  const double angle = angleTolerance(opt), modal = modalTolerance(opt);
  const int n = sc.dof();
  Vec atol(2 * static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    atol[i] = sc.layout().isAngle(i) ? angle : modal;
    atol[n + i] = atol[i];
    if (!bdf) continue;
    atol[n + i] *= std::max(1.0, modal_rates[i]);
    if (sc.layout().isAngle(i)) atol[n + i] *= std::sqrt(std::max(1.0, max_rate));
  }
  return atol;
}

std::string where(double theta) {
  return "at theta = " + numberText(theta * 180.0 / M_PI) + " deg";
}

/// One run: the spacecraft, the options, the result being filled, and the segment's regime.
struct Run {
  const model::Spacecraft& sc;
  const IntegratorOptions& opt;
  const std::function<void(const State&)>& on_sample;
  IntegrationResult& res;
  int n;
  // Each segment between break points evaluates the profiles' pieces of its own interior
  // (model::Regime), so a step that overshoots the segment end continues smoothly.
  model::Regime regime;
  // Not null with quasi-static modes (run.fast_modes, or auto): those modes follow their static
  // deflection (dynamics/fast_modes.hpp); their entries of x stay constant.
  QuasiStaticModes* quasi = nullptr;

  // The state and q'' keep their storage from one evaluation to the next (no allocation).
  State rhs_state{};
  Eigen::VectorXd rhs_qdd{};
  double last_sample_theta;  ///< the start until the first sample

  void checkInterrupt() const {
    if (opt.interrupt != nullptr && *opt.interrupt != 0) throw InterruptedRun{};
  }
  void rhs(double theta, const double* x, double* dxdt) {
    checkInterrupt();
    rhs_state.theta = theta;
    rhs_state.q = Eigen::Map<const Eigen::VectorXd>(x, n);
    rhs_state.qd = Eigen::Map<const Eigen::VectorXd>(x + n, n);
    if (quasi) {
      quasi->accelerations(sc, regime, rhs_state, rhs_qdd, res.rhs_evaluations);
    } else {
      accelerations(sc, rhs_state, regime, rhs_qdd);
      ++res.rhs_evaluations;
    }
    for (int i = 0; i < n; ++i) {
      dxdt[i] = rhs_state.qd[i];
      dxdt[n + i] = rhs_qdd[i];
    }
  }
  void rhs(const Vec& x, Vec& dxdt, double theta) {
    dxdt.resize(2 * static_cast<size_t>(n));
    rhs(theta, x.data(), dxdt.data());
  }
  // The stiff stepper integrates the autonomous system of y = (q, q', theta), theta' = 1
  // (Odeint's Rosenbrock 4 loses its order on a non-autonomous system: measured 5e-8 rad
  // after 0.4 rad in an elliptic orbit at rtol 1e-9). Its Jacobian: central differences of
  // q'' with steps 6e-6 max(|y_j|, 1), about eps^(1/3) (counted as evaluations).
  void stiffRhs(const Vec& y, Vec& dydt) {
    dydt.resize(y.size());
    rhs(y.back(), y.data(), dydt.data());
    dydt.back() = 1.0;
  }
  void stiffJacobian(const Vec& y, Vec& J, Vec& dfdt) {
    const int m = 2 * n + 1;  // J is m x m, row-major
    const State s = toState(y, y.back(), n);
    std::fill(J.begin(), J.end(), 0.0);
    std::fill(dfdt.begin(), dfdt.end(), 0.0);
    for (int i = 0; i < n; ++i) J[i * m + n + i] = 1.0;
    for (int j = 0; j < m; ++j) {
      auto shifted = [&](double by) {
        State p = s;
        (j == m - 1 ? p.theta : (j < n ? p.q[j] : p.qd[j - n])) += by;
        return accelerations(sc, p, regime);
      };
      const double h = 6e-6 * std::max(std::abs(y[j]), 1.0);
      const Eigen::VectorXd d = (shifted(h) - shifted(-h)) / (2.0 * h);
      for (int i = 0; i < n; ++i) J[(n + i) * m + j] = d[i];
    }
    res.rhs_evaluations += 2L * m;
  }
  void observe(const Vec& x, double theta) {
    State s = toState(x, theta, n);
    if (quasi) {  // the static deflection at the sample
      quasi->accelerations(sc, regime, s, rhs_qdd, res.rhs_evaluations);
      quasi->recordSample(s);
    }
    last_sample_theta = theta;
    if (opt.keep_samples) res.samples.push_back(s);
    if (on_sample) on_sample(s);
    checkInterrupt();
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(s.q[k])) throw Diverged{"non-finite libration angle " + where(theta)};
    if (opt.angle_limit_rad > 0)
      for (int k = 0; k < 3; ++k)
        if (std::abs(s.q[k]) > opt.angle_limit_rad) {
          static const char* names[3] = {"yaw", "roll", "pitch"};
          throw Diverged{std::string(names[k]) + " = " + numberText(s.q[k] * 180.0 / M_PI) +
                         " deg exceeds the angle limit " +
                         numberText(opt.angle_limit_rad * 180.0 / M_PI) + " deg " + where(theta)};
        }
  }
  template <class Stepper>
  using Retrying = RetryOnInvalidState<odeint::controlled_runge_kutta<Stepper>>;
  /// Odeint's controller of `Stepper` at the run's tolerances, as make_controlled builds it.
  template <class Stepper>
  Retrying<Stepper> retrying() const {
    using Controller = odeint::controlled_runge_kutta<Stepper>;
    return Retrying<Stepper>(Controller(typename Controller::error_checker_type(opt.atol, opt.rtol),
                                        typename Controller::step_adjuster_type(), Stepper()));
  }
  /// x through `times` (times[0] the segment start) with `method`, observer at each.
  void segment(Method method, const SegmentProblem& sundials, Vec& x, const SampleTimes& times,
               const std::function<void(const Vec&, double)>& observer) {
    const double a = times.front(), b = times.back();
    auto f = [this](const Vec& xs, Vec& dxdt, double theta) { rhs(xs, dxdt, theta); };
    const double dt0 = std::max(1e-9, std::min(1e-3, (b - a) / 10.0));
    // Odeint's make_dense_output / make_controlled, with the controller retrying a trial step
    // that leaves the admissible set (dynamics/odeint_retry.hpp).
    if (method == Method::Dopri5) {
      odeint::dense_output_runge_kutta<Retrying<odeint::runge_kutta_dopri5<Vec>>> stepper(
          retrying<odeint::runge_kutta_dopri5<Vec>>());
      odeint::integrate_times(stepper, f, x, times.begin(), times.end(), dt0, observer);
    } else if (method == Method::Rkf78) {
      auto stepper = retrying<odeint::runge_kutta_fehlberg78<Vec>>();
      odeint::integrate_times(stepper, f, x, times.begin(), times.end(), dt0, observer);
    } else if (method == Method::Rosenbrock4) {
      Vec y = x;
      y.push_back(a);
      integrateStiff(
          {[this](const Vec& ys, Vec& dydt, double) { stiffRhs(ys, dydt); },
           [this](const Vec& ys, Vec& J, double, Vec& dfdt) { stiffJacobian(ys, J, dfdt); }},
          y, times, dt0, opt.atol, opt.rtol,
          [&](const Vec& ys, double th) { observer(Vec(ys.begin(), ys.end() - 1), th); });
      x.assign(y.begin(), y.end() - 1);
    } else {
      (method == Method::Bdf     ? integrateBdfCvode
       : method == Method::Adams ? integrateAdamsCvode
                                 : integrateErk8Arkode)(sundials, x, times, observer);
    }
  }
};

/// Within this of a break point a sample is the break point.
constexpr double kSnapRad = 1e-10;

/// The segments' bounds: the start, the break points inside the run, the last sample. A
/// sample within rounding of a break point (a maneuver ending on a sample) is put on the
/// break point (snappedSamples): segments shorter than kSnapRad would be degenerate for the
/// steppers.
std::vector<double> segmentBounds(const model::Spacecraft& sc, double theta0, double last) {
  std::vector<double> bounds{theta0};
  for (double b : breakPointAnomalies(sc)) {
    if (b <= theta0 + kSnapRad || b >= last - kSnapRad) continue;
    if (b - bounds.back() > kSnapRad) bounds.push_back(b);
  }
  bounds.push_back(last);
  return bounds;
}

/// The samples from index `first` on, each within kSnapRad of a break point (an inner
/// bound) moved onto it.
SampleTimes snappedSamples(const SampleTimes& all, size_t first,
                           const std::vector<double>& bounds) {
  return SampleTimes(all.size() - first, [&all, first, &bounds](size_t k) {
    const double th = all[first + k];
    for (size_t j = 1; j + 1 < bounds.size(); ++j)
      if (std::abs(th - bounds[j]) < kSnapRad) return bounds[j];
    return th;
  });
}

/// One segment's anomalies: its start a, the samples [k0, k1) (all inside (a, b]), and b
/// itself when the last sample falls short of it; `emit` says which of them are samples.
struct SegmentTimes {
  SampleTimes times;
  bool first_is_sample = false, last_is_bound = false;
  bool emit(size_t idx) const {
    if (idx == 0) return first_is_sample;
    return !(last_is_bound && idx + 1 == times.size());
  }
};

SegmentTimes segmentTimes(const SampleTimes& samples, size_t& next, double a, double b) {
  SegmentTimes seg;
  seg.first_is_sample = next < samples.size() && samples[next] == a;
  while (next < samples.size() && samples[next] == a) ++next;  // (a repeated sample: once)
  const size_t k0 = next;
  while (next < samples.size() && samples[next] <= b) ++next;
  const size_t k1 = next;
  seg.last_is_bound = k1 == k0 || samples[k1 - 1] < b;
  const size_t count = 1 + (k1 - k0) + (seg.last_is_bound ? 1 : 0);
  seg.times = SampleTimes(count, [&samples, a, b, k0, k1](size_t i) {
    if (i == 0) return a;
    return k0 + i - 1 < k1 ? samples[k0 + i - 1] : b;
  });
  return seg;
}

}  // namespace

std::vector<double> breakPointAnomalies(const model::Spacecraft& sc) {
  const model::Orbit& o = sc.orbit();
  const double n = sc.meanMotion();
  const double t0 = timeSincePerigee(o.eccentricity, n, o.initial_true_anomaly_rad);
  std::vector<double> th;
  for (double t : sc.breakPoints()) {
    const double b = trueAnomalyAt(o.eccentricity, n, t0 + t);
    if (b > o.initial_true_anomaly_rad) th.push_back(b);
  }
  return th;
}

const std::vector<std::string>& methodNames() {
  static const std::vector<std::string> names = {"auto",   "bdf",   "adams",      "erk8",
                                                 "dopri5", "rkf78", "rosenbrock4"};
  return names;
}

namespace {

/// The run through `from` (not empty, from initial.theta on), `quasi` (may be empty) the
/// quasi-static modes.
IntegrationResult integrateWith(const model::Spacecraft& sc, const State& initial,
                                const SampleTimes& from, const IntegratorOptions& opt,
                                const std::function<void(const State&)>& on_sample,
                                std::optional<QuasiStaticModes>& quasi) {
  const int n = sc.dof();
  IntegrationResult res;
  Run run{sc, opt, on_sample, res, n, {}, nullptr, {}, {}, initial.theta};
  const std::vector<double> bounds = segmentBounds(sc, initial.theta, from.back());
  const SampleTimes samples = snappedSamples(from, 0, bounds);

  const std::vector<int> quasi_coords = quasi ? quasi->coordinates() : std::vector<int>{};
  run.quasi = quasi ? &*quasi : nullptr;

  Method method = opt.method;
  double rtol_factor = 1.0;
  if (method == Method::Auto) {
    const MethodChoice c = chooseMethod(sc, opt, initial, samples.back(), quasi_coords);
    method = c.method;
    rtol_factor = c.rtol_factor;
    res.method_report = c.reason;
  } else {
    res.method_report = methodName(method);
  }
  Eigen::VectorXd rates = modalRatesPerRad(sc, initial.theta, samples.back());
  for (int c : quasi_coords) rates[c] = 0.0;  // constant in x
  if (method == Method::Bdf && rates.size() > 0 && rates.maxCoeff() > 1.0) {
    std::ostringstream os;
    os.precision(3);
    os << " (bdf weighs a modal rate's tolerance by its mode's frequency per rad, up to "
       << rates.maxCoeff() << ", and an angle rate's by its square root)";
    res.method_report += os.str();
  }
  SegmentProblem sundials;
  sundials.rtol = opt.rtol * rtol_factor;
  sundials.atol = atolPerComponent(sc, opt, rates, method == Method::Bdf);
  sundials.rhs = [&run](double theta, const double* xs, double* dxdt) { run.rhs(theta, xs, dxdt); };

  // Segments between break points; at each one the momenta carry the rates over.
  Vec x = toVec(initial);
  size_t next = 0;  // next sample to emit
  try {
    if (quasi)  // the run starts from the static deflection: the vibration is dropped
      x = toVec(
          quasi->settleInitial(sc, model::Regime::of(runTime_s(sc, 0.5 * (bounds[0] + bounds[1]))),
                               initial, res.rhs_evaluations));
    for (size_t j = 0; j + 1 < bounds.size(); ++j) {
      const double a = bounds[j], b = bounds[j + 1];
      run.regime = model::Regime::of(runTime_s(sc, 0.5 * (a + b)));
      const SegmentTimes seg = segmentTimes(samples, next, a, b);
      size_t idx = 0;
      run.segment(method, sundials, x, seg.times, [&](const Vec& xs, double th) {
        if (seg.emit(idx++)) run.observe(xs, th);
      });
      if (j + 2 < bounds.size()) {  // crossing a break point
        const model::Regime after = model::Regime::of(runTime_s(sc, 0.5 * (b + bounds[j + 2])));
        const Eigen::VectorXd qd_after =
            quasi ? quasi->ratesAfterJump(sc, toState(x, b, n), run.regime, after,
                                          res.rhs_evaluations)
                  : ratesAfterJump(sc, toState(x, b, n), run.regime, after);
        for (int i = 0; i < n; ++i) x[n + i] = qd_after[i];
      }
    }
  } catch (const Diverged& d) {
    res.stopped = true;
    res.stop_reason = d.reason;
  } catch (const InterruptedRun&) {
    res.stopped = res.interrupted = true;
    res.stop_reason = "interrupted after the sample " + where(run.last_sample_theta);
  } catch (const EvaluationError& e) {
    res.stopped = true;
    res.stop_reason = std::string(e.what()) + " (last sample " + where(run.last_sample_theta) + ")";
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {  // CVODE or ARKODE gave up, Odeint's step underflow
    res.stopped = true;
    res.stop_reason = std::string("the integrator gave up: ") + e.what() + " (last sample " +
                      where(run.last_sample_theta) + ")";
  }
  if (quasi) res.fast_modes_report = quasi->report(sc);
  res.quasi_static_coordinates = quasi_coords;
  return res;
}

/// The most samples of the probe run (probeQuasiStatic).
constexpr double kMaxProbeSamples = 1e5;

/// FastModes::Auto's check of its quasi-static modes before the run: a probe run without
/// output, sampled three times per period of the slowest quasi-static mode or at the run's
/// shortest sample spacing if finer (so that the run's own report stays within; at most
/// kMaxProbeSamples), estimates what the modes neglect (QuasiStaticModes::maxNeglected_m: the
/// inertia within the segments, the vibration started at the break points); above the modal
/// tolerance (or when the probe stops) the modes are resolved after all and `rejected` says
/// why. Figure 6-11: 1.8e-9 m (with atol_modal_m = 1e-6, quasi-static pitch within 4e-5 deg of
/// the resolved run); Figure 6-25: 1.2e-3 m (the deployment's stop starts a vibration of
/// 1.0e-3 m in the resolved run).
long probeQuasiStatic(const model::Spacecraft& sc, const State& initial,
                      const SampleTimes& samples, const IntegratorOptions& opt,
                      std::optional<QuasiStaticModes>& quasi, std::string& rejected) {
  const double theta0 = initial.theta, theta_end = samples.back();
  double spacing = 2.0 / quasi->slowestRatePerRad();
  for (size_t k = 1; k < samples.size(); ++k)
    if (samples[k] - samples[k - 1] > 1e-9)
      spacing = std::min(spacing, samples[k] - samples[k - 1]);
  // n equal steps to theta_end, at most kMaxProbeSamples (a mode of 1e18 per rad would ask for
  // 1e18 samples: the estimates need the loads' variation resolved, not the mode's period): a
  // rule, not a list.
  const double n = std::clamp(std::ceil((theta_end - theta0) / spacing), 1.0,
                              static_cast<double>(kMaxProbeSamples));
  const double step = (theta_end - theta0) / n;
  const auto count = static_cast<size_t>(n);
  const SampleTimes probe(count + 1, [theta0, step, count, theta_end](size_t k) {
    return k < count ? theta0 + static_cast<double>(k) * step : theta_end;
  });
  IntegratorOptions o = opt;
  o.keep_samples = false;
  const double atol_modal = modalTolerance(opt);
  // The estimates only grow: the probe ends at the first sample beyond the tolerance (Figure
  // 6-29(a) at the defaults: its whole probe took 216k evaluations, twice the resolved run).
  double exceeded_at = -1.0;
  const auto watch = [&](const State& s) {
    if (quasi->maxNeglected_m() <= atol_modal) return;
    exceeded_at = s.theta;
    throw Diverged{"the quasi-static modes' estimate passed the modal tolerance"};
  };
  const IntegrationResult r = integrateWith(sc, initial, probe, o, watch, quasi);
  if (r.interrupted) return r.rhs_evaluations;
  if (r.stopped || quasi->maxNeglected_m() > atol_modal) {
    std::ostringstream os;
    os.precision(3);
    os << "auto: resolved (quasi-static modes ";
    if (r.stopped && exceeded_at < 0)
      os << "stopped: " << r.stop_reason;
    else
      os << "would neglect ~" << quasi->maxNeglected_m() << " m"
         << (exceeded_at >= 0 ? " " + where(exceeded_at) + " already" : std::string())
         << " > the modal tolerance " << atol_modal << " m";
    os << ")";
    rejected = os.str();
    quasi.reset();
  } else {
    quasi = quasiStaticModes(sc, opt, initial, theta_end);  // afresh for the run itself
  }
  return r.rhs_evaluations;
}

}  // namespace

IntegrationResult integrate(const model::Spacecraft& sc, const State& initial,
                            const SampleTimes& sample_thetas, const IntegratorOptions& opt,
                            const std::function<void(const State&)>& on_sample) {
  const size_t first = sample_thetas.lowerBound(initial.theta);
  if (first == sample_thetas.size()) return {};
  const SampleTimes samples(sample_thetas.size() - first,
                            [&sample_thetas, first](size_t k) { return sample_thetas[first + k]; });
  std::optional<QuasiStaticModes> quasi = quasiStaticModes(sc, opt, initial, samples.back());
  std::string rejected;
  long probe_evaluations = 0;
  if (quasi && opt.fast_modes == FastModes::Auto)
    probe_evaluations = probeQuasiStatic(sc, initial, samples, opt, quasi, rejected);
  IntegrationResult res = integrateWith(sc, initial, samples, opt, on_sample, quasi);
  res.rhs_evaluations += probe_evaluations;
  if (!rejected.empty()) res.fast_modes_report = rejected;
  return res;
}

}  // namespace dsdsa::dynamics
