#!/usr/bin/env python3
"""Converts Winter (2009) Table A.1 (raw 2-D marker coordinates in cm, ~70 Hz) into SI CSV.

Input:  reference_data/sources/winter2009_tableA1/WinterTableA1.txt (BMClab/BMC, CC-BY 4.0)
Output: reference_data/winter2009_tableA1/tableA1_markers.csv and tableA1_markers.meta.json
Only units and names change: positions cm -> m, the sampling time from the first and last TIME
values (the column is rounded to 1 ms). No filtering: exoguard scale filters (6 Hz by default).
Usage: python3 reference_data/winter2009_tableA1/convert.py [--check]   (stdlib only)
"""
import json
import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
SOURCE = ROOT / "reference_data" / "sources" / "winter2009_tableA1" / "WinterTableA1.txt"
MARKERS = ["rib_cage", "hip", "knee", "fibula", "ankle", "heel", "mt5", "toe"]
SOURCE_NAMES = ["RIB CAGE", "RIGHT HIP", "RIGHT KNEE", "RIGHT FIBULA", "RIGHT ANKLE", "RIGHT HEEL",
                "RIGHT MT5", "RIGHT TOE"]


def convert():
    lines = SOURCE.read_text().splitlines()
    header = lines[0]
    for name in SOURCE_NAMES:
        if f"'{name}'" not in header:
            raise SystemExit(f"{SOURCE}: line 1: marker '{name}' not found")
    rows = []
    for number, line in enumerate(lines[2:], start=3):
        if not line.strip():
            continue
        fields = line.split()
        if len(fields) != 2 + 2 * len(MARKERS):
            raise SystemExit(f"{SOURCE}:{number}: {len(fields)} fields, expected {2 + 2 * len(MARKERS)}")
        rows.append([float(f) for f in fields])
    frames = [int(r[0]) for r in rows]
    if frames != list(range(1, len(rows) + 1)):
        raise SystemExit(f"{SOURCE}: frames are not 1..{len(rows)} in order")
    dt = (rows[-1][1] - rows[0][1]) / (len(rows) - 1)
    columns = ["frame", "time_s"] + [f"{m}_{c}_m" for m in MARKERS for c in ("x", "y")]
    out = [",".join(columns)]
    for i, r in enumerate(rows):
        values = [str(frames[i]), f"{i * dt:.6f}"] + [f"{v / 100.0:.4f}" for v in r[2:]]
        out.append(",".join(values))
    meta = {
        "table": "tableA1_markers.csv",
        "title": "Winter (2009) Table A.1: raw 2-D coordinates of eight markers on the right side of one subject walking, one stride and more",
        "citation": "Winter DA (2009) Biomechanics and Motor Control of Human Movement, 4th ed. John Wiley & Sons, Hoboken NJ. Appendix A, Table A.1 (raw coordinate data). ISBN 978-0-470-39818-0.",
        "doi": "10.1002/9780470549148",
        "source": {
            "file": "reference_data/sources/winter2009_tableA1/WinterTableA1.txt",
            "origin": "github.com/BMClab/BMC data/WinterTableA1.txt",
            "licence": "CC-BY 4.0 (BMClab transcription); the numbers are Winter's, cite Winter 2009",
        },
        "generated_by": "reference_data/winter2009_tableA1/convert.py",
        "subject": {
            "note": "One adult walking at natural cadence in the sagittal plane, right side filmed. Body mass and height are not given with Table A.1. The shipped exoguard scale run uses 56.7 kg and 1.62 m, the subject values stored with the BioMAC copy of Winter's normal-gait data (winter1991_normal_cadence.meta.json), as a stand-in: segment lengths come from the markers, only the masses and the untracked segments depend on them.",
        },
        "sampling": f"{len(rows)} frames; time step {dt:.7f} s ({1.0 / dt:.3f} Hz) from TIME's first and last values (the TIME column is rounded to 1 ms). Raw, unfiltered: Winter filters these data at 6 Hz (4th-order zero-lag Butterworth) before computing angles.",
        "frames": "Sagittal plane of the camera. Winter's X = walking direction (the subject walks toward +X) -> model x (forward) of G; Winter's Y = up -> model y. No z (2-D).",
        "units": {"frame": "1", "time_s": "s", "*_x_m, *_y_m": "m (Winter: cm, divided by 100)"},
        "markers": dict(zip(MARKERS, [
            "rib cage (lower rib, trunk line with the hip marker)",
            "right greater trochanter (hip)",
            "right lateral femoral condyle (knee)",
            "right head of the fibula",
            "right lateral malleolus (ankle)",
            "right heel",
            "right fifth metatarsal head",
            "right toe (tip)"])),
        "sign_mapping": {"x": "model x = +Winter X / 100", "y": "model y = +Winter Y / 100"},
        "notes": [
            "Winter's own gait events for this trial are not transcribed here; exoguard scale detects heel strike and toe-off from the heel and toe markers' forward speed.",
            "The ground is not in the table: marker heights include the marker's height above the floor.",
        ],
        "licence": "CC-BY 4.0 (transcription by BMClab); numbers from Winter (2009), cited.",
    }
    return "\n".join(out) + "\n", json.dumps(meta, indent=2) + "\n"


def main():
    csv, meta = convert()
    targets = {HERE / "tableA1_markers.csv": csv, HERE / "tableA1_markers.meta.json": meta}
    if "--check" in sys.argv:
        bad = [str(p) for p, text in targets.items() if not p.exists() or p.read_text() != text]
        if bad:
            raise SystemExit("out of date: " + ", ".join(bad))
        print("up to date")
        return
    for path, text in targets.items():
        path.write_text(text)
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
