"""The spine goldens: outputs of the one control step that must not change by accident.

Each case runs an `exoguard` command and keeps the deterministic part of what it prints or writes:
JSON with its wall-clock fields removed, or the first rows of a CSV with its wall-clock columns
removed. `tools/write_spine_goldens.py` writes them with a binary and records the commit that
built it; `tests/regression/check_spine_goldens.py` runs the same cases and compares bit for bit
(numbers as the text the program printed).
"""

import csv
import io
import json
import os
import re
import subprocess
import tempfile

# Keys and columns that measure the machine, not the simulation.
VOLATILE = re.compile(r"wall|elapsed|steps_per_s|per_second|throughput|commit|hostname|date|"
                      r"seconds_per|started|finished|_host|binary|^rollout_time_s$|^update_time_s$|^threads$",
                      re.IGNORECASE)
# Where the repository is differs between checkouts: a path into it is kept from the folder on.
CHECKOUT = re.compile(r"/[^\s:\"',]*?/(?=(?:trained|tests|reference_data|model|learning)/)")

# name, arguments (the policy and data paths are relative to the repository), what to keep.
CASES = [
    {"name": "simulate_60s",
     "args": ["simulate", "--duration", "60", "--json"],
     "keep": "stdout_json"},
    {"name": "evaluate_walk_200",
     "args": ["evaluate", "walk", "--policy", "trained/walk", "--pushes", "200", "--seed", "1", "--json"],
     "keep": "stdout_json"},
    {"name": "stability_8x50",
     "args": ["stability", "--directions", "8", "--resolution", "50", "--json"],
     "keep": "stdout_json"},
    {"name": "dataset_falls_1000",
     "args": ["dataset", "falls", "--samples", "1000", "--seed", "1", "--out", "{out}/falls.csv"],
     "keep": "csv:falls.csv", "rows": 1000},
    {"name": "train_walk_tiny",
     # The goldens predate the human profiles and ran on the paper's ideal servos; a new training
     # run's person is `young`, so this case names the profile (a trained walker's config without
     # one is read as paper, so the other cases need nothing).
     "args": ["train", "walk", "--config", "tests/cli/data/walk_tiny.toml", "--out", "{out}/run",
              "--human-profile", "paper"],
     "keep": "csv:run/log.csv"},
    {"name": "train_recovery_tiny",
     "args": ["train", "recovery", "--sensors", "imu+encoder", "--actuation", "sagittal",
              "--walk", "tests/data/interim_walker", "--config", "tests/cli/data/recovery_tiny.toml",
              "--out", "{out}/run"],
     "keep": "csv:run/log.csv"},
]


def strip_volatile(value):
    if isinstance(value, dict):
        return {k: strip_volatile(v) for k, v in value.items() if not VOLATILE.search(k)}
    if isinstance(value, list):
        return [strip_volatile(v) for v in value]
    if isinstance(value, str):
        return CHECKOUT.sub("<repo>/", value)
    return value


def csv_rows(text, rows=None):
    """The CSV's header and rows without comment lines and volatile columns, a line of text each."""
    lines = [ln for ln in text.splitlines() if ln and not ln.startswith("#")]
    table = list(csv.reader(io.StringIO("\n".join(lines))))
    if not table:
        return []
    keep = [i for i, name in enumerate(table[0]) if not VOLATILE.search(name)]
    body = table[1:] if rows is None else table[1:rows + 1]
    return [",".join(r[i] for i in keep if i < len(r)) for r in [table[0]] + body]


def run_case(exe, repo, case):
    """Runs one case from the repository's root; returns what the golden keeps (JSON-able)."""
    with tempfile.TemporaryDirectory() as out:
        args = [a.replace("{out}", out) for a in case["args"]]
        env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
        proc = subprocess.run([exe] + args, cwd=repo, env=env, capture_output=True, text=True)
        if proc.returncode != 0:
            raise RuntimeError("{}: exit {}\n{}".format(" ".join(case["args"]), proc.returncode,
                                                        proc.stderr[-2000:]))
        kind = case["keep"]
        if kind == "stdout_json":
            # Parsed with floats kept as their printed text, so that equal means bit-identical.
            return strip_volatile(json.loads(proc.stdout, parse_float=str))
        if kind.startswith("csv:"):
            with open(os.path.join(out, kind[4:])) as f:
                return csv_rows(f.read(), case.get("rows"))
        raise ValueError("unknown keep kind " + kind)


def differences(golden, now, path="", limit=20):
    """Where two kept outputs differ: a list of 'path: golden -> now' lines (at most `limit`)."""
    out = []

    def walk(a, b, p):
        if len(out) >= limit:
            return
        if isinstance(a, dict) and isinstance(b, dict):
            for k in a:
                if k not in b:
                    out.append("{}/{}: missing now".format(p, k))
                else:
                    walk(a[k], b[k], "{}/{}".format(p, k))
            # A field the golden lacks is new output, not a change of the simulation.
        elif isinstance(a, list) and isinstance(b, list):
            if len(a) != len(b):
                out.append("{}: {} items -> {}".format(p, len(a), len(b)))
            for i, (x, y) in enumerate(zip(a, b)):
                walk(x, y, "{}[{}]".format(p, i))
        elif a != b:
            out.append("{}: {} -> {}".format(p, repr(a)[:300], repr(b)[:300]))

    walk(golden, now, path)
    return out


def new_fields(golden, now, path=""):
    """Fields printed now that the golden does not have (reported as notes)."""
    out = []
    if isinstance(golden, dict) and isinstance(now, dict):
        for k in now:
            if k not in golden:
                out.append("{}/{}".format(path, k))
            else:
                out += new_fields(golden[k], now[k], "{}/{}".format(path, k))
    elif isinstance(golden, list) and isinstance(now, list):
        for i, (x, y) in enumerate(zip(golden, now)):
            out += new_fields(x, y, "{}[{}]".format(path, i))
    return out
