#!/usr/bin/env python3
"""Draw the figures of a reproduced paper from the CSV responses written by mintime.

Usage: python3 scripts/plot_reproduction.py <paper> <dir>

Every CSV in <dir> has the header t,y1,y2,u; the PNG figures are written to the same <dir>.
Known papers: fanni (Fanni et al. 2000, "Time-optimal control of high-speed flexible-robot
arm using PD algorithms"); kim-shin (Kim and Shin 1985, "Suboptimal control of industrial
manipulators with a weighted minimum time-fuel criterion"; its CSV files have their own headers). Exit codes: 0 success, 1 missing CSV, 2 unknown paper or bad usage.
To add a paper, write a function drawing its figures and register it in PAPERS.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

FIGSIZE = (6.4, 4.8)
DPI = 120
COLUMNS = ("t", "y1", "y2", "u")


class MissingCsv(Exception):
    """A CSV file a figure needs is not in the results directory."""


class Responses:
    """Loads (and caches) the CSV responses of one results directory by series name."""

    def __init__(self, directory):
        self.directory = directory
        self._cache = {}

    def path(self, name):
        return os.path.join(self.directory, name + ".csv")

    def has(self, name):
        return os.path.isfile(self.path(name))

    def __getitem__(self, name):
        return self.table(name, COLUMNS)

    def table(self, name, columns):
        """The CSV `name`, checked to have at least these columns."""
        if name not in self._cache:
            path = self.path(name)
            if not self.has(name):
                raise MissingCsv(path)
            data = np.atleast_1d(np.genfromtxt(path, delimiter=",", names=True))
            if data.dtype.names is None or not set(columns) <= set(data.dtype.names):
                raise ValueError(f"{path}: expected the columns {','.join(columns)}")
            self._cache[name] = data
        return self._cache[name]


class Figures:
    """Draws line figures into one directory and keeps the list of files written."""

    def __init__(self, responses, paper_label):
        self.responses = responses
        self.paper_label = paper_label
        self.written = []

    def line(self, filename, title, curves, x, y, labels, band=None, xlim=None, ylim=None):
        """One axes with a curve per (series, legend label, style dict) in curves."""
        fig, ax = plt.subplots(figsize=FIGSIZE)
        self._draw(ax, curves, x, y, labels, band)
        ax.set_title(f"{self.paper_label}, {title}")
        if xlim:
            ax.set_xlim(*xlim)
        if ylim:
            ax.set_ylim(*ylim)
        self._save(fig, filename)

    def panels(self, filename, title, panels, x, y):
        """A grid of axes, one per (subtitle, curves, labels) in panels (two per row)."""
        rows = (len(panels) + 1) // 2
        fig, axes = plt.subplots(rows, 2, figsize=FIGSIZE, squeeze=False)
        for ax, (subtitle, curves, labels) in zip(axes.flat, panels):
            self._draw(ax, curves, x, y, labels, None, fontsize="x-small")
            ax.set_title(subtitle, fontsize="small")
        fig.suptitle(f"{self.paper_label}, {title}")
        self._save(fig, filename)

    def _draw(self, ax, curves, x, y, labels, band, fontsize="small"):
        for name, label, style in curves:
            data = self.responses[name]
            ax.plot(data[x], data[y], label=label, **style)
        if band is not None:
            for sign in (1.0, -1.0):
                ax.axhline(sign * band, color="0.35", linestyle="--", linewidth=0.7,
                           label="±2 % band" if sign > 0 else None)
        ax.set_xlabel(labels[0])
        ax.set_ylabel(labels[1])
        ax.grid(True, alpha=0.4)
        ax.legend(fontsize=fontsize)

    def _save(self, fig, filename):
        fig.tight_layout()
        fig.savefig(os.path.join(self.responses.directory, filename), dpi=DPI)
        plt.close(fig)
        self.written.append(filename)


def plain(color, **extra):
    return dict(color=color, linewidth=1.3, **extra)


REFERENCE = dict(color="0.55", linewidth=1.0, linestyle=":")


def fanni(responses):
    """Fanni, Al-Salem, Abdel-Rahman 2000: rigid servo, flexible arm and model-error figures."""
    figs = Figures(responses, "Fanni et al. 2000")
    r_t, r_x1, r_x2 = "t [s]", "x1 [output unit]", "x2 [output unit/s]"
    f_t, f_y1, f_y2 = "t [s]", "y1 [rad]", "y2 [rad/s]"
    rigid_band = 0.02 * abs(responses["rigid_bang_bang"]["y1"][0])
    flex_band = 0.02 * abs(responses["flexible_bang_bang"]["y1"][0])

    rigid = [("rigid_bang_bang", "bang-bang", plain("C0")),
             ("rigid_pd_k300", "PD, k = 300", plain("C1", linestyle="--")),
             ("rigid_pd_k10", "PD, k = 10", plain("C2", linestyle="-."))]
    figs.line("fig01_rigid_phase_plane.png", "Fig. 1: rigid servo, phase plane",
              rigid, "y1", "y2", (r_x1, r_x2))
    figs.line("fig02_rigid_displacement.png", "Fig. 2: rigid servo, displacement",
              rigid, "t", "y1", (r_t, r_x1), band=rigid_band)

    tuned = [("rigid_optimal_2pct", "optimal gains, 2 %", plain("C0")),
             ("rigid_optimal_1pct", "optimal gains, 1 %", plain("C2")),
             ("rigid_optimal_0p5pct", "optimal gains, 0.5 %", plain("C3")),
             ("rigid_pd_k300", "time-optimal PD, k = 300", plain("C1", linestyle="--"))]
    if all(responses.has(name) for name, _, _ in tuned):
        figs.line("fig04_rigid_optimal_gains.png", "Fig. 4: rigid servo, optimal PD gains",
                  tuned, "t", "y1", (r_t, r_x1), band=rigid_band,
                  xlim=(1.8, 3.2), ylim=(-0.3, 1.0))
    else:
        print("note: tuned rigid responses absent (tuning skipped); fig04 not drawn")

    bang_bang = ("flexible_bang_bang", "bang-bang", REFERENCE)
    double_line = [("flexible_bang_bang", "bang-bang", plain("C0")),
                   ("flexible_double_line", "double-line PD", plain("C1", linestyle="--"))]
    figs.line("fig07_flexible_phase_plane.png", "Fig. 7: flexible arm, phase plane",
              double_line, "y1", "y2", (f_y1, f_y2))
    figs.line("fig08_flexible_displacement.png", "Fig. 8: flexible arm, displacement",
              double_line, "t", "y1", (f_t, f_y1), band=flex_band)
    single_line = [bang_bang, ("flexible_single_line", "single-line PD", plain("C2"))]
    figs.line("fig09_single_line_phase_plane.png", "Fig. 9: single-line PD, phase plane",
              single_line, "y1", "y2", (f_y1, f_y2))
    figs.line("fig10_single_line_displacement.png", "Fig. 10: single-line PD, displacement",
              single_line, "t", "y1", (f_t, f_y1), band=flex_band)
    figs.line("fig11_rigid_pd_on_flexible.png", "Fig. 11: rigid PD on the flexible arm",
              [("flexible_rigid_pd", "rigid time-optimal PD", plain("C3"))],
              "t", "y1", (f_t, f_y1), band=flex_band)
    figs.line("fig12_optimal_pole.png", "Fig. 12: optimal-pole PD",
              [("flexible_optimal_pole", "optimal-pole PD", plain("C4"))],
              "t", "y1", (f_t, f_y1), band=flex_band)

    errors = [("error_double_line", "double-line PD", plain("C1")),
              ("error_single_line", "single-line PD", plain("C2", linestyle="--")),
              ("error_optimal_pole", "optimal-pole PD", plain("C4", linestyle="-.")),
              ("error_bang_bang_pd", "bang-bang + tuned PD", plain("C0", linestyle=":"))]
    if not responses.has("error_bang_bang_pd"):
        print("note: error_bang_bang_pd.csv absent (tuning skipped); fig13 drawn without it")
        errors = errors[:-1]
    figs.line("fig13_model_error_comparison.png", "Fig. 13: 5 % error in b0 (Table 2)",
              errors, "t", "y1", (f_t, f_y1), band=flex_band)

    b0_cases = [("flexible_double_line", "0 %"), ("error_double_line", "+5 %"),
                ("fig14_b0_plus10", "+10 %"), ("fig14_b0_plus20", "+20 %"),
                ("fig14_b0_plus30", "+30 %")]
    figs.line("fig14_b0_error.png", "Fig. 14: double-line PD, error in b0",
              [(name, f"b0 {label}", plain(f"C{i}")) for i, (name, label) in enumerate(b0_cases)],
              "t", "y1", (f_t, f_y1), band=flex_band)

    r_u, f_u = (r_t, "u [input unit]"), (f_t, "u [N m]")
    figs.panels("controls.png", "control inputs", [
        ("rigid, bang-bang", [("rigid_bang_bang", "bang-bang", plain("C0"))], r_u),
        ("rigid, PD k = 300", [("rigid_pd_k300", "PD, k = 300", plain("C1"))], r_u),
        ("flexible, bang-bang", [("flexible_bang_bang", "bang-bang", plain("C0"))], f_u),
        ("flexible, double-line PD",
         [("flexible_double_line", "double-line PD", plain("C1"))], f_u),
    ], "t", "u")
    return figs.written


PEDRO_COLUMNS = ("t", "q1", "q2", "dq1", "dq2", "ddq1", "ddq2", "u1", "u2", "sigma1", "sigma2")


def pedro(responses):
    """Pedro, Mthethwa, Nyandoro: Figs 2-5 (angles, velocities and accelerations, voltages,
    costates and switching functions) of the solution matching the published T*, and T*(eps)."""
    written = []
    name = "solution_matched" if responses.has("solution_matched") else "solution_12V"
    data = responses.table(name, PEDRO_COLUMNS)
    bound = np.max(np.abs(np.concatenate([data["u1"], data["u2"]])))
    t = data["t"]
    label = "Pedro et al."

    def save(fig, filename):
        fig.tight_layout()
        fig.savefig(os.path.join(responses.directory, filename), dpi=DPI)
        plt.close(fig)
        written.append(filename)

    def joints(ax, column, unit, scale=1.0):
        for j, style in ((1, "C0"), (2, "C1")):
            ax.plot(t, scale * data[f"{column}{j}"], color=style, linewidth=1.3,
                    label=f"joint {j}")
        ax.set_xlabel("t [s]")
        ax.set_ylabel(unit)
        ax.grid(True, alpha=0.4)
        ax.legend(fontsize="small")

    deg = 180.0 / np.pi
    fig, ax = plt.subplots(figsize=FIGSIZE)
    joints(ax, "q", "q [deg]", deg)
    ax.set_title(f"{label}, Fig. 2: joint angles (T* = {t[-1]:.4f} s)")
    save(fig, "fig02_joint_angles.png")

    fig, axes = plt.subplots(2, 1, figsize=FIGSIZE, sharex=True)
    joints(axes[0], "dq", "dq [deg/s]", deg)
    joints(axes[1], "ddq", "ddq [deg/s^2]", deg)
    axes[0].set_title(f"{label}, Fig. 3: velocities and accelerations")
    save(fig, "fig03_velocities_accelerations.png")

    fig, ax = plt.subplots(figsize=FIGSIZE)
    joints(ax, "u", "u [V]")
    for sign in (1.0, -1.0):
        ax.axhline(sign * bound, color="0.35", linestyle="--", linewidth=0.7)
    ax.set_title(f"{label}, Fig. 4: motor voltages (bound ±{bound:.4g} V)")
    save(fig, "fig04_voltages.png")

    fig, axes = plt.subplots(2, 1, figsize=FIGSIZE, sharex=True)
    lams = [c for c in data.dtype.names if c.startswith("lam")]
    for k, c in enumerate(lams):
        axes[0].plot(t, data[c], linewidth=1.1, label=c, color=f"C{k}")
    axes[0].set_ylabel("costates")
    axes[0].set_yscale("symlog", linthresh=1e-3)
    axes[0].grid(True, alpha=0.4)
    axes[0].legend(fontsize="x-small", ncol=3)
    joints(axes[1], "sigma", "switching function sigma = B' lam")
    axes[0].set_title(f"{label}, Fig. 5: costates and switching functions")
    save(fig, "fig05_costates_switching.png")

    if responses.has("final_time_vs_eps"):
        sweep = responses.table("final_time_vs_eps", ("eps", "T"))
        fig, ax = plt.subplots(figsize=FIGSIZE)
        ax.semilogx(sweep["eps"], sweep["T"], "o-", color="C0", linewidth=1.2)
        ax.set_xlabel("eps")
        ax.set_ylabel("T* [s]")
        ax.invert_xaxis()
        ax.grid(True, which="both", alpha=0.4)
        ax.set_title(f"{label}: T* along the eps continuation")
        save(fig, "final_time_vs_eps.png")
    return written


def load_table(directory, name):
    """A CSV written by mintime as a structured array (any header)."""
    path = os.path.join(directory, name + ".csv")
    if not os.path.isfile(path):
        raise MissingCsv(path)
    return np.atleast_1d(np.genfromtxt(path, delimiter=",", names=True))


def kim_shin(responses):
    """Kim, Shin 1985: joint responses (Fig. 6), switching curves (Figs 1-3), sampling (Table 4)."""
    directory = responses.directory
    label = "Kim & Shin 1985"
    written = []

    def save(fig, filename):
        fig.tight_layout()
        fig.savefig(os.path.join(directory, filename), dpi=DPI)
        plt.close(fig)
        written.append(filename)

    for case in ("I", "II", "III", "II_loaded"):
        data = load_table(directory, f"response_case_{case}")
        fig, (ax_q, ax_u) = plt.subplots(2, 1, figsize=(6.4, 6.4), sharex=True)
        for j, color in zip((1, 2, 3), ("C0", "C1", "C2")):
            q = data[f"q{j}"]
            ax_q.plot(data["t"], q, color=color, linewidth=1.3, label=f"joint {j}")
            ax_q.axhline(q[-1], color=color, linewidth=0.6, linestyle=":")
            ax_u.plot(data["t"], data[f"u{j}"], color=color, linewidth=0.9, label=f"u{j}")
        ax_q.set_ylabel("q [deg]")
        ax_u.set_ylabel("u [N m]")
        ax_u.set_xlabel("t [s]")
        ax_q.legend(fontsize="small")
        ax_u.legend(fontsize="small")
        title = "Fig. 6" if case == "II" else "response"
        ax_q.set_title(f"{label}, {title}: case {case.replace('_', ', ')}")
        save(fig, f"fig06_response_case_{case}.png")

    names = {"A": ("fig01", "lambda > |b|"), "B": ("fig02", "b > lambda"),
             "C": ("fig03", "-b > lambda")}
    for case, (stem, condition) in names.items():
        curves = load_table(directory, f"switching_curves_{case}")
        paths = load_table(directory, f"switching_paths_{case}")
        fig, ax = plt.subplots(figsize=FIGSIZE)
        styles = {"final_plus": ("Gamma+ (u+ into the target)", "C0", "-"),
                  "final_minus": ("Gamma- (u- into the target)", "C3", "-"),
                  "coast": ("coast starts / Gamma0", "C2", "--"),
                  "inner": ("Lambda (u+/u- -> coast)", "C4", "-.")}
        for column, (name, color, style) in styles.items():
            if np.isfinite(curves[column]).any():
                ax.plot(curves[column], curves["z_v"], color=color, linestyle=style,
                        linewidth=1.5, label=name)
        for p in np.unique(paths["path"]):
            rows = paths[paths["path"] == p]
            ax.plot(rows["z_p"], rows["z_v"], color="0.4", linewidth=0.8)
            ax.plot(rows["z_p"][0], rows["z_v"][0], "o", color="0.4", markersize=3)
        ax.axhline(0.0, color="0.8", linewidth=0.6)
        ax.axvline(0.0, color="0.8", linewidth=0.6)
        ax.set_xlim(-2.5, 2.5)
        ax.set_ylim(-2.0, 2.0)
        ax.set_xlabel("z_p [rad]")
        ax.set_ylabel("z_v [rad/s]")
        ax.set_title(f"{label}, Fig. {stem[-1]}: switching curves, {condition}")
        ax.legend(fontsize="x-small", loc="upper right")
        save(fig, f"{stem}_switching_curves_{case}.png")

    fig, axes = plt.subplots(3, 1, figsize=(6.4, 7.2), sharex=True)
    for k, period in enumerate(("0.001", "0.002", "0.005", "0.01", "0.02")):
        name = f"response_case_II_dT_{period}"
        if not responses.has(name):
            continue
        data = load_table(directory, name)
        for j in range(3):
            axes[j].plot(data["t"], data[f"q{j + 1}"], color=f"C{k}", linewidth=1.0,
                         label=f"dT = {period} s")
    for j in range(3):
        axes[j].set_ylabel(f"q{j + 1} [deg]")
    axes[0].legend(fontsize="x-small")
    axes[-1].set_xlabel("t [s]")
    axes[0].set_title(f"{label}, Table 4: case II for several sampling intervals")
    save(fig, "table4_sampling_responses.png")
    return written


PAPERS = {"fanni": fanni, "kim-shin": kim_shin, "pedro": pedro}


def main(argv):
    if len(argv) != 3:
        print(f"usage: {argv[0]} <paper> <dir>   (papers: {', '.join(PAPERS)})", file=sys.stderr)
        return 2
    paper, directory = argv[1], argv[2]
    if paper not in PAPERS:
        print(f"unknown paper '{paper}' (known: {', '.join(PAPERS)})", file=sys.stderr)
        return 2
    try:
        written = PAPERS[paper](Responses(directory))
    except MissingCsv as missing:
        print(f"error: missing CSV file {missing}", file=sys.stderr)
        return 1
    except ValueError as bad:
        print(f"error: {bad}", file=sys.stderr)
        return 1
    for filename in written:
        print(os.path.join(directory, filename))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
