// H_ab(xi) = int_0^xi w_a,xi w_b,xi by Gauss-Legendre quadrature on [0, xi]
// (docs/model.md section 2.3).
#include "modes/shortening.hpp"

#include <stdexcept>

namespace dsdsa::modes {

Eigen::MatrixXd shorteningIntegrals(const std::function<Eigen::VectorXd(double)>& slopes, double xi,
                                    const QuadratureRule& rule) {
  if (!(xi >= 0.0 && xi <= 1.0))
    throw std::invalid_argument("shorteningIntegrals: xi must lie in [0, 1]");
  Eigen::MatrixXd H;
  for (size_t g = 0; g < rule.nodes.size(); ++g) {
    const Eigen::VectorXd s = slopes(xi * rule.nodes[g]);
    if (H.size() == 0) H.setZero(s.size(), s.size());
    H.noalias() += (xi * rule.weights[g]) * s * s.transpose();
  }
  return H;
}

}  // namespace dsdsa::modes
