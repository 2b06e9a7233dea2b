#include "dynamics/fast_modes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "dsdsa_error.hpp"
#include "dynamics/method_choice.hpp"
#include "dynamics/orbit_time.hpp"
#include "dynamics/system_properties.hpp"
#include "number_text.hpp"

namespace dsdsa::dynamics {
namespace {

/// Newton iterations per evaluation of the right-hand side before giving up.
constexpr int kMaxIterations = 30;
/// A reused Jacobian is refreshed when a Newton step is not this much shorter than the last.
constexpr double kContraction = 0.1;

}  // namespace

Eigen::VectorXd slowestModalRatesPerRad(const model::Spacecraft& sc, double theta_begin,
                                        double theta_end) {
  const double e = sc.orbit().eccentricity;
  const double t_end = runTime_s(sc, theta_end);
  // Fastest orbital rate over the run: at periapsis if the run passes it.
  double nu_max = std::max(orbitalRateRatio(e, theta_begin), orbitalRateRatio(e, theta_end));
  if (std::floor(theta_end / (2.0 * M_PI)) > std::floor(theta_begin / (2.0 * M_PI)) ||
      std::fmod(theta_begin, 2.0 * M_PI) == 0.0)
    nu_max = orbitalRateRatio(e, 0.0);
  Eigen::VectorXd rates = Eigen::VectorXd::Zero(sc.dof());
  for (size_t i = 0; i < sc.appendages().size(); ++i) {
    const model::Appendage& a = sc.appendages()[i];
    const model::AppendageCoordinates& c = sc.layout().appendages[i];
    const Eigen::VectorXd w = clampedModalFrequencies(sc, i, a.length.maxValue(t_end));  // [rad/s]
    for (int m = 0; m < c.modal_count && m < w.size(); ++m)
      rates[c.modal_offset + m] = w[m] / (sc.meanMotion() * nu_max);
  }
  return rates;
}

QuasiStaticModes::QuasiStaticModes(const model::Spacecraft& sc, double theta_begin,
                                   double theta_end, double ratio, double rtol, double atol_m)
    : rtol_(rtol), atol_m_(atol_m) {
  const Eigen::VectorXd rates = slowestModalRatesPerRad(sc, theta_begin, theta_end);
  for (int i = 0; i < sc.dof(); ++i)
    if (!sc.layout().isAngle(i) && rates[i] > 0.0 && rates[i] >= ratio) {
      coords_.push_back(i);
      slowest_rate_.push_back(rates[i]);
    }
  const auto nf = static_cast<Eigen::Index>(coords_.size());
  max_deflection_ = max_inertia_ = max_step_ = dropped_ = Eigen::VectorXd::Zero(nf);
}

void QuasiStaticModes::refreshJacobian(const model::Spacecraft& sc, model::Regime regime,
                                       const State& s, const Eigen::VectorXd& qdd,
                                       long& evaluations) {
  const auto nf = static_cast<Eigen::Index>(coords_.size());
  jacobian_.resize(sc.dof(), nf);  // d q'' / d q_f, all rows
  probe_ = s;
  for (Eigen::Index k = 0; k < nf; ++k) {
    const int c = coords_[static_cast<size_t>(k)];
    // q'' is nearly linear in q_f (the elastic force): a small step, well above rounding.
    const double h = 1e-8 + 1e-6 * std::abs(s.q[c]);
    probe_.q[c] = s.q[c] + h;
    dynamics::accelerations(sc, probe_, regime, probe_qdd_);
    ++evaluations;
    jacobian_.col(k) = (probe_qdd_ - qdd) / h;
    probe_.q[c] = s.q[c];
  }
  Eigen::MatrixXd jff(nf, nf);
  for (Eigen::Index r = 0; r < nf; ++r) jff.row(r) = jacobian_.row(coords_[static_cast<size_t>(r)]);
  lu_.compute(jff);
}

void QuasiStaticModes::accelerations(const model::Spacecraft& sc, model::Regime regime, State& s,
                                     Eigen::VectorXd& qdd, long& evaluations) {
  const auto nf = static_cast<Eigen::Index>(coords_.size());
  if (guess_.size() != nf) {
    guess_.resize(nf);
    for (Eigen::Index k = 0; k < nf; ++k) guess_[k] = s.q[coords_[static_cast<size_t>(k)]];
  }
  for (Eigen::Index k = 0; k < nf; ++k) {
    s.q[coords_[static_cast<size_t>(k)]] = guess_[k];
    s.qd[coords_[static_cast<size_t>(k)]] = 0.0;
  }
  dynamics::accelerations(sc, s, regime, qdd);
  ++evaluations;
  Eigen::VectorXd g(nf), delta(nf);
  double last_step = std::numeric_limits<double>::infinity();
  bool fresh = false;
  for (int it = 0; it < kMaxIterations; ++it) {
    if (jacobian_.size() == 0) {
      refreshJacobian(sc, regime, s, qdd, evaluations);
      fresh = true;
    }
    for (Eigen::Index k = 0; k < nf; ++k) g[k] = qdd[coords_[static_cast<size_t>(k)]];
    delta = -lu_.solve(g);
    bool converged = delta.allFinite();
    for (Eigen::Index k = 0; k < nf && converged; ++k) {
      const double q = std::abs(s.q[coords_[static_cast<size_t>(k)]]);
      converged = std::abs(delta[k]) <= 0.1 * rtol_ * q + 1e-9 * atol_m_;
    }
    const double step = delta.lpNorm<Eigen::Infinity>();
    if (!delta.allFinite()) break;
    for (Eigen::Index k = 0; k < nf; ++k) s.q[coords_[static_cast<size_t>(k)]] += delta[k];
    if (converged) {
      // The last step's effect on q'' to first order (its square is below rounding).
      qdd += jacobian_ * delta;
      for (Eigen::Index k = 0; k < nf; ++k) {
        const int c = coords_[static_cast<size_t>(k)];
        guess_[k] = s.q[c];
        qdd[c] = 0.0;
      }
      return;
    }
    dynamics::accelerations(sc, s, regime, qdd);
    ++evaluations;
    if (!fresh && step > kContraction * last_step) jacobian_.resize(0, 0);  // refresh next
    fresh = false;
    last_step = step;
  }
  throw EvaluationError("quasi-static modes: Newton's method did not converge at theta = " +
                        numberText(s.theta * 180.0 / M_PI) + " deg");
}

Eigen::VectorXd QuasiStaticModes::ratesAfterJump(const model::Spacecraft& sc, const State& at_break,
                                                 model::Regime before, model::Regime after,
                                                 long& evaluations) {
  State b = at_break;
  Eigen::VectorXd qdd;
  accelerations(sc, before, b, qdd, evaluations);  // the deflection at the break, q_f' = 0
  const Equations eb = equationsOfMotion(sc, b, before);
  const Equations ea = equationsOfMotion(sc, b, after);  // p = M q' + N, the same q'
  evaluations += 2;
  std::vector<int> slow;
  for (int i = 0; i < sc.dof(); ++i)
    if (std::find(coords_.begin(), coords_.end(), i) == coords_.end()) slow.push_back(i);
  const auto ns = static_cast<Eigen::Index>(slow.size());
  Eigen::MatrixXd mss(ns, ns);
  Eigen::VectorXd dp(ns);
  for (Eigen::Index r = 0; r < ns; ++r) {
    dp[r] = eb.momentum[slow[static_cast<size_t>(r)]] - ea.momentum[slow[static_cast<size_t>(r)]];
    for (Eigen::Index c = 0; c < ns; ++c)
      mss(r, c) = ea.M(slow[static_cast<size_t>(r)], slow[static_cast<size_t>(c)]);
  }
  const Eigen::VectorXd dqd = mss.llt().solve(dp);
  Eigen::VectorXd qd = b.qd;
  for (Eigen::Index r = 0; r < ns; ++r) qd[slow[static_cast<size_t>(r)]] += dqd[r];
  // What a resolved mode would do here: a load that steps (a deployment or slew that stops)
  // steps the static deflection by d, and the momenta's continuity (the resolved rates after
  // the break, from the same state with q_f' = 0) gives the mode a rate v; it then vibrates
  // about the new deflection with amplitude sqrt(d^2 + (v / omega)^2), omega its slowest
  // rate (the larger estimate). Within a segment the samples' second differences estimate
  // the inertia; across the break they would see d over the spacing squared: they restart.
  // (p = M q' + N on both sides: the resolved rates are b.qd + M_after^-1 (p_before - p_after),
  // p_after at the same q', as dynamics::ratesAfterJump but from eb and ea.)
  const Eigen::VectorXd qd_resolved = b.qd + ea.M.llt().solve(eb.momentum - ea.momentum);
  State a = b;
  a.qd = qd;
  jacobian_.resize(0, 0);  // the loads changed
  accelerations(sc, after, a, qdd, evaluations);
  for (size_t k = 0; k < coords_.size(); ++k) {
    const auto kk = static_cast<Eigen::Index>(k);
    const int c = coords_[k];
    max_step_[kk] =
        std::max(max_step_[kk], std::hypot(a.q[c] - b.q[c], qd_resolved[c] / slowest_rate_[k]));
  }
  last_samples_.clear();
  return qd;
}

State QuasiStaticModes::settleInitial(const model::Spacecraft& sc, model::Regime regime,
                                      const State& given, long& evaluations) {
  State settled = given;
  Eigen::VectorXd qdd;
  accelerations(sc, regime, settled, qdd, evaluations);
  for (size_t k = 0; k < coords_.size(); ++k) {
    const int c = coords_[k];
    dropped_[static_cast<Eigen::Index>(k)] =
        std::abs(given.q[c] - settled.q[c]) + std::abs(given.qd[c]) / slowest_rate_[k];
  }
  return settled;
}

void QuasiStaticModes::recordSample(const State& s) {
  last_samples_.push_back(s);
  if (last_samples_.size() > 3) last_samples_.erase(last_samples_.begin());
  for (size_t k = 0; k < coords_.size(); ++k) {
    const auto kk = static_cast<Eigen::Index>(k);
    const int c = coords_[k];
    max_deflection_[kk] = std::max(max_deflection_[kk], std::abs(s.q[c]));
    if (last_samples_.size() < 3) continue;
    // q_f'' by the three-point formula on unequal spacing; the neglected inertia M_ff q_f''
    // against the stiffness K_ff = omega^2 M_ff is a deflection of q_f'' / omega^2.
    const State &a = last_samples_[0], &b = last_samples_[1], &d = last_samples_[2];
    const double h1 = b.theta - a.theta, h2 = d.theta - b.theta;
    if (h1 <= 0.0 || h2 <= 0.0) continue;
    const double qdd = 2.0 * ((d.q[c] - b.q[c]) / h2 - (b.q[c] - a.q[c]) / h1) / (h1 + h2);
    max_inertia_[kk] =
        std::max(max_inertia_[kk], std::abs(qdd) / (slowest_rate_[k] * slowest_rate_[k]));
  }
}

std::string QuasiStaticModes::report(const model::Spacecraft& sc) const {
  std::ostringstream os;
  os.precision(3);
  if (!reason_.empty()) os << reason_ << ": ";
  os << "quasi-static";
  for (size_t k = 0; k < coords_.size(); ++k) {
    const auto kk = static_cast<Eigen::Index>(k);
    os << (k == 0 ? " " : "; ") << sc.layout().names[static_cast<size_t>(coords_[k])]
       << " (slowest " << slowest_rate_[k] << " per rad; max deflection " << max_deflection_[kk]
       << " m; neglected inertia ~" << max_inertia_[kk] << " m; vibration started at break points ~"
       << max_step_[kk] << " m; initial vibration dropped " << dropped_[kk] << " m)";
  }
  return os.str();
}

std::optional<QuasiStaticModes> quasiStaticModes(const model::Spacecraft& sc,
                                                 const IntegratorOptions& opt, const State& initial,
                                                 double theta_end) {
  if (opt.fast_modes == FastModes::Resolved) return std::nullopt;
  std::string reason;
  if (opt.fast_modes == FastModes::Auto) {
    // Only where the resolved run is stiff (MethodChoice::quasi_static_candidate): Auto then
    // follows the stiff vibration cycle by cycle, and the quasi-static limit costs a small
    // fraction of that where a probe run shows it neglects less than the modal tolerance
    // (dynamics/integrate.cpp). Measured on Figure 6-11 with atol_modal_m = 1e-6: 1.6k
    // evaluations and pitch within 3.8e-5 deg of the resolved rkf78 run.
    if (opt.method != Method::Auto) return std::nullopt;
    const MethodChoice resolved = chooseMethod(sc, opt, initial, theta_end);
    if (!resolved.quasi_static_candidate) return std::nullopt;
    std::ostringstream why;
    why.precision(3);
    why << "auto (the resolved run is stiff, largest modal frequency "
        << resolved.max_modal_rate_per_rad << " per rad; modes"
        << " slowest at >= " << opt.fast_mode_ratio << " times the orbital rate are not resolved)";
    reason = why.str();
  }
  std::optional<QuasiStaticModes> q(std::in_place, sc, initial.theta, theta_end,
                                    opt.fast_mode_ratio, opt.rtol,
                                    modalTolerance(opt));
  if (q->empty()) return std::nullopt;
  if (opt.method == Method::Rosenbrock4)
    throw InputError("quasi-static modes need a method other than rosenbrock4");
  q->setReason(reason);
  return q;
}

}  // namespace dsdsa::dynamics
