# A unit rest-to-rest move of a double integrator x1' = x2, x2' = u, |u| <= 1: the minimum time is
# 2 s (bang-bang, one switch at T/2). The time-energy continuation approaches it from above.
name: double integrator, unit move
model:
  double_integrator: {gain: 1.0}
bounds: {lower: -1, upper: 1}
start: {x: [0, 0]}
target: {x: [1, 0]}
cost: {type: time_energy, eps_start: 1, eps_end: 0.001}
solver: {tolerance: 1e-6, final_time_guess: 3.0}
# Also samples.csv: the solution every 10 ms, as a controller at 100 Hz takes it.
output: {directory: results/double_integrator, sample_period: 0.01}
