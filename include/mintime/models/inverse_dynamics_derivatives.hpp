#pragma once

#include "mintime/models/serial_chain_algorithms.hpp"

namespace mintime::models {

/// Partial derivatives of inverse dynamics, d tau / d q and d tau / d dq (n x n each), at
/// (q, dq, ddq), by differentiating the Newton-Euler recursion analytically (a tangent recursion
/// with all 2n directions at once, docs/derivations/inverse_dynamics_derivatives.md); d tau / d ddq
/// is the mass matrix. Faster than AD scalars by a wide margin.
void inverse_dynamics_derivatives(const SerialChain& model, SerialChainData<double>& data,
                                  const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                  const Eigen::VectorXd& ddq, Eigen::MatrixXd& dtau_dq,
                                  Eigen::MatrixXd& dtau_dv, bool with_gravity = true);

}  // namespace mintime::models
