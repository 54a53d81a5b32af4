#!/usr/bin/env python3
"""Checks what `exoguard simulate --out DIR` (or validate, in REPORT/viewer) writes for the 3-D viewer
(validation/viewer/README.md).

usage: check_motion_bodies.py DIR DURATION_S BODIES [PUSH_START_S PUSH_DIRECTION_DEG]

DIR/motion_bodies.json: format and version, one frame per 20 ms (50 Hz) over the run, BODIES bodies
with a box or capsule each, unit quaternions, the pelvis walking forward (+x of G), feet on the
ground carrying about the body weight, the push present around its start pointing its way and
absent long before it. DIR/motion_bodies.js wraps the same data; DIR/viewer.html and the vendored
three.js are beside it. Exit 0 if all hold, 1 with the failed check otherwise.
"""
import json
import math
import os
import sys


def fail(msg):
    print("check_motion_bodies: " + msg)
    sys.exit(1)


def main():
    if len(sys.argv) not in (4, 6):
        print(__doc__)
        sys.exit(2)
    out, duration, nbodies = sys.argv[1], float(sys.argv[2]), int(sys.argv[3])
    m = json.load(open(os.path.join(out, "motion_bodies.json")))
    if m.get("format") != "exoguard_motion_bodies" or m.get("format_version") != 1:
        fail("format %r version %r" % (m.get("format"), m.get("format_version")))
    for key in ("label", "command", "commit", "frame", "units", "columns", "exo"):
        if key not in m:
            fail("no metadata key " + key)
    if not any(c in m["command"] for c in (" simulate ", " validate")):
        fail("command %r names neither simulate nor validate" % m["command"])
    if abs(m["frame_rate_hz"] - 50) > 1e-6:
        fail("frame_rate_hz %r, expected 50" % m["frame_rate_hz"])
    t = m["time_s"]
    n = len(t)
    # Frames at 0, 20 ms, ..., the last step (duration / 2 ms steps after the first).
    if n != round(duration * 50) + 1:
        fail("%d frames for %g s, expected %d" % (n, duration, round(duration * 50) + 1))
    if any(b - a <= 0 for a, b in zip(t, t[1:])) or abs(t[-1] - t[0] - duration) > 1e-3:
        fail("times not increasing over the run: %r ... %r" % (t[:3], t[-3:]))
    bodies = m["bodies"]
    if len(bodies) != nbodies:
        fail("%d bodies, expected %d: %r" % (len(bodies), nbodies, [b["name"] for b in bodies]))
    names = [b["name"] for b in bodies]
    for want in ("pelvis", "thigh_l", "foot_r", "head"):
        if want not in names:
            fail("no body " + want)
    for b in bodies:
        if b["shape"] == "box":
            ok = len(b["size_m"]) == 3 and all(s > 0 for s in b["size_m"]) and len(b["center_m"]) == 3
        elif b["shape"] == "capsule":
            ok = b["radius_m"] > 0 and math.dist(b["p_BA_m"], b["p_BB_m"]) > 0.05
        else:
            ok = False
        if not ok:
            fail("body %s: bad shape %r" % (b["name"], b))
    for key, width in (("X_GB", 7 * nbodies), ("grf", 12), ("push", 6)):
        rows = m[key]
        if len(rows) != n:
            fail("%s has %d rows, expected %d" % (key, len(rows), n))
        if any(r is not None and len(r) != width for r in rows):
            fail("%s rows are not %d wide" % (key, width))
    for f, row in enumerate(m["X_GB"]):
        for b in range(nbodies):
            q = row[7 * b + 3: 7 * b + 7]
            if abs(math.sqrt(sum(c * c for c in q)) - 1) > 1e-3:
                fail("frame %d body %s: |q_GB| = %g" % (f, names[b], math.sqrt(sum(c * c for c in q))))
    ip = names.index("pelvis")
    x0, x1 = m["X_GB"][0][7 * ip], m["X_GB"][-1][7 * ip]
    if not x1 - x0 > 0.3 * duration:
        fail("the pelvis moved %.3f m forward in %g s" % (x1 - x0, duration))
    heights = [row[7 * ip + 1] for row in m["X_GB"]]
    if not all(0.7 < h < 1.2 for h in heights):
        fail("pelvis height out of (0.7, 1.2) m: %g..%g" % (min(heights), max(heights)))
    # The feet carry the person: mean vertical ground force within 25 % of the weight, points on the ground.
    mass = m["human_mass_kg"]
    fy = [r[1] + r[7] for r in m["grf"]]
    if abs(sum(fy) / n - mass * 9.81) > 0.25 * mass * 9.81:
        fail("mean vertical ground force %.0f N, weight %.0f N" % (sum(fy) / n, mass * 9.81))
    for r in m["grf"]:
        for side in (0, 6):
            if r[side + 1] > 1 and (r[side + 3] is None or abs(r[side + 4]) > 1e-6):
                fail("a loaded foot without its point on the ground: %r" % r)
    if len(sys.argv) == 6:
        start, direction = float(sys.argv[4]), math.radians(float(sys.argv[5]))
        pushed = [i for i, p in enumerate(m["push"]) if p is not None]
        if not pushed or abs(t[pushed[0]] - start) > 0.021:
            fail("push frames at %r, the push starts at %g s" % ([t[i] for i in pushed], start))
        p = m["push"][pushed[0]]
        want = (math.cos(direction), 0, -math.sin(direction))
        norm = math.sqrt(sum(c * c for c in p[:3]))
        if norm <= 0 or math.dist([c / norm for c in p[:3]], want) > 1e-3:
            fail("push force %r, expected along %r" % (p[:3], want))
        if math.dist(p[3:], m["X_GB"][pushed[0]][7 * ip: 7 * ip + 3]) > 0.05:
            fail("push point %r is not at the pelvis" % p[3:])
    elif any(p is not None for p in m["push"]):
        fail("a push in a run without one")
    js = open(os.path.join(out, "motion_bodies.js")).read()
    if "window.EXOGUARD_MOTIONS" not in js or '"exoguard_motion_bodies"' not in js:
        fail("motion_bodies.js does not wrap the motion")
    for f in ("viewer.html", "viewer.js", "vendor/three/three.min.js", "vendor/three/LICENSE", "vendor/three/README.md"):
        if not os.path.isfile(os.path.join(out, f)):
            fail("no " + f + " beside the motion")
    print("check_motion_bodies: %d frames, %d bodies, pelvis %.2f m forward, %d bytes"
          % (n, nbodies, x1 - x0, os.path.getsize(os.path.join(out, "motion_bodies.json"))))


if __name__ == "__main__":
    main()
