#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

namespace mintime {

/// Forward-mode automatic differentiation scalar with N derivative directions (Eigen's AutoDiff
/// module). N = Eigen::Dynamic sizes the derivative vector at run time.
template <int N = Eigen::Dynamic>
using AutoDiff = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;

/// The value part of a scalar, for double and AutoDiff alike.
inline double value_of(double x) {
  return x;
}
template <class Derivatives>
double value_of(const Eigen::AutoDiffScalar<Derivatives>& x) {
  return value_of(x.value());
}

/// Vector of AutoDiff scalars seeded as independent variables: entry i has derivative e_(offset+i)
/// in a space of `directions` directions.
template <class AD>
Eigen::Matrix<AD, Eigen::Dynamic, 1> seed(const Eigen::Ref<const Eigen::VectorXd>& x, int offset,
                                          int directions) {
  Eigen::Matrix<AD, Eigen::Dynamic, 1> out(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    out[i].value() = x[i];
    out[i].derivatives() = AD::DerType::Unit(directions, offset + i);
  }
  return out;
}

}  // namespace mintime
