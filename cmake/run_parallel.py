#!/usr/bin/env python3
"""Runs the commands of a file side by side: one per line, arguments separated by tabs.

    run_parallel.py FILE JOBS

Used at configure time (cmake/cosim.cmake) for the Verilator runs of the cosimulation models.
Each command's output is printed only if it fails; the exit status is 1 if any failed.
"""
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor


def run(args):
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return args, p.returncode, p.stdout


def main():
    path, jobs = sys.argv[1], max(1, int(sys.argv[2]))
    with open(path) as f:
        cmds = [line.rstrip("\n").split("\t") for line in f if line.strip()]
    failed = 0
    with ThreadPoolExecutor(jobs) as pool:
        for args, rc, out in pool.map(run, cmds):
            if rc != 0:
                failed += 1
                sys.stderr.write("failed (%d): %s\n%s\n" % (rc, " ".join(args), out))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
