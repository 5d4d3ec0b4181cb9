#!/usr/bin/env python3
"""Seeds for fuzz_mat_file made from real PyShoe VICON trials, written to a folder outside the
repository (the trials are not the project's to commit):

    /usr/bin/python3 experiments/fuzz/mat_seeds.py ../shared/datasets/pyshoe-vicon /tmp/mat-seeds

Each trial is shortened to its first 400 samples (every per-sample variable sliced, the others
kept) so one run of every algorithm stays fast, and written as MAT v5 plain and compressed
(MathWorks' "MAT-File Format", the layout datasets/formats/mat_layout.hpp checks). From
each file: truncations (60 %, inside the last variables, 8 bytes short, inside a tag), the
header of `imu` claiming one more row, and single-byte flips at random offsets.
"""
import os
import random
import struct
import sys
import zlib

SAMPLES = 400
TRIALS = 3
FLIPS = 12
TYPE_BYTES = {1: 1, 2: 1, 3: 2, 4: 2, 5: 4, 6: 4, 7: 4, 9: 8, 12: 8, 13: 8, 16: 1, 17: 2, 18: 4}


def sub(data, at):
    """(type, payload, next offset) of the sub-element at `at` ("Data Element Format")."""
    tag = struct.unpack_from("<I", data, at)[0]
    if tag >> 16:
        return tag & 0xFFFF, data[at + 4:at + 4 + (tag >> 16)], at + 8
    n = struct.unpack_from("<I", data, at + 4)[0]
    return tag, data[at + 8:at + 8 + n], at + 8 + (n + 7) // 8 * 8


def element(typ, payload):
    pad = b"\0" * ((8 - len(payload) % 8) % 8)
    return struct.pack("<II", typ, len(payload)) + payload + pad


def variables(data):
    """The uncompressed numeric/char variables of a MAT v5 file: (flags, dims, name, type, data)."""
    at = 128
    while at + 8 <= len(data):
        typ, n = struct.unpack_from("<II", data, at)
        if typ == 14:
            _, flags, p = sub(data, at + 8)
            _, dims, p = sub(data, p)
            _, name, p = sub(data, p)
            dtype, real, _ = sub(data, p)
            yield flags, list(struct.unpack("<%di" % (len(dims) // 4), dims)), name, dtype, real
        at += 8 + n


def shortened(path, compressed):
    """The trial with every per-sample variable cut to its first SAMPLES samples, as MAT v5 bytes."""
    data = open(path, "rb").read()
    rows = next(d[0] for _, d, name, _, _ in variables(data) if name == b"imu")
    out = bytearray(data[:128])
    for flags, dims, name, dtype, real in variables(data):
        size = TYPE_BYTES[dtype]
        if dims[0] == rows:  # column-major: keep the first SAMPLES of each column
            cols = [real[c * rows * size:(c * rows + SAMPLES) * size] for c in range(dims[1])]
            dims, real = [SAMPLES, dims[1]], b"".join(cols)
        elif dims == [1, rows]:
            dims, real = [1, SAMPLES], real[:SAMPLES * size]
        body = (element(6, flags) + element(5, struct.pack("<%di" % len(dims), *dims)) + element(1, name) +
                element(dtype, real))
        matrix = struct.pack("<II", 14, len(body)) + body
        out += struct.pack("<II", 15, len(z := zlib.compress(matrix))) + z if compressed else matrix
    return bytes(out)


def imu_rows_offset(data):
    """Byte offset of the row count of the uncompressed variable `imu` (miMATRIX layout)."""
    at = 128
    while at + 8 <= len(data):
        typ, nbytes = struct.unpack_from("<II", data, at)
        if typ == 14:
            name_tag = at + 8 + 16 + 16  # flags (8 + 8), dimensions (8 + 8 for 2-D)
            small = struct.unpack_from("<I", data, name_tag)[0]
            name = data[name_tag + 4:name_tag + 4 + (small >> 16)] if small >> 16 else \
                data[name_tag + 8:name_tag + 8 + struct.unpack_from("<I", data, name_tag + 4)[0]]
            if name == b"imu":
                return at + 32
        at += 8 + nbytes
    return None


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    src, dst = sys.argv[1], sys.argv[2]
    os.makedirs(dst, exist_ok=True)
    rng = random.Random(1)
    trials = sorted(f for f in os.listdir(src) if f.endswith(".mat"))[:TRIALS]
    written = 0
    for t in trials:
        for compressed in (False, True):
            stem = os.path.join(dst, t[:-4] + ("-z" if compressed else ""))
            data = shortened(os.path.join(src, t), compressed)
            with open(stem + ".mat", "wb") as f:
                f.write(data)
            variants = {
                "cut60": data[: len(data) * 6 // 10],
                "cut90": data[: len(data) * 9 // 10],
                "short8": data[:-8],
                "tag": data[:132],
            }
            rows = imu_rows_offset(data)
            if rows is not None:
                b = bytearray(data)
                struct.pack_into("<i", b, rows, struct.unpack_from("<i", b, rows)[0] + 1)
                variants["rows+1"] = bytes(b)
            for i in range(FLIPS):
                b = bytearray(data)
                at = rng.randrange(128, len(b))
                b[at] ^= 1 << rng.randrange(8)
                variants["flip%02d" % i] = bytes(b)
            for name, v in variants.items():
                with open(stem + "-" + name + ".mat", "wb") as f:
                    f.write(v)
            written += 1 + len(variants)
    print("%d seeds from %d trials in %s" % (written, len(trials), dst))


if __name__ == "__main__":
    main()
