#!/usr/bin/env python3
"""The motion viewer in headless Chromium, opened from file:// as a user opens it.

usage: check_viewer_chromium.py CHROMIUM DIR T0 T1 [OTHER_MOTION_JS]

DIR/viewer.html (written by `exoguard simulate --out DIR`) must load with no error (the page's
status element, validation/viewer/viewer.html, and Chromium's console log), draw a canvas that is
not blank (a screenshot's pixels: many colours, much of it not the background), and move the
person with the time slider (?t=T0 and ?t=T1: the pelvis the page reports moves forward, and the
two screenshots differ). With OTHER_MOTION_JS (a path relative to DIR), both motions side by side.
Screenshots stay in the working directory (viewer_t0.png, viewer_t1.png, viewer_pair.png).
Exit 0 if all hold, 1 with the failed check, 77 (skipped) without Chromium.
"""
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

BACKGROUND = (0xDF, 0xE6, 0xEC)  # viewer.js scene.background


def fail(msg, log=""):
    print("check_viewer_chromium: " + msg)
    if log:
        print(log[-4000:])
    sys.exit(1)


def chromium(exe, url, *extra):
    """Runs headless Chromium on url with a fresh profile; returns (stdout, stderr)."""
    profile = tempfile.mkdtemp(prefix="exoguard-chromium-")
    try:
        cmd = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader", "--disable-quic",
               "--no-first-run", "--disable-background-networking", "--disable-component-update", "--disable-sync",
               "--user-data-dir=" + profile, "--enable-logging=stderr", "--v=0", "--window-size=800,600",
               "--run-all-compositor-stages-before-draw", "--virtual-time-budget=10000", *extra, url]
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        return p.stdout, p.stderr
    finally:
        shutil.rmtree(profile, ignore_errors=True)


def status_of(dom):
    m = re.search(r'<output id="status"([^>]*)>', dom)
    if not m:
        return None
    return dict(re.findall(r'data-([a-z]+)="([^"]*)"', m.group(1)))


def console_errors(log):
    """Uncaught exceptions and console.error lines Chromium logged for the page."""
    return [line for line in log.splitlines()
            if "CONSOLE" in line and ("Uncaught" in line or "ERROR:CONSOLE" in line or "error" in line.lower())]


def read_png(path):
    """(width, height, rows of (r, g, b)) of an 8-bit RGB or RGBA PNG, without PIL."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + ": not a PNG")
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6) or body[12] != 0:
                fail("%s: PNG of bit depth %d, colour type %d, interlace %d not read" % (path, depth, colour, body[12]))
            bpp = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * bpp:x * bpp + 3]) for x in range(width)])
        prev = line
    return width, height, rows


def open_page(exe, page, query, shot):
    url = "file://" + os.path.abspath(page) + query
    dom, log = chromium(exe, url, "--dump-dom")
    st = status_of(dom)
    if st is None:
        fail(url + ": no status element in the page", log)
    if st.get("state") != "ready" or st.get("errors") != "0":
        fail("%s: state %s, %s errors: %s" % (url, st.get("state"), st.get("errors"),
                                              re.sub(r"<[^>]*>", "", dom.split('id="status"')[1])[:500]), log)
    errs = console_errors(log)
    if errs:
        fail(url + ": console errors:\n" + "\n".join(errs), log)
    _, log2 = chromium(exe, url, "--screenshot=" + os.path.abspath(shot))
    if not os.path.isfile(shot):
        fail(url + ": no screenshot", log2)
    errs = console_errors(log2)
    if errs:
        fail(url + ": console errors:\n" + "\n".join(errs), log2)
    return st


def check_not_blank(shot):
    w, h, rows = read_png(shot)
    pixels = [p for row in rows for p in row]
    colours = len(set(pixels))
    # Not the sky: the ground, the person, the arrows (the bar and legend are a small part).
    drawn = sum(1 for p in pixels if max(abs(p[k] - BACKGROUND[k]) for k in range(3)) > 12) / len(pixels)
    if colours < 50 or drawn < 0.10:
        fail("%s: looks blank (%d colours, %.1f %% not background)" % (shot, colours, 100 * drawn))
    return rows


def main():
    if len(sys.argv) not in (5, 6):
        print(__doc__)
        sys.exit(2)
    exe, out, t0, t1 = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
    if not shutil.which(exe):
        print("check_viewer_chromium: no %s: skipped (apt-get install chromium)" % exe)
        sys.exit(77)
    page = os.path.join(out, "viewer.html")
    a = open_page(exe, page, "?t=%g&play=0" % t0, "viewer_t0.png")
    b = open_page(exe, page, "?t=%g&play=0" % t1, "viewer_t1.png")
    if abs(float(a["time"]) - t0) > 1e-6 or abs(float(b["time"]) - t1) > 1e-6:
        fail("the slider is at %s s and %s s, asked %g s and %g s" % (a["time"], b["time"], t0, t1))
    xa, xb = float(a["pelvis"].split(",")[0]), float(b["pelvis"].split(",")[0])
    if not xb - xa > 0.1:
        fail("the pelvis moved %.3f m from t = %g s to %g s" % (xb - xa, t0, t1))
    ra, rb = check_not_blank("viewer_t0.png"), check_not_blank("viewer_t1.png")
    changed = sum(1 for y in range(len(ra)) for x in range(len(ra[0])) if ra[y][x] != rb[y][x])
    if changed < 0.005 * len(ra) * len(ra[0]):
        fail("the screenshots at %g s and %g s are the same (%d pixels differ)" % (t0, t1, changed))
    msg = "pelvis %.3f -> %.3f m, %d pixels differ" % (xa, xb, changed)
    if len(sys.argv) == 6:
        pair = open_page(exe, page, "?motion=motion_bodies.js,%s&t=%g&play=0" % (sys.argv[5], t1), "viewer_pair.png")
        if pair.get("motions") != "2":
            fail("side by side: %s motions shown, expected 2" % pair.get("motions"))
        check_not_blank("viewer_pair.png")
        msg += "; side by side: frames " + pair["frames"] + ", bodies " + pair["bodies"]
    # A motion that is not there is an error the page shows, not a blank page.
    dom, _ = chromium(exe, "file://" + os.path.abspath(page) + "?motion=no_such_motion.js", "--dump-dom")
    st = status_of(dom) or {}
    if st.get("state") != "error" or "no_such_motion.js" not in dom:
        fail("a missing motion file: state %r, not named in the page" % st.get("state"))
    print("check_viewer_chromium: " + msg)


if __name__ == "__main__":
    main()
