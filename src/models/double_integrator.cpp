#include "mintime/models/double_integrator.hpp"

#include "mintime/core/error.hpp"

namespace mintime::models {

void DoubleIntegrator::validate() const {
  check::positive("DoubleIntegrator.gain (b)", gain);
  check::positive("DoubleIntegrator.input_bound (M)", input_bound);
}

LinearSystem DoubleIntegrator::state_space() const {
  validate();
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, gain;
  return {A, B, Eigen::MatrixXd::Identity(2, 2)};
}

}  // namespace mintime::models
