"""Reading what `aimpc run` writes (docs/log-format.md), shared by the plot and report scripts.

    require_matplotlib()      matplotlib with the Agg backend, or exit code 3 with the reason
    load_log(folder)          RUN/log.csv as {column: numpy array} (`safety`, `mode`: lists of
                              str), or None when there is no log.csv
    load_timing(folder)       RUN/timing.csv the same way (None when absent)
    read_config(folder)       RUN/effective_config.yaml as nested dicts (the subset of YAML our
                              writer emits: block mappings, flow lists, quoted strings, numbers)
    door_truth(folder)        the truth door of the run's scene: hinge damping [N m s/rad],
                              Coulomb friction [N m], spring [N m/rad], handle radius r [m], and
                              what the MIAC filter estimates along the handle's path: b = d / r^2
                              [N s/m], f_s = c / r [N], k = k_h / r^2 [N/m]; None for no door
    dofs(log, prefix), inputs(log, prefix)   the <dof>/<input> names and unit suffixes present
    legend_below(fig, axes, ncol)   one figure legend under the axes (no curve hidden by it)

Column names carry their unit (time_s, q_ball_x_m, q_elbow_rad, u_wheel_0_nm, door_true_deg,
f_ee_x_n, ...). The scene values come from the run's effective_config.yaml
(`scenario.door.scene:` overrides), else from the scene MJCF (models/truth/<scene>.xml, or
`run.scene_file`): MuJoCo's joint `damping`, `frictionloss`, `stiffness` of `door_hinge` and the
`door_handle` site's distance from the hinge axis (sim/include/aimpc/sim/door_scene.h).
"""
import csv
import os
import re
import sys
import xml.etree.ElementTree as ElementTree

NO_MATPLOTLIB = 3  # exit code: this python has no matplotlib (apps/src/python_script.h)
STRING_COLUMNS = ("safety", "mode")


def require_matplotlib():
    """matplotlib.pyplot with the Agg backend (no display), or exit NO_MATPLOTLIB."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        sys.stderr.write(f"{os.path.basename(sys.argv[0])}: matplotlib is missing for "
                         f"{sys.executable} ({e}); Debian: apt-get install python3-matplotlib\n")
        sys.exit(NO_MATPLOTLIB)
    return plt


def _read_csv(path):
    import numpy as np
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header is None:
            return None
        rows = list(reader)
    cols = {}
    for i, name in enumerate(header):
        values = [r[i] if i < len(r) else "" for r in rows]
        if name in STRING_COLUMNS:
            cols[name] = values
        else:
            cols[name] = np.array([_number(v) for v in values], dtype=float)
    return cols


def _number(text):
    try:
        return float(text)
    except ValueError:
        return float("nan")


def load_log(folder):
    """folder/log.csv as {column: array}; None without one. Raises ValueError for a log without
    the time_s column (a log of an older aimpc, before the units)."""
    cols = _read_csv(os.path.join(folder, "log.csv"))
    if cols is not None and "time_s" not in cols:
        raise ValueError(f"{os.path.join(folder, 'log.csv')}: no time_s column (written by an "
                         "older aimpc? docs/log-format.md)")
    return cols


def load_timing(folder):
    return _read_csv(os.path.join(folder, "timing.csv"))


def _scalar(text):
    text = text.strip()
    if not text:
        return {}
    if text.startswith('"') and text.endswith('"'):
        return text[1:-1]
    if text.startswith("[") and text.endswith("]"):
        return [_scalar(x) for x in text[1:-1].split(",") if x.strip()]
    if text in ("true", "false"):
        return text == "true"
    try:
        return float(text)
    except ValueError:
        return text


def read_config(folder):
    """folder/effective_config.yaml as nested dicts ({} when absent)."""
    path = os.path.join(folder, "effective_config.yaml")
    root = {}
    if not os.path.exists(path):
        return root
    stack = [(-1, root)]
    for raw in open(path):
        line = raw.split(" #", 1)[0].rstrip() if not raw.lstrip().startswith("#") else ""
        m = re.match(r"^( *)([^:]+):(.*)$", line)
        if not m:
            continue
        indent, key, rest = len(m.group(1)), m.group(2).strip(), m.group(3)
        while stack[-1][0] >= indent:
            stack.pop()
        value = _scalar(rest)
        stack[-1][1][key] = value
        if isinstance(value, dict):
            stack.append((indent, value))
    return root


def _get(tree, *keys):
    for k in keys:
        if not isinstance(tree, dict) or k not in tree:
            return None
        tree = tree[k]
    return tree


def _models_dir():
    env = os.environ.get("AIMPC_MODELS_DIR")
    if env:
        return env
    data = os.environ.get("AIMPC_DATA_DIR")
    if data:
        return os.path.join(data, "models")
    # scripts/ beside models/ in the source tree, the build tree and an install (share/aimpc)
    return os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "models")


def _scene_defaults(path):
    """damping, frictionloss, stiffness of joint door_hinge and the handle radius in an MJCF."""
    try:
        tree = ElementTree.parse(path)
    except (OSError, ElementTree.ParseError):
        return None
    hinge = tree.find(".//joint[@name='door_hinge']")
    handle = tree.find(".//site[@name='door_handle']")
    if hinge is None:
        return None
    out = {k: float(hinge.get(k, "0")) for k in ("damping", "frictionloss", "stiffness")}
    pos = [float(x) for x in (handle.get("pos", "0 0 0") if handle is not None else "0 0 0").split()]
    hinge_pos = [float(x) for x in hinge.get("pos", "0 0 0").split()]
    out["radius"] = ((pos[0] - hinge_pos[0]) ** 2 + (pos[1] - hinge_pos[1]) ** 2) ** 0.5
    return out


def door_truth(folder):
    """The run's truth door (see the module docstring), or None when it has no door."""
    cfg = read_config(folder)
    if _get(cfg, "scenario", "task") != "door":
        return None
    scene_file = _get(cfg, "run", "scene_file")
    scene = _get(cfg, "scenario", "scene") or "door"
    path = scene_file if scene_file else os.path.join(_models_dir(), "truth", f"{scene}.xml")
    base = _scene_defaults(path)
    if base is None:
        return None
    over = _get(cfg, "scenario", "door", "scene") or {}
    d = float(over.get("hinge_damping", base["damping"]))
    c = float(over.get("hinge_frictionloss", base["frictionloss"]))
    k = float(over.get("hinge_stiffness", base["stiffness"]))
    r = float(over.get("handle_radius", base["radius"]))
    if r <= 0:
        return None
    return {"hinge_damping": d, "hinge_frictionloss": c, "hinge_stiffness": k, "radius": r,
            "damping": d / r ** 2, "static_force": c / r, "stiffness": k / r ** 2}


def dofs(log, prefix="q_"):
    """[(name, unit)] of the columns prefix<name>_<unit>, unit m or rad, in file order."""
    out = []
    for col in log:
        if col.startswith(prefix):
            m = re.match(rf"^{re.escape(prefix)}(.+)_(m|rad)$", col)
            if m:
                out.append((m.group(1), m.group(2)))
    return out


def inputs(log, prefix="u_"):
    """[(name, unit)] of the columns prefix<name>_<unit>, unit nm or n, in file order."""
    out = []
    for col in log:
        m = re.match(rf"^{re.escape(prefix)}(.+)_(nm|n)$", col)
        if m:
            out.append((m.group(1), m.group(2)))
    return out


def legend_below(fig, axes, ncol=4, top=0.95, fontsize=10):
    """One legend for the figure below its axes, each label once, and the axes laid out above
    it: a legend never covers a curve. fontsize [pt]."""
    handles, labels = [], []
    for ax in axes:
        for h, label in zip(*ax.get_legend_handles_labels()):
            if label not in labels:
                handles.append(h)
                labels.append(label)
    if handles:
        fig.legend(handles, labels, loc="lower center", ncol=ncol, frameon=False,
                   fontsize=fontsize)
    rows = -(-len(handles) // ncol)
    height = (0.03 * fontsize * rows + 0.1) / fig.get_figheight() if handles else 0.0
    fig.tight_layout(rect=(0, height, 1, top))
