# A harmonic oscillator x'' = -4 x + u (natural frequency 2 rad/s) brought to rest at the origin
# from (3, 1) under |u| <= 1: the time-optimal control is bang-bang with a switch every half
# period (minimum time 9.7912 s). The branch of time-energy extremals folds as eps falls (one
# more half period of saturation at a time): the continuation crosses those folds in T.
name: harmonic oscillator to rest
model:
  linear:
    A: [[0, 1], [-4, 0]]
    B: [[0], [1]]
bounds: {lower: -1, upper: 1}
start: {x: [3, 1]}
target: {x: [0, 0]}
cost: {eps_start: 10, eps_end: 0.001}
solver: {tolerance: 1e-6}
