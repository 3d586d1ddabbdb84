#!/usr/bin/env python3
"""scripts/hls_check.py finds each kind of violation planted in tests/lint/hls_check/ (one file
per kind; its first line says which rules must be reported, and no others may be), passes the
files written with the idioms the subset allows, and passes hls/ as it is. Every planted file is
valid C99 (compiled with the project's strict flags here), so a finding is about the subset, not
a parse of broken code.
usage: test_hls_check.py SOURCE_DIR [CC]"""
import os
import re
import subprocess
import sys

src = sys.argv[1]
cc = sys.argv[2] if len(sys.argv) > 2 else "cc"
checker = os.path.join(src, "scripts", "hls_check.py")
planted = os.path.join(src, "tests", "lint", "hls_check")
strict = ["-std=c99", "-fsyntax-only", "-Wall", "-Wextra", "-Werror", "-Wno-unknown-pragmas",
          "-Wno-unused-label"]
fails = 0


def report(ok, what):
    global fails
    print(("PASS " if ok else "FAIL ") + what)
    fails += not ok


kinds = set()
for name in sorted(os.listdir(planted)):
    path = os.path.join(planted, name)
    first = open(path).readline()
    m = re.search(r"expect: ([a-z, -]+?)(?: --|\s*\*/|$)", first)
    if not m:
        report(False, f"{name}: no 'expect:' on its first line")
        continue
    want = set() if m.group(1).strip() == "none" else {r.strip() for r in m.group(1).split(",")}
    kinds |= want
    c = subprocess.run([cc, *strict, path], capture_output=True, text=True)
    report(c.returncode == 0, f"{name}: valid C99 under the strict flags{(': ' + c.stderr) if c.returncode else ''}")
    r = subprocess.run([sys.executable, checker, path], capture_output=True, text=True)
    got = set(re.findall(r":\d+: \[([a-z-]+)\]", r.stdout))
    status_ok = (r.returncode == 1) == bool(want) and r.returncode in (0, 1)
    report(got == want and status_ok,
           f"{name}: reports {sorted(got) or 'nothing'} (exit {r.returncode}), expected {sorted(want) or 'nothing'}")

# every rule the checker has is planted at least once
rules = {"dynamic-memory", "recursion", "unbounded-loop", "float", "loop-label", "loop-pragma"}
report(kinds == rules, f"every rule planted: {sorted(rules - kinds) or 'none missing'}")

r = subprocess.run([sys.executable, checker, os.path.join(src, "hls")], capture_output=True, text=True)
report(r.returncode == 0, "hls/ is in the subset" + ("" if r.returncode == 0 else ":\n" + r.stdout + r.stderr))
print(f"{fails} failed" if fails else "all passed")
sys.exit(1 if fails else 0)
