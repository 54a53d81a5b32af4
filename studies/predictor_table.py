#!/usr/bin/env python3
"""Markdown table of the shipped fall predictors' scores, from their evaluate.json and metadata.json
(written by `exoguard predictor ship`): python3 studies/predictor_table.py [trained]"""
import json
import os
import sys

root = sys.argv[1] if len(sys.argv) > 1 else "trained"
rows = []
for s in ("imu+encoder", "imu", "encoder"):
    d = os.path.join(root, f"predictor-{s}")
    if not os.path.exists(os.path.join(d, "evaluate.json")):
        continue
    e = json.load(open(os.path.join(d, "evaluate.json")))
    m = json.load(open(os.path.join(d, "metadata.json")))
    p10 = {r["persistence_ms"]: r for r in e.get("by_alarm_persistence", [])}.get(10.0, {})

    def f(v, fmt="{:.3f}"):
        return "-" if v is None else fmt.format(v)

    rows.append(
        f"| `{s}` | {m['train_samples']} ({m['train_falls']} fell) | {f(m['C'], '{:g}')} / {f(m['gamma'], '{:g}')} | "
        f"{m['support_vectors']} | {f(e['cv_accuracy'])} | {f(e['majority_class_accuracy'])} | "
        f"{f(e['precision'])} | {f(e['recall'])} | {f(e['balanced_accuracy'])} | {f(e['roc_auc'])} | "
        f"{f(e['heldout_accuracy'])} | {f(e['false_alarms_per_minute'], '{:.1f}')} / "
        f"{f(p10.get('false_alarms_per_minute'), '{:.1f}')} | {e['falls_warned']}/{e['pushed_falls']} | "
        f"{f(e['median_lead_time_ms'], '{:.0f}')} / {f(p10.get('median_lead_time_ms'), '{:.0f}')} |")
print("| sensors | trained on | C / gamma | SVs | CV accuracy | majority class | precision | recall | "
      "balanced accuracy | ROC AUC | held-out accuracy | false alarms/min (bare / 10 ms) | falls warned | "
      "median lead ms (bare / 10 ms) |")
print("|---" * 14 + "|")
print("\n".join(rows))
