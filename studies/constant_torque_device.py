#!/usr/bin/env python3
"""A copy of a recovery device whose policy commands constant hip torques: a probe of what the
device's actuators can do at all, whatever a learned policy does with them.

    studies/constant_torque_device.py SRC_DEVICE_DIR DST_DIR TAU_0 TAU_1 [ON_PROBABILITY]

SRC_DEVICE_DIR is a device (exoguard train recovery --out, or trained/recovery-*); DST_DIR gets its
device.toml, predictor and train_config.toml, and a policy.exgp of the same layer sizes with every
weight 0 and the output bias (TAU_0, TAU_1) N m, in the order of HumanExoSystem::setExoTorques
(flexion_l, flexion_r; + is flexion). With ON_PROBABILITY the gate's on_probability is set to it and
off_probability to 0.4 times it. The gate, clamp and delays are the device's own, so
`exoguard stability --device DST_DIR` scores the constant torques behind the same gate.

Sagittal devices only (two actuators). Writes rl/exported_policy.h's format in the version of the policy it starts from.
"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from device_policy_file import read_policy, write_device_copy  # noqa: E402


def main(argv):
    if len(argv) not in (4, 5):
        sys.exit(__doc__)
    src, dst = argv[0], argv[1]
    try:
        tau = [float(argv[2]), float(argv[3])]
        on = float(argv[4]) if len(argv) == 5 else None
    except ValueError as e:
        sys.exit(f"constant_torque_device: {e}: TAU_0, TAU_1 and ON_PROBABILITY must be numbers")
    if on is not None and not 0 < on < 1:
        sys.exit(f"constant_torque_device: ON_PROBABILITY = {on}: expected in (0, 1)")
    policy = read_policy(src, "constant_torque_device")
    if policy.action_size != 2:
        sys.exit(f"constant_torque_device: {src}/policy.exgp: field 'action_size': {policy.action_size}, "
                 "expected 2 (a sagittal device)")
    policy.theta = [0.0] * len(policy.theta)
    policy.theta[-2:] = tau  # the output layer's bias comes last

    def set_gate(tmp):
        toml = os.path.join(tmp, "device.toml")
        t = open(toml).read()
        t = re.sub(r"(?m)^on_probability = .*$", f"on_probability = {on!r}", t)
        t = re.sub(r"(?m)^off_probability = .*$", f"off_probability = {0.4 * on!r}", t)
        open(toml, "w").write(t)

    write_device_copy(src, dst, policy, set_gate if on is not None else None)
    print(f"{dst}: constant torques {tau} N m behind {src}'s gate" + (f" at on_probability {on}" if on else ""))


if __name__ == "__main__":
    main(sys.argv[1:])
