#!/usr/bin/env python3
"""The experiment report (scripts/report.py) in a real browser: headless Chromium.

Usage: report_browser_test.py REPORT_SCRIPT [CHROMIUM]

Builds a small `aimpc bench paper`-like folder in a temporary folder of its own (summary.json
with a met and a missed target, table.md, two figures drawn with matplotlib, one of them in
paperlike/, two runs with a video.mp4 and one without), makes report.html and checks
  - the page is self-contained: no http(s) or protocol-relative src/href, the figures are data
    URIs, each video is a <video controls> with the run's relative path;
  - Chromium loads it: --dump-dom after the page's load handler shows the targets table and
    the results tables, and every <img> rendered (naturalWidth > 0), and --screenshot gives a
    PNG of the window's size that is not blank;
  - a figure that cannot be decoded is seen as not rendered (the check is not vacuous);
  - a folder without summary.json is refused with exit code 2 and the reason.
No wall-clock assertion; the browser's time-out only guards against a hang. Set
AIMPC_KEEP_TEST_FILES to keep the folder.
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from PIL import Image  # noqa: E402 (python3-pil, a dependency of python3-matplotlib)

REPORT = None
CHROMIUM = "chromium"
WINDOW = (1280, 2200)


def figure(path, color):
    fig, ax = plt.subplots(figsize=(6, 3))
    ax.plot([0, 1, 2, 3], [0, 1, 0.5, 2], color=color, label="curve")
    ax.set_title(os.path.basename(path))
    fig.savefig(path, dpi=80)
    plt.close(fig)


def fixture(folder, broken_figure=False):
    runs = [
        {"variant": "ours", "scenario": "door_light", "controller": "mrac", "profile": "sim",
         "folder": "door_light_mrac_sim", "exit_code": 0, "failure": ""},
        {"variant": "ours", "scenario": "lift", "controller": "pd", "profile": "sim",
         "folder": "lift_pd_sim", "exit_code": 1, "failure": "FELL"},
        {"variant": "paper_like", "scenario": "door_light", "controller": "pd", "profile": "sim",
         "folder": "door_light_pd_sim", "exit_code": 0, "failure": ""},
    ]
    summary = {"runs": runs,
               "targets": [{"target": "no run fell", "met": False, "detail": "lift_pd_sim fell"},
                           {"target": "MRAC light door RMSE < 2 deg", "met": True,
                            "detail": "0.21 deg"}],
               "all_targets_met": False, "interrupted": False, "runs_not_started": 0}
    with open(os.path.join(folder, "summary.json"), "w") as f:
        json.dump(summary, f)
    with open(os.path.join(folder, "table.md"), "w") as f:
        f.write("# aimpc bench paper\n\nDoor-angle error [deg] as RMSE / final error.\n\n"
                "## Ours (the shipped scenarios)\n\n### Profile `sim`\n\n"
                "| controller | light door (est.) | lift height [mm] |\n|---|---|---|\n"
                "| MRAC | 0.21 / -0.17 | - |\n| PD | - | 1.0 / 2.0 FELL |\n\n"
                "## Targets (judged on the worst seed)\n\n| target | met | detail |\n"
                "|---|---|---|\n| no run fell | **no** | lift_pd_sim fell |\n")
    os.makedirs(os.path.join(folder, "paperlike", "door_light_pd_sim"))
    for run in ("door_light_mrac_sim", "lift_pd_sim"):
        os.makedirs(os.path.join(folder, run))
    for video in ("door_light_mrac_sim/video.mp4", "paperlike/door_light_pd_sim/video.mp4"):
        with open(os.path.join(folder, video), "wb") as f:
            f.write(b"\x00\x00\x00\x18ftypmp42 stand-in, not played by the test")
    figure(os.path.join(folder, "fig3_door_angle_sim.png"), "C0")
    figure(os.path.join(folder, "paperlike", "fig6_lift.png"), "C3")
    if broken_figure:
        with open(os.path.join(folder, "fig9_broken.png"), "wb") as f:
            f.write(b"\x89PNG\r\n\x1a\nthis is not a PNG")


def chromium(page, folder, *flags):
    """Runs headless Chromium on the file `page`; returns its stdout."""
    env = dict(os.environ, HOME=folder, XDG_CONFIG_HOME=os.path.join(folder, "xdg-config"),
               XDG_CACHE_HOME=os.path.join(folder, "xdg-cache"))
    cmd = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
           "--hide-scrollbars", f"--user-data-dir={os.path.join(folder, 'chromium-profile')}",
           f"--window-size={WINDOW[0]},{WINDOW[1]}", *flags, "file://" + page]
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=300)
    if r.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)} failed ({r.returncode}):\n{r.stderr[-3000:]}")
    return r.stdout


def attribute(dom, tag, name):
    m = re.search(rf"<{tag}\b[^>]*\b{name}=\"([^\"]*)\"", dom)
    return m.group(1) if m else None


class ReportInChromium(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="report_browser_")

    def tearDown(self):
        if not os.environ.get("AIMPC_KEEP_TEST_FILES"):
            shutil.rmtree(self.dir, ignore_errors=True)

    def make_report(self, folder):
        r = subprocess.run([sys.executable, REPORT, folder], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        page = os.path.join(folder, "report.html")
        self.assertTrue(os.path.isfile(page))
        return page

    def test_table_and_every_image_render_and_the_screenshot_is_not_blank(self):
        bench = os.path.join(self.dir, "bench")
        os.makedirs(bench)
        fixture(bench)
        page = self.make_report(bench)
        with open(page) as f:
            text = f.read()
        # self-contained: nothing from the network, figures embedded, videos linked relatively
        self.assertIsNone(re.search(r"(src|href)=\"(https?:)?//", text))
        self.assertEqual(len(re.findall(r"<img [^>]*src=\"data:image/png;base64,", text)), 2)
        videos = re.findall(r"<video controls[^>]*src=\"([^\"]*)\"", text)
        self.assertEqual(videos, ["door_light_mrac_sim/video.mp4",
                                  "paperlike/door_light_pd_sim/video.mp4"])
        self.assertIn('<span class="missed">missed</span>', text)
        self.assertIn('<span class="met">met</span>', text)

        dom = chromium(page, self.dir, "--virtual-time-budget=5000", "--dump-dom")
        self.assertIn('<table id="targets"', dom)
        self.assertEqual(attribute(dom, "body", "data-images"), "2", dom[:2000])
        self.assertEqual(attribute(dom, "body", "data-images-rendered"), "2")
        self.assertEqual(attribute(dom, "body", "data-tables"), "2",
                         "the targets and table.md's results (its targets section is the first)")
        self.assertIn("<td>0.21 / -0.17</td>", dom)
        self.assertEqual(len(re.findall(r"<img [^>]*data-rendered=\"true\"", dom)), 2)
        self.assertIn("lift_pd_sim fell", dom)
        self.assertEqual(len(re.findall(r"<video\b", dom)), 2)

        shot = os.path.join(self.dir, "screenshot.png")
        chromium(page, self.dir, "--virtual-time-budget=5000", f"--screenshot={shot}")
        with open(shot, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        image = Image.open(shot).convert("RGB")
        self.assertEqual(image.size, WINDOW)
        colors = image.getcolors(maxcolors=1 << 24)
        self.assertGreater(len(colors), 50, "a blank page has a handful of colours")
        most = max(c[0] for c in colors)
        self.assertLess(most, 0.97 * WINDOW[0] * WINDOW[1], "not one colour nearly everywhere")

    def test_a_figure_that_does_not_decode_is_seen_as_not_rendered(self):
        bench = os.path.join(self.dir, "broken")
        os.makedirs(bench)
        fixture(bench, broken_figure=True)
        dom = chromium(self.make_report(bench), self.dir, "--virtual-time-budget=5000",
                       "--dump-dom")
        self.assertEqual(attribute(dom, "body", "data-images"), "3")
        self.assertEqual(attribute(dom, "body", "data-images-rendered"), "2")
        self.assertIn("1 of 3 figures did not render.", dom)

    def test_a_folder_without_summary_is_refused(self):
        r = subprocess.run([sys.executable, REPORT, self.dir], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)
        self.assertIn("no summary.json in", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "report.html")))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    REPORT = sys.argv[1]
    if len(sys.argv) > 2:
        CHROMIUM = sys.argv[2]
    if not shutil.which(CHROMIUM):
        sys.exit(f"report_browser_test.py: no '{CHROMIUM}' (Debian package chromium; "
                 "scripts/install-deps.sh installs it)")
    unittest.main(argv=[sys.argv[0], "-v"])
