model:
  double_integrator: {}
bounds: {lower: -1, upper: 1}
start: {x: [0, 0]}
target: {x: [1, 0]}
solver: {tolerance: 1e-15}
