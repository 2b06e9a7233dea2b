#include "analysis/equilibria.hpp"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>
#include <random>
#include <sstream>

#include "analysis/equivalent_potential.hpp"
#include "dsdsa_error.hpp"
#include "model/bryant.hpp"

namespace dsdsa::analysis {

using model::bryantAngles;
using model::bryantMatrix;

std::string orientationName(const Eigen::Matrix3d& A) {
  static const char* kBody[3] = {"x0", "y0", "z0"};
  static const char* kOrbit[3] = {"X", "Y", "Z"};
  // An axis counts as along an orbital axis when its direction cosine is within this of 1.
  const double kAligned = 1e-6;
  std::string out;
  for (int i = 0; i < 3; ++i) {
    int j = 0;
    A.row(i).cwiseAbs().maxCoeff(&j);
    const double c = A(i, j);
    out += std::string(i ? " " : "") + kBody[i] + (std::abs(c) > 1.0 - kAligned ? "=" : "~") +
           (c > 0 ? "+" : "-") + kOrbit[j];
  }
  return out;
}

Eigen::Matrix3d orientationFromName(const std::string& text) {
  std::istringstream in(text);
  std::string tok;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  int count = 0;
  while (in >> tok) {
    if (tok.size() != 5 || tok[0] < 'x' || tok[0] > 'z' || tok[1] != '0' || tok[2] != '=' ||
        (tok[3] != '+' && tok[3] != '-') || tok[4] < 'X' || tok[4] > 'Z')
      throw InputError("orientation '" + text + "': expected e.g. \"x0=+X y0=+Z z0=-Y\"");
    A(tok[0] - 'x', tok[4] - 'X') = tok[3] == '+' ? 1.0 : -1.0;
    ++count;
  }
  if (count != 3 || !(A * A.transpose()).isIdentity(1e-12) || A.determinant() < 0)
    throw InputError("orientation '" + text + "' is not a right-handed set of the three body axes");
  return A;
}

namespace {

double wrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

/// Inertia scale [kg m^2] for the stationarity tolerance: the body's moments plus each
/// appendage's mass times its reach squared.
double inertiaScale(const model::SpacecraftDescription& d) {
  double s = d.body.J_body_kgm2.sum();
  for (const model::Appendage& a : d.appendages)
    s += a.mass_kg * (std::pow(a.length_m + a.hinge_body_m.norm(), 2) + a.width_m * a.width_m);
  return s > 0 ? s : 1.0;
}

std::vector<Eigen::Matrix3d> properSignedPermutations() {
  std::vector<Eigen::Matrix3d> out;
  int perm[3] = {0, 1, 2};
  do {
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
      for (int i = 0; i < 3; ++i) P(i, perm[i]) = (signs >> i & 1) ? -1.0 : 1.0;
      if (P.determinant() > 0) out.push_back(P);
    }
  } while (std::next_permutation(perm, perm + 3));
  return out;
}

struct Local {
  Eigen::Matrix3d chart;
  Eigen::VectorXd q;
  double gnorm = INFINITY;
};

class Solver {
 public:
  Solver(const model::SpacecraftDescription& d, const SearchOptions& opt)
      : d_(d), opt_(opt), scale_(inertiaScale(d)), probe_(d) {
    requireEquilibriumProblem(probe_);
    for (const model::AppendageCoordinates& c : probe_.layout().appendages)
      for (int k : c.slew_index)
        if (k >= 0) free_.push_back(k);
  }

  const model::Spacecraft& probe() const { return probe_; }
  const std::vector<int>& freeAngles() const { return free_; }
  double scale() const { return scale_; }

  /// NLopt on |grad V_e|^2 (unless newton_only), then Newton; re-charting away from the
  /// singularity.
  Local solve(Eigen::Matrix3d chart, Eigen::VectorXd q, bool newton_only = false) const {
    bool use_nlopt = !newton_only;
    for (int attempt = 0; attempt < kMaxCharts; ++attempt) {
      const model::Spacecraft sc(withChart(d_, chart));
      bool left = use_nlopt ? minimiseGradientNorm(sc, q) : false;
      use_nlopt = left && !newton_only;
      if (!left) left = newton(sc, q, kNewtonSteps);
      if (left) {
        chart = chart * bryantMatrix(q[0], q[1], q[2]);
        q.head(3).setZero();
        continue;
      }
      return {chart, q, potentialDerivatives(sc, q).gradient.norm()};
    }
    return {chart, q, INFINITY};
  }

  /// Moves a converged point to its reporting chart and polishes it there.
  Local finalize(const Local& in) const {
    const Eigen::Matrix3d A = in.chart * bryantMatrix(in.q[0], in.q[1], in.q[2]);
    const Eigen::Matrix3d& A0 = d_.body.reference_orientation;
    Local out = in;
    const Eigen::Matrix3d X = A0.transpose() * A;
    Eigen::Vector3d ang = bryantAngles(X);
    if (std::abs(std::cos(ang[1])) >= opt_.singular_cos) {
      out.chart = A0;
    } else {
      static const std::vector<Eigen::Matrix3d> perms = properSignedPermutations();
      const Eigen::Matrix3d* best = &perms[0];
      for (const Eigen::Matrix3d& P : perms)
        if ((P.transpose() * X).trace() > (best->transpose() * X).trace()) best = &P;
      ang = bryantAngles(best->transpose() * X);
      if (std::abs(std::cos(ang[1])) >= opt_.singular_cos) {
        out.chart = A0 * *best;
      } else {
        out.chart = A;
        ang.setZero();
      }
    }
    out.q.head(3) = ang;
    for (int i = 0; i < 3; ++i) out.q[i] = wrapAngle(out.q[i]);
    for (int k : free_) out.q[k] = wrapAngle(out.q[k]);
    const model::Spacecraft sc(withChart(d_, out.chart));
    newton(sc, out.q, kPolishSteps);
    out.gnorm = potentialDerivatives(sc, out.q).gradient.norm();
    return out;
  }

  bool stationary(const Local& l) const { return l.gnorm < kStationaryRelative * scale_; }

  Equilibrium classify(const Local& l) const {
    const model::Spacecraft sc(withChart(d_, l.chart));
    Equilibrium e;
    e.chart = l.chart;
    e.q = l.q;
    e.orientation = l.chart * bryantMatrix(l.q[0], l.q[1], l.q[2]);
    e.potential = equivalentPotential(sc, l.q);
    e.gradient_norm = l.gnorm;
    e.stability = analyseStability(sc, l.q);
    return e;
  }

  bool same(const Equilibrium& a, const Local& b) const {
    const Eigen::Matrix3d Ab = b.chart * bryantMatrix(b.q[0], b.q[1], b.q[2]);
    if ((a.orientation - Ab).norm() > kSamePoint) return false;
    for (int i = 3; i < a.q.size(); ++i) {
      const bool angle = std::find(free_.begin(), free_.end(), i) != free_.end();
      const double diff = angle ? wrapAngle(a.q[i] - b.q[i]) : a.q[i] - b.q[i];
      if (std::abs(diff) > kSamePoint) return false;
    }
    return true;
  }

 private:
  static constexpr int kMaxCharts = 6;
  static constexpr int kNewtonSteps = 60;
  static constexpr int kPolishSteps = 8;

  bool nearSingular(double roll) const { return std::abs(std::cos(roll)) < opt_.singular_cos; }

  struct Context {
    const Solver* self;
    const model::Spacecraft* sc;
    bool left = false;
    std::vector<double> where;
  };

  static double objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
    Context& c = *static_cast<Context*>(data);
    if (c.self->nearSingular(x[1])) {
      c.left = true;
      c.where = x;
      throw nlopt::forced_stop();
    }
    const Eigen::Map<const Eigen::VectorXd> q(x.data(), static_cast<Eigen::Index>(x.size()));
    const int n = static_cast<int>(x.size());
    const double s2 = c.self->scale_ * c.self->scale_;
    if (grad.empty()) return potentialGradient(*c.sc, q).squaredNorm() / s2;
    const Eigen::VectorXd g = potentialGradient(*c.sc, q);
    const Eigen::VectorXd Hg = gradientAndCurvature(*c.sc, q, g).hessian_times_v;
    for (int i = 0; i < n; ++i) grad[i] = 2.0 * Hg[i] / s2;
    return g.squaredNorm() / s2;
  }

  /// Returns true when the point left the chart (q then holds where).
  bool minimiseGradientNorm(const model::Spacecraft& sc, Eigen::VectorXd& q) const {
    const int n = static_cast<int>(q.size());
    nlopt::opt o(nlopt::LD_LBFGS, n);
    Context c{this, &sc, false, {}};
    o.set_min_objective(&Solver::objective, &c);
    // NLopt brings the point into Newton's basin; Newton converges quadratically from
    // there. Stop at |grad| < 1e-6 scale, or after 150 evaluations (Newton judges).
    o.set_maxeval(150);
    o.set_stopval(1e-12);
    o.set_xtol_rel(1e-12);
    std::vector<double> x(q.data(), q.data() + n);
    double f = 0;
    try {
      o.optimize(x, f);
    } catch (const nlopt::forced_stop&) {
    } catch (const nlopt::roundoff_limited&) {
    } catch (const std::runtime_error&) {  // nlopt failure: keep the best point, Newton judges
    }
    if (c.left) x = c.where;
    q = Eigen::Map<Eigen::VectorXd>(x.data(), n);
    return c.left;
  }

  /// Damped Newton steps on grad V_e = 0 with the AD Hessian (pseudo-inverse for the
  /// near-zero curvatures). Returns true when the point left the chart.
  bool newton(const model::Spacecraft& sc, Eigen::VectorXd& q, int steps) const {
    for (int it = 0; it < steps; ++it) {
      const PotentialDerivatives D = potentialDerivatives(sc, q);
      const double gn = D.gradient.norm();
      if (gn <= 1e-15 * scale_) return false;  // at round-off
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(D.hessian);
      const Eigen::VectorXd lam = es.eigenvalues();
      const double lmax = lam.cwiseAbs().maxCoeff();
      Eigen::VectorXd c = es.eigenvectors().transpose() * D.gradient;
      for (int i = 0; i < lam.size(); ++i)
        c[i] = std::abs(lam[i]) > 1e-12 * lmax ? c[i] / lam[i] : 0.0;
      const Eigen::VectorXd dq = -(es.eigenvectors() * c);
      bool accepted = false;
      for (double t = 1.0; t > 1e-3; t *= 0.5) {
        const Eigen::VectorXd qn = q + t * dq;
        if (nearSingular(qn[1])) {
          q = qn;
          return true;
        }
        if (potentialGradient(sc, qn).norm() < gn) {
          q = qn;
          accepted = true;
          break;
        }
      }
      if (!accepted) return false;
    }
    return false;
  }

  const model::SpacecraftDescription& d_;
  SearchOptions opt_;
  double scale_;
  model::Spacecraft probe_;
  std::vector<int> free_;
};

Eigen::Matrix3d randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::Quaterniond u(g(rng), g(rng), g(rng), g(rng));
  u.normalize();
  return u.toRotationMatrix();
}

}  // namespace

namespace {

struct Start {
  Eigen::Matrix3d chart;
  Eigen::VectorXd q;
};

/// The free angles' values at the description's initial (nominal) values.
void setNominalFreeAngles(const model::SpacecraftDescription& d, const model::Spacecraft& sc,
                          Eigen::VectorXd& q) {
  for (size_t i = 0; i < d.appendages.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (d.appendages[i].slew[k].mode == model::AxisMode::Free)
        q[sc.layout().appendages[i].slew_index[k]] = d.appendages[i].slew[k].profile.value0;
}

/// The symmetric candidates: 24 signed axis permutations x free angles at multiples of
/// 90 deg (or of 180 deg, or nominal; kMaxFreeAngleCombinations), modal coordinates zero.
std::vector<Start> symmetricCandidates(const Solver& solver,
                                       const model::SpacecraftDescription& d) {
  const int n = solver.probe().dof();
  const std::vector<int>& fr = solver.freeAngles();
  const int k = static_cast<int>(fr.size());
  int levels = 1;
  if (k == 0 || std::pow(4.0, k) <= kMaxFreeAngleCombinations)
    levels = 4;
  else if (std::pow(2.0, k) <= kMaxFreeAngleCombinations)
    levels = 2;
  const int combos = levels == 1 ? 1 : static_cast<int>(std::lround(std::pow(levels, k)));
  std::vector<Start> out;
  for (const Eigen::Matrix3d& P : properSignedPermutations())
    for (int c = 0; c < combos; ++c) {
      Start s{d.body.reference_orientation * P, Eigen::VectorXd::Zero(n)};
      if (levels == 1) {
        setNominalFreeAngles(d, solver.probe(), s.q);
      } else {
        int code = c;
        for (int j = 0; j < k; ++j, code /= levels)
          s.q[fr[j]] = wrapAngle((code % levels) * 2.0 * M_PI / levels);
      }
      out.push_back(s);
    }
  return out;
}

/// Solves from a start and merges the point into `found`; true if it is new.
bool accumulate(const Solver& solver, const Start& st, bool candidate,
                std::vector<Equilibrium>& found) {
  const Local l = solver.solve(st.chart, st.q);
  if (!solver.stationary(l)) return false;
  const Local f = solver.finalize(l);
  if (!solver.stationary(f)) return false;
  auto it = std::find_if(found.begin(), found.end(),
                         [&](const Equilibrium& e) { return solver.same(e, f); });
  if (it != found.end()) {
    ++it->hits;
    it->candidate_hits += candidate;
    return false;
  }
  found.push_back(solver.classify(f));
  found.back().candidate_hits = candidate;
  return true;
}

}  // namespace

EquilibriumSearch searchEquilibria(const model::SpacecraftDescription& frozen,
                                   const SearchOptions& opt) {
  if (opt.starts < 1)
    throw InputError("starts must be at least 1, got " + std::to_string(opt.starts));
  if (opt.rounds_until_stable < 1 || opt.max_rounds < opt.rounds_until_stable)
    throw InputError("need 1 <= rounds_until_stable <= max_rounds, got " +
                     std::to_string(opt.rounds_until_stable) + " and " +
                     std::to_string(opt.max_rounds));
  const Solver solver(frozen, opt);
  const int n = solver.probe().dof();
  EquilibriumSearch out;
  std::vector<Equilibrium>& found = out.equilibria;
  if (opt.symmetric_candidates) {
    const std::vector<Start> cand = symmetricCandidates(solver, frozen);
    out.candidate_starts = static_cast<int>(cand.size());
    for (const Start& st : cand) accumulate(solver, st, true, found);
  }
  std::mt19937_64 rng(opt.seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  int quiet = 0;
  while (out.rounds < opt.max_rounds && quiet < opt.rounds_until_stable) {
    bool news = false;
    for (int s = 0; s < opt.starts; ++s) {
      Start st{randomRotation(rng), Eigen::VectorXd::Zero(n)};
      for (int k : solver.freeAngles()) {
        const double a = angle(rng);  // drawn always: the orientations do not depend on the flag
        st.q[k] = opt.random_free_angles ? a : 0.0;
      }
      if (!opt.random_free_angles) setNominalFreeAngles(frozen, solver.probe(), st.q);
      news |= accumulate(solver, st, false, found);
    }
    ++out.rounds;
    out.random_starts += opt.starts;
    quiet = news ? 0 : quiet + 1;
  }
  out.stable = quiet >= opt.rounds_until_stable;
  std::sort(found.begin(), found.end(),
            [](const Equilibrium& a, const Equilibrium& b) { return a.potential < b.potential; });
  for (size_t i = 0; i < found.size(); ++i)
    if (found[i].hits == 1 && found[i].candidate_hits == 0)
      out.reached_once.push_back(static_cast<int>(i));
  return out;
}

std::vector<Equilibrium> findEquilibria(const model::SpacecraftDescription& frozen,
                                        const SearchOptions& opt) {
  return searchEquilibria(frozen, opt).equilibria;
}

std::optional<Equilibrium> refineEquilibrium(const model::SpacecraftDescription& frozen,
                                             const Eigen::VectorXd& q0, const SearchOptions& opt) {
  const Solver solver(frozen, opt);
  if (q0.size() != solver.probe().dof())
    throw InputError("initial state has " + std::to_string(q0.size()) +
                     " coordinates, the spacecraft " + std::to_string(solver.probe().dof()));
  // Newton alone first: from near a stationary point it converges to that one (NLopt on
  // |grad|^2 may slide to another); the full solve only if Newton fails.
  Local l = solver.solve(frozen.body.reference_orientation, q0, true);
  if (!solver.stationary(l)) l = solver.solve(frozen.body.reference_orientation, q0);
  if (!solver.stationary(l)) return std::nullopt;
  const Local f = solver.finalize(l);
  if (!solver.stationary(f)) return std::nullopt;
  return solver.classify(f);
}

}  // namespace dsdsa::analysis
