#!/usr/bin/env python3
"""One run's figure set (`aimpc plot RUN_DIR`), drawn into RUN_DIR.

Usage: scripts/plot_run.py RUN_DIR

Reads RUN_DIR/log.csv, RUN_DIR/timing.csv and RUN_DIR/effective_config.yaml (written by
`aimpc run`; columns in docs/log-format.md) and writes:
  RUN_DIR/plot_states.png     per planning dof: true, reference and estimated position (slides
                              [m], hinges [deg]), and the base tilt [deg]
  RUN_DIR/plot_torques.png    per input: applied and measured torque [N m] (a slide: [N])
  RUN_DIR/plot_forces.png     x, y, z [N], world: the virtual force f_ee handed to the MPC, the
                              observer's estimate of the force on the environment and the true
                              grasp force
  RUN_DIR/plot_estimates.png  the environment terms handed to the MPC (m^, b^, k^, f_s^; with
                              the scene's true door values as lines) and the interaction law's
                              feedback and adaptive terms [N]
  RUN_DIR/plot_task.png       a door: the desired, estimated and true angle and the errors
                              [deg]; any other task: the grasp point and its reference, x, y, z
                              [m], and the error norm [mm]
  RUN_DIR/plot_mpc.png        MPC update wall time [ms] (timing.csv; a real-time run has none),
                              the status code per update and the policy age [ms]
Time is the task time (task_time_s); the settle phase (task time < 0) is shaded. Exit codes: 0
the figures were written, 2 bad input (no folder, no log.csv, a log without the unit columns), 3
no matplotlib for this python.
"""
import math
import os
import sys

import aimpc_log

USAGE = "usage: plot_run.py RUN_DIR (an `aimpc run --out` folder)"
FIGURES = ["plot_states.png", "plot_torques.png", "plot_forces.png", "plot_estimates.png",
           "plot_task.png", "plot_mpc.png"]
# the MPC status codes of log.csv and timing.csv (docs/log-format.md)
STATUS = {-2: "async (real time)", -1: "none yet", 0: "converged", 1: "iteration limit",
          2: "no descent", 3: "non-finite", 4: "regularization limit"}


def shade_settle(ax, t):
    if len(t) and t[0] < 0:
        ax.axvspan(t[0], 0.0, color="0.92", zorder=0)


def grid(n, cols):
    rows = max(1, math.ceil(n / cols))
    return rows, min(cols, max(1, n))


def finish(plt, fig, axes, path, title, ncol=3):
    fig.suptitle(title)
    aimpc_log.legend_below(fig, axes, ncol)
    fig.savefig(path, dpi=90)
    plt.close(fig)


def states(plt, log, out, t):
    ds = aimpc_log.dofs(log)
    n = len(ds) + ("tilt_deg" in log)
    rows, cols = grid(n, 3)
    fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, 2.6 * rows + 0.8), sharex=True,
                             squeeze=False)
    flat = [a for r in axes for a in r]
    for ax, (name, unit) in zip(flat, ds):
        scale, shown = (180.0 / math.pi, "deg") if unit == "rad" else (1.0, "m")
        ax.plot(t, scale * log[f"ref_q_{name}_{unit}"], "k--", lw=1.0, label="reference")
        ax.plot(t, scale * log[f"q_{name}_{unit}"], "C0-", lw=1.2, label="true")
        if f"est_q_{name}_{unit}" in log:
            ax.plot(t, scale * log[f"est_q_{name}_{unit}"], "C1:", lw=1.4, label="estimated")
        ax.set_title(name.replace("_", " "), fontsize=10)
        ax.set_ylabel(f"[{shown}]")
    if "tilt_deg" in log:
        ax = flat[len(ds)]
        ax.plot(t, log["tilt_deg"], "C3-", label="true tilt")
        ax.set_title("base tilt", fontsize=10)
        ax.set_ylabel("[deg]")
    for ax in flat[n:]:
        ax.set_visible(False)
    for ax in flat[:n]:
        shade_settle(ax, t)
        ax.grid(True, alpha=0.3)
    for ax in flat[max(0, n - cols):n]:
        ax.set_xlabel("task time [s]")
    finish(plt, fig, flat[:n], os.path.join(out, "plot_states.png"),
           "States: true, reference, estimate (planning coordinates)", ncol=4)


def torques(plt, log, out, t):
    us = aimpc_log.inputs(log)
    rows, cols = grid(len(us), 3)
    fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, 2.6 * rows + 0.8), sharex=True,
                             squeeze=False)
    flat = [a for r in axes for a in r]
    for ax, (name, unit) in zip(flat, us):
        ax.plot(t, log[f"tau_meas_{name}_{unit}"], "C1-", lw=0.6, alpha=0.7, label="measured")
        ax.plot(t, log[f"u_{name}_{unit}"], "C0-", lw=1.0, label="applied $u$")
        ax.set_title(name.replace("_", " "), fontsize=10)
        ax.set_ylabel("[N m]" if unit == "nm" else "[N]")
        shade_settle(ax, t)
        ax.grid(True, alpha=0.3)
    for ax in flat[len(us):]:
        ax.set_visible(False)
    for ax in flat[max(0, len(us) - cols):len(us)]:
        ax.set_xlabel("task time [s]")
    finish(plt, fig, flat[:len(us)], os.path.join(out, "plot_torques.png"),
           "Torques: applied to the truth and measured by the controller")


def forces(plt, log, out, t):
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2), sharex=True, squeeze=False)
    for ax, axis in zip(axes[0], "xyz"):
        ax.plot(t, log[f"grasp_force_{axis}_n"], "k-", lw=1.4, alpha=0.6, label="true grasp force")
        ax.plot(t, log[f"force_est_{axis}_n"], "C1-", lw=1.0, label="observer estimate")
        ax.plot(t, log[f"f_ee_{axis}_n"], "C0--", lw=1.0, label=r"$f_{ee}$ to the MPC")
        ax.set_title(f"{axis} (world)")
        ax.set_ylabel("force [N]")
        ax.set_xlabel("task time [s]")
        shade_settle(ax, t)
        ax.grid(True, alpha=0.3)
    finish(plt, fig, axes[0], os.path.join(out, "plot_forces.png"),
           "End-effector forces (on the environment)")


def estimates(plt, log, out, t, truth):
    panels = [("env_mass_kg", r"mass $\hat m$ [kg]", None),
              ("env_damping_ns_per_m", r"damping $\hat b$ [N s/m]", "damping"),
              ("env_stiffness_n_per_m", r"stiffness $\hat k$ [N/m]", "stiffness"),
              ("env_static_force_n", r"static force $\hat f_s$ [N]", "static_force")]
    fig, axes = plt.subplots(2, 3, figsize=(14, 6.5), squeeze=False)
    flat = [a for r in axes for a in r]
    for ax, (key, label, truth_key) in zip(flat, panels):
        ax.plot(t, log[key], "C1-", label="handed to the MPC")
        if truth is not None and truth_key:
            ax.axhline(truth[truth_key], color="k", ls="--", lw=1.0,
                       label="scene's true value (door)")
        ax.set_title(label, fontsize=10)
    ax = flat[4]
    ax.plot(t, log["term_feedback_n"], "C0-", label=r"feedback ($k_s\sigma$, PD)")
    ax.plot(t, log["term_adaptive_n"], "C2-", label=r"adaptive $Y\hat\pi$")
    ax.set_title("interaction law along $v$ [N]", fontsize=10)
    flat[5].set_visible(False)
    for ax in flat[:5]:
        shade_settle(ax, t)
        ax.grid(True, alpha=0.3)
    for ax in flat[:5]:
        ax.set_xlabel("task time [s]")
    finish(plt, fig, flat[:5], os.path.join(out, "plot_estimates.png"),
           "Environment terms and interaction law")


def task(plt, log, out, t, is_door):
    if is_door:
        fig, axes = plt.subplots(1, 2, figsize=(13, 4.5), sharex=True, squeeze=False)
        ax, err = axes[0]
        ref, est, true = log["door_ref_deg"], log["door_est_deg"], log["door_true_deg"]
        ax.plot(t, ref, "k--", label=r"desired $\theta_d$")
        ax.plot(t, est, "C0-", label=r"EKF $\hat\theta$")
        ax.plot(t, true, "C3:", lw=1.6, label=r"true $\theta$")
        ax.set_ylabel("door angle [deg]")
        err.axhline(0.0, color="0.6", lw=0.8)
        err.plot(t, ref - true, "C3-", label=r"$\theta_d - \theta$")
        err.plot(t, ref - est, "C0-", alpha=0.8, label=r"$\theta_d - \hat\theta$")
        err.set_ylabel("angle error [deg]")
        used = [ax, err]
        title = "Door angle and its error"
    else:
        fig, axes = plt.subplots(1, 4, figsize=(17, 4.2), sharex=True, squeeze=False)
        used = list(axes[0])
        for ax, axis in zip(used, "xyz"):
            ax.plot(t, log[f"ee_ref_{axis}_m"], "k--", label="reference")
            ax.plot(t, log[f"ee_{axis}_m"], "C0-", label="true")
            ax.set_ylabel(f"grasp point {axis} [m]")
        e = sum((log[f"ee_ref_{a}_m"] - log[f"ee_{a}_m"]) ** 2 for a in "xyz") ** 0.5
        used[3].plot(t, 1e3 * e, "C3-", label="|reference - true|")
        used[3].set_ylabel("grasp-point error [mm]")
        title = "Grasp point (world) and its reference"
    for ax in used:
        ax.set_xlabel("task time [s]")
        shade_settle(ax, t)
        ax.grid(True, alpha=0.3)
    finish(plt, fig, used, os.path.join(out, "plot_task.png"), title)


def mpc(plt, log, timing, out, t):
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2), squeeze=False)
    solve, status, age = axes[0]
    if timing is not None and len(timing.get("time_s", [])):
        tt = timing["time_s"] - (log["time_s"][0] - log["task_time_s"][0])
        solve.plot(tt, timing["solve_ms"], "C0.", ms=2, label="update wall time")
        status.plot(tt, timing["status"], "C0.", ms=2, label="status per update")
    else:
        solve.text(0.5, 0.5, "no synchronous updates\n(real-time run: see summary.json)",
                   ha="center", va="center", transform=solve.transAxes)
    status.plot(t, log["mpc_status"], "C1-", lw=0.8, label="status in the log")
    status.set_yticks(sorted(STATUS))
    status.set_yticklabels([f"{k}: {v}" for k, v in sorted(STATUS.items())], fontsize=7)
    age.plot(t, 1e3 * log["policy_age_s"], "C2-", lw=0.8, label="policy age")
    solve.set_ylabel("[ms]")
    age.set_ylabel("[ms]")
    solve.set_title("MPC update wall time")
    status.set_title("MPC status (1 is the normal case)")
    age.set_title("age of the policy in force")
    for ax in axes[0]:
        ax.set_xlabel("task time [s]")
        shade_settle(ax, t)
        ax.grid(True, alpha=0.3)
    finish(plt, fig, axes[0], os.path.join(out, "plot_mpc.png"), "MPC")


def main(argv):
    if len(argv) != 2:
        print(USAGE, file=sys.stderr)
        return 2
    out = argv[1]
    if not os.path.isdir(out):
        print(f"plot_run.py: no folder '{out}'", file=sys.stderr)
        return 2
    try:
        log = aimpc_log.load_log(out)
    except ValueError as e:
        print(f"plot_run.py: {e}", file=sys.stderr)
        return 2
    if log is None:
        print(f"plot_run.py: no log.csv in '{out}'", file=sys.stderr)
        return 2
    plt = aimpc_log.require_matplotlib()
    t = log["task_time_s"]
    states(plt, log, out, t)
    torques(plt, log, out, t)
    forces(plt, log, out, t)
    truth = aimpc_log.door_truth(out)
    estimates(plt, log, out, t, truth)
    is_door = aimpc_log.read_config(out).get("scenario", {}).get("task") == "door"
    task(plt, log, out, t, is_door)
    mpc(plt, log, aimpc_log.load_timing(out), out, t)
    print(f"plot_run.py: {', '.join(FIGURES)} written to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
