#pragma once
#include <Eigen/Dense>

namespace dsdsa::modes {

/// Integrals over [0, 1] of cantilever shapes 1..n (thesis eq. 3.9 and the energies).
struct CantileverIntegrals {
  Eigen::VectorXd phi;        ///< int phi_i
  Eigen::VectorXd xi_phi;     ///< int xi phi_i
  Eigen::MatrixXd phi_phi;    ///< int phi_i phi_j
  Eigen::MatrixXd d1_d1;      ///< int phi_i' phi_j'
  Eigen::MatrixXd d2_d2;      ///< int phi_i'' phi_j''
  Eigen::MatrixXd xi_d1_phi;  ///< int xi phi_i' phi_j (deployment terms)
};
CantileverIntegrals cantileverIntegrals(int n);
/// The same with an explicit Gauss-Legendre order (>= 1) instead of
/// quadratureOrderFor(n); for convergence checks.
CantileverIntegrals cantileverIntegrals(int n, int order);

/// The same integrals for free-free shapes 0..n-1 (index as in freeFree()).
struct FreeFreeIntegrals {
  Eigen::VectorXd psi;      ///< int psi_k
  Eigen::MatrixXd psi_psi;  ///< int psi_k psi_l
  Eigen::MatrixXd d1_d1;    ///< int psi_k' psi_l'
  Eigen::MatrixXd d2_d2;    ///< int psi_k'' psi_l''
};
FreeFreeIntegrals freeFreeIntegrals(int n);
/// The same with an explicit Gauss-Legendre order (>= 1).
FreeFreeIntegrals freeFreeIntegrals(int n, int order);

}  // namespace dsdsa::modes
