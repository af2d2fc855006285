#!/usr/bin/env python3
"""Writes the seed inputs of fuzz_api into corpus/api/ (run from anywhere).

fuzz_api reads its bytes with FuzzedDataProvider, which takes every integer from the END of
the data: each seed is written here in the order the target consumes it, then reversed.
Argument shapes per opcode follow the switch in fuzz_api.cpp.
"""
import os

F11 = "f" * 11
ARGS = {0: "ii", 1: "f", 2: "ffff", 3: "f", 4: "ff", 5: "fff", 6: "ffff", 7: "f", 8: "ffff",
        13: "fff", 14: "ffffff", 15: "ffffff", 16: "ffffff", 17: F11, 18: "fff", 19: "f",
        20: "fff", 21: "f", 22: "fff", 23: "f", 24: "fff", 25: "f", 26: "fff", 27: "f",
        28: "f", 29: "f", 30: "d", 31: "dd", 32: "f", 33: "fff", 34: "fff", 35: "ff",
        36: "f", 37: "f", 38: "f", 39: "f", 40: "ffff", 41: "f", 42: "fff", 47: "f" * 9,
        49: "ffff", 51: "ffff", 52: "ffffff", 53: "i", 54: "r", 55: "B", 56: "f", 57: "f",
        58: "ff", 59: "ffffff", 60: "B"}
NFLOATS = 30  # len(kFloats)
NINTS = 20    # len(kInts)


def small(v):  # f() selector 3: an integer-valued float in -10..300
    x = v + 10
    return [3, x >> 8, x & 255]


def table(i):  # f() selector 0: kFloats[i]
    return [0, i % NFLOATS]


def encode(calls, value):
    """calls: opcodes; value(op, k) -> the bytes of argument k of that call."""
    out = [0]  # no size() arguments: 400x300
    for op in calls:
        out.append(op)
        for k, kind in enumerate(ARGS.get(op, "")):
            if kind == "f":
                out += value(op, k)
            elif kind == "i":
                out += [1, (op + k) % NINTS]  # kInts[...]
            elif kind == "d":
                out += [1, 20]  # detail 15
            elif kind == "r":
                out += [op % 8]
            elif kind == "B":
                out += [0, 2]
    return bytes(reversed(out))


here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "api")
os.makedirs(here, exist_ok=True)
every = list(range(64))
seeds = {
    "every_call_small_values": encode(every, lambda op, k: small((op * 7 + k * 31) % 200)),
    "every_call_adversarial": encode(every, lambda op, k: table(op + k)),
    "lit_sphere": encode([11, 5, 24, 27, 34, 30, 28, 63], lambda op, k: small(100)),
    "nan_inf_lights": encode([11, 15, 16, 17, 18, 20, 28, 32], lambda op, k: table([12, 14, 15, 8, 0, 1][k % 6])),
    "transforms_and_frames": encode([43, 34, 40, 42, 28, 44, 44, 61, 47, 49, 52, 51, 32, 46, 48, 50, 45, 32],
                                    lambda op, k: small(k * 13 % 250)),
    "shading_models": encode([11, 54, 55, 56, 57, 58, 59, 60, 28, 33, 63], lambda op, k: small(k + 1)),
}
for name, data in seeds.items():
    with open(os.path.join(here, name), "wb") as f:
        f.write(data)
print("wrote", len(seeds), "seeds to", here)
