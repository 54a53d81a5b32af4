#!/usr/bin/env python3
"""Checks a validate suite's pair of motions for the 3-D viewer (validation/viewer/README.md).

usage: check_suite_viewer.py REPORT FOLDER

REPORT/index.html links FOLDER/viewer.html?motion=with_device.js,without_device.js; FOLDER holds
both motions (JSON and script) and the viewer; the first is the device's, the second the walker
alone, both wearing the same exo (the pair differs in the device's control only), both pushed by
the same push, and each label says its outcome. Exit 0 if all hold, 1 with the failed check.
"""
import json
import os
import sys


def fail(msg):
    print("check_suite_viewer: " + msg)
    sys.exit(1)


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        sys.exit(2)
    report, folder = sys.argv[1], sys.argv[2]
    index = open(os.path.join(report, "index.html")).read()
    link = 'href="%s/viewer.html?motion=with_device.js,without_device.js"' % folder
    if link not in index:
        fail("index.html has no " + link)
    d = os.path.join(report, folder)
    for f in ("viewer.html", "viewer.js", "vendor/three/three.min.js", "with_device.js", "without_device.js"):
        if not os.path.isfile(os.path.join(d, f)):
            fail("no " + os.path.join(folder, f))
    w = json.load(open(os.path.join(d, "with_device.json")))
    a = json.load(open(os.path.join(d, "without_device.json")))
    if not w["label"].startswith("with the device") or not a["label"].startswith("without the device"):
        fail("labels %r, %r" % (w["label"], a["label"]))
    for m in (w, a):
        if not any(o in m["label"] for o in ("walked on", "fell at")):
            fail("label %r gives no outcome" % m["label"])
    if w["exo"] != a["exo"] or w["exo"] == "none":
        fail("exo %r with the device, %r without: the pair must wear the same exo" % (w["exo"], a["exo"]))
    if w["pushes"] != a["pushes"] or len(w["pushes"]) != 1:
        fail("pushes %r and %r: expected the same one push" % (w["pushes"], a["pushes"]))
    if not any(p is not None for p in w["push"]):
        fail("the device's motion never shows the push")


main()
