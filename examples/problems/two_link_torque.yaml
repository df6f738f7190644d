# A torque-driven two-link planar arm given by its DH table (links as thin rods with a tip mass),
# moving in a horizontal plane from rest at (0, 0) to rest at (60 deg, -30 deg) under |tau| <= 20 N m.
name: two-link arm, torque-driven
angle_unit: deg
model:
  dh:
    convention: standard
    links:
      # DH frame i sits at the far end of link i with x along the link, so a rod's centre of
      # mass is at -l/2 on x; inertia about the centre of mass, m l^2 / 12 about y and z.
      - {a: 0.5, alpha: 0, d: 0, theta: 0, mass: 3.0, com: [-0.25, 0, 0],
         inertia: {xx: 0, yy: 0.0625, zz: 0.0625}, effort: 20}
      - {a: 0.4, alpha: 0, d: 0, theta: 0, mass: 2.0, com: [-0.2, 0, 0],
         inertia: {xx: 0, yy: 0.026667, zz: 0.026667}, effort: 20}
  gravity: [0, 0, -9.81]     # joint axes vertical: no gravity torque
  state_form: torque
start: {q: [0, 0], dq: [0, 0]}
target: {q: [60, -30], dq: [0, 0]}
# eps weighs u^2 in (N m)^2: at 0.01 the energy with both torques at 20 N m would cost 4 per
# second against the time term's 1, and T = 0.606 s; at 1e-4 it is 0.3495 s, near minimum time.
cost: {eps_start: 0.1, eps_end: 1e-4}
solver: {tolerance: 1e-6, final_time_guess: 2.0}   # the zero-costate start needs a T guess that is not too short
