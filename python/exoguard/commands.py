"""The command line's studies from Python: `validate(...)` and `stability(...)` run the `exoguard`
program built beside this module (or the one named by the EXOGUARD_CLI environment variable) and
return what it writes as JSON, so the numbers are the command line's, bit for bit. The simulations
themselves are the C++ ones; these calls only spare a user the subprocess and the file handling.

    import exoguard
    r = exoguard.stability(policy="trained/walk", directions=8, resolution=100)
    r["area_N2"], r["max_survived_N_by_direction"]
    v = exoguard.validate(suites=["gait_cycle"], policy="trained/walk", out="report")
    v["exit_status"], [c for c in v["checks"] if not c["pass"]]

Bad input raises exoguard.InputError (a ValueError) with the command line's message (exit 2).
"""
import json
import os
import subprocess
import tempfile

from ._exoguard import InputError
from . import _paths


def _cli():
    return os.environ.get("EXOGUARD_CLI") or _paths.CLI


def _flags(options):
    """{"stability_directions": 8, "no_figures": True} -> ["--stability-directions", "8", "--no-figures"]."""
    out = []
    for key, value in options.items():
        if value is None or value is False:
            continue
        flag = "--" + key.replace("_", "-")
        if value is True:
            out.append(flag)
        elif isinstance(value, (list, tuple)):
            for v in value:
                out += [flag, str(v)]
        else:
            out += [flag, str(value)]
    return out


def _run(args):
    r = subprocess.run([_cli(), *args], capture_output=True, text=True)
    if r.returncode == 2:
        lines = [l for l in r.stderr.splitlines() if "error" in l] or r.stderr.splitlines() or ["exit status 2"]
        raise InputError(lines[-1].split("error: ", 1)[-1])
    return r


def stability(policy=None, device=None, **options):
    """`exoguard stability --json` as a dict: the region's area_N2, max_survived_N_by_direction, cost and
    timing. options are the command's flags with underscores (directions=72, resolution=10,
    max=5000, ladder_step=250, settle=4, onsets=1, repeats=1, jitter=0.02, threads=..., phase=30,
    phase_of="left-swing", human_profile=...)."""
    args = ["stability", "--json"]
    if policy is not None:
        args += ["--policy", str(policy)]
    if device is not None:
        args += ["--device", str(device)]
    r = _run(args + _flags(options))
    if r.returncode != 0:
        raise RuntimeError(f"exoguard stability exited {r.returncode}: {r.stderr.strip()}")
    return json.loads(r.stdout)


def validate(out=None, policy=None, suites=(), **options):
    """`exoguard validate` into `out` (a temporary folder when None, removed afterwards), returning its
    metrics.json as a dict with "exit_status" added (0: every check passed, 1: some failed) and
    "report" (the index.html path, or None for a temporary folder). suites: names of --suite (all
    when empty). options are the command's flags with underscores (trials=8, no_figures=True,
    stability_directions=8, stability_onsets=2, human_profile="young", ...). With trials > 1 the
    dict also has "trials_summary" (trials_summary.json)."""
    def run(folder):
        args = ["validate", "--quiet", "--out", str(folder)]
        if policy is not None:
            args += ["--policy", str(policy)]
        for s in suites:
            args += ["--suite", str(s)]
        r = _run(args + _flags(options))
        if r.returncode not in (0, 1):
            raise RuntimeError(f"exoguard validate exited {r.returncode}: {r.stderr.strip()}")
        with open(os.path.join(folder, "metrics.json")) as f:
            result = json.load(f)
        summary = os.path.join(folder, "trials_summary.json")
        if os.path.exists(summary):
            with open(summary) as f:
                result["trials_summary"] = json.load(f)
        result["exit_status"] = r.returncode
        return result

    if out is not None:
        result = run(out)
        result["report"] = os.path.join(str(out), "index.html")
        return result
    with tempfile.TemporaryDirectory(prefix="exoguard_validate_") as tmp:
        result = run(os.path.join(tmp, "report"))
        result["report"] = None
        return result
