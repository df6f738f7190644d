# One continuation step allowed from eps = 1 towards 0.001: stops early (max_iterations: the step budget ran out).
model:
  double_integrator: {gain: 1}
bounds: {lower: -1, upper: 1}
start: {x: [0, 0]}
target: {x: [1, 0]}
cost: {eps_start: 1, eps_end: 0.001}
solver: {final_time_guess: 3, max_steps: 1}
