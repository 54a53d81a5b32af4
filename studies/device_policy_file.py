"""Reading and writing a recovery device's policy.exgp (learning/exported_policy.h's format,
version 1) and copying a device directory around a new policy: shared by the probe tools
constant_torque_device.py and scaled_torque_device.py, which import it from this folder.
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


class Policy:
    """An exported policy split into its header (through the normalizer's clip), its network
    parameters theta (float32, layer by layer, each layer's weights then bias) and its log-std."""

    def __init__(self, head: bytes, action_size: int, sizes, theta, log_std: bytes):
        self.head, self.action_size, self.sizes = head, action_size, sizes
        self.theta, self.log_std = theta, log_std

    def to_bytes(self) -> bytes:
        body = self.head + struct.pack(f"<{len(self.theta)}f", *self.theta) + self.log_std
        return body + struct.pack("<Q", fnv1a64(body))


def read_policy(device_dir: str, tool: str) -> Policy:
    """DEVICE_DIR/policy.exgp; exits naming the file and field on a bad one."""
    path = os.path.join(device_dir, "policy.exgp")
    try:
        b = open(path, "rb").read()
    except OSError as e:
        sys.exit(f"{tool}: {path}: {e}")
    if b[:8] != b"EXGPOLCY" or len(b) < 32:
        sys.exit(f"{tool}: {path}: field 'magic': not an exported policy file")
    (version,) = struct.unpack_from("<I", b, 8)
    if version not in (1, 2):
        sys.exit(f"{tool}: {path}: field 'version': {version}, expected 1 or 2")
    at = 12 if version == 1 else 20  # version 2 holds the training iteration (i64) after the version
    n, k, layers = struct.unpack_from("<3I", b, at)
    sizes = struct.unpack_from(f"<{layers + 1}I", b, at + 12)
    head_end = at + 12 + 4 * (layers + 1) + 8 * n + 4  # header, sizes, mean, invStd, clip
    count = sum(sizes[i] * sizes[i + 1] + sizes[i + 1] for i in range(layers))
    if head_end + 4 * count + 4 * k + 8 != len(b):
        sys.exit(f"{tool}: {path}: {len(b)} bytes, expected {head_end + 4 * count + 4 * k + 8} for sizes {sizes}")
    if fnv1a64(b[:-8]) != struct.unpack_from("<Q", b, len(b) - 8)[0]:
        sys.exit(f"{tool}: {path}: field 'checksum': does not match the contents")
    theta = list(struct.unpack_from(f"<{count}f", b, head_end))
    log_std = b[head_end + 4 * count: head_end + 4 * count + 4 * k]
    return Policy(b[:head_end], k, sizes, theta, log_std)


def write_device_copy(src: str, dst: str, policy: Policy, edit=None) -> None:
    """DST gets SRC's device.toml, train_config.toml and predictor/ and POLICY as its policy.exgp,
    written to DST.tmp and renamed, so nothing half-written is left. EDIT, if given, is called with
    the temporary directory before the rename (e.g. to change device.toml)."""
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
        f.write(policy.to_bytes())
    if edit is not None:
        edit(tmp)
    shutil.rmtree(dst, ignore_errors=True)
    os.rename(tmp, dst)
