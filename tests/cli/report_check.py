#!/usr/bin/env python3
"""report_check.py - check a crashsim report page and its screenshot.

usage: report_check.py PNG_STAT INDEX.HTML SHOT.PNG CONSOLE.LOG [MIN_PLOTS]

The page (host_sim/report/page.h) must be self-contained: no script, no font,
no reference to another file or the network (no src=, href=, url(), no
http(s) address but the SVG namespace). Each plot sits in a box whose place
and size the page states in its style; in the screenshot the plot's frame
(the rectangle stroked #444 in its SVG) must hold data: pixels of at least
one of its series' colours, and the box must not be blank. The browser's
log must hold no console message (an SVG attribute it could not parse, say).
Prints one line per failed check; exits 1 if any failed. The pixels are
counted by png_stat (tests/cli/png_stat.c, a PNG reader in C).
"""
import re
import subprocess
import sys


def png_stat(tool, png, x, y, w, h, colors):
    """png_stat's counts in a box: (image size, inked pixels, {colour: pixels})."""
    out = subprocess.run([tool, png, str(x), str(y), str(w), str(h)] + [c.lstrip("#") for c in colors],
                         capture_output=True, text=True, check=True).stdout.split("\n")
    size = tuple(int(v) for v in out[0].split()[1:3])
    inked = int(out[1].split()[1])
    hits = {"#" + line.split()[0]: int(line.split()[1]) for line in out[2:] if line}
    return size, inked, hits


def main():
    tool, html_path, png_path, log_path = sys.argv[1:5]
    min_plots = int(sys.argv[5]) if len(sys.argv) > 5 else 1
    html = open(html_path, encoding="utf-8").read()
    fails = []

    for pat, what in [(r"<script", "a script"), (r"@font-face|<link\b", "a font or a linked file"),
                      (r"\b(src|href)\s*=", "a reference to another file"), (r"url\(", "a url()"),
                      (r"\bon[a-z]+\s*=", "an event handler")]:
        if re.search(pat, html, re.I):
            fails.append("the page holds " + what)
    for addr in re.findall(r"https?://[^\s\"'<>]+", html):
        if addr != "http://www.w3.org/2000/svg":
            fails.append("the page names a network address: " + addr)

    boxes = re.findall(r'<div class="plot" id="(plot-\d+)" style="position:absolute;left:(\d+)px;top:(\d+)px;'
                       r'width:(\d+)px;height:(\d+)px">(.*?)</div>', html, re.S)
    if len(boxes) < min_plots:
        fails.append("%d plots, want at least %d" % (len(boxes), min_plots))
    for pid, left, top, bw, bh, svg in boxes:
        left, top, bw, bh = int(left), int(top), int(bw), int(bh)
        frame = re.search(r'<rect x="(\d+)" y="(\d+)" width="(\d+)" height="(\d+)" fill="none" stroke="#444"/>', svg)
        colors = sorted(set(re.findall(r'<path fill="none" stroke="(#[0-9a-fA-F]{6})"', svg)) |
                        set(re.findall(r'<circle cx="[^"]*" cy="[^"]*" r="3" fill="(#[0-9a-fA-F]{6})"', svg)))
        if not frame or not colors:
            fails.append("%s: no frame or no data series in its SVG" % pid)
            continue
        fx, fy, fw, fh = (int(v) for v in frame.groups())
        # inside the frame only: the title and the legend's swatches are outside it
        (w, h), inked, hits = png_stat(tool, png_path, left + fx + 2, top + fy + 2, fw - 3, fh - 3, colors)
        if left + bw > w or top + bh > h:
            fails.append("%s: box %dx%d+%d+%d outside the %dx%d screenshot" % (pid, bw, bh, left, top, w, h))
            continue
        dots = len(re.findall(r'<circle ', svg))
        if inked < (200 if "<path" in svg else 15 * dots):   # a disc of 3 px radius inks about 28 pixels
            fails.append("%s: blank (%d inked pixels inside its frame)" % (pid, inked))
        if max(hits.values()) < (50 if "<path" in svg else 20):   # a scatter: dots of 3 px radius
            fails.append("%s: no series drawn inside its frame (%s)" % (pid, hits))
    log = open(log_path, encoding="utf-8", errors="replace").read()
    for line in log.splitlines():
        if ":CONSOLE" in line or "Uncaught" in line:
            fails.append("console: " + line.strip())
    for f in fails:
        print("FAIL %s: %s" % (html_path, f))
    print("%s: %d plots checked" % (html_path, len(boxes)))
    sys.exit(1 if fails else 0)


if __name__ == "__main__":
    main()
