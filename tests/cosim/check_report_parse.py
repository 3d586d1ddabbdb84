#!/usr/bin/env python3
"""make report reads what every cosimulation program prints (scripts/report_cosim.parse).

    check_report_parse.py BIN_DIR

Runs each cosim_* of BIN_DIR on a few tests and checks that the report's one parser finds in
its output what the report's tables show: for a streaming core, the vectors of its random run
(asked for on the command line, so the expected count is known here), no mismatch, the
measured latency, and an II of 1 for a pipelined core, above 1 for a folded, serial or
scheduled one, and the II in the name of a modulo-scheduled one (_ii<II>, _ii<II>_c<MHz>, either with _mult18); for a bus wrapper program, the results read back. A program whose printed
lines drift from the parser fails here rather than showing "-" in the report.
"""
import glob
import os
import re
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(TOP, "scripts"))
import report_cosim  # noqa: E402

VECTORS = 300
STREAM_TESTS = "*BitExactOnRandom*:*LatencyAndThroughputMatchTheGenerator*"
AXI_TESTS = "*StreamBatchWithStallsOnEveryChannelEqualsTheModel*"


def check(exe):
    name = os.path.basename(exe)[len("cosim_"):]
    axi = name.startswith("axi_")
    p = subprocess.run([exe, "--vectors", str(VECTORS), "--gtest_filter=" + (AXI_TESTS if axi else STREAM_TESTS)],
                       capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        return [f"{name}: exit {p.returncode}\n{p.stdout[-1500:]}"]
    c = report_cosim.parse(p.stdout)
    bad = []
    if c["tests"] != (1 if axi else 2):
        bad.append(f"{name}: {c['tests']} tests counted, {1 if axi else 2} ran")
    if axi:
        if c["runs"] != 1 or c["vectors"] <= 0:
            bad.append(f"{name}: results read back not found ({c})")
        return bad
    if c["runs"] < 1 or c["vectors"] < VECTORS or c["mismatches"] != 0 or not c["rate"]:
        bad.append(f"{name}: the random run's {VECTORS} vectors not found ({c})")
    if c["latency"] is None or c["latency"] <= 0:
        bad.append(f"{name}: no latency ({c})")
    # a modulo-scheduled kernel names its II (and the clock it is chained for: _ii<II>_c<MHz>;
    # and _mult18 for the branch that ECP5 synthesis reads)
    modulo = re.search(r"_ii(\d+)(_c[0-9p]+)?(_mult18)?$", name)
    pipelined = not modulo and not {"fold", "serial", "sched"} & set(name.split("_"))
    if modulo:
        if c["ii"] != float(modulo.group(1)):
            bad.append(f"{name}: II {c['ii']} for a kernel scheduled at II {modulo.group(1)}")
    elif c["ii"] is None or (pipelined and c["ii"] != 1.0) or (not pipelined and c["ii"] <= 1.0):
        bad.append(f"{name}: II {c['ii']} for a {'pipelined' if pipelined else 'folded, serial or scheduled'} core")
    return bad


def main():
    exes = sorted(glob.glob(os.path.join(sys.argv[1], "cosim_*")))
    if not exes:
        sys.exit(f"no cosim_* in {sys.argv[1]}")
    bad = [b for e in exes for b in check(e)]
    for b in bad:
        print("FAIL", b)
    print(f"{len(exes)} programs, {len(bad)} failures")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
