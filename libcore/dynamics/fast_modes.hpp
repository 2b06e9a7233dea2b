#pragma once
// Quasi-static (singular-perturbation) treatment of modes far faster than anything of
// interest (run.fast_modes = "quasi-static", docs/spacecraft-file.md): such a modal
// coordinate is not integrated but follows its static deflection under the current loads,
// the root q_f of its rows of the equations of motion with q_f'' = q_f' = 0 given the other
// coordinates and their rates (the accelerations a_f(q_s, q_f, q_s', 0) = 0: then M (a_s, 0) = f,
// i.e. the slow rows with q_f'' = 0 and the fast rows balanced by the d'Alembert loads of
// a_s). Solved by Newton's method with a forward-difference Jacobian over q_f, reused while
// the iterations contract; every evaluation is counted. What this neglects is estimated
// along the run (the mode's inertia against its stiffness, the vibration dropped at the
// start) and reported.
#include <Eigen/Dense>
#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dynamics/equations.hpp"
#include "dynamics/integrate.hpp"

namespace dsdsa::dynamics {

/// Per coordinate of q: the slowest clamped modal frequency of a modal coordinate over the
/// run (at the longest deployed length, the fastest orbital rate) per rad of true anomaly;
/// 0 for the angles.
Eigen::VectorXd slowestModalRatesPerRad(const model::Spacecraft& sc, double theta_begin,
                                        double theta_end);

class QuasiStaticModes {
 public:
  /// The modal coordinates whose slowest rate over the run is at least `ratio` per rad of
  /// true anomaly (ratio times the orbital rate). `rtol` and `atol_m` set the Newton
  /// iterations' convergence (steps below 1e-3 of the integrator's tolerance).
  QuasiStaticModes(const model::Spacecraft& sc, double theta_begin, double theta_end, double ratio,
                   double rtol, double atol_m);

  bool empty() const { return coords_.empty(); }
  const std::vector<int>& coordinates() const { return coords_; }

  /// Puts the static deflection into s.q (and 0 into s.qd) for the quasi-static
  /// coordinates and q'' into qdd (0 for them). Adds the evaluations to `evaluations`.
  /// Throws EvaluationError when Newton's method does not converge.
  void accelerations(const model::Spacecraft& sc, model::Regime regime, State& s,
                     Eigen::VectorXd& qdd, long& evaluations);

  /// Rates of the other coordinates just after a break point: their generalized momenta
  /// continuous with q_f' = 0 on both sides (docs/model.md section 1). Records the step of
  /// the static deflection across it (the vibration a resolved mode would start there).
  Eigen::VectorXd ratesAfterJump(const model::Spacecraft& sc, const State& at_break,
                                 model::Regime before, model::Regime after, long& evaluations);

  /// The run's first state with the static deflection (the vibration about it dropped, and
  /// recorded for the report).
  State settleInitial(const model::Spacecraft& sc, model::Regime regime, const State& given,
                      long& evaluations);
  /// Records a sample (for the estimate of the neglected inertia).
  void recordSample(const State& s);

  /// One line for the metadata and stderr: the coordinates, their slowest rates, the
  /// largest deflection, the estimated neglected inertia and the dropped vibration [m].
  std::string report(const model::Spacecraft& sc) const;

  /// What the quasi-static treatment neglects so far, as a deflection [m]: the largest of the
  /// neglected inertia within the segments and the deflection's steps at the break points.
  double maxNeglected_m() const {
    return max_inertia_.size() > 0 ? std::max(max_inertia_.maxCoeff(), max_step_.maxCoeff())
                                   : 0.0;
  }
  /// The slowest rate of the quasi-static modes [per rad of true anomaly].
  double slowestRatePerRad() const {
    return slowest_rate_.empty() ? 0.0
                                 : *std::min_element(slowest_rate_.begin(), slowest_rate_.end());
  }

  /// Why the modes are quasi-static (FastModes::Auto: the resolved run's method choice),
  /// prefixed to the report; empty for FastModes::QuasiStatic.
  void setReason(std::string why) { reason_ = std::move(why); }

 private:
  std::vector<int> coords_;
  std::vector<double> slowest_rate_;  ///< per rad of true anomaly, per coordinate in coords_
  double rtol_, atol_m_;
  std::string reason_;
  Eigen::VectorXd guess_;     ///< the last solution (warm start)
  Eigen::MatrixXd jacobian_;  ///< d a_f / d q_f, empty until first needed
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  State probe_;  ///< storage for the Jacobian's shifted states
  Eigen::VectorXd probe_qdd_;
  // For the report.
  std::vector<State> last_samples_;  ///< the last three samples since the last break point
  Eigen::VectorXd max_deflection_, max_inertia_, max_step_, dropped_;

  void refreshJacobian(const model::Spacecraft& sc, model::Regime regime, const State& s,
                       const Eigen::VectorXd& qdd, long& evaluations);
};

/// The quasi-static modes of a run with opt.fast_modes = QuasiStatic, or with Auto (and
/// Method::Auto) where the resolved run would get BDF; none (nullopt) when resolved or when
/// no mode is above the ratio. InputError with Method::Rosenbrock4 and QuasiStatic.
std::optional<QuasiStaticModes> quasiStaticModes(const model::Spacecraft& sc,
                                                 const IntegratorOptions& opt, const State& initial,
                                                 double theta_end);

}  // namespace dsdsa::dynamics
