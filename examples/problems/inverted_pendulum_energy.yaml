# An inverted pendulum, linearised (x'' = 25 x + u: it falls away from x = 0 at the rate 5 /s),
# moved from rest at 0 to rest at 1 in 4 s with the least control energy. Errors grow by e^20
# (5e8) over the move, so the computed control integrated from the start ends 0.03 from the
# target, while integrated piecewise from 16 points of the solution it follows it to 3e-9: the
# run passes with a warning that the control applied open-loop (without feedback) will not reach
# the target. The control is u = a e^(5 (4 - t)) + b e^(-5 (4 - t)) (docs/problem_file.md).
name: inverted pendulum, minimum energy in 4 s
model:
  linear:
    A: [[0, 1], [25, 0]]
    B: [[0], [1]]
bounds: {lower: -1000, upper: 1000}
start: {x: [0, 0]}
target: {x: [1, 0]}
cost: {type: energy, final_time: 4}
solver: {tolerance: 1e-6}
