# Paper 001 (Pedro et al.): the two-link arm driven by DC motors through gears, from rest at
# (0, 0) to rest at (45 deg, 60 deg), time with energy perturbation eps from 10 to 0.002.
# Model choices the paper leaves open: docs/models/pedro_two_link.md. Takes a few seconds.
name: paper 001, two-link DC-motor arm
angle_unit: deg
model:
  preset: {name: pedro_two_link, link_mass: uniform_rod, elbow_motor: at_elbow}
  state_form: voltage_current     # x = (q, dq, i); voltage_jerk is the paper's (q, dq, ddq)
  rotor_inertia: true             # N^2 I_m added to the diagonal of M(q)
bounds: {lower: [-12, -12], upper: [12, 12]}   # motor voltages [V]; the paper gives no bound
start: {q: [0, 0], dq: [0, 0]}                 # currents default to the holding currents (0)
target: {q: [45, 60], dq: [0, 0]}
cost: {type: time_energy, eps_start: 10, eps_end: 0.002, weights: [1, 1]}
solver: {tolerance: 1e-5, max_nodes: 5000, initial_nodes: 41, final_time_guess: 2.0}
output: {directory: results/pedro, plots: true}
