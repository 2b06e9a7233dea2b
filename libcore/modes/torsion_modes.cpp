#include "modes/torsion_modes.hpp"

#include <cmath>
#include <stdexcept>

namespace dsdsa::modes {
namespace {

double waveNumber(int j) { return (2.0 * j - 1.0) * M_PI / 2.0; }

}  // namespace

ShapeValue shaftMode(int j, double xi) {
  if (j < 1) throw std::invalid_argument("shaftMode: mode index must be >= 1");
  const double k = waveNumber(j);
  const double s = std::sin(k * xi), c = std::cos(k * xi);
  return {s, k * c, -k * k * s, -k * k * k * c};
}

TorsionTables torsionTables(int count, double gj_nm2, const std::vector<double>& xi,
                            const std::vector<double>& w) {
  TorsionTables t;
  t.count = count;
  t.weight = w;
  const int np = static_cast<int>(xi.size());
  t.shape.setZero(np, count);
  t.stretch.setZero(np, count);
  Eigen::MatrixXd basis(np, 2 * count);
  for (int p = 0; p < np; ++p)
    for (int j = 0; j < count; ++j) {
      const ShapeValue v = shaftMode(j + 1, xi[static_cast<size_t>(p)]);
      t.shape(p, j) = v.f;
      t.stretch(p, j) = v.d1 * (1.0 - xi[static_cast<size_t>(p)]);
      basis(p, j) = t.shape(p, j);
      basis(p, count + j) = t.stretch(p, j);
    }
  const Eigen::Map<const Eigen::VectorXd> wv(w.data(), np);
  t.gram = basis.transpose() * wv.asDiagonal() * basis;
  t.mean = basis.transpose() * wv;
  t.K_l1.setZero(count, count);
  for (int j = 0; j < count; ++j) t.K_l1(j, j) = gj_nm2 * 0.5 * std::pow(waveNumber(j + 1), 2);
  return t;
}

}  // namespace dsdsa::modes
