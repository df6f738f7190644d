"""Checks what `mintime solve problem.yaml --out DIR --json FILE` wrote.

Usage: check_solve.py success FILE DIR MIN_FIGURES   converged, checked, CSV and figures present
       check_solve.py trivial FILE DIR               target == start: T = 0, no trajectory
       check_solve.py failure FILE DIR               a failed summary and no result files
Only the standard library: json and csv.
"""
import csv
import json
import math
import os
import sys

RESULTS = ("trajectory.csv", "samples.csv", "continuation.csv", "states.png", "controls.png", "costates.png",
           "switching.png", "continuation.png")
KEYS = {"success", "status", "message", "problem_file", "trivial", "final_time", "eps_requested",
        "eps_reached", "nodes", "checks", "cost", "continuation", "problem"}


def load(json_path, out_dir):
    with open(json_path) as f:
        summary = json.load(f)
    with open(os.path.join(out_dir, "summary.json")) as f:
        assert json.load(f) == summary, "summary.json differs from the --json output"
    missing = KEYS - set(summary)
    assert not missing, f"summary lacks {sorted(missing)}"
    return summary


def check_cost(summary, values, nx):
    """The summary's cost adds up, and its energy integral agrees with the trapezoidal rule over
    the written trajectory (to 2 %: the rule is second order, the kinks of saturation sit on
    nodes)."""
    cost, spec = summary["cost"], summary["problem"]["cost"]
    if spec.get("type") in ("time_energy", "time_fuel"):
        c = spec.get("time_weight", 1.0)
        assert math.isclose(cost["time_term"], c * summary["final_time"], rel_tol=1e-12), cost
    else:  # fixed final time: T is given, J has no time term
        assert cost["time_term"] == 0, cost
    total = cost["time_term"] + cost["energy_term"] + cost["fuel_term"]
    assert math.isclose(cost["objective"], total, rel_tol=1e-12), cost
    eps = summary["eps_reached"]
    assert math.isclose(cost["energy_term"], 0.5 * eps * cost["energy_integral"], rel_tol=1e-12)
    weights = spec.get("weights")
    if spec.get("type") not in ("time_energy", "energy") or weights is None:
        return
    first = 1 + 2 * nx
    rate = [sum(w * row[first + j] ** 2 for j, w in enumerate(weights)) for row in values]
    energy = sum(0.5 * (b[0] - a[0]) * (ra + rb)
                 for a, b, ra, rb in zip(values, values[1:], rate, rate[1:]))
    assert math.isclose(cost["energy_integral"], energy, rel_tol=2e-2), (cost, energy)
    print(f"cost J = {cost['objective']:.6g}, energy integral {energy:.6g} by the trapezoidal rule")


def check_samples(summary, out_dir, header, nodes):
    """samples.csv: the trajectory's columns every period from 0, then at T; its first and last
    rows are the trajectory's end nodes (the cubic passes through them)."""
    spec = summary["samples"]
    with open(os.path.join(out_dir, "samples.csv")) as f:
        rows = list(csv.reader(f))
    assert rows[0] == header, rows[0]
    values = [[float(v) for v in row] for row in rows[1:]]
    assert len(values) == spec["count"], (len(values), spec)
    assert all(math.isfinite(v) for row in values for v in row)
    period, T = spec["period"], summary["final_time"]
    assert values[0][0] == 0 and values[-1][0] == T, (values[0][0], values[-1][0], T)
    steps = [b[0] - a[0] for a, b in zip(values, values[1:])]
    assert all(abs(s - period) <= 1e-9 * max(1.0, T) for s in steps[:-1]), steps
    assert 0 < steps[-1] <= period * (1 + 1e-9), steps[-1]
    for node, sample in ((nodes[0], values[0]), (nodes[-1], values[-1])):
        assert all(math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-9) for a, b in zip(node, sample)), (
            node, sample)
    print(f"{len(values)} samples every {period:g} s: ok")


def success(summary, out_dir, min_figures):
    assert summary["success"] is True and summary["status"] == "success", summary["message"]
    assert summary["eps_reached"] <= summary["eps_requested"] * (1 + 1e-12)
    assert summary["final_time"] > 0
    checks = summary["checks"]
    assert checks["passed"] is True
    # From the start, or (a motion unstable open-loop, with a warning saying so) piecewise.
    if checks["final_state_error"] >= 1e-6:
        assert checks["unstable_open_loop"] is True, checks
        assert checks["piecewise_final_state_error"] < 1e-6, checks
        assert any("unstable open-loop" in w for w in summary.get("warnings", [])), summary
    else:
        assert checks["unstable_open_loop"] is False, checks
    assert checks["max_abs_hamiltonian"] < 1e-6, checks
    problem = summary["problem"]
    names = [s["name"] for s in problem["states"]]
    controls = [c["name"] for c in problem["controls"]]
    with open(os.path.join(out_dir, "trajectory.csv")) as f:
        rows = list(csv.reader(f))
    header = ["t"] + names + ["lam_" + n for n in names] + controls + ["sigma_" + c for c in controls]
    assert rows[0] == header, rows[0]
    assert len(rows) - 1 == summary["nodes"], (len(rows), summary["nodes"])
    values = [[float(v) for v in row] for row in rows[1:]]
    assert all(math.isfinite(v) for row in values for v in row)
    assert abs(values[-1][0] - summary["final_time"]) < 1e-9
    for k, (lo, hi) in enumerate(zip(problem["bounds"]["lower"], problem["bounds"]["upper"])):
        column = 1 + 2 * len(names) + k
        assert all(lo - 1e-12 <= row[column] <= hi + 1e-12 for row in values), controls[k]
    accepted = [s for s in summary["continuation"] if s["accepted"]]
    assert accepted and accepted[-1]["eps"] == summary["eps_reached"]
    assert accepted[-1]["newton_iterations"] == summary["newton_iterations"], accepted[-1]
    steps = summary["continuation"]
    assert all(s["seconds"] > 0 and s["factorisations"] >= 0 for s in steps), steps
    assert sum(s["seconds"] for s in steps) <= summary["solve_seconds"] + 1e-9
    with open(os.path.join(out_dir, "continuation.csv")) as f:
        table = list(csv.DictReader(f))
    assert len(table) == len(steps)
    for row, step in zip(table, steps):
        assert int(float(row["newton_iterations"])) == step["newton_iterations"], (row, step)
        assert int(float(row["factorisations"])) == step["factorisations"], (row, step)
        assert abs(float(row["seconds"]) - step["seconds"]) <= 1e-9 + 1e-9 * step["seconds"]
    check_cost(summary, values, len(names))
    if summary.get("samples") is not None:
        check_samples(summary, out_dir, header, values)
    else:
        assert not os.path.exists(os.path.join(out_dir, "samples.csv"))
    pngs = [n for n in os.listdir(out_dir) if n.endswith(".png")]
    assert len(pngs) >= min_figures, f"only {len(pngs)} figures"
    for name in pngs:
        with open(os.path.join(out_dir, name), "rb") as f:
            assert f.read(8) == b"\x89PNG\r\n\x1a\n", name
    print(f"T = {summary['final_time']:.6g} s at eps = {summary['eps_reached']:g}, "
          f"{summary['nodes']} nodes, final-state error {checks['final_state_error']:.2e}: ok")


def no_results(out_dir):
    present = [n for n in RESULTS if os.path.exists(os.path.join(out_dir, n))]
    assert not present, f"result files of a run that did not succeed: {present}"


def trivial(summary, out_dir):
    assert summary["success"] is True and summary["trivial"] is True
    assert summary["final_time"] == 0 and "T = 0" in summary["message"]
    no_results(out_dir)
    print("target equals start: T = 0: ok")


def failure(summary, out_dir):
    assert summary["success"] is False and summary["status"] != "success", summary["status"]
    no_results(out_dir)
    print(f"failed as expected ({summary['status']}): only the summary written: ok")


if __name__ == "__main__":
    mode, json_path, out_dir = sys.argv[1:4]
    s = load(json_path, out_dir)
    if mode == "success":
        success(s, out_dir, int(sys.argv[4]))
    elif mode == "trivial":
        trivial(s, out_dir)
    else:
        failure(s, out_dir)
