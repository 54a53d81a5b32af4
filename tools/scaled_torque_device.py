#!/usr/bin/env python3
"""A copy of a recovery device whose policy's mean torques are scaled: a probe of whether a
device's effect comes from the size of its torques or from their pattern.

    tools/scaled_torque_device.py SRC_DEVICE_DIR DST_DIR SCALE

DST_DIR gets SRC's device.toml, predictor and train_config.toml, and a policy.exgp whose output
layer (weights and bias) is multiplied by SCALE (in (0, 1]), so the mean action, the torques the
device commands before the ±torque_limit clamp, is SCALE times SRC's; the log-std is kept. The
gate, clamp and delays are the device's own, so `exoguard stability --device DST_DIR` scores the
scaled policy behind the same gate. Writes learning/exported_policy.h's format, version 1.
"""
import os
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
    if len(argv) != 3:
        sys.exit(__doc__)
    src, dst = argv[0], argv[1]
    try:
        scale = float(argv[2])
    except ValueError as e:
        sys.exit(f"scaled_torque_device: SCALE: {e}")
    if not 0 < scale <= 1:
        sys.exit(f"scaled_torque_device: SCALE = {scale}: expected in (0, 1]")
    path = os.path.join(src, "policy.exgp")
    try:
        b = open(path, "rb").read()
    except OSError as e:
        sys.exit(f"scaled_torque_device: {path}: {e}")
    if b[:8] != b"EXGPOLCY" or len(b) < 32:
        sys.exit(f"scaled_torque_device: {path}: field 'magic': not an exported policy file")
    version, n, k, layers = struct.unpack_from("<4I", b, 8)
    if version != 1:
        sys.exit(f"scaled_torque_device: {path}: field 'version': {version}, expected 1")
    sizes = struct.unpack_from(f"<{layers + 1}I", b, 24)
    head_end = 24 + 4 * (layers + 1) + 8 * n + 4  # header, sizes, mean, invStd, clip
    count = sum(sizes[i] * sizes[i + 1] + sizes[i + 1] for i in range(layers))
    if head_end + 4 * count + 4 * k + 8 != len(b):
        sys.exit(f"scaled_torque_device: {path}: {len(b)} bytes, expected {head_end + 4 * count + 4 * k + 8} for sizes {sizes}")
    if fnv1a64(b[:-8]) != struct.unpack_from("<Q", b, len(b) - 8)[0]:
        sys.exit(f"scaled_torque_device: {path}: field 'checksum': does not match the contents")
    theta = list(struct.unpack_from(f"<{count}f", b, head_end))
    last = sizes[-2] * sizes[-1] + sizes[-1]  # the output layer's weights and bias come last
    theta[-last:] = [scale * x for x in theta[-last:]]
    log_std = b[head_end + 4 * count: head_end + 4 * count + 4 * k]
    body = b[:head_end] + struct.pack(f"<{count}f", *theta) + log_std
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
    shutil.rmtree(dst, ignore_errors=True)
    os.rename(tmp, dst)
    print(f"{dst}: {src}'s policy with its mean torques scaled by {scale}")


if __name__ == "__main__":
    main(sys.argv[1:])
