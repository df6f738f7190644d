# A planar three-link arm in a vertical plane (gravity along -x, the links upright at q = 0),
# rods of 0.4 m and 2 kg under |tau| <= 40 / 25 / 10 N m, from rest upright to rest at
# (45, -30, 60) deg. No fixed-time start converges from the straight line or the quintic path at
# any T searched; the start is found by moving the target (a few seconds).
name: three-link arm against gravity
angle_unit: deg
model:
  dh:
    convention: standard
    links:
      # DH frame i at the far end of link i, x along the link: a rod's centre of mass at -l/2.
      - {a: 0.4, alpha: 0, mass: 2.0, com: [-0.2, 0, 0], inertia: {xx: 0, yy: 0.026667, zz: 0.026667}, effort: 40}
      - {a: 0.4, alpha: 0, mass: 2.0, com: [-0.2, 0, 0], inertia: {xx: 0, yy: 0.026667, zz: 0.026667}, effort: 25}
      - {a: 0.4, alpha: 0, mass: 2.0, com: [-0.2, 0, 0], inertia: {xx: 0, yy: 0.026667, zz: 0.026667}, effort: 10}
  gravity: [-9.81, 0, 0]
  state_form: torque
start: {q: [0, 0, 0], dq: [0, 0, 0]}
target: {q: [45, -30, 60], dq: [0, 0, 0]}
# eps weighs u^2 in (N m)^2: at eps_end = 0.01 the energy at full torque outweighs time (mintime
# warns), T = 0.764 s; the same arm at 1e-4 takes 0.382 s (and its start then converges without
# moving the target).
cost: {eps_start: 0.1, eps_end: 0.01}
solver: {tolerance: 1e-6, final_time_guess: 2.0}
