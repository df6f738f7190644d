model:
  double_integrator: {gain: 1}
bounds: {lower: -1, upper: 1}
start: {x: [0, 0]}
target: {x: [1, 0]}
solver: {tolerance: 1e-6, max_node: 100}
