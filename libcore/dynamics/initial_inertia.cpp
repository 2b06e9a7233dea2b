#include "dynamics/initial_inertia.hpp"

#include <cmath>

#include "dsdsa_error.hpp"
#include "dynamics/equations.hpp"
#include "number_text.hpp"

namespace dsdsa::dynamics {

void checkInitialInertia(const model::Spacecraft& sc, const model::State& s) {
  const Eigen::MatrixXd M = equationsOfMotion(sc, s).M;
  const int n = static_cast<int>(M.rows());
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n; ++k) {
    double pivot = M(k, k);
    for (int j = 0; j < k; ++j) pivot -= L(k, j) * L(k, j);
    if (!(M(k, k) > 0.0) || !(pivot > kInertiaPivotFraction * M(k, k))) {
      throw InputError("initial." + sc.layout().columnName(k) + ": the coordinate '" +
                       sc.layout().names[static_cast<size_t>(k)] +
                       "' carries no inertia at the initial state (the mass matrix is singular "
                       "there: pivot " +
                       numberText(pivot) + " of diagonal " + numberText(M(k, k)) +
                       "); hold or prescribe it, or change the model");
    }
    L(k, k) = std::sqrt(pivot);
    for (int i = k + 1; i < n; ++i) {
      double v = M(i, k);
      for (int j = 0; j < k; ++j) v -= L(i, j) * L(k, j);
      L(i, k) = v / L(k, k);
    }
  }
}

}  // namespace dsdsa::dynamics
