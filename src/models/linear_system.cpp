#include "mintime/models/linear_system.hpp"

#include "mintime/core/error.hpp"

namespace mintime::models {
namespace {

void require_finite(const char* field, const Eigen::MatrixXd& m) {
  if (!m.allFinite()) throw InvalidArgument(std::string(field) + ": expected finite entries");
}

}  // namespace

LinearSystem::LinearSystem(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C)
    : A_(std::move(A)), B_(std::move(B)), C_(std::move(C)) {
  if (A_.rows() == 0) throw InvalidArgument("LinearSystem.A: expected a non-empty matrix");
  check::size("LinearSystem.A columns", A_.rows(), A_.cols());
  check::size("LinearSystem.B rows", A_.rows(), B_.rows());
  check::size("LinearSystem.C columns", A_.rows(), C_.cols());
  require_finite("LinearSystem.A", A_);
  require_finite("LinearSystem.B", B_);
  require_finite("LinearSystem.C", C_);
}

void LinearSystem::dynamics(double, const Eigen::Ref<const Eigen::VectorXd>& x,
                            const Eigen::Ref<const Eigen::VectorXd>& u,
                            Eigen::Ref<Eigen::VectorXd> dxdt) const {
  dxdt.noalias() = A_ * x;
  dxdt.noalias() += B_ * u;
}

void LinearSystem::output(const Eigen::Ref<const Eigen::VectorXd>& x,
                          Eigen::Ref<Eigen::VectorXd> y) const {
  y.noalias() = C_ * x;
}

void LinearSystem::output_rate(const Eigen::Ref<const Eigen::VectorXd>&,
                               const Eigen::Ref<const Eigen::VectorXd>& dxdt,
                               Eigen::Ref<Eigen::VectorXd> dydt) const {
  dydt.noalias() = C_ * dxdt;
}

}  // namespace mintime::models
