#!/usr/bin/env python3
"""A copy of a recovery device whose policy commands constant hip torques: a probe of what the
device's actuators can do at all, whatever a learned policy does with them.

    tools/constant_torque_device.py SRC_DEVICE_DIR DST_DIR TAU_0 TAU_1 [ON_PROBABILITY]

SRC_DEVICE_DIR is a device (exoguard train recovery --out, or trained/recovery-*); DST_DIR gets its
device.toml, predictor and train_config.toml, and a policy.exgp of the same layer sizes with every
weight 0 and the output bias (TAU_0, TAU_1) N m, in the order of HumanExoSystem::setExoTorques
(flexion_l, flexion_r; + is flexion). With ON_PROBABILITY the gate's on_probability is set to it and
off_probability to 0.4 times it. The gate, clamp and delays are the device's own, so
`exoguard stability --device DST_DIR` scores the constant torques behind the same gate.

Sagittal devices only (two actuators). Writes learning/exported_policy.h's format, version 1.
"""
import os
import re
import shutil
import struct
import sys

# learning/exported_policy.cpp's FNV-1a offset basis (not the published 14695981039346656037).
FNV_BASIS = 1469598103934665603
FNV_PRIME = 1099511628211


def fnv1a64(data: bytes) -> int:
    h = FNV_BASIS
    for c in data:
        h ^= c
        h = (h * FNV_PRIME) & 0xFFFFFFFFFFFFFFFF
    return h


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
    path = os.path.join(src, "policy.exgp")
    try:
        b = open(path, "rb").read()
    except OSError as e:
        sys.exit(f"constant_torque_device: {path}: {e}")
    if b[:8] != b"EXGPOLCY" or len(b) < 32:
        sys.exit(f"constant_torque_device: {path}: field 'magic': not an exported policy file")
    version, n, k, layers = struct.unpack_from("<4I", b, 8)
    if version != 1:
        sys.exit(f"constant_torque_device: {path}: field 'version': {version}, expected 1")
    if k != 2:
        sys.exit(f"constant_torque_device: {path}: field 'action_size': {k}, expected 2 (a sagittal device)")
    sizes = struct.unpack_from(f"<{layers + 1}I", b, 24)
    head_end = 24 + 4 * (layers + 1) + 8 * n + 4  # header, sizes, mean, invStd, clip
    count = sum(sizes[i] * sizes[i + 1] + sizes[i + 1] for i in range(layers))
    theta = [0.0] * count
    theta[-k:] = tau  # the output layer's bias comes last
    log_std = b[head_end + 4 * count: head_end + 4 * count + 4 * k]
    body = b[:head_end] + struct.pack(f"<{count}f", *theta) + log_std
    if len(body) + 8 != len(b):
        sys.exit(f"constant_torque_device: {path}: {len(b)} bytes, expected {len(body) + 8} for sizes {sizes}")
    tmp = dst + ".tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    for name in ("device.toml", "train_config.toml", "predictor"):
        p = os.path.join(src, name)
        if os.path.isdir(p):
            shutil.copytree(p, os.path.join(tmp, name))
        elif os.path.exists(p):
            shutil.copy(p, tmp)
    with open(os.path.join(tmp, "policy.exgp"), "wb") as f:
        f.write(body + struct.pack("<Q", fnv1a64(body)))
    if on is not None:
        toml = os.path.join(tmp, "device.toml")
        t = open(toml).read()
        t = re.sub(r"(?m)^on_probability = .*$", f"on_probability = {on!r}", t)
        t = re.sub(r"(?m)^off_probability = .*$", f"off_probability = {0.4 * on!r}", t)
        open(toml, "w").write(t)
    shutil.rmtree(dst, ignore_errors=True)
    os.rename(tmp, dst)
    print(f"{dst}: constant torques {tau} N m behind {src}'s gate" + (f" at on_probability {on}" if on else ""))


if __name__ == "__main__":
    main(sys.argv[1:])
