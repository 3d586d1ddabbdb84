"""One run of each measuring program per `make report`.

Several sections of the report quote the same program (the CORDIC cosimulations appear in the
CORDIC table and in the cosimulation counts, test_cordic_accuracy in a table and in a plot, the
biped cosimulations in seed 000's Table 2 and in the counts). report.py sets KH_REPORT_RUNS to a
directory it empties first; run() then keeps each program's answer there, keyed by the program's
name, its arguments and its input, and a second section asking the same question reads that
answer instead of running the program again. build/bin holds copies of build/release/bin, so the
key names the program, not its path. Without KH_REPORT_RUNS (a section script run on its own)
every call runs the program.
"""
import hashlib
import json
import os
import subprocess

ENV = "KH_REPORT_RUNS"


def _key(cmd, stdin):
    text = json.dumps([os.path.basename(cmd[0])] + list(cmd[1:]) + [stdin])
    return hashlib.sha256(text.encode()).hexdigest()[:32]


def run(cmd, stdin=None):
    """subprocess.run(cmd, input=stdin, capture_output=True, text=True), once per report."""
    d = os.environ.get(ENV)
    path = os.path.join(d, _key(cmd, stdin) + ".json") if d else None
    if path and os.path.exists(path):
        r = json.load(open(path))
        return subprocess.CompletedProcess(cmd, r["returncode"], r["stdout"], r["stderr"])
    p = subprocess.run(cmd, input=stdin, capture_output=True, text=True)
    if path:
        tmp = path + ".%d" % os.getpid()
        with open(tmp, "w") as f:
            json.dump({"cmd": cmd, "returncode": p.returncode, "stdout": p.stdout, "stderr": p.stderr}, f)
        os.replace(tmp, path)
    return p
