// Built against an installed mintime through find_package(mintime): the exported package works.
#include <cmath>

#include "mintime/control/time_optimal_pd.hpp"

int main() {
  return std::abs(mintime::control::rigid_time_optimal_rho(1, 5, 10) - std::sqrt(2.0)) < 1e-15 ? 0
                                                                                               : 1;
}
