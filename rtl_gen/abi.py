"""What the C models, the driver and the generator share, defined once: the limits that size the C
models' arrays (and bound the specs the generator accepts) and the enums whose values the
generated configurations carry. `python3 -m rtl_gen all` writes them as kh_abi.h, which
hls/primitives, hls/kernels and hls/top include; the generator's families read the same names
here."""
from __future__ import annotations

from .hdl.c_abi import banner_comment

# name -> (value, why)
LIMITS = {
    "KH_CORDIC_MAX_ITERS": (64, "iterations of one CORDIC core: the C model's constant loop bound"),
    "KH_CORDIC_MAX_CSD": (32, "CSD digits of a CORDIC gain constant"),
    "KH_ROT_MAX_ITERS": (62, "iterations of the DH kernels' rotations (angle words fit 64 bits)"),
    "KH_ROT_MAX_CSD": (32, "CSD digits of the DH kernels' gain constant"),
    "KH_DH_MAX_JOINTS": (8, "joints of a DH kernel"),
    "KH_DH_MAX_OPS": (48, "operations of a DH kernel's program"),
    "KH_DH_MAX_RED": (4, "steps of 2 pi in a DH joint's angle reduction"),
    "KH_CFR_MAX_MICRO": (64, "micro-steps of a CFR-CORDIC rotation"),
    "KH_FP_E_MIN": (2, "exponent bits of a floating-point format, at least"),
    "KH_FP_E_MAX": (11, "and at most (binary64's)"),
    "KH_FP_M_MIN": (4, "fraction bits, at least"),
    "KH_FP_M_MAX": (52, "and at most (binary64's): products fit the C model's 128-bit words"),
    "KH_FP_DH_MAX_JOINTS": (8, "joints of a floating-point DH chain"),
    "KH_FP_DH_MAX_OPS": (32, "operations of its program: four per joint"),
    "KH_ITEM_MAX_FIELDS": (24, "fields (ports) of one input item or one result"),
    "KH_ITEM_MAX_WORDS": (32, "32-bit bus words of one input item or one result"),
}

# C enum name -> [(constant, value, comment)]
ENUMS = {
    "kh_cordic_mode": [("KH_CORDIC_CV", 0, "circular vectoring"), ("KH_CORDIC_CR", 1, "circular rotation"),
                       ("KH_CORDIC_HV", 2, "hyperbolic vectoring")],
    "kh_cordic_gain": [("KH_GAIN_NONE", 0, "the gain left in"), ("KH_GAIN_BINOMIAL", 1, "seed 000's binomial steps"),
                       ("KH_GAIN_CSD", 2, "one CSD constant"), ("KH_GAIN_MULT", 3, "one exact product")],
    "kh_dh_op_kind": [
        ("KH_DH_ROT_JOINT", 0, "rotation about `axis` by q[joint] + offset"),
        ("KH_DH_ROT_CONST", 1, "rotation about `axis` by a constant: `pre`, `sigma` bits"),
        ("KH_DH_ROT_QUARTER", 2, "`pre` quarter turns about `axis` (exact)"),
        ("KH_DH_ADD_CONST", 3, "p[axis] += value"),
        ("KH_DH_ADD_JOINT", 4, "p[axis] += q[joint] << len_shift + offset (prismatic)")],
    "kh_fp_dh_op_kind": [
        ("KH_FP_DH_ROT_JOINT", 0, "turn about `axis` by q[joint] (+ c when k = 1)"),
        ("KH_FP_DH_ROT_CONST", 1, "turn about `axis` by a constant: cosine c, sine s"),
        ("KH_FP_DH_ROT_QUARTER", 2, "k quarter turns about `axis` (exact)"),
        ("KH_FP_DH_ADD_CONST", 3, "p += c * column `axis`"),
        ("KH_FP_DH_ADD_JOINT", 4, "p += (q[joint] (+ c when k = 1)) * column `axis` (prismatic)")],
}


def limit(name: str) -> int:
    return LIMITS[name][0]


def value(enum: str, const: str) -> int:
    """The value of one enum constant."""
    return next(v for c, v, _ in ENUMS[enum] if c == const)


def header(banner: str) -> str:
    L = banner_comment(banner)
    L += ["#ifndef KH_ABI_H", "#define KH_ABI_H", ""]
    for name, (v, why) in LIMITS.items():
        L.append(f"#define {name} {v} /* {why} */")
    for enum, items in ENUMS.items():
        L += ["", f"enum {enum} {{"]
        for i, (c, v, why) in enumerate(items):
            L.append(f"    {c} = {v}{',' if i + 1 < len(items) else ''} /* {why} */")
        L.append("};")
    L += ["", "#endif /* KH_ABI_H */", ""]
    return "\n".join(L)
