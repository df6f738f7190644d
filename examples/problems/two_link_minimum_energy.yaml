# The torque-driven two-link arm of two_link_torque.yaml moved in a given time: minimum energy
# (J = integral of u'Wu / 2) from rest at (0, 0) to (60 deg, -30 deg) in 1.5 s under |tau| <= 20 N m,
# arriving with any velocity of the elbow (free).
name: two-link arm, minimum energy in 1.5 s
angle_unit: deg
model:
  dh:
    convention: standard
    links:
      - {a: 0.5, alpha: 0, d: 0, theta: 0, mass: 3.0, com: [-0.25, 0, 0],
         inertia: {xx: 0, yy: 0.0625, zz: 0.0625}, effort: 20}
      - {a: 0.4, alpha: 0, d: 0, theta: 0, mass: 2.0, com: [-0.2, 0, 0],
         inertia: {xx: 0, yy: 0.026667, zz: 0.026667}, effort: 20}
  gravity: [0, 0, -9.81]     # joint axes vertical: no gravity torque
  state_form: torque
start: {q: [0, 0], dq: [0, 0]}
target: {q: [60, -30], dq: [0, free]}
cost: {type: energy, final_time: 1.5}
solver: {tolerance: 1e-6}
