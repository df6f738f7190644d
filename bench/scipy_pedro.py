#!/usr/bin/env python3
"""Paper 001's continuation side by side: `mintime solve` against scipy.integrate.solve_bvp.

Usage: python3 bench/scipy_pedro.py MINTIME_BINARY [TOLERANCE] [MAX_NODES] [FACTOR] [INTERMEDIATE]

Each solver runs REPEATS times (environment variable, default 3) and the medians are compared:
one run of either varies by 20-40 % on a shared machine. scipy's repeats run in one Python
process, so all but its first are warm; each `mintime solve` is a fresh process, a cold start.
Where bench/bench_indirect sits next to the binary's build (or BENCH_INDIRECT names it), the
same continuation repeated in one process (BM_PedroContinuation, Google Benchmark) gives the warm
ratio too, at tolerances 1e-3, 1e-4 and 1e-5, with every intermediate step at mintime's default.

With FACTOR (e.g. 0.8) scipy follows the geometric schedule eps_(k+1) = FACTOR eps_k from 10 to
0.002 instead of mintime's accepted steps (- keeps mintime's). INTERMEDIATE sets the tolerance of
the steps before eps_end for both (default: mintime's default, 1e-2; 0: every step at TOLERANCE).

Both solve the same Pontryagin boundary value problem (the two-link DC-motor arm of paper 001 in
the state (q, dq, i), rest to rest (0, 0) -> (45, 60) deg, |u| <= 12 V, rods, elbow motor at the
elbow, rotor inertia N^2 I_m on the diagonal of M) with the same collocation tolerance, the same
start (a fixed-time solve at T = 2 s and eps_start = 10 from zero costates, then eps and the
costates scaled together until H = 0, as mintime does) and the same eps sequence: the steps mintime
accepted, read from its summary.json, each at the same tolerance (the intermediate tolerance before
eps_end, the requested one at eps_end). scipy gets the costate equations from
complex-step derivatives of f (exact to rounding, so its own finite-difference Jacobian is clean)
and builds its Newton Jacobian by finite differences, as solve_bvp does by default. Prints T* and
wall time of each, the ratio, and (with mintime's schedule) the time of each step on both sides. Needs python3-numpy and python3-scipy (Debian 12).
"""
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.integrate import solve_bvp

# Paper 001's data (docs/models/pedro_two_link.md).
L1, L2, M1, M2, M_JOINT2, M_END, M_MOTOR = 0.4, 0.3, 5.0, 5.0, 6.5, 6.0, 13.2
R, L, KE, KT, N, I_M = 1.45, 0.006, 0.535, 0.5298, 10.0, 0.00485
BOUND = 12.0
TARGET = np.array([np.pi / 4, np.pi / 3, 0, 0, 0, 0])

# Link 1 carries the joint-2 mass and motor 2 at the elbow; link 2 the end effector at the tip.
MASS2 = M2 + M_END
FIRST2 = M2 * L2 / 2 + M_END * L2  # first moment of link 2 about joint 2
I1 = M1 * L1**2 / 3 + (M_JOINT2 + M_MOTOR) * L1**2  # about joint 1
I2 = M2 * L2**2 / 3 + M_END * L2**2  # about joint 2
J_ROTOR = N**2 * I_M


def dynamics(x, u):
    """f(x, u) for columns of states x (6 x m) and controls u (2 x m); complex-safe."""
    q2, dq1, dq2, i1, i2 = x[1], x[2], x[3], x[4], x[5]
    c, s = np.cos(q2), np.sin(q2)
    m11 = I1 + I2 + MASS2 * L1**2 + 2 * L1 * FIRST2 * c + J_ROTOR
    m12 = I2 + L1 * FIRST2 * c
    m22 = I2 + J_ROTOR
    h = L1 * FIRST2 * s
    tau1 = N * KT * i1 + h * (2 * dq1 * dq2 + dq2**2)
    tau2 = N * KT * i2 - h * dq1**2
    det = m11 * m22 - m12**2
    ddq1 = (m22 * tau1 - m12 * tau2) / det
    ddq2 = (m11 * tau2 - m12 * tau1) / det
    di1 = (u[0] - R * i1 - N * KE * dq1) / L
    di2 = (u[1] - R * i2 - N * KE * dq2) / L
    return np.array([dq1, dq2, ddq1, ddq2, di1, di2])


def control(lam, eps):
    """The minimiser of H over the box: u = clamp(-sigma / eps), sigma = B' lam = lam_i / L."""
    return np.clip(-lam[4:6] / (L * eps), -BOUND, BOUND)


def costate_rate(x, u, lam):
    """-fx' lam by complex-step derivatives along each state direction."""
    out = np.empty_like(lam)
    step = 1e-30
    for k in range(6):
        xc = x.astype(complex)
        xc[k] += 1j * step
        out[k] = -np.sum(lam * dynamics(xc, u).imag / step, axis=0)
    return out


# Calls of the right-hand side and the mesh points they covered (its finite-difference Jacobian
# included): how much work scipy did, next to its time.
CALLS = {"rhs": 0, "points": 0}
# Seconds of each of scipy's steps in the last run: the fixed-time start, then each eps.
STEPS = []


def pmp(eps, fixed_time=None):
    def rhs(s, y, p=None):
        CALLS["rhs"] += 1
        CALLS["points"] += y.shape[1]
        T = fixed_time if fixed_time is not None else p[0]
        x, lam = y[:6], y[6:]
        u = control(lam, eps)
        return T * np.vstack([dynamics(x, u), costate_rate(x, u, lam)])

    def bc(ya, yb, p=None):
        r = [ya[:6], yb[:6] - TARGET]
        if fixed_time is None:
            r.append([hamiltonian(eps, yb)])
        return np.concatenate(r)

    return rhs, bc


def run_mintime(binary, tolerance, max_nodes, intermediate, directory):
    problem = os.path.join(directory, "pedro.yaml")
    with open(problem, "w") as f:
        f.write(f"""angle_unit: deg
model:
  preset: {{name: pedro_two_link, link_mass: uniform_rod, elbow_motor: at_elbow}}
  state_form: voltage_current
  rotor_inertia: true
bounds: {{lower: [-{BOUND}, -{BOUND}], upper: [{BOUND}, {BOUND}]}}
start: {{q: [0, 0], dq: [0, 0]}}
target: {{q: [45, 60], dq: [0, 0]}}
cost: {{type: time_energy, eps_start: 10, eps_end: 0.002}}
solver: {{tolerance: {tolerance}, max_nodes: {max_nodes}, initial_nodes: 41, final_time_guess: 2.0{intermediate}}}
# The comparison is at the given tolerance: no re-solve at a tighter one to meet the checks.
checks: {{final_state_error: 1, hamiltonian: 1}}
""")
    out = os.path.join(directory, "out")
    start = time.perf_counter()
    code = subprocess.run([binary, "solve", problem, "--out", out, "--no-plots", "-q"]).returncode
    wall = time.perf_counter() - start
    if code != 0:
        raise SystemExit(f"mintime solve exited with {code}")
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    schedule = [step["eps"] for step in summary["continuation"]
                if step["accepted"] and not step["fixed_time"]]
    return summary, schedule, wall


def step_seconds(summary):
    """Seconds of each step of mintime's run: the fixed-time start (every attempt before the first
    free-time one), then each accepted eps step with the attempts that led to it."""
    steps = summary["continuation"]
    first = next((k for k, step in enumerate(steps) if not step["fixed_time"]), len(steps))
    out, pending = [sum(step["seconds"] for step in steps[:first])], 0.0
    for step in steps[first:]:
        pending += step["seconds"]
        if step["accepted"] and not step["fixed_time"]:
            out.append(pending)
            pending = 0.0
    return out


def bench_binary(mintime_binary):
    """bench_indirect of the same build, or None."""
    named = os.environ.get("BENCH_INDIRECT")
    if named:
        return named
    build = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(mintime_binary))))
    candidate = os.path.join(build, "bench", "bench_indirect")
    return candidate if os.access(candidate, os.X_OK) else None


def run_warm(binary, tolerance, repeats):
    """Median wall time [s] of BM_PedroContinuation's repetitions at `tolerance`, or None."""
    exponent = -np.log10(tolerance)
    if abs(exponent - round(exponent)) > 1e-9 or round(exponent) not in (3, 4, 5):
        return None
    out = subprocess.run([binary, f"--benchmark_filter=BM_PedroContinuation/{round(exponent)}/",
                          f"--benchmark_repetitions={max(repeats, 3)}",
                          "--benchmark_format=json"], capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(f"{binary} exited with {out.returncode}: {out.stderr}")
    runs = [b for b in json.loads(out.stdout)["benchmarks"] if b.get("run_type") == "iteration"]
    if not runs or any(b.get("error_occurred") for b in runs):
        raise SystemExit(f"{binary}: BM_PedroContinuation did not run cleanly")
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    return float(np.median([b["real_time"] * scale[b["time_unit"]] for b in runs]))


def hamiltonian(eps, y):
    x, lam = y[:6, None], y[6:, None]
    u = control(lam, eps)
    return 1 + eps / 2 * np.sum(u**2) + float(np.sum(lam * dynamics(x, u)))


def run_scipy(schedule, tolerance, intermediate, max_nodes, eps_start=10.0):
    mesh = np.linspace(0, 1, 41)
    y = np.zeros((12, mesh.size))
    y[:6] = TARGET[:, None] * mesh
    start = time.perf_counter()
    rhs, bc = pmp(eps_start, fixed_time=2.0)
    sol = solve_bvp(rhs, bc, mesh, y, tol=max(tolerance, intermediate), max_nodes=max_nodes)
    STEPS.clear()
    STEPS.append(time.perf_counter() - start)
    if not sol.success:
        return None, eps_start, time.perf_counter() - start, "fixed-time start: " + sol.message
    mesh, y, p = sol.x, sol.y, np.array([2.0])
    # H = 1 + h0 along the fixed-time solution: scaling eps and the costates by -1 / h0 makes it a
    # free-time solution at eps_start / -h0 (the first eps of mintime's schedule).
    h0 = hamiltonian(eps_start, y[:, -1]) - 1.0
    if h0 < 0:
        y[6:] *= -1.0 / h0
    for k, eps in enumerate(schedule):
        rhs, bc = pmp(eps)
        tol = tolerance if k + 1 == len(schedule) else max(tolerance, intermediate)
        step_start = time.perf_counter()
        sol = solve_bvp(rhs, bc, mesh, y, p, tol=tol, max_nodes=max_nodes)
        STEPS.append(time.perf_counter() - step_start)
        if not sol.success:
            return None, eps, time.perf_counter() - start, sol.message
        mesh, y, p = sol.x, sol.y, sol.p
    return p[0], schedule[-1], time.perf_counter() - start, f"{mesh.size} nodes"


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    binary = argv[1]
    tolerance = float(argv[2]) if len(argv) > 2 else 1e-4
    max_nodes = int(argv[3]) if len(argv) > 3 else 5000
    factor = float(argv[4]) if len(argv) > 4 and argv[4] != "-" else None
    intermediate = f", intermediate_tolerance: {argv[5]}" if len(argv) > 5 else ""
    repeats = int(os.environ.get("REPEATS", "3"))
    solve_times, walls, our_steps = [], [], []
    for _ in range(repeats):
        with tempfile.TemporaryDirectory() as directory:
            summary, schedule, wall = run_mintime(binary, tolerance, max_nodes, intermediate,
                                                  directory)
        solve_times.append(summary["solve_seconds"])
        walls.append(wall)
        our_steps.append(step_seconds(summary))
    ours = float(np.median(solve_times))
    bench = bench_binary(binary)
    warm = run_warm(bench, tolerance, repeats) if bench and intermediate == "" else None
    print(f"tolerance {tolerance:g}, eps schedule {', '.join(f'{e:.4g}' for e in schedule)}")
    print(f"mintime: T* = {summary['final_time']:.6f} s on {summary['nodes']} nodes, "
          f"solve {ours:.4f} s (median of {repeats}: "
          f"{', '.join(f'{t:.4f}' for t in solve_times)}), wall {np.median(walls):.3f} s")
    if factor is not None:
        steps = int(np.ceil(np.log(schedule[-1] / schedule[0]) / np.log(factor)))
        schedule = list(np.geomspace(schedule[0], schedule[-1], steps + 1))
        print(f"scipy schedule: {len(schedule)} geometric steps")
    intermediate = summary["problem"]["solver"].get("intermediate_tolerance", 0.0)
    print(f"intermediate tolerance {intermediate:g}")
    scipy_times, scipy_steps = [], []
    for _ in range(repeats):
        CALLS["rhs"] = CALLS["points"] = 0
        T, eps, theirs, message = run_scipy(schedule, tolerance, intermediate, max_nodes)
        if T is None:
            print(f"scipy solve_bvp failed at eps = {eps:g} after {theirs:.1f} s: {message}")
            return 1
        scipy_times.append(theirs)
        scipy_steps.append(list(STEPS))
    theirs = float(np.median(scipy_times))
    print(f"scipy:   T* = {T:.6f} s ({message}), {theirs:.3f} s (median of {repeats}: "
          f"{', '.join(f'{t:.3f}' for t in scipy_times)}); {CALLS['rhs']} calls of "
          f"the rhs over {CALLS['points']} points, {1e6 * theirs / CALLS['points']:.2f} us a point")
    print(f"ratio scipy / mintime (solve time): {theirs / ours:.0f}x; "
          f"|T difference| {abs(T - summary['final_time']):.2e} s")
    if warm is not None:
        print(f"mintime warm (BM_PedroContinuation, median of its repetitions): {warm:.4f} s; "
              f"ratio scipy / mintime warm: {theirs / warm:.0f}x")
    # Step by step (medians over the runs; mintime's from its summary's per-attempt times, a cold
    # process each), where the schedules are the same.
    if factor is None and all(len(s) == len(schedule) + 1 for s in our_steps + scipy_steps):
        ours_by_step = np.median(np.array(our_steps), axis=0)
        theirs_by_step = np.median(np.array(scipy_steps), axis=0)
        print("step             mintime [ms]  scipy [s]  ratio")
        for k, (a, b) in enumerate(zip(ours_by_step, theirs_by_step)):
            name = "fixed-time start" if k == 0 else f"eps {schedule[k - 1]:<12.4g}"
            print(f"{name:<16} {1e3 * a:12.2f} {b:10.3f} {b / a:6.0f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
