#pragma once

#include <cstddef>
#include <vector>

#include "mintime/indirect/time_energy_solver.hpp"

namespace mintime::indirect {

/// A solution read at equally spaced instants, as a controller running at a fixed rate takes a
/// feedforward: states and costates from the collocation's C1 cubic, the control the minimiser
/// of H at each instant (the control law itself, so that a switching between two nodes shows at
/// the instant it happens, where the nodes' controls joined by lines would smear it over an
/// interval) and the switching functions sigma = fu' lam.
struct SolutionSamples {
  std::vector<double> time;   ///< t_k = k period, and T when that is not one of them [s]
  Eigen::MatrixXd states;     ///< nx x samples
  Eigen::MatrixXd costates;   ///< nx x samples
  Eigen::MatrixXd controls;   ///< nu x samples
  Eigen::MatrixXd switching;  ///< nu x samples
};

/// How many samples sample_solution takes over [0, T] at `period`: floor(T / period) + 1, one
/// more when T is not a multiple of the period (to 1e-9 of a period: the last two instants may
/// be closer than a period, never closer than that), the largest size_t when the count passes
/// 10^18. Throws InvalidArgument unless T >= 0 and the period are finite and the period positive.
std::size_t sample_count(double final_time, double period);

/// The solution at t_k = k period over [0, T] and at T. Throws InvalidArgument for a period that
/// is not positive and finite, a solution without a trajectory, or more than max_samples samples.
SolutionSamples sample_solution(ocp::DifferentiableDynamics& dynamics,
                                const ocp::TimeEnergyProblem& problem,
                                const IndirectSolution& solution, double period,
                                std::size_t max_samples = 10'000'000);

}  // namespace mintime::indirect
