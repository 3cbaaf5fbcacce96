#!/usr/bin/env python3
"""Figures of the paper (Minniti et al. 2021, section V) from an `aimpc bench paper` folder.

Usage: scripts/plot_paper.py DIR

Reads DIR/<scenario>_<controller>_<profile>/log.csv (written by `aimpc run` / `aimpc bench
paper`, columns in docs/log-format.md; the first seed's runs, other seeds' folders end in
_seed<S>) and writes, for each profile present:
  DIR/fig3_door_angle_<profile>.png   per controller (rows PD, MIAC, MRAC) and door (light,
                                      heavy): the desired, estimated and true door angle, and
                                      beside it the errors desired minus true and desired minus
                                      estimated [deg], where PD's lag and the adaptive
                                      controllers' sub-degree errors show
  DIR/fig4_mrac_terms_<profile>.png   MRAC's adaptive term Y pi^ and feedback term k_s sigma [N]
  DIR/fig5_miac_estimates_<profile>.png  MIAC's damping b^ [N s/m] and static force f_s^ [N],
                                      with the scene's true values along the handle's path as
                                      horizontal lines (b = d / r^2, f_s = c / r from the hinge's
                                      damping d, friction c and the handle radius r; aimpc_log.py)
and DIR/fig6_lift.png (grasp-point height, its reference and the height error per controller,
both profiles). Time is the log's task time (task_time_s). Legends sit outside the axes, so
that no curve hides under one. Missing runs leave their panel empty with a note.
"""
import os
import sys

import aimpc_log

plt = aimpc_log.require_matplotlib()

CONTROLLERS = ["pd", "miac", "mrac"]
DOORS = [("door_light", "light door"), ("door_heavy", "heavy door")]
COLORS = {"pd": "C0", "miac": "C1", "mrac": "C2"}


def load(folder):
    try:
        return aimpc_log.load_log(folder)
    except ValueError as e:
        print(f"plot_paper.py: {e}", file=sys.stderr)
        return None


def after_start(log, key):
    keep = log["task_time_s"] >= 0.0
    return log["task_time_s"][keep], log[key][keep]


def missing(ax, what):
    ax.text(0.5, 0.5, f"no run: {what}", ha="center", va="center", transform=ax.transAxes)


def door_figure(out, profile, runs):
    fig, axes = plt.subplots(3, 4, figsize=(16, 9.5), sharex=True, squeeze=False)
    for col, (scenario, title) in enumerate(DOORS):
        for row, c in enumerate(CONTROLLERS):
            ax, err = axes[row][2 * col], axes[row][2 * col + 1]
            log = runs[(scenario, c)]
            if log is None:
                missing(ax, f"{scenario} {c}")
                missing(err, f"{scenario} {c}")
                continue
            t, ref = after_start(log, "door_ref_deg")
            _, est = after_start(log, "door_est_deg")
            _, true = after_start(log, "door_true_deg")
            ax.plot(t, ref, "k--", lw=1.2, label=r"desired $\theta_d$")
            ax.plot(t, est, "C0-", lw=1.0, label=r"EKF estimate $\hat\theta$")
            ax.plot(t, true, "C3:", lw=1.6, label=r"true $\theta$")
            ax.set_title(f"{c.upper()}, {title}")
            ax.set_ylabel("door angle [deg]")
            err.axhline(0.0, color="0.6", lw=0.8)
            err.plot(t, ref - true, "C3-", lw=1.0, label=r"$\theta_d - \theta$ (true)")
            err.plot(t, ref - est, "C0-", lw=1.0, alpha=0.8,
                     label=r"$\theta_d - \hat\theta$ (estimated)")
            err.set_title(f"{c.upper()}, {title}: error")
            err.set_ylabel("angle error [deg]")
            for a in (ax, err):
                a.grid(True, alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("task time [s]")
    fig.suptitle(f"Door angle tracking and error (profile {profile}), cf. paper Fig. 3")
    aimpc_log.legend_below(fig, [axes[0][0], axes[0][1]], ncol=5)
    fig.savefig(os.path.join(out, f"fig3_door_angle_{profile}.png"), dpi=100)
    plt.close(fig)


def mrac_figure(out, profile, runs):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), squeeze=False)
    for col, (scenario, title) in enumerate(DOORS):
        ax = axes[0][col]
        log = runs[(scenario, "mrac")]
        if log is None:
            missing(ax, f"{scenario} mrac")
            continue
        for key, label in [("term_adaptive_n", r"adaptive $Y\hat\pi$"),
                           ("term_feedback_n", r"feedback $k_s\sigma$")]:
            t, v = after_start(log, key)
            ax.plot(t, v, label=label)
        ax.set_title(f"MRAC, {title}")
        ax.set_xlabel("task time [s]")
        ax.set_ylabel("force along $v$ [N]")
        ax.grid(True, alpha=0.3)
    fig.suptitle(f"MRAC adaptive and feedback terms (profile {profile}), cf. paper Fig. 4")
    aimpc_log.legend_below(fig, axes[0], ncol=2)
    fig.savefig(os.path.join(out, f"fig4_mrac_terms_{profile}.png"), dpi=100)
    plt.close(fig)


def miac_figure(out, profile, runs):
    fig, axes = plt.subplots(2, 2, figsize=(11, 6.5), sharex=True, squeeze=False)
    rows = [("env_damping_ns_per_m", "damping", r"damping $\hat b$ [N s/m]", r"$\hat b$",
             r"scene $b = d/r^2$"),
            ("env_static_force_n", "static_force", r"static force $\hat f_s$ [N]",
             r"$\hat f_s$", r"scene $f_s = c/r$")]
    for col, (scenario, title) in enumerate(DOORS):
        folder = os.path.join(out, f"{scenario}_miac_{profile}")
        log = runs[(scenario, "miac")]
        truth = aimpc_log.door_truth(folder) if log is not None else None
        for row, (key, truth_key, ylabel, label, truth_label) in enumerate(rows):
            ax = axes[row][col]
            if log is None:
                missing(ax, f"{scenario} miac")
                continue
            t, v = after_start(log, key)
            ax.plot(t, v, "C1-", label=f"MIAC estimate {label}")
            if truth is not None:
                ax.axhline(truth[truth_key], color="k", ls="--", lw=1.0,
                           label=f"{truth_label} (true)")
                ax.text(0.99, truth[truth_key], f" {truth[truth_key]:.1f}", ha="right",
                        va="bottom", transform=ax.get_yaxis_transform(), fontsize=8)
            ax.set_ylabel(ylabel)
            ax.set_title(f"MIAC, {title}")
            ax.grid(True, alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("task time [s]")
    fig.suptitle(f"MIAC estimates and the scene's true values (profile {profile}), "
                 "cf. paper Fig. 5")
    aimpc_log.legend_below(fig, [axes[0][0], axes[1][0], axes[0][1], axes[1][1]], ncol=4)
    fig.savefig(os.path.join(out, f"fig5_miac_estimates_{profile}.png"), dpi=100)
    plt.close(fig)


def lift_figure(out, profiles):
    n = max(1, len(profiles))
    fig, axes = plt.subplots(2, n, figsize=(5.5 * n, 6.5), sharex=True, squeeze=False)
    for col, profile in enumerate(profiles):
        ax, err = axes[0][col], axes[1][col]
        ref_drawn = False
        for c in CONTROLLERS:
            log = load(os.path.join(out, f"lift_{c}_{profile}"))
            if log is None:
                continue
            t, ref = after_start(log, "ee_ref_z_m")
            _, z = after_start(log, "ee_z_m")
            if not ref_drawn:
                ax.plot(t, ref, "k--", label=r"reference $z_d$")
                ref_drawn = True
            ax.plot(t, z, color=COLORS[c], label=c.upper())
            err.plot(t, 1e3 * (ref - z), color=COLORS[c], label=c.upper())
        if not ref_drawn:
            missing(ax, f"lift {profile}")
        err.axhline(0.0, color="0.6", lw=0.8)
        ax.set_title(f"Lift, 2 kg unknown payload (profile {profile})")
        ax.set_ylabel("grasp-point height $z$ [m]")
        err.set_ylabel("height error $z_d - z$ [mm]")
        err.set_xlabel("task time [s]")
        for a in (ax, err):
            a.grid(True, alpha=0.3)
    fig.suptitle("Lift height tracking, cf. paper Fig. 6")
    aimpc_log.legend_below(fig, [axes[0][0], axes[1][0]], ncol=4)
    fig.savefig(os.path.join(out, "fig6_lift.png"), dpi=100)
    plt.close(fig)


def main(out):
    # the first seed's runs (folders without a _seed<S> suffix)
    profiles = sorted({name.rsplit("_", 1)[1] for name in os.listdir(out)
                       if os.path.isdir(os.path.join(out, name)) and "_" in name
                       and "_seed" not in name and name.rsplit("_", 1)[1] in ("sim", "hardware")})
    for profile in profiles:
        runs = {(s, c): load(os.path.join(out, f"{s}_{c}_{profile}"))
                for s, _ in DOORS for c in CONTROLLERS}
        door_figure(out, profile, runs)
        mrac_figure(out, profile, runs)
        miac_figure(out, profile, runs)
    lift_figure(out, profiles)
    print(f"figures written to {out}")


if __name__ == "__main__":
    if len(sys.argv) != 2 or not os.path.isdir(sys.argv[1]):
        sys.exit("usage: plot_paper.py DIR (an `aimpc bench paper` output folder)")
    main(sys.argv[1])
