# A sample period must be a positive time in seconds.
model:
  double_integrator: {}
bounds: {lower: -1, upper: 1}
start: {x: [0, 0]}
target: {x: [1, 0]}
output:
  sample_period: -0.01
