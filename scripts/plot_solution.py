#!/usr/bin/env python3
"""Draw the figures of a `mintime solve` run from the files it wrote.

Usage: python3 scripts/plot_solution.py <dir>

Reads <dir>/summary.json (names, units, bounds), <dir>/trajectory.csv (t, states, lam_<state>,
controls, sigma_<control>; samples.csv instead when it was written and has more rows) and
<dir>/continuation.csv, and writes states.png, controls.png,
costates.png, switching.png and continuation.png to <dir>. Revolute-joint angles are drawn in
degrees (the CSV stays in SI units). Exit codes: 0 success, 1 missing or failed results, 2 usage.
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DPI = 120
MAX_TITLE = 80  # characters of the problem's name in a figure's title
RAD_TO_DEG = 180.0 / math.pi


def load_csv(path):
    data = np.atleast_1d(np.genfromtxt(path, delimiter=",", names=True))
    if data.dtype.names is None:
        raise ValueError(f"{path}: no header")
    return data


def display(name, unit):
    """Column scale and unit for drawing: radians shown as degrees."""
    if unit.startswith("rad"):
        return RAD_TO_DEG, "deg" + unit[3:]
    return 1.0, unit


def panel_figure(path, title, t, series, bounds=None):
    """One subplot per entry of series = [(label, values, unit)], stacked, sharing t."""
    n = len(series)
    fig, axes = plt.subplots(n, 1, figsize=(6.4, 1.6 + 1.5 * n), sharex=True, squeeze=False)
    for k, (label, values, unit) in enumerate(series):
        ax = axes[k][0]
        ax.plot(t, values, lw=1.4)
        if bounds is not None:
            lo, hi = bounds[k]
            for b in (lo, hi):
                if b is not None and math.isfinite(b):
                    ax.axhline(b, color="0.5", lw=0.8, ls="--")
        # Names come from the problem file: shown as written, never parsed as TeX.
        ax.set_ylabel(f"{label} [{unit}]" if unit != "-" else label, parse_math=False)
        ax.grid(True, lw=0.3)
    axes[-1][0].set_xlabel("t [s]")
    fig.suptitle(title, parse_math=False)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def main(directory):
    summary_path = os.path.join(directory, "summary.json")
    with open(summary_path) as f:
        summary = json.load(f)
    if not summary.get("success"):
        print(f"{summary_path}: the run did not succeed; nothing to draw", file=sys.stderr)
        return 1
    traj = load_csv(os.path.join(directory, "trajectory.csv"))
    if summary.get("samples"):
        # The samples follow the C1 solution and the control law between the nodes: drawn
        # instead of the nodes when they are the finer of the two.
        samples = load_csv(os.path.join(directory, summary["samples"]["file"]))
        if samples.size > traj.size:
            traj = samples
    problem = summary["problem"]
    states, controls = problem["states"], problem["controls"]
    t = traj["t"]
    title = problem.get("name") or os.path.basename(summary["problem_file"])
    if len(title) > MAX_TITLE:  # a figure shows a line of text, not a document
        title = title[: MAX_TITLE - 1] + "\u2026"
    T, eps = summary["final_time"], summary["eps_reached"]
    energy = problem["cost"]["type"] == "energy"  # minimum energy in a given T: no continuation
    title = f"{title}: " + (f"minimum energy in T = {T:.6g} s" if energy
                            else f"T = {T:.6g} s at eps = {eps:.3g}")
    written = []

    series = []
    for s in states:
        scale, unit = display(s["name"], s["unit"])
        series.append((s["name"], scale * traj[s["name"]], unit))
    written.append(panel_figure(os.path.join(directory, "states.png"), title, t, series))

    lower, upper = problem["bounds"]["lower"], problem["bounds"]["upper"]
    series = [(c["name"], traj[c["name"]], c["unit"]) for c in controls]
    written.append(
        panel_figure(os.path.join(directory, "controls.png"), title, t, series,
                     bounds=list(zip(lower, upper))))

    series = [("lam_" + s["name"], traj["lam_" + s["name"]], "-") for s in states]
    written.append(panel_figure(os.path.join(directory, "costates.png"), title, t, series))

    series = [("sigma_" + c["name"], traj["sigma_" + c["name"]], "-") for c in controls]
    written.append(panel_figure(os.path.join(directory, "switching.png"), title, t, series))

    if not energy:  # T(eps) along the continuation
        cont = load_csv(os.path.join(directory, "continuation.csv"))
        free = cont["fixed_time"] < 0.5  # the fixed-time start's T is the guess, not a result
        cont = cont[free]
        ok = cont["accepted"] > 0.5
        fig, ax = plt.subplots(figsize=(6.4, 4.0))
        ax.semilogx(cont["eps"][ok], cont["final_time"][ok], "o-", ms=3, label="accepted")
        if (~ok).any():
            ax.semilogx(cont["eps"][~ok], cont["final_time"][~ok], "x", color="C3",
                        label="rejected")
        ax.invert_xaxis()
        ax.set_xlabel("eps")
        ax.set_ylabel("T [s]")
        ax.grid(True, which="both", lw=0.3)
        ax.legend()
        ax.set_title("continuation")
        fig.tight_layout()
        path = os.path.join(directory, "continuation.png")
        fig.savefig(path, dpi=DPI)
        plt.close(fig)
        written.append(path)

    for p in written:
        print(p)
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    try:
        sys.exit(main(sys.argv[1]))
    except (OSError, ValueError, KeyError) as e:
        print(f"plot_solution.py: {e}", file=sys.stderr)
        sys.exit(1)
