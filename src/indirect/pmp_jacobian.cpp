#include "pmp_jacobian.hpp"

#include <utility>

#include "mintime/core/fixed_length.hpp"

namespace mintime::indirect::detail {
namespace {

/// Column by column: each of the four blocks' column c sums nu columns of fu and Hxu, with the
/// state dimension a compile-time constant where NX > 0 so that Eigen's fixed-size vector code
/// runs it (its run-time-sized expressions cost more in set-up than in arithmetic at these sizes).
/// The same operations in the same order for every NX.
template <int NX>
MINTIME_VECTOR_CLONES void assemble(int nx_at_run_time, int nu, double T, const double* fx,
                                    long fx_stride, const double* fu, long fu_stride,
                                    const double* H, long H_stride, const double* D, double* J,
                                    long J_stride) {
  static constexpr int kRows = NX > 0 ? NX : Eigen::Dynamic;
  using Column = Eigen::Matrix<double, kRows, 1>;
  using Out = Eigen::Map<Column>;
  using In = Eigen::Map<const Column>;
  using StridedIn = Eigen::Map<const Column, 0, Eigen::InnerStride<>>;
  const int nx = FixedLength<NX>::of(nx_at_run_time);
  for (int c = 0; c < nx; ++c) {
    Out xx(J + c * J_stride, nx), lx(J + c * J_stride + nx, nx);
    Out xl(J + (nx + c) * J_stride, nx), ll(J + (nx + c) * J_stride + nx, nx);
    xx.setZero();
    xl.setZero();
    lx.setZero();
    ll.setZero();
    for (int j = 0; j < nu; ++j) {
      if (D[j] == 0.0) continue;
      const double a = D[j] * H[(nx + j) + c * H_stride];  // du_j/dx_c = (D Hux)(j, c)
      const double b = D[j] * fu[c + j * fu_stride];       // du_j/dlam_c = (D fu')(j, c)
      const In fu_j(fu + j * fu_stride, nx), Hxu_j(H + (nx + j) * H_stride, nx);
      xx += fu_j * a;
      xl += fu_j * b;
      lx += Hxu_j * a;
      ll += Hxu_j * b;
    }
    const In fx_c(fx + c * fx_stride, nx), Hxx_c(H + c * H_stride, nx);
    const StridedIn fx_row(fx + c, nx, Eigen::InnerStride<>(fx_stride));
    xx = T * (fx_c + xx);
    xl = T * xl;
    lx = T * (-Hxx_c - lx);
    ll = T * (-fx_row - ll);
  }
}

struct Assemblies {
  template <int NX>
  static PmpJacobian::Kernel at() {
    return assemble<NX>;
  }
};

/// The state dimensions of the usual models, unrolled: arms of 1 to 7 joints in the torque and
/// static forms (2 n), of 1, 2, 3 and 6 joints in the current and jerk forms (3 n); any other at
/// run time.
using StateDimensions = std::integer_sequence<int, 2, 3, 4, 6, 8, 9, 10, 12, 14, 18>;

}  // namespace

PmpJacobian::PmpJacobian(int state_dim)
    : nx_(state_dim), kernel_(instantiation_for<Assemblies>(state_dim, StateDimensions{})) {}

void PmpJacobian::operator()(double T, const Eigen::MatrixXd& fx, const Eigen::MatrixXd& fu,
                             const Eigen::MatrixXd& H, const Eigen::VectorXd& D,
                             Eigen::Ref<Eigen::MatrixXd> J) const {
  kernel_(nx_, static_cast<int>(fu.cols()), T, fx.data(), fx.outerStride(), fu.data(),
          fu.outerStride(), H.data(), H.outerStride(), D.data(), J.data(), J.outerStride());
}

}  // namespace mintime::indirect::detail
