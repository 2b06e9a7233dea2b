// Butenin's method for the planar single-beam slew (thesis Sections 5.2 and 5.3);
// derivation and the re-derived equations in docs/butenin.md.
#include "analysis/butenin.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>

#include "dsdsa_error.hpp"
#include "number_text.hpp"

namespace dsdsa::analysis {

namespace {

/// A trigonometric sum sum_k a_k sin(w_k theta + g_k) in the true anomaly: the algebra of
/// the forcing terms (products of sin/cos alpha, alpha', alpha'').
struct Term {
  double amp, omega, phase;
};
using TrigSum = std::vector<Term>;

/// Frequencies and phases closer than this are the same component (round-off of sums).
constexpr double kSameFrequency = 1e-9;
constexpr double kSamePhase = 1e-9;

Term canonical(Term t) {
  if (t.omega < 0) t = {-t.amp, -t.omega, -t.phase};
  if (std::abs(t.omega) < kSameFrequency) return {t.amp * std::sin(t.phase), 0.0, M_PI / 2};
  t.phase = std::remainder(t.phase, 2 * M_PI);  // (-pi, pi]
  if (t.phase > M_PI / 2) t = {-t.amp, t.omega, t.phase - M_PI};
  if (t.phase <= -M_PI / 2) t = {-t.amp, t.omega, t.phase + M_PI};
  return t;
}

void add(TrigSum& s, Term t) {
  t = canonical(t);
  if (t.amp == 0.0) return;
  for (Term& e : s)
    if (std::abs(e.omega - t.omega) < kSameFrequency * std::max(1.0, t.omega) &&
        std::abs(e.phase - t.phase) < kSamePhase) {
      e.amp += t.amp;
      return;
    }
  s.push_back(t);
}

TrigSum operator+(TrigSum a, const TrigSum& b) {
  for (const Term& t : b) add(a, t);
  return a;
}
TrigSum operator*(double c, TrigSum a) {
  for (Term& t : a) t.amp *= c;
  return a;
}
TrigSum operator*(const TrigSum& a, const TrigSum& b) {
  TrigSum out;
  // sin A sin B = 1/2 [cos(A - B) - cos(A + B)], cos z = sin(z + pi/2).
  for (const Term& x : a)
    for (const Term& y : b) {
      add(out, {0.5 * x.amp * y.amp, x.omega - y.omega, x.phase - y.phase + M_PI / 2});
      add(out, {-0.5 * x.amp * y.amp, x.omega + y.omega, x.phase + y.phase + M_PI / 2});
    }
  return out;
}
TrigSum constant(double c) { return c == 0.0 ? TrigSum{} : TrigSum{{c, 0.0, M_PI / 2}}; }

/// Builds sin/cos of (m alpha + c) and the slew rates as trigonometric sums over a phase.
struct SlewTrig {
  bool slewing = false;
  double x_rate = 0, x0 = 0;  ///< secular part alpha0 + s (theta - theta_b) = x_rate theta + x0
  double y_rate = 0, y0 = 0;  ///< profile angle w_s (theta - theta_b)
  double b = 0;               ///< Dalpha / (2 pi)
  double alpha_const = 0;     ///< alpha when not slewing
  int order = 0;

  /// sin(m alpha + c) = sum_k J_k(m b) sin(m x + c - k y) (Jacobi-Anger; k = 0: eq. 5.13).
  TrigSum sinOf(double m, double c) const {
    if (!slewing) return constant(std::sin(m * alpha_const + c));
    TrigSum s;
    for (int k = -order; k <= order; ++k) {
      const double jk =
          (k < 0 ? (k % 2 ? -1.0 : 1.0) : 1.0) * std::cyl_bessel_j(std::abs(k), m * b);
      add(s, {jk, m * x_rate - k * y_rate, m * x0 + c - k * y0});
    }
    return s;
  }
  TrigSum cosOf(double m, double c) const { return sinOf(m, c + M_PI / 2); }
  /// alpha' = s (1 - cos y), alpha'' = s w_s sin y.
  TrigSum rate() const {
    if (!slewing) return {};
    TrigSum s = constant(x_rate);
    add(s, {-x_rate, y_rate, y0 + M_PI / 2});
    return s;
  }
  TrigSum acceleration() const {
    if (!slewing) return {};
    TrigSum s;
    add(s, {x_rate * y_rate, y_rate, y0});
    return s;
  }
};

Eigen::Matrix2d stiffnessAt(const PlanarSlew& p, double psi0, double s1, double c1, double s2,
                            double c2) {
  const double m1 = p.m1, LL = p.mu * p.L * p.l * p.c1, La = p.mu * p.L * p.a1;
  const double C2p = std::cos(2 * psi0), S2p = std::sin(2 * psi0);
  const double cos_a2p = c1 * C2p - s1 * S2p;   // <cos(alpha + 2 psi0)>
  const double cos_2a2p = c2 * C2p - s2 * S2p;  // <cos(2 alpha + 2 psi0)>
  Eigen::Matrix2d K;
  K(0, 0) = 3 * (p.J02 - p.J01 + m1 * p.mu * p.L * p.L) * C2p +
            3 * m1 * p.B2 * p.l * p.l * cos_2a2p + 6 * m1 * LL * cos_a2p;
  K(0, 1) = K(1, 0) = 3 * m1 * (La * cos_a2p + p.Bx * p.l * cos_2a2p);
  K(1, 1) = p.kappa - 1.5 * m1 * p.Bu * (1 - cos_2a2p);
  return K;
}

}  // namespace

ButeninOptions refinedButeninOptions() { return ButeninOptions{}; }

ButeninOptions literalButeninOptions() {
  ButeninOptions o;
  o.alpha_expansion_order = 0;
  o.modal_handoff = false;
  o.exact_rates = false;
  return o;
}

std::pair<double, double> FreeMode::valueAndRate(double theta, double theta_begin,
                                                 bool exact) const {
  const double A = amplitudeAt(theta, theta_begin), tau = phaseAt(theta, theta_begin);
  const double rate =
      exact ? amplitude_rate * std::sin(tau) + A * (omega + phase_rate) * std::cos(tau)
            : A * omega * std::cos(tau);
  return {A * std::sin(tau), rate};
}

Eigen::Vector2d StandardForm::forcingAt(double theta) const {
  Eigen::Vector2d F = Eigen::Vector2d::Zero();
  for (const ForcingComponent& c : forcing) {
    const double s = std::sin(c.frequency * theta + c.phase);
    F += Eigen::Vector2d(c.D1, c.D2) * s;
  }
  return F;
}

Eigen::Matrix<double, 2, 3> StandardForm::forcedResponse(double theta) const {
  Eigen::Matrix<double, 2, 3> r = Eigen::Matrix<double, 2, 3>::Zero();
  for (const ForcingComponent& c : forcing) {
    const double w = c.frequency, a = w * theta + c.phase;
    const Eigen::Vector2d X(c.psi, c.u);
    r.col(0) += X * std::sin(a);
    r.col(1) += X * (w * std::cos(a));
    r.col(2) += X * (-w * w * std::sin(a));
  }
  return r;
}

namespace {

/// The slew's phase (alpha linear in theta plus the profile) for the trigonometric sums and
/// the averages of sin/cos (2) alpha over the phase (thesis, after eq. 5.8).
SlewTrig slewAverages(const PlanarSlew& p, StandardForm& sf) {
  SlewTrig tr;
  tr.order = sf.alpha_expansion_order;
  if (sf.slewing) {
    const double da = p.alpha1 - p.alpha0;
    sf.alpha_begin = p.alpha0;
    sf.alpha_end = p.alpha1;
    sf.slew_rate = da / p.slew_duration;
    sf.slew_frequency = 2 * M_PI / p.slew_duration;
    tr.slewing = true;
    tr.x_rate = sf.slew_rate;
    tr.x0 = p.alpha0 - sf.slew_rate * p.slew_begin;
    tr.y_rate = sf.slew_frequency;
    tr.y0 = -sf.slew_frequency * p.slew_begin;
    tr.b = da / (2 * M_PI);
    if (std::abs(da) > 1e-12) {  // averages over alpha linear in theta (thesis, after eq. 5.8)
      sf.avg_sin = (std::cos(p.alpha0) - std::cos(p.alpha1)) / da;
      sf.avg_cos = (std::sin(p.alpha1) - std::sin(p.alpha0)) / da;
      sf.avg_sin2 = (std::cos(2 * p.alpha0) - std::cos(2 * p.alpha1)) / (2 * da);
      sf.avg_cos2 = (std::sin(2 * p.alpha1) - std::sin(2 * p.alpha0)) / (2 * da);
    } else {
      sf.avg_sin = std::sin(p.alpha0), sf.avg_cos = std::cos(p.alpha0);
      sf.avg_sin2 = std::sin(2 * p.alpha0), sf.avg_cos2 = std::cos(2 * p.alpha0);
    }
  } else {
    const double a =
        p.alpha(0.5 * (sf.theta_begin + std::min(sf.theta_end, sf.theta_begin + 1.0)))[0];
    sf.alpha_begin = sf.alpha_end = a;
    tr.alpha_const = a;
    sf.avg_sin = std::sin(a), sf.avg_cos = std::cos(a);
    sf.avg_sin2 = std::sin(2 * a), sf.avg_cos2 = std::cos(2 * a);
  }
  return tr;
}

/// The forcing components (minus the exact equations at psi = psi0, u = 0, all rates zero,
/// sin/cos alpha expanded as eq. 5.13; docs/butenin.md, eq. B.14) and their forced response
/// (eq. 5.21). EvaluationError at a resonance.
void forcing(const PlanarSlew& p, const SlewTrig& tr, StandardForm& sf) {
  const double m1 = p.m1, LL = p.mu * p.L * p.l * p.c1, La = p.mu * p.L * p.a1;
  const double psi0 = sf.psi0;
  const TrigSum ad = tr.rate(), add_ = tr.acceleration();
  const TrigSum Sa = tr.sinOf(1, 0), Ca = tr.cosOf(1, 0);
  const double S2p = std::sin(2 * psi0);
  const TrigSum F1 = (2 * m1 * LL) * (Sa * ad) + (m1 * LL) * (Sa * (ad * ad)) +
                     (-m1 * p.B2 * p.l * p.l) * add_ + (-m1 * LL) * (Ca * add_) +
                     constant(-1.5 * (p.J02 - p.J01 + m1 * p.mu * p.L * p.L) * S2p) +
                     (-1.5 * m1 * p.B2 * p.l * p.l) * tr.sinOf(2, 2 * psi0) +
                     (-3 * m1 * LL) * tr.sinOf(1, 2 * psi0);
  const TrigSum F2 = (-m1 * p.l * p.Bx) * add_ +
                     (-3 * m1 * La * std::cos(psi0)) * tr.sinOf(1, psi0) +
                     (-1.5 * m1 * p.Bx * p.l) * tr.sinOf(2, 2 * psi0);
  auto component = [&](const Term& t) -> ForcingComponent& {
    for (ForcingComponent& c : sf.forcing)
      if (std::abs(c.frequency - t.omega) < kSameFrequency * std::max(1.0, t.omega) &&
          std::abs(c.phase - t.phase) < kSamePhase)
        return c;
    sf.forcing.push_back({t.omega, t.phase, 0, 0, 0, 0});
    return sf.forcing.back();
  };
  for (const Term& t : F1) component(t).D1 += t.amp;
  for (const Term& t : F2) component(t).D2 += t.amp;
  const Eigen::Matrix2d& M = sf.C_inertia;
  const Eigen::Matrix2d& K = sf.C_stiffness;
  for (ForcingComponent& c : sf.forcing) {
    const Eigen::Matrix2d A = K - c.frequency * c.frequency * M;  // Delta_i of eq. (5.21)
    if (std::abs(A.determinant()) < 1e-9 * std::abs(K.determinant())) {
      throw EvaluationError("forcing frequency " + numberText(c.frequency) +
                            " per rad resonates with a linear frequency of the standard form: the "
                            "method does not apply");
    }
    const Eigen::Vector2d X = A.partialPivLu().solve(Eigen::Vector2d(c.D1, c.D2));
    c.psi = X[0], c.u = X[1];
  }
}

}  // namespace

StandardForm standardForm(const PlanarSlew& p, double theta_begin, double theta_end, bool slewing,
                          const ButeninOptions& opt) {
  StandardForm sf;
  sf.slewing = slewing;
  sf.theta_begin = theta_begin;
  sf.theta_end = theta_end;
  sf.alpha_expansion_order = opt.alpha_expansion_order;
  const SlewTrig tr = slewAverages(p, sf);
  const double m1 = p.m1, LL = p.mu * p.L * p.l * p.c1, La = p.mu * p.L * p.a1;
  // Eq. (5.8): tan 2 psi0 = -N / D from the average gravitational moment (u terms
  // ignored); of the two roots psi0 and psi0 + pi/2 the stable one (C13 > 0).
  const double N = m1 * p.B2 * p.l * p.l * sf.avg_sin2 + 2 * m1 * LL * sf.avg_sin;
  const double D = p.J02 - p.J01 + m1 * p.mu * p.L * p.L + m1 * p.B2 * p.l * p.l * sf.avg_cos2 +
                   2 * m1 * LL * sf.avg_cos;
  double psi0 = 0.5 * std::atan2(-N, D);
  if (stiffnessAt(p, psi0, sf.avg_sin, sf.avg_cos, sf.avg_sin2, sf.avg_cos2)(0, 0) <= 0)
    throw EvaluationError(
        "the pitch equilibrium of the averaged gravitational moment is unstable "
        "(C13 <= 0): the standard form (5.9) has no oscillatory pitch");
  sf.psi0 = psi0;
  // Constant inertia (u terms into f, cos alpha averaged) and stiffness (eqs. 5.10-5.12).
  sf.C_inertia = p.massMatrix(0.0, 0.0);
  sf.C_inertia(0, 0) = p.J03 + m1 * (p.mu * p.L * p.L + p.B2 * p.l * p.l + 2 * LL * sf.avg_cos);
  sf.C_inertia(0, 1) = sf.C_inertia(1, 0) = m1 * (La * sf.avg_cos + p.Bx * p.l);
  sf.C_stiffness = stiffnessAt(p, psi0, sf.avg_sin, sf.avg_cos, sf.avg_sin2, sf.avg_cos2);
  forcing(p, tr, sf);
  return sf;
}

Eigen::Vector2d remainder(const PlanarSlew& p, const StandardForm& sf, double theta,
                          const Eigen::Vector2d& qt, const Eigen::Vector2d& qtd,
                          const Eigen::Vector2d& qtdd) {
  const Eigen::Vector2d q(sf.psi0 + qt[0], qt[1]);
  return sf.C_inertia * qtdd + sf.C_stiffness * qt - sf.forcingAt(theta) -
         p.residual(p.alpha(theta), q, qtd, qtdd);
}

namespace {

struct Modes {
  double wp, wv, ap, av;
  Eigen::Matrix2d Phi, N;
};

Modes linearModes(const StandardForm& sf) {
  const Eigen::Matrix2d& M = sf.C_inertia;
  const Eigen::Matrix2d& K = sf.C_stiffness;
  // det(K - lambda M) = 0 (eq. 5.22).
  const double a = M.determinant();
  const double b = -(K(0, 0) * M(1, 1) + K(1, 1) * M(0, 0) - K(0, 1) * M(1, 0) - K(1, 0) * M(0, 1));
  const double c = K.determinant();
  const double disc = b * b - 4 * a * c;
  if (!(a > 0) || disc < 0)
    throw EvaluationError("the standard form has no real linear frequencies");
  const double sq = std::sqrt(disc);
  const double l2 = (-b + sq) / (2 * a), l1 = c / (a * l2);
  if (!(l1 > 0) || !(l2 > 0))
    throw EvaluationError("the linear standard form is unstable (a squared frequency <= 0)");
  Modes m;
  m.wp = std::sqrt(l1), m.wv = std::sqrt(l2);
  m.ap = -(K(1, 0) - l1 * M(1, 0)) / (K(1, 1) - l1 * M(1, 1));  // eq. (5.23)
  m.av = -(K(0, 1) - l2 * M(0, 1)) / (K(0, 0) - l2 * M(0, 0));
  m.Phi << 1, m.av, m.ap, 1;
  m.N = (M * m.Phi).inverse();
  return m;
}

PhaseSolution solvePhase(const PlanarSlew& p, const StandardForm& sf, const Eigen::Vector4d& x0,
                         const ButeninOptions& opt) {
  PhaseSolution ps;
  ps.sf = sf;
  const Modes m = linearModes(sf);
  const double tb = sf.theta_begin;
  // Free amplitudes and phases from the state at theta_begin (eq. 5.20 at theta_begin).
  const Eigen::Matrix<double, 2, 3> fr = sf.forcedResponse(tb);
  const Eigen::Vector2d qt(x0[0] - sf.psi0 - fr(0, 0), x0[1] - fr(1, 0));
  const Eigen::Vector2d qtd(x0[2] - fr(0, 1), x0[3] - fr(1, 1));
  const Eigen::Matrix2d Pinv = m.Phi.inverse();
  const Eigen::Vector2d eta = Pinv * qt, etad = Pinv * qtd;
  const double w[2] = {m.wp, m.wv};
  FreeMode* modes[2] = {&ps.pitch, &ps.vibration};
  for (int k = 0; k < 2; ++k) {
    FreeMode& fm = *modes[k];
    fm.omega = w[k];
    fm.shape = k == 0 ? m.ap : m.av;
    fm.amplitude_begin = std::hypot(eta[k], etad[k] / w[k]);
    fm.phase_begin = std::atan2(eta[k], etad[k] / w[k]);
  }
  // Averaged rates of the amplitudes and phases (eq. 5.25), over both fast phases and
  // (slewing) over the slew, at the amplitudes of theta_begin.
  const int np = std::max(4, opt.average_phase_points);
  const int nt = sf.slewing ? std::max(1, opt.average_theta_points) : 1;
  const double span = sf.slewing ? sf.theta_end - sf.theta_begin : 0.0;
  double sum_cos[2] = {0, 0}, sum_sin[2] = {0, 0};
  const double Ap = ps.pitch.amplitude_begin, Av = ps.vibration.amplitude_begin;
  for (int it = 0; it < nt; ++it) {
    const double th = tb + span * (it + 0.5) / nt;
    const Eigen::Matrix<double, 2, 3> f = sf.forcedResponse(th);
    for (int i = 0; i < np; ++i) {
      const double tp = 2 * M_PI * i / np;
      for (int j = 0; j < np; ++j) {
        const double tv = 2 * M_PI * j / np;
        const Eigen::Vector2d e(Ap * std::sin(tp), Av * std::sin(tv));
        const Eigen::Vector2d ed(Ap * m.wp * std::cos(tp), Av * m.wv * std::cos(tv));
        const Eigen::Vector2d edd(-m.wp * m.wp * e[0], -m.wv * m.wv * e[1]);
        const Eigen::Vector2d r = remainder(p, sf, th, m.Phi * e + f.col(0), m.Phi * ed + f.col(1),
                                            m.Phi * edd + f.col(2));
        const Eigen::Vector2d h = m.N * r;  // modal remainder
        sum_cos[0] += h[0] * std::cos(tp), sum_sin[0] += h[0] * std::sin(tp);
        sum_cos[1] += h[1] * std::cos(tv), sum_sin[1] += h[1] * std::sin(tv);
      }
    }
  }
  const double count = double(nt) * np * np;
  // A' = <h cos tau> / w; A gamma' = -<h sin tau> / w (variation of parameters, 5.24).
  for (int k = 0; k < 2; ++k) {
    FreeMode& fm = *modes[k];
    if (!opt.vary_parameters) continue;
    fm.amplitude_rate = sum_cos[k] / count / w[k];
    const double A = fm.amplitude_begin;
    fm.phase_rate = A > 1e-12 ? -sum_sin[k] / count / (w[k] * A) : 0.0;
    if (!opt.exact_rates) continue;
    // Match the state at theta_begin with the closed form's own derivative,
    // eta' = A' sin tau + A (w + gamma') cos tau (a few fixed-point steps; A' is small).
    const double wt = w[k] + fm.phase_rate;
    const double S = eta[k];
    double Cc = etad[k] / wt;
    for (int it = 0; it < 4; ++it) {
      const double Ak = std::hypot(S, Cc);
      Cc = (etad[k] - (Ak > 0 ? fm.amplitude_rate * S / Ak : 0.0)) / wt;
    }
    fm.amplitude_begin = std::hypot(S, Cc);
    fm.phase_begin = std::atan2(S, Cc);
  }
  ps.exact_rates = opt.exact_rates;
  return ps;
}

}  // namespace

Eigen::Vector4d PhaseSolution::state(double theta) const {
  const double tb = sf.theta_begin;
  const Eigen::Matrix<double, 2, 3> f = sf.forcedResponse(theta);
  double eta[2], etad[2];
  const FreeMode* modes[2] = {&pitch, &vibration};
  for (int k = 0; k < 2; ++k)
    std::tie(eta[k], etad[k]) = modes[k]->valueAndRate(theta, tb, exact_rates);
  Eigen::Vector4d x;
  x[0] = sf.psi0 + eta[0] + vibration.shape * eta[1] + f(0, 0);
  x[1] = pitch.shape * eta[0] + eta[1] + f(1, 0);
  x[2] = etad[0] + vibration.shape * etad[1] + f(0, 1);
  x[3] = pitch.shape * etad[0] + etad[1] + f(1, 1);
  return x;
}

ButeninSolution::ButeninSolution(const model::Spacecraft& sc, const model::State& initial,
                                 const ButeninOptions& opt)
    : problem_(sc) {
  const PlanarSlew& p = problem_;
  if (std::abs(initial.q[0]) > 0 || std::abs(initial.q[1]) > 0 || std::abs(initial.qd[0]) > 0 ||
      std::abs(initial.qd[1]) > 0)
    throw InputError(
        "the initial yaw and roll and their rates must be zero (planar motion, thesis eqs. 5.2, "
        "5.3)");
  if (!(opt.alpha_expansion_order >= 0 && opt.alpha_expansion_order <= 8))
    throw InputError("alpha_expansion_order: expected 0 to 8");
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::pair<double, double>> spans;
  std::vector<bool> slewing;
  const double t0 = initial.theta;
  if (p.slew_duration > 0) {
    const double se = p.slew_begin + p.slew_duration;
    if (t0 < p.slew_begin) spans.push_back({t0, p.slew_begin}), slewing.push_back(false);
    if (t0 < se) spans.push_back({std::max(t0, p.slew_begin), se}), slewing.push_back(true);
    spans.push_back({std::max(t0, se), inf}), slewing.push_back(false);
  } else {
    spans.push_back({t0, inf}), slewing.push_back(false);
  }
  Eigen::Vector4d x(initial.q[p.pitch_index], initial.q[p.u_index], initial.qd[p.pitch_index],
                    initial.qd[p.u_index]);
  for (size_t k = 0; k < spans.size(); ++k) {
    const StandardForm sf = standardForm(p, spans[k].first, spans[k].second, slewing[k], opt);
    if (k > 0 && opt.modal_handoff) {
      // x + (Phi_next - Phi_prev) eta_prev: the free part keeps its modal amplitudes.
      const PhaseSolution& prev = phases_.back();
      const Modes mp = linearModes(prev.sf), mn = linearModes(sf);
      const double te = spans[k].first;
      const FreeMode* fm[2] = {&prev.pitch, &prev.vibration};
      Eigen::Vector2d eta, etad;
      for (int j = 0; j < 2; ++j)
        std::tie(eta[j], etad[j]) = fm[j]->valueAndRate(te, prev.sf.theta_begin, prev.exact_rates);
      const Eigen::Matrix2d dPhi = mn.Phi - mp.Phi;
      x.head<2>() += dPhi * eta;
      x.tail<2>() += dPhi * etad;
    }
    phases_.push_back(solvePhase(p, sf, x, opt));
    if (std::isfinite(spans[k].second)) x = phases_.back().state(spans[k].second);
  }
}

Eigen::Vector4d ButeninSolution::state(double theta) const {
  for (const PhaseSolution& ph : phases_)
    if (theta <= ph.sf.theta_end) return ph.state(theta);
  return phases_.back().state(theta);
}

}  // namespace dsdsa::analysis
