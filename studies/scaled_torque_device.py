#!/usr/bin/env python3
"""A copy of a recovery device whose policy's mean torques are scaled: a probe of whether a
device's effect comes from the size of its torques or from their pattern.

    studies/scaled_torque_device.py SRC_DEVICE_DIR DST_DIR SCALE

DST_DIR gets SRC's device.toml, predictor and train_config.toml, and a policy.exgp whose output
layer (weights and bias) is multiplied by SCALE (in (0, 1]), so the mean action, the torques the
device commands before the ±torque_limit clamp, is SCALE times SRC's; the log-std is kept. The
gate, clamp and delays are the device's own, so `exoguard stability --device DST_DIR` scores the
scaled policy behind the same gate. Writes rl/exported_policy.h's format in the version of the policy it starts from.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from device_policy_file import read_policy, write_device_copy  # noqa: E402


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    src, dst = argv[0], argv[1]
    try:
        scale = float(argv[2])
    except ValueError as e:
        sys.exit(f"scaled_torque_device: SCALE: {e}")
    if not 0 < scale <= 1:
        sys.exit(f"scaled_torque_device: SCALE = {scale}: expected in (0, 1]")
    policy = read_policy(src, "scaled_torque_device")
    last = policy.sizes[-2] * policy.sizes[-1] + policy.sizes[-1]  # the output layer's weights and bias come last
    policy.theta[-last:] = [scale * x for x in policy.theta[-last:]]
    write_device_copy(src, dst, policy)
    print(f"{dst}: {src}'s policy with its mean torques scaled by {scale}")


if __name__ == "__main__":
    main(sys.argv[1:])
