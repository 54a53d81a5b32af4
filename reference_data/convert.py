#!/usr/bin/env python3
"""Convert the raw Winter (1991) transcriptions into ExoGuard's reference table.

Reads  reference_data/sources/winter1991/  (relative to the repository root, or --sources DIR)
Writes reference_data/winter1991_normal_cadence.csv and .meta.json (or --out DIR).

Deterministic: the same inputs give the same bytes. Python 3 standard library only.
The script checks the two independent transcriptions against each other and against the
transcriber's merged file, and stops with a message naming the file, row and column when
they disagree.

Usage:  python3 reference_data/convert.py [--sources DIR] [--out DIR] [--check]
  --check   regenerate into memory and fail (exit 1) if the committed files differ.
"""

import argparse
import csv
import io
import json
import math
import os
import sys

G_WINTER = 9.81  # m/s^2: the factor the transcriber used for BW -> N/kg (PROVENANCE.md, section 3)
VAR_FLOOR = 0.0025  # BioMAC-Sim-Toolbox TrackingData.correctVariance floor (rad^2 or BW^2)

MEANS_FILE = "Winter_normal_vandenBogert.csv"
VAR_FILE = "Winter_normal_BioMAC_mean_var.csv"
MERGED_FILE = "Winter1991_natural_cadence_merged.csv"
OUT_STEM = "winter1991_normal_cadence"


def fail(msg):
    sys.stderr.write("convert.py: error: " + msg + "\n")
    sys.exit(2)


def read_means(path):
    """51 rows of pct, hip, knee, ankle (deg), grf_h, grf_v (N/kg), hip, knee, ankle moments (Nm/kg)."""
    with open(path, encoding="utf-8-sig", newline="") as f:
        rows = list(csv.reader(f))
    header = [c.strip() for c in rows[4]]
    expect = ["sample", "%gait cycle", "", "", "hip angle", "knee angle", "ankle angle",
              "horizontal GRF", "vertical GRF", "hip moment", "knee moment", "ankle moment"]
    if header != expect:
        fail(f"{path}: line 5: header {header} is not the expected {expect}")
    units = [c.strip() for c in rows[5]][4:]
    if units != ["(deg)"] * 3 + ["(N/kg)"] * 2 + ["(Nm/kg)"] * 3:
        fail(f"{path}: line 6: units {units} are not deg x3, N/kg x2, Nm/kg x3")
    out = []
    for i, row in enumerate(rows[6:57], start=7):
        try:
            vals = [float(row[1])] + [float(x) for x in row[4:12]]
        except (ValueError, IndexError):
            fail(f"{path}: line {i}: expected 12 numeric fields, got {row}")
        out.append(vals)
    if len(out) != 51 or [round(r[0], 6) for r in out] != [2.0 * k for k in range(51)]:
        fail(f"{path}: expected 51 rows at 0,2,...,100 %")
    return out


def read_csv_dict(path):
    with open(path, encoding="utf-8", newline="") as f:
        return list(csv.DictReader(f))


def is_floor(var):
    return abs(var - VAR_FLOOR) < 1e-9


def fmt(x, nd):
    s = f"{x:.{nd}f}"
    if s.startswith("-") and float(s) == 0.0:
        s = s[1:]
    return s


def build(sources):
    wdir = os.path.join(sources, "winter1991")
    means = read_means(os.path.join(wdir, MEANS_FILE))
    var_rows = read_csv_dict(os.path.join(wdir, VAR_FILE))
    merged = read_csv_dict(os.path.join(wdir, MERGED_FILE))
    if len(var_rows) != 50:
        fail(f"{VAR_FILE}: expected 50 rows (0..98 %), got {len(var_rows)}")
    if len(merged) != 51:
        fail(f"{MERGED_FILE}: expected 51 rows, got {len(merged)}")

    # (name in BioMAC file, sign onto flexion/dorsiflexion +, scale to output unit)
    deg = 180.0 / math.pi
    var_cols = [("hip_flexion_r", 1.0, deg), ("knee_angle_r", -1.0, deg), ("ankle_angle_r", 1.0, deg),
                ("GRF_x_r", 1.0, G_WINTER), ("GRF_y_r", 1.0, G_WINTER)]
    table = []
    for k in range(51):
        m = means[k]
        vr = var_rows[k % 50]  # 100 % reuses the 0 % SD (periodic; BioMAC omits 100 %)
        if int(float(vr["pct_gait_cycle"])) != (2 * k) % 100:
            fail(f"{VAR_FILE}: row {k + 2}: pct {vr['pct_gait_cycle']} != {(2 * k) % 100}")
        sds, flags = [], []
        for j, (name, sign, scale) in enumerate(var_cols):
            mean_b = sign * float(vr[name + "_mean_" + ("rad" if j < 3 else "BW")]) * scale
            # The two transcriptions must agree on the means (PROVENANCE: max diff 0.000).
            if k < 50 and abs(mean_b - m[1 + j]) > 0.006 + 1e-9:
                fail(f"{VAR_FILE}: row {k + 2}, column {name}: mean {mean_b:.4f} disagrees with "
                     f"{MEANS_FILE} value {m[1 + j]} (tolerance 0.006)")
            var = float(vr[name + "_var_" + ("rad2" if j < 3 else "BW2")])
            sds.append(math.sqrt(var) * scale)
            flags.append(1 if is_floor(var) else 0)
        mr = merged[k]
        mflags = [int(c) for c in mr["sd_is_floor_flags_hip_knee_ankle_grfap_grfv"]]
        if mflags != flags:
            fail(f"{MERGED_FILE}: row {k + 2}: floor flags {mflags} != recomputed {flags}")
        for col, val in (("hip_flex_deg_sd", sds[0]), ("knee_flex_deg_sd", sds[1]),
                         ("ankle_dorsi_deg_sd", sds[2]), ("grf_ap_N_per_kg_sd", sds[3]),
                         ("grf_vert_N_per_kg_sd", sds[4])):
            if abs(float(mr[col]) - val) > 0.006:
                fail(f"{MERGED_FILE}: row {k + 2}, column {col}: {mr[col]} != recomputed {val:.4f}")
        table.append((m, sds, flags))
    return table


COLUMNS = [
    ("pct", "%", "percent of the stride; 0 = right heel strike, 100 = next right heel strike"),
    ("hip_flexion_deg", "deg", "hip flexion angle, flexion +"),
    ("hip_flexion_sd_deg", "deg", "SD of hip flexion angle"),
    ("hip_flexion_sd_is_floor", "1", "1 = the SD is the toolbox variance floor (0.05 rad), not Winter's SD"),
    ("knee_flexion_deg", "deg", "knee flexion angle, flexion +"),
    ("knee_flexion_sd_deg", "deg", "SD of knee flexion angle"),
    ("knee_flexion_sd_is_floor", "1", "1 = the SD is the toolbox variance floor (0.05 rad)"),
    ("ankle_dorsiflexion_deg", "deg", "ankle angle, dorsiflexion +"),
    ("ankle_dorsiflexion_sd_deg", "deg", "SD of ankle angle"),
    ("ankle_dorsiflexion_sd_is_floor", "1", "1 = the SD is the toolbox variance floor (0.05 rad)"),
    ("grf_x_N_per_kg", "N/kg", "horizontal GRF on the foot, +x of G = anterior"),
    ("grf_x_sd_N_per_kg", "N/kg", "SD of horizontal GRF"),
    ("grf_x_sd_is_floor", "1", "1 = the SD is the toolbox variance floor (0.05 BW = 0.4905 N/kg)"),
    ("grf_y_N_per_kg", "N/kg", "vertical GRF on the foot, +y of G = up"),
    ("grf_y_sd_N_per_kg", "N/kg", "SD of vertical GRF"),
    ("grf_y_sd_is_floor", "1", "1 = the SD is the toolbox variance floor (0.05 BW = 0.4905 N/kg)"),
    ("hip_flexion_moment_Nm_per_kg", "N*m/kg",
     "net internal hip moment, FLEXOR + (model convention) = minus Winter's extensor + value"),
    ("knee_flexion_moment_Nm_per_kg", "N*m/kg",
     "net internal knee moment, FLEXOR + (model convention) = minus Winter's extensor + value"),
    ("ankle_dorsiflexion_moment_Nm_per_kg", "N*m/kg",
     "net internal ankle moment, DORSIFLEXOR + (model convention) = minus Winter's plantarflexor + value"),
    ("ankle_moment_suspect", "1",
     "1 = value judged a transcription error (94 %: 0.087 vs neighbours 0.001 and 0.011); "
     "ExoGuard interpolates across it when it compares"),
]


def render_csv(table):
    buf = io.StringIO(newline="")
    w = csv.writer(buf, lineterminator="\n")
    w.writerow([c[0] for c in COLUMNS])
    for m, sds, flags in table:
        pct = m[0]
        suspect = 1 if abs(pct - 94.0) < 1e-9 else 0
        if suspect and abs(m[8] - 0.087) > 1e-9:
            fail(f"{MEANS_FILE}: the ankle moment at 94 % is {m[8]}, not the 0.087 this script flags; "
                 "review the flag")
        row = [fmt(pct, 0)]
        for j in range(3):
            row += [fmt(m[1 + j], 2), fmt(sds[j], 4), str(flags[j])]
        for j in range(2):  # horizontal, vertical GRF
            row += [fmt(m[4 + j], 2), fmt(sds[3 + j], 4), str(flags[3 + j])]
        row += [fmt(-m[6], 3), fmt(-m[7], 3), fmt(-m[8], 3), str(suspect)]
        w.writerow(row)
    return buf.getvalue()


def render_meta():
    meta = {
        "table": OUT_STEM + ".csv",
        "title": "Winter (1991) normal-cadence gait: sagittal joint angles with SD, joint moments, "
                 "ground reaction forces, 0-100 % of the stride",
        "citation": "Winter DA (1991) The Biomechanics and Motor Control of Human Gait: Normal, Elderly "
                    "and Pathological, 2nd ed. University of Waterloo Press, Waterloo, Ontario. "
                    "ISBN 0-88898-105-8. Normal cadence (natural cadence) ensemble.",
        "doi": None,
        "doi_note": "The book has no DOI.",
        "table_or_figure": "Winter (1991) normal (natural) cadence ensemble averages: angles (Ch. 3), "
                           "reaction forces (Ch. 4), joint moments (Ch. 5); as transcribed digitally "
                           "by the two sources below (Winter_normal.mat lineage).",
        "sources": [
            {"file": "reference_data/sources/winter1991/" + MEANS_FILE,
             "origin": "github.com/mechmotum/gait-closed-loop-id data/Winter_normal.csv "
                       "(commit 9e6434d0160842b98b8f3b0886f5fa4c7fdfcc0c)",
             "licence": "MIT (transcription); the numbers are Winter's, cite Winter 1991",
             "used_for": "all means: angles, GRF, moments"},
            {"file": "reference_data/sources/winter1991/" + VAR_FILE,
             "origin": "github.com/mad-lab-fau/BioMAC-Sim-Toolbox data/Walking/Winter_normal.mat "
                       "(commit ba7d90a5f012759ad221e3ccee34260626db807b), decoded to CSV",
             "licence": "Apache-2.0 (transcription); the numbers are Winter's, cite Winter 1991",
             "used_for": "SDs of angles and GRF (sqrt of the variances); means cross-checked"},
            {"file": "reference_data/sources/winter1991/" + MERGED_FILE,
             "used_for": "cross-check only (SDs and floor flags must agree)"},
        ],
        "generated_by": "reference_data/convert.py",
        "subject": {"stride_duration_s": 1.1396, "walking_speed_m_per_s": 1.325,
                    "cadence_steps_per_min": round(120.0 / 1.1396, 1), "leg": "right",
                    "toe_off_pct": "62-64 (vertical GRF 0.33 N/kg at 62 %, 0.06 at 64 %, 0 at 66 %)",
                    "mass_kg_of_BioMAC_copy": 56.7, "height_m_of_BioMAC_copy": 1.62},
        "sampling": "51 rows, 0 to 100 % in 2 % steps; row 100 % closes the cycle (its SD reuses 0 %). "
                    "ExoGuard interpolates linearly to 101 points (1 % steps) in code.",
        "frames": "Sagittal plane. GRF in G: x forward (walking direction), y up. Forces are those of the "
                  "ground on the foot.",
        "units": {c[0]: c[1] for c in COLUMNS},
        "columns": {c[0]: c[2] for c in COLUMNS},
        "sign_mapping": {
            "hip_flexion_deg": {"winter": "flexion +", "model_coordinate": "hip_flexion_r (and _l)",
                                "factor": 1,
                                "note": "Winter's hip angle is 2-D, thigh relative to the trunk line from "
                                        "his markers, not a 3-D pelvis frame: expect a constant offset of "
                                        "several degrees (3-D models typically read ~5-15 deg more flexion "
                                        "at heel strike). Compare shapes with the offset removed."},
            "knee_flexion_deg": {"winter": "flexion +", "model_coordinate": "knee_flexion_r", "factor": 1},
            "ankle_dorsiflexion_deg": {"winter": "dorsiflexion +",
                                       "model_coordinate": "ankle_dorsiflexion_r", "factor": 1,
                                       "note": "Winter's 0 is foot perpendicular to the shank, as the model's "
                                               "zero pose (feet flat, standing)."},
            "grf_x_N_per_kg": {"winter": "anterior +", "model": "+x of G", "factor": 1},
            "grf_y_N_per_kg": {"winter": "up +", "model": "+y of G", "factor": 1},
            "hip_flexion_moment_Nm_per_kg": {
                "winter": "internal moment, extensor +", "model_coordinate": "hip_flexion_r",
                "factor": -1,
                "note": "The model's generalized force is + in the + coordinate direction (flexion), so the "
                        "table stores -(Winter's value). Per kg of body mass."},
            "knee_flexion_moment_Nm_per_kg": {
                "winter": "internal moment, extensor +", "model_coordinate": "knee_flexion_r", "factor": -1},
            "ankle_dorsiflexion_moment_Nm_per_kg": {
                "winter": "internal moment, plantarflexor +", "model_coordinate": "ankle_dorsiflexion_r",
                "factor": -1},
        },
        "notes": [
            "Ankle moment at 94 %: Winter's transcribed value 0.087 N*m/kg (plantarflexor +) lies between "
            "0.001 (92 %) and 0.011 (96 %) in swing, where the foot's moment is near zero; it is almost "
            "certainly a transcription error. It is kept as transcribed (sign-flipped: -0.087) and flagged "
            "in ankle_moment_suspect; ExoGuard's loader replaces it by linear interpolation of its "
            "neighbours before comparing.",
            "SD columns flagged *_sd_is_floor = 1 are the BioMAC-Sim-Toolbox variance floor "
            "(variance 0.0025: SD 0.05 rad = 2.865 deg, or 0.05 BW = 0.4905 N/kg), not Winter's SD. "
            "All horizontal-GRF SDs but two are floors; the vertical-GRF SD is a floor in swing.",
            "No SDs of joint moments are available (not in either transcription).",
            "BW -> N/kg uses g = 9.81 m/s^2, as the transcriber did.",
            "Winter's data are one (right) leg; the left leg is the same curve shifted by 50 %.",
        ],
        "licence": "Numbers from a copyrighted book, used as a scientific reference with citation; the "
                   "transcriptions are MIT and Apache-2.0 licensed (see sources).",
    }
    return json.dumps(meta, indent=2, ensure_ascii=False, sort_keys=False) + "\n"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    repo = os.path.dirname(here)
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sources", default=os.path.join(repo, "reference_data", "sources"))
    ap.add_argument("--out", default=here)
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args()
    table = build(os.path.normpath(args.sources))
    outputs = {OUT_STEM + ".csv": render_csv(table), OUT_STEM + ".meta.json": render_meta()}
    status = 0
    for name, text in outputs.items():
        path = os.path.join(args.out, name)
        if args.check:
            try:
                with open(path, encoding="utf-8", newline="") as f:
                    same = f.read() == text
            except FileNotFoundError:
                same = False
            if not same:
                sys.stderr.write(f"convert.py: {path} differs from what the sources give\n")
                status = 1
        else:
            with open(path, "w", encoding="utf-8", newline="") as f:
                f.write(text)
            print("wrote", path)
    return status


if __name__ == "__main__":
    sys.exit(main())
