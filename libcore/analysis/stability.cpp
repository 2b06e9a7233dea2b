#include "analysis/stability.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "analysis/equivalent_potential.hpp"

namespace dsdsa::analysis {

std::string name(KVerdict v) {
  switch (v) {
    case KVerdict::Definite:
      return "stable";
    case KVerdict::Indefinite:
      return "indefinite";
    case KVerdict::Semidefinite:
      return "semidefinite";
  }
  return "?";
}

std::string name(LinearVerdict v) {
  switch (v) {
    case LinearVerdict::Stable:
      return "stable";
    case LinearVerdict::Unstable:
      return "unstable";
    case LinearVerdict::Marginal:
      return "marginal";
  }
  return "?";
}

KVerdict classifyStiffness(const Eigen::VectorXd& ev) {
  const double scale = ev.cwiseAbs().maxCoeff();
  const double zero = kKZeroRelative * scale;
  if (ev.minCoeff() < -zero) return KVerdict::Indefinite;
  if (ev.minCoeff() <= zero) return KVerdict::Semidefinite;
  return KVerdict::Definite;
}

StabilityReport analyseStability(const model::Spacecraft& sc, const Eigen::VectorXd& q) {
  const int n = sc.dof();
  StabilityReport r;
  r.lin = linearizeAtRest(sc, q);

  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(r.lin.K);
  r.k_eigenvalues = es.eigenvalues();
  r.k_eigenvectors = es.eigenvectors();
  r.k_verdict = classifyStiffness(r.k_eigenvalues);
  const double zero = kKZeroRelative * r.k_eigenvalues.cwiseAbs().maxCoeff();
  std::set<std::string> seen;
  for (int k = 0; k < n; ++k) {
    if (r.k_eigenvalues[k] >= -zero) continue;
    const Eigen::VectorXd v = r.k_eigenvectors.col(k);
    const double big = v.cwiseAbs().maxCoeff();
    std::string names;
    for (int i = 0; i < n; ++i)
      if (std::abs(v[i]) >= 0.5 * big) names += (names.empty() ? "" : "+") + sc.layout().names[i];
    if (seen.insert(names).second) r.k_negative_coordinates.push_back(names);
  }

  r.eigenvalues = linearEigenvalues(r.lin);
  const double smax = r.eigenvalues.cwiseAbs().maxCoeff();
  r.max_real_part = -INFINITY;
  bool zero_root = false;
  for (int i = 0; i < r.eigenvalues.size(); ++i) {
    const std::complex<double> z = r.eigenvalues[i];
    r.max_real_part = std::max(r.max_real_part, z.real());
    if (std::abs(z) <= kRealPartRelative * smax) zero_root = true;
    if (z.imag() > kRealPartRelative * smax && std::abs(z.real()) <= kRealPartRelative * smax)
      r.frequencies_cpo.push_back(z.imag());  // rad per rad of theta = cycles per orbit
  }
  std::sort(r.frequencies_cpo.begin(), r.frequencies_cpo.end());
  if (r.max_real_part > kRealPartRelative * smax)
    r.linear_verdict = LinearVerdict::Unstable;
  else if (zero_root)
    r.linear_verdict = LinearVerdict::Marginal;
  else
    r.linear_verdict = LinearVerdict::Stable;
  return r;
}

}  // namespace dsdsa::analysis
