#!/usr/bin/env python3
"""cli_tune_model_config_roundtrip: the model that `exoguard model --model-config DIR/model_tuned.toml
--json` builds carries exactly the values `exoguard tune` reports as best in DIR/tune_result.json.
  check_model_tuned.py TUNE_RESULT_JSON MODEL_JSON
Exit 0 when every model.* parameter and every human.body.<b>.com_m.<axis> / mass_kg matches, else 1."""
import json
import sys

result = json.load(open(sys.argv[1]))
model = json.load(open(sys.argv[2]))
bodies = {b["name"]: b for b in model["bodies"]}
bad = []
for p in result["parameters"]:
    path, best = p["path"], p["best"]
    parts = path.split(".")
    if parts[0] == "model":
        got = model["parameters"][".".join(parts[1:])]
    elif parts[:2] == ["human", "body"] and parts[3] == "com_m":
        got = bodies[parts[2]]["com_m"]["xyz".index(parts[4])]
    elif parts[:2] == ["human", "body"] and parts[3] == "mass_kg":
        got = bodies[parts[2]]["mass_kg"]
    else:
        bad.append(f"{path}: this check does not read it")
        continue
    if got != best:
        bad.append(f"{path}: tune's best {best!r}, the model built from model_tuned.toml {got!r}")
    if got == p["start"]:
        bad.append(f"{path}: still at its start {got!r}, so the check proves nothing")
for b in bad:
    print(b, file=sys.stderr)
sys.exit(1 if bad else 0)
