"""compare_metrics.py A B: two validate reports' metrics.json give the same numbers, every metric
but the wall times (which no two runs share). Exit 1 naming the first metric that differs."""
import json
import sys


def metrics(path):
    return {m["name"]: m["value"] for m in json.load(open(path))["metrics"] if not m["name"].endswith("wall_time")}


a, b = metrics(sys.argv[1]), metrics(sys.argv[2])
if set(a) != set(b):
    sys.exit(f"metrics differ in name: {sorted(set(a) ^ set(b))}")
for name in a:
    if a[name] != b[name]:
        sys.exit(f"{name}: {a[name]} against {b[name]}")
print(f"{len(a)} metrics equal")
