#!/usr/bin/env python3
"""Random robot files for the DH kernel tests, and their kernels through rtl_gen.

    gen_random_robots.py --count N --seed S --arith specs/dh/d32.json --out DIR

Writes DIR/rand_<k>.yaml (half of them as JSON, which is YAML too) and runs
`python3 -m rtl_gen dh` on all of them (the spec without its dataflow-graph IIs), so
DIR/rand_<k>_<spec>/kh_dh_rand_<k>_<spec>.json holds each configuration. The robots cover what the built-in ones do not: arbitrary twists (not only
multiples of 90 degrees), offsets, prismatic joints with constant joint angles, modified DH,
degree files, base and tool transforms, 1 to 8 joints, revolute ranges beyond +-pi.
"""
import argparse
import json
import math
import os
import random
import subprocess
import sys


def rot(axis, a):
    c, s = math.cos(a), math.sin(a)
    if axis == 0:
        return [[1, 0, 0], [0, c, -s], [0, s, c]]
    if axis == 1:
        return [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def mul(p, q):
    return [[sum(p[i][k] * q[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def transform(rng, scale):
    r = mul(mul(rot(2, rng.uniform(-math.pi, math.pi)), rot(1, rng.uniform(0, math.pi))),
            rot(2, rng.uniform(-math.pi, math.pi)))
    t = [rng.uniform(-scale, scale) for _ in range(3)]
    return [r[0] + [t[0]], r[1] + [t[1]], r[2] + [t[2]], [0, 0, 0, 1]]


def robot(rng, k):
    deg = rng.random() < 0.4
    ang = (lambda v: math.degrees(v)) if deg else (lambda v: v)
    scale = rng.choice([0.1, 1.0, 1.0, 100.0, 1000.0])
    n = rng.randint(1, 8)
    links = []
    for _ in range(n):
        if rng.random() < 0.5:
            alpha = rng.choice([0, math.pi / 2, -math.pi / 2, math.pi])
        else:
            alpha = rng.uniform(-math.pi, math.pi)
        l = {"a": rng.uniform(-scale, scale) if rng.random() < 0.7 else 0, "alpha": ang(alpha)}
        if rng.random() < 0.2:
            lo = rng.uniform(-scale, scale)
            l.update(joint="prismatic", theta=ang(rng.uniform(-math.pi, math.pi)),
                     offset=rng.uniform(-scale, scale) if rng.random() < 0.5 else 0,
                     limits=[lo, lo + rng.uniform(0, scale)])
        else:
            span = rng.choice([math.pi, math.pi, 2 * math.pi, 3 * math.pi])
            lo = rng.uniform(-span, span)
            l.update(joint="revolute", d=rng.uniform(-scale, scale) if rng.random() < 0.6 else 0,
                     offset=ang(rng.uniform(-math.pi, math.pi)) if rng.random() < 0.5 else 0,
                     limits=[ang(lo), ang(rng.uniform(lo, span))])
        links.append(l)
    doc = {"name": f"rand_{k}", "convention": rng.choice(["standard", "modified"]),
           "angle_unit": "deg" if deg else "rad", "length_unit": "u", "links": links}
    if rng.random() < 0.4:
        doc["base"] = transform(rng, scale)
    if rng.random() < 0.5:
        doc["tool"] = transform(rng, scale * 0.3)
    return doc


def to_yaml(doc):
    out = []
    for key in ("name", "convention", "angle_unit", "length_unit"):
        out.append(f"{key}: {doc[key]}")
    out.append("links:")
    for l in doc["links"]:
        out.append("  - {" + ", ".join(f"{k}: {json.dumps(v)}" for k, v in l.items()) + "}")
    for key in ("base", "tool"):
        if key in doc:
            out.append(f"{key}:")
            out += [f"  - {json.dumps(row)}" for row in doc[key]]
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--count", type=int, required=True)
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--arith", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    os.makedirs(a.out, exist_ok=True)
    files = []
    for k in range(a.count):
        doc = robot(rng, k)
        p = os.path.join(a.out, f"rand_{k}.yaml")
        with open(p, "w") as f:
            f.write(json.dumps(doc, indent=1) + "\n" if k % 2 else to_yaml(doc))
        files.append(p)
    top = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    # The tests read the configurations only. The spec's dataflow-graph variants (key "ii") took
    # nine tenths of the generation time (20 s of the build's configure for 60 robots): the
    # spec is passed on without them, under its own name (rtl_gen checks the name).
    with open(a.arith) as f:
        spec = json.load(f)
    spec.pop("ii", None)
    spec_dir = os.path.join(a.out, "spec")
    os.makedirs(spec_dir, exist_ok=True)
    arith = os.path.join(spec_dir, os.path.basename(a.arith))
    with open(arith, "w") as f:
        json.dump(spec, f)
    r = subprocess.run([sys.executable, "-m", "rtl_gen", "dh", "--arith", arith, "--robot",
                        *files, "--out", a.out], cwd=top)
    return r.returncode


if __name__ == "__main__":
    sys.exit(main())
