#!/usr/bin/env python3
"""Figures of the paper (Minniti et al. 2021, section V) from an `aimpc bench paper` folder.

Usage: scripts/plot_paper.py DIR

Reads DIR/<scenario>_<controller>_<profile>/log.csv (written by `aimpc run` / `aimpc bench
paper`; the first seed's runs, other seeds' folders end in _seed<S>) and writes, for each
profile present:
  DIR/fig3_door_angle_<profile>.png   desired, estimated and true door angle per controller
                                      (rows PD, MIAC, MRAC; columns light, heavy door)
  DIR/fig4_mrac_terms_<profile>.png   MRAC's adaptive term Y pi^ and PD term k_s sigma [N]
  DIR/fig5_miac_estimates_<profile>.png  MIAC's damping b [N s/m] and static force f_s [N]
and DIR/fig6_lift.png (grasp-point height and its reference per controller, both profiles).
Time is task time (the log's time minus the scenario's settle time, read from
effective_config.yaml). Missing runs leave their panel empty with a note.
"""
import csv
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

CONTROLLERS = ["pd", "miac", "mrac"]
DOORS = [("door_light", "light door"), ("door_heavy", "heavy door")]


def load(folder):
    path = os.path.join(folder, "log.csv")
    if not os.path.exists(path):
        return None
    settle = 0.0
    cfg = os.path.join(folder, "effective_config.yaml")
    if os.path.exists(cfg):
        m = re.search(r"settle_time:\s*([0-9.eE+-]+)", open(cfg).read())
        if m:
            settle = float(m.group(1))
    cols = {}
    with open(path) as f:
        reader = csv.DictReader(f)
        for row in reader:
            for k, v in row.items():
                try:
                    cols.setdefault(k, []).append(float(v))
                except (TypeError, ValueError):
                    cols.setdefault(k, []).append(float("nan"))
    if "time" not in cols:
        return None
    cols["task_time"] = [t - settle for t in cols["time"]]
    return cols


def after_start(log, key):
    pairs = [(t, v) for t, v in zip(log["task_time"], log[key]) if t >= 0.0]
    return [p[0] for p in pairs], [p[1] for p in pairs]


def missing(ax, what):
    ax.text(0.5, 0.5, f"no run: {what}", ha="center", va="center", transform=ax.transAxes)


def main(out):
    # the first seed's runs (folders without a _seed<S> suffix)
    profiles = sorted({name.rsplit("_", 1)[1] for name in os.listdir(out)
                       if os.path.isdir(os.path.join(out, name)) and "_" in name
                       and "_seed" not in name})
    for profile in profiles:
        runs = {(s, c): load(os.path.join(out, f"{s}_{c}_{profile}"))
                for s in ["door_light", "door_heavy", "lift"] for c in CONTROLLERS}
        # Fig. 3: door angle
        fig, axes = plt.subplots(3, 2, figsize=(10, 9), sharex=True, squeeze=False)
        for col, (scenario, title) in enumerate(DOORS):
            for row, c in enumerate(CONTROLLERS):
                ax = axes[row][col]
                log = runs[(scenario, c)]
                if log is None:
                    missing(ax, f"{scenario} {c}")
                    continue
                for key, label, style in [("door_ref_deg", "desired", "k--"),
                                          ("door_est_deg", "estimated", "C0-"),
                                          ("door_true_deg", "true", "C1:")]:
                    t, v = after_start(log, key)
                    ax.plot(t, v, style, label=label)
                ax.set_title(f"{c.upper()}, {title}")
                ax.set_ylabel("door angle [deg]")
                ax.grid(True, alpha=0.3)
        axes[0][0].legend(loc="lower right")
        for ax in axes[-1]:
            ax.set_xlabel("task time [s]")
        fig.suptitle(f"Door angle tracking (profile {profile}), cf. paper Fig. 3")
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"fig3_door_angle_{profile}.png"), dpi=110)
        plt.close(fig)
        # Fig. 4: MRAC terms
        fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), squeeze=False)
        for col, (scenario, title) in enumerate(DOORS):
            ax = axes[0][col]
            log = runs[(scenario, "mrac")]
            if log is None:
                missing(ax, f"{scenario} mrac")
                continue
            for key, label in [("term_adaptive", "adaptive Y pi^"), ("term_feedback", "PD k_s sigma")]:
                t, v = after_start(log, key)
                ax.plot(t, v, label=label)
            ax.set_title(f"MRAC, {title}")
            ax.set_xlabel("task time [s]")
            ax.set_ylabel("force along v [N]")
            ax.grid(True, alpha=0.3)
            ax.legend()
        fig.suptitle(f"MRAC adaptive and PD terms (profile {profile}), cf. paper Fig. 4")
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"fig4_mrac_terms_{profile}.png"), dpi=110)
        plt.close(fig)
        # Fig. 5: MIAC estimates
        fig, axes = plt.subplots(2, 2, figsize=(10, 6), sharex=True, squeeze=False)
        for col, (scenario, title) in enumerate(DOORS):
            log = runs[(scenario, "miac")]
            for row, (key, label) in enumerate([("env_damping", "damping b [N s/m]"),
                                                ("env_static_force", "static force f_s [N]")]):
                ax = axes[row][col]
                if log is None:
                    missing(ax, f"{scenario} miac")
                    continue
                t, v = after_start(log, key)
                ax.plot(t, v)
                ax.set_ylabel(label)
                ax.set_title(f"MIAC, {title}")
                ax.grid(True, alpha=0.3)
        for ax in axes[-1]:
            ax.set_xlabel("task time [s]")
        fig.suptitle(f"MIAC estimates (profile {profile}), cf. paper Fig. 5")
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"fig5_miac_estimates_{profile}.png"), dpi=110)
        plt.close(fig)
    # Fig. 6: lift, both profiles
    fig, axes = plt.subplots(1, max(1, len(profiles)), figsize=(5 * max(1, len(profiles)), 3.8),
                             squeeze=False)
    for col, profile in enumerate(profiles):
        ax = axes[0][col]
        ref_drawn = False
        for c in CONTROLLERS:
            log = load(os.path.join(out, f"lift_{c}_{profile}"))
            if log is None:
                continue
            if not ref_drawn:
                t, v = after_start(log, "ee_ref_z")
                ax.plot(t, v, "k--", label="reference")
                ref_drawn = True
            t, v = after_start(log, "ee_z")
            ax.plot(t, v, label=c.upper())
        if not ref_drawn:
            missing(ax, f"lift {profile}")
        ax.set_title(f"Lift, 2 kg unknown payload (profile {profile})")
        ax.set_xlabel("task time [s]")
        ax.set_ylabel("grasp-point height [m]")
        ax.grid(True, alpha=0.3)
        ax.legend()
    fig.suptitle("Lift height tracking, cf. paper Fig. 6")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig6_lift.png"), dpi=110)
    plt.close(fig)
    print(f"figures written to {out}")


if __name__ == "__main__":
    if len(sys.argv) != 2 or not os.path.isdir(sys.argv[1]):
        sys.exit("usage: plot_paper.py DIR (an `aimpc bench paper` output folder)")
    main(sys.argv[1])
