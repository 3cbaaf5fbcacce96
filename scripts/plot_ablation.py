#!/usr/bin/env python3
"""The ablation figure of `aimpc bench paper --ablation`.

Usage: scripts/plot_ablation.py DIR

Reads DIR/ablation.json (one entry per run: scenario, controller, profile, position_weight,
guide, exit_code, failure and the metrics) and writes DIR/fig_ablation.png: one panel per
scenario and guide setting (light door, heavy door: guide on and off; lift), RMSE against the
MPC's end-effector position weight, one line per controller, solid for `sim` and dashed for
`hardware`. Door: desired vs estimated angle [deg]; lift: grasp-point height [mm]. A run that
failed (fell, touched the frame, faulted) is drawn above the curves, x for `sim` and + for
`hardware`, one row per controller, not dropped.
"""
import json
import os
import sys

import aimpc_log

plt = aimpc_log.require_matplotlib()

CONTROLLERS = [("none", "MPC alone", "C7"), ("pd", "PD", "C0"), ("miac", "MIAC", "C1"),
               ("mrac", "MRAC", "C2")]
PANELS = [("door_light", "on", "light door, guide on"), ("door_light", "off", "light door, guide off"),
          ("door_heavy", "on", "heavy door, guide on"), ("door_heavy", "off", "heavy door, guide off"),
          ("lift", "n/a", "lift")]


def value(run):
    if run["scenario"] == "lift":
        return 1e3 * run["lift_rmse_m"]
    return run["door_rmse_estimated_deg"]


def main(out):
    runs = json.load(open(os.path.join(out, "ablation.json")))
    panels = [p for p in PANELS if any(r["scenario"] == p[0] and r["guide"] == p[1] for r in runs)]
    if not panels:
        print("plot_ablation.py: no ablation runs in", out)
        return 1
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.8), squeeze=False)
    for ax, (scenario, guide, title) in zip(axes[0], panels):
        mine = [r for r in runs if r["scenario"] == scenario and r["guide"] == guide]
        ok = [value(r) for r in mine if r["exit_code"] == 0]
        top = 1.15 * max(ok) if ok else 1.0
        for k, (c, label, color) in enumerate(CONTROLLERS):
            for m, (profile, style) in enumerate([("sim", "-"), ("hardware", "--")]):
                cell = sorted((r for r in mine if r["controller"] == c and r["profile"] == profile),
                              key=lambda r: r["position_weight"])
                if not cell:
                    continue
                good = [(r["position_weight"], value(r)) for r in cell if r["exit_code"] == 0]
                bad = [r["position_weight"] for r in cell if r["exit_code"] != 0]
                if good:
                    ax.plot([g[0] for g in good], [g[1] for g in good], style, color=color,
                            marker="o", label=f"{label} ({profile})")
                if bad:
                    # one row of crosses per controller and profile above the curves
                    ax.plot(bad, [top * (1.0 + 0.07 * (2 * k + m))] * len(bad), "x" if m == 0 else "+",
                            color=color, markersize=9, label=f"{label} ({profile}) failed")
        ax.set_xscale("log")
        ax.set_xlabel("end-effector position weight [1/m$^2$]")
        ax.set_ylabel("height RMSE [mm]" if scenario == "lift" else "door-angle RMSE [deg]")
        ax.set_title(title)
        ax.grid(True, alpha=0.3)
    aimpc_log.legend_below(fig, axes[0], ncol=4, top=1.0, fontsize=8)
    path = os.path.join(out, "fig_ablation.png")
    fig.savefig(path, dpi=110)
    print("wrote", path)
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
