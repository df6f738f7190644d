#pragma once

#include "mintime/control/saturated_pd.hpp"
#include "mintime/models/double_integrator.hpp"
#include "mintime/models/flexible_arm.hpp"
#include "mintime/ocp/flexible_time_optimal.hpp"

namespace mintime::control {

/// Eq 3 of paper 003: the slope of the line through the bang-bang switching point and the origin,
/// rho = 2 sqrt(b M / |x1_0|) [1/s]. Throws for b <= 0, M <= 0 or x1_0 = 0.
double rigid_time_optimal_rho(double gain, double input_bound, double x1_0);

/// Eq 2 for the double integrator: the saturated PD law with rho from eq 3 and the given k.
SaturatedPd rigid_time_optimal_pd(const models::DoubleIntegrator& plant, double x1_0, double k);
/// The same law run by a digital controller with period T [s]: also checks eqs 4-5.
SaturatedPd rigid_time_optimal_pd(const models::DoubleIntegrator& plant, double x1_0, double k,
                                  double sampling_period);

/// Eqs 4-5: a sampled PD loop with period T [s] needs k < 2/(b T) and rho < 2/T. Throws
/// InvalidArgument naming the violated limit; b is the plant's high-frequency input gain.
void check_sampling_limits(const PdGains& gains, double gain, double sampling_period);

/// Everything the PD laws of paper 003's section 3 need, derived from the bang-bang solution.
struct FlexiblePdDesign {
  ocp::FlexibleRestToRest bang_bang;  ///< eqs 9, 10, 13, 14
  double rho1;                        ///< slope of line A through s1, s2 (eq 15) [1/s]
  double rho2;                        ///< slope of line B through s3 and the origin (eq 15) [1/s]
  ocp::PhasePoint average_point;      ///< mean of s1, s2, s3 (single-line PD)
  double rho_single;                  ///< slope of the line through average_point and the origin
  double rho_rigid;                   ///< eq 3 with b = b0^2 (flexibility neglected)
};

FlexiblePdDesign design_flexible_pd(const models::FlexibleArm& arm, double y1_0);

}  // namespace mintime::control
