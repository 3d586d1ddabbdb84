"""The Python robot-file loader (rtl_gen/robot.py) against the corpus the C++ loader is tested
with: each file of invalid/ is rejected with exactly the message its first line states, each
file of valid/ and each built-in robot loads. Then three refusals the corpus cannot hold (the
C++ loader words or checks them differently, docs/errors.md): a file that is not UTF-8, a path
that cannot be read (a directory), and an unknown built-in name.

Usage: PYTHONPATH=<repo> python3 check_python_loader.py [TESTS_ROBOTS_DIR]
Exit status 0 when every file behaves, 1 otherwise (each failure printed).
"""
import os
import sys
import tempfile

from rtl_gen import robot


def expectation(path):
    """(text, prefix_only) from the file's first line, or (None, False) if it states none."""
    with open(path, encoding="utf-8") as f:
        line = f.readline().rstrip("\n")
    for tag, prefix_only in (("# expect: ", False), ("# expect-prefix: ", True)):
        if line.startswith(tag):
            return line[len(tag):], prefix_only
    return None, False


def yaml_files(directory):
    return sorted(os.path.join(directory, n) for n in os.listdir(directory) if n.endswith(".yaml"))


def check_invalid(path):
    text, prefix_only = expectation(path)
    if text is None:
        return "the first line states no expectation"
    want = f"{path}: {text}"
    try:
        robot.load(path)
    except robot.RobotError as e:
        got = str(e)
        ok = got.startswith(want) if prefix_only else got == want
        return None if ok else f"got {got!r}, want {want!r}" + (" (prefix)" if prefix_only else "")
    return f"accepted, want {want!r}"


def check_valid(path):
    try:
        robot.load(path)
    except robot.RobotError as e:
        return f"rejected: {e}"
    return None


def refusal(fn, want):
    """None if fn() raises RobotError with exactly the message want, else what happened."""
    try:
        fn()
    except robot.RobotError as e:
        return None if str(e) == want else f"got {str(e)!r}, want {want!r}"
    return f"accepted, want {want!r}"


def check_python_only():
    """(what, problem) for each refusal only the Python loader is held to here."""
    out = []
    with tempfile.TemporaryDirectory() as d:
        latin1 = os.path.join(d, "latin1.yaml")
        with open(latin1, "wb") as f:
            f.write(b"name: r\xe9sum\xe9\nlinks: []\n")  # Latin-1 bytes, not UTF-8
        out.append(("a file that is not UTF-8",
                    refusal(lambda: robot.load(latin1), f"{latin1}: (top): not valid YAML: not UTF-8 text")))
        out.append(("a directory", refusal(lambda: robot.load(d), f"{d}: (top): cannot read the file (Is a directory)")))
    names = ", ".join(robot.builtin_names())
    out.append(("an unknown built-in name",
                refusal(lambda: robot.load_any("nosuchrobot"), f"unknown robot 'nosuchrobot' (built-in: {names})")))
    return out


def main():
    here = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    builtins = os.path.join(here, "..", "..", "specs", "robots")
    checks = [(p, check_invalid) for p in yaml_files(os.path.join(here, "invalid"))]
    checks += [(p, check_valid) for p in yaml_files(os.path.join(here, "valid")) + yaml_files(builtins)]
    failures = 0
    for path, check in checks:
        problem = check(path)
        if problem is not None:
            failures += 1
            print(f"FAIL {path}: {problem}")
    print(f"python loader: {len(checks) - failures} of {len(checks)} files as expected")
    for what, problem in check_python_only():
        failures += problem is not None
        print(f"{'FAIL' if problem else 'ok'} {what}" + (f": {problem}" if problem else ""))
    # an empty corpus would pass vacuously
    return 1 if failures or len(checks) < 20 else 0


if __name__ == "__main__":
    sys.exit(main())
