#pragma once
// The linear-quadratic regulator of the lqr control law (docs/model.md section 3.7): the
// state-space model about the reference (analysis/state_space.hpp, over the true anomaly),
// the weights of the [control] table and the continuous algebraic Riccati equation
//   A^T X + X A - X B R^-1 B^T X + Q = 0
// solved by SLICOT's SB02OD (the generalized Schur method); K = R^-1 B^T X, tau = -K dx.
#include <Eigen/Dense>

#include "analysis/state_space.hpp"
#include "model/spacecraft.hpp"
#include "model/state.hpp"

namespace dsdsa::analysis {

struct RiccatiSolution {
  Eigen::MatrixXd X;                         ///< the stabilizing solution, symmetric
  Eigen::VectorXcd closed_loop_eigenvalues;  ///< SB02OD's: eigenvalues of A - B R^-1 B^T X
  double rcond = 0.0;                        ///< SB02OD's reciprocal condition number
};

/// The stabilizing solution of the continuous Riccati equation (SLICOT SB02OD, DICO = 'C',
/// JOBB = 'B', L = 0). Throws InputError when SB02OD reports no stabilizing solution (INFO
/// names why).
RiccatiSolution solveContinuousRiccati(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                       const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

struct LqrDesign {
  StateSpace model;           ///< A, B about the reference (open loop)
  Eigen::MatrixXd Q, R;       ///< the weights
  Eigen::MatrixXd K;          ///< 3 x 2n [N m per unit of x = [q; q']]
  Eigen::VectorXd reference;  ///< x_ref
  RiccatiSolution riccati;
};

/// The reference state of the lqr law: the libration angles at the spec's reference attitude,
/// the other coordinates as in `initial`, every rate zero, at the initial true anomaly.
model::State lqrReferenceState(const model::ControlSpec& c, const model::State& initial);

/// The design for spacecraft `sc` (its own [control] table, law = "lqr"; the model is that of
/// sc without the control) about lqrReferenceState.
LqrDesign designLqr(const model::Spacecraft& sc, const model::State& initial);

/// d's control spec with the designed gain and reference state filled in (what the file
/// reader calls for law = "lqr").
void fillLqrGain(model::SpacecraftDescription& d, const model::State& initial);

}  // namespace dsdsa::analysis
