#include "analysis/linearize.hpp"

namespace dsdsa::analysis {

Linearization linearize(const model::Spacecraft& sc, const model::State& s, double h) {
  const int n = sc.dof();
  Linearization lin;
  lin.M = dynamics::equationsOfMotion(sc, s).M;
  lin.G.resize(n, n);
  lin.K.resize(n, n);
  for (int j = 0; j < n; ++j) {
    for (int which = 0; which < 2; ++which) {
      model::State plus = s, minus = s;
      Eigen::VectorXd& vp = which == 0 ? plus.q : plus.qd;
      Eigen::VectorXd& vm = which == 0 ? minus.q : minus.qd;
      vp[j] += h;
      vm[j] -= h;
      const Eigen::VectorXd df =
          (dynamics::equationsOfMotion(sc, plus).f - dynamics::equationsOfMotion(sc, minus).f) /
          (2 * h);
      (which == 0 ? lin.K : lin.G).col(j) = -df;
    }
  }
  return lin;
}

Eigen::VectorXcd linearEigenvalues(const Linearization& lin) {
  const int n = static_cast<int>(lin.M.rows());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  const Eigen::LLT<Eigen::MatrixXd> llt(lin.M);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -llt.solve(lin.K);
  A.bottomRightCorner(n, n) = -llt.solve(lin.G);
  return Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
}

}  // namespace dsdsa::analysis
