#!/usr/bin/env python3
"""The experiment report of an `aimpc bench paper` folder: DIR/report.html.

Usage: scripts/report.py DIR

One self-contained page, readable offline: CSS inline, every figure embedded as a base64 data
URI, no script or style from the network. It holds
  - the targets of DIR/summary.json, each marked met or missed;
  - the tables of DIR/table.md (the results in the paper's Table I form, the MPC update times,
    the ablation), turned into HTML (its targets section is the list above);
  - every figure: DIR/*.png, DIR/paperlike/*.png, DIR/ablation/*.png;
  - the videos when present: each <run folder>/video.mp4 under DIR (the runs' folders, also in
    paperlike/ and ablation/), linked with <video controls src="..."> by its path relative to
    DIR (not embedded: an MP4 is large and the page stays valid when DIR moves as a whole).
A small inline script marks, after the page loaded, each <img> with data-rendered="true" or
"false" (naturalWidth > 0) and <body> with data-images, data-images-rendered and data-tables,
and shows a warning on the page when a figure did not render (the browser test reads these
from the DOM: tests/apps/report_browser_test.py).

Why a script and not C++: the figures are already made by Python next to it, base64 and HTML
escaping are in Python's standard library, the page needs no matplotlib, and a report can be
rebuilt from any existing bench folder (`scripts/report.py DIR`) without running anything.
`aimpc bench paper` runs it after the figures (apps/src/python_script.h). Exit code 0 when
report.html was written, 2 for a DIR without summary.json or table.md.
"""
import base64
import html
import json
import os
import re
import sys

FIGURE_FOLDERS = ["", "paperlike", "ablation"]
VIDEO = "video.mp4"

CSS = """
body { font-family: sans-serif; margin: 2em auto; max-width: 1400px; color: #222;
       padding: 0 1em; }
h1 { font-size: 1.6em; } h2 { border-bottom: 1px solid #ccc; padding-bottom: .2em; }
table { border-collapse: collapse; margin: .8em 0; font-size: .9em; }
th, td { border: 1px solid #bbb; padding: .25em .6em; text-align: left; }
th { background: #eee; }
tr:nth-child(even) td { background: #fafafa; }
.met { color: #fff; background: #2a7d2a; padding: .1em .5em; border-radius: .3em; }
.missed { color: #fff; background: #b22; padding: .1em .5em; border-radius: .3em; }
figure { margin: 1.2em 0; } figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: .85em; color: #555; }
video { max-width: 640px; width: 100%; display: block; }
.videos { display: grid; grid-template-columns: repeat(auto-fill, minmax(420px, 1fr));
          gap: 1em; }
.warning { background: #fee; border: 1px solid #b22; padding: .5em; display: none; }
code { background: #f3f3f3; padding: 0 .2em; }
"""

# After load: mark what rendered (read by the browser test), warn when a figure did not.
SCRIPT = """
window.addEventListener('load', function () {
  var images = document.querySelectorAll('img'), rendered = 0;
  images.forEach(function (img) {
    var ok = img.complete && img.naturalWidth > 0;
    img.setAttribute('data-rendered', ok ? 'true' : 'false');
    if (ok) rendered++;
  });
  document.body.setAttribute('data-images', String(images.length));
  document.body.setAttribute('data-images-rendered', String(rendered));
  document.body.setAttribute('data-tables', String(document.querySelectorAll('table').length));
  if (rendered < images.length) {
    var w = document.getElementById('render-warning');
    w.textContent = (images.length - rendered) + ' of ' + images.length +
                    ' figures did not render.';
    w.style.display = 'block';
  }
});
"""


def inline(text):
    """Markdown inline code and bold, on escaped text."""
    text = html.escape(text)
    text = re.sub(r"`([^`]*)`", r"<code>\1</code>", text)
    return re.sub(r"\*\*([^*]*)\*\*", r"<strong>\1</strong>", text)


def cells(line):
    """The cells of a pipe-table row; a \\| in a cell is a literal |."""
    return [c.strip().replace("\\|", "|")
            for c in re.split(r"(?<!\\)\|", line.strip().strip("|"))]


def markdown_to_html(md, skip=()):
    """The subset of Markdown table.md uses: #-headings, paragraphs, pipe tables. The level-1
    title is left out (the page has its own), and so are the sections whose heading starts with
    one of `skip`, up to the next heading of the same or a higher level."""
    out, paragraph, lines, i = [], [], md.splitlines(), 0
    skipping = 0  # the level of the heading being skipped, 0: none

    def flush():
        if paragraph:
            out.append(f"<p>{inline(' '.join(paragraph))}</p>")
            paragraph.clear()

    while i < len(lines):
        line = lines[i]
        m = re.match(r"^(#{1,4})\s+(.*)$", line)
        if m and skipping and len(m.group(1)) <= skipping:
            skipping = 0
        if m and any(m.group(2).startswith(s) for s in skip):
            skipping = len(m.group(1))
        if skipping or (m and len(m.group(1)) == 1):
            flush()
            i += 1
            continue
        if line.startswith("|"):
            flush()
            rows = []
            while i < len(lines) and lines[i].startswith("|"):
                rows.append(cells(lines[i]))
                i += 1
            body = [r for r in rows[1:] if not all(re.fullmatch(r":?-+:?", c) for c in r)]
            out.append("<table><thead><tr>" + "".join(f"<th>{inline(c)}</th>" for c in rows[0])
                       + "</tr></thead><tbody>"
                       + "".join("<tr>" + "".join(f"<td>{inline(c)}</td>" for c in r) + "</tr>"
                                 for r in body)
                       + "</tbody></table>")
            continue
        if m:
            flush()
            level = min(len(m.group(1)) + 1, 5)  # the page's own title is the only h1
            out.append(f"<h{level}>{inline(m.group(2))}</h{level}>")
        elif line.strip():
            paragraph.append(line.strip())
        else:
            flush()
        i += 1
    flush()
    return "\n".join(out)


def targets_html(summary):
    targets = summary.get("targets", [])
    if not targets:
        return "<p>No targets.</p>"
    met = sum(1 for t in targets if t.get("met"))
    rows = "".join(
        f"<tr><td>{html.escape(str(t.get('target', '')))}</td>"
        f"<td><span class=\"{'met' if t.get('met') else 'missed'}\">"
        f"{'met' if t.get('met') else 'missed'}</span></td>"
        f"<td>{html.escape(str(t.get('detail', '')))}</td></tr>" for t in targets)
    return (f"<p>{met} of {len(targets)} targets met.</p><table id=\"targets\"><thead><tr>"
            f"<th>target</th><th>result</th><th>detail</th></tr></thead><tbody>{rows}</tbody>"
            "</table>")


def entries(out):
    """(sub, name, path) of every entry of out and of its paperlike/ and ablation/, sorted."""
    for sub in FIGURE_FOLDERS:
        folder = os.path.join(out, sub)
        if os.path.isdir(folder):
            for name in sorted(os.listdir(folder)):
                yield sub, name, os.path.join(folder, name)


def figures_html(out):
    parts = []
    for sub, name, path in entries(out):
        if not name.endswith(".png"):
            continue
        with open(path, "rb") as f:
            data = base64.b64encode(f.read()).decode("ascii")
        shown = os.path.join(sub, name) if sub else name
        parts.append(f"<figure><img alt=\"{html.escape(shown)}\" "
                     f"src=\"data:image/png;base64,{data}\"><figcaption>"
                     f"{html.escape(shown)}</figcaption></figure>")
    return "\n".join(parts) if parts else "<p>No figures (<code>--no-plots</code>?).</p>"


def videos(out):
    """Paths relative to out of every <run>/video.mp4, in paperlike/ and ablation/ too."""
    return ["/".join(p for p in (sub, run, VIDEO) if p) for sub, run, path in entries(out)
            if os.path.isfile(os.path.join(path, VIDEO))]


def videos_html(out):
    found = videos(out)
    if not found:
        return "<p>No videos (<code>aimpc bench paper --videos</code> makes them).</p>"
    items = "".join(
        f"<div><video controls preload=\"metadata\" src=\"{html.escape(v, quote=True)}\">"
        f"</video><div>{html.escape(os.path.dirname(v))}</div></div>" for v in found)
    return f"<div class=\"videos\">{items}</div>"


def report(out):
    summary_path, table_path = os.path.join(out, "summary.json"), os.path.join(out, "table.md")
    for p in (summary_path, table_path):
        if not os.path.isfile(p):
            print(f"report.py: no {os.path.basename(p)} in '{out}' (an `aimpc bench paper` "
                  "folder has one)", file=sys.stderr)
            return 2
    with open(summary_path) as f:
        summary = json.load(f)
    with open(table_path) as f:
        table = f.read()
    runs = summary.get("runs", [])
    failed = sum(1 for r in runs if r.get("exit_code") != 0)
    status = ("all targets met" if summary.get("all_targets_met") else "targets missed")
    if summary.get("interrupted"):
        status += f"; stopped by a signal, {summary.get('runs_not_started', 0)} runs not started"
    page = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>aimpc bench paper: report</title>
<style>{CSS}</style></head>
<body>
<h1>aimpc bench paper</h1>
<p>{len(runs)} runs, {failed} failed; {html.escape(status)}. Each run's folder holds its
<code>log.csv</code>, <code>timing.csv</code>, <code>summary.json</code> and
<code>effective_config.yaml</code> (<code>docs/log-format.md</code>); <code>aimpc plot
RUN_DIR</code> draws its figures.</p>
<div id="render-warning" class="warning"></div>
<h2>Targets</h2>
{targets_html(summary)}
<h2>Results</h2>
{markdown_to_html(table, skip=("Targets",))}
<h2>Figures</h2>
{figures_html(out)}
<h2>Videos</h2>
{videos_html(out)}
<script>{SCRIPT}</script>
</body></html>
"""
    path = os.path.join(out, "report.html")
    with open(path + ".tmp", "w") as f:
        f.write(page)
    os.replace(path + ".tmp", path)
    print("report.py: report.html written")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2 or not os.path.isdir(sys.argv[1]):
        print("usage: report.py DIR (an `aimpc bench paper` output folder)", file=sys.stderr)
        sys.exit(2)
    sys.exit(report(sys.argv[1]))
