"""Robot description loader (SPEC 3.3). The rules and every rejection message are those of
docs/robot_files.md; host/robot/kh_robot.cpp implements the same document, and the tests in
tests/robots/ hold both loaders to the same corpus of invalid files.

YAML is read with PyYAML under a YAML 1.2 core-schema resolver: PyYAML's default (YAML 1.1)
would read `1e-3` as a string and `yes` as a boolean, neither of which YAML 1.2 does.
"""
from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field

import yaml

MAX_LINKS = 8
ROBOT_DIR = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                         "specs", "robots")

_TOP_KEYS = ("name", "convention", "angle_unit", "length_unit", "links", "base", "tool")
_LINK_KEYS = ("joint", "a", "alpha", "d", "theta", "offset", "limits")


class RobotError(ValueError):
    pass


class _Loader(yaml.SafeLoader):
    pass


# YAML 1.2 core schema: replace every implicit resolver of the 1.1 schema
_Loader.yaml_implicit_resolvers = {}
for _tag, _rx, _first in (
        ("tag:yaml.org,2002:null", r"^(?:~|null|Null|NULL|)$", list("~nN") + [""]),
        ("tag:yaml.org,2002:bool", r"^(?:true|True|TRUE|false|False|FALSE)$", list("tTfF")),
        ("tag:yaml.org,2002:int", r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$",
         list("-+0123456789")),
        ("tag:yaml.org,2002:float",
         r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
         r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$", list("-+.0123456789"))):
    _Loader.add_implicit_resolver(_tag, re.compile(_rx), _first)


def _int12(loader, node):
    v = loader.construct_scalar(node)
    try:
        if v.startswith("0o"):
            return int(v[2:], 8)
        if v.startswith("0x"):
            return int(v[2:], 16)
        return int(v)
    except ValueError:  # an explicit !!int on a non-integer: not a number
        return v


def _float12(loader, node):
    v = loader.construct_scalar(node).lower()
    if v.endswith(".inf"):
        return -math.inf if v.startswith("-") else math.inf
    if v == ".nan":
        return math.nan
    try:
        return float(v)
    except ValueError:
        return v


def _node_text(node) -> str:
    """A key as its file writes it: a scalar's text (so `0x10:` stays 0x10 and `~:` stays ~, as
    in the C++ loader, which compares keys as text), a collection in flow style."""
    if isinstance(node, yaml.ScalarNode):
        return node.value
    if isinstance(node, yaml.SequenceNode):
        return "[" + ", ".join(_node_text(n) for n in node.value) + "]"
    return "{" + ", ".join(f"{_node_text(k)}: {_node_text(v)}" for k, v in node.value) + "}"


def _mapping_unique(loader, node, deep=False):
    """A mapping whose keys are their text. YAML requires distinct keys; parsers that accept
    duplicates disagree on which wins. No merge key (`<<`): the C++ loader has none either."""
    out = {}
    for key_node, value_node in node.value:
        k = _node_text(key_node)
        if k in out:
            m = key_node.start_mark
            raise yaml.constructor.ConstructorError(
                None, None, f"duplicate key '{_key_text(k)}' at line {m.line + 1}, column {m.column + 1}")
        out[k] = loader.construct_object(value_node, deep=True)
    return out


_Loader.add_constructor("tag:yaml.org,2002:int", _int12)
_Loader.add_constructor("tag:yaml.org,2002:float", _float12)
_Loader.add_constructor("tag:yaml.org,2002:map", _mapping_unique)


@dataclass
class Link:
    prismatic: bool
    a: float = 0.0
    alpha: float = 0.0      # radians
    d: float = 0.0          # 0 for a prismatic joint (d = q + offset)
    theta: float = 0.0      # radians; 0 for a revolute joint (theta = q + offset)
    offset: float = 0.0     # radians (revolute) or length (prismatic)
    lo: float = -math.pi    # limits of q (radians or length)
    hi: float = math.pi

    def d_range(self) -> tuple[float, float]:
        if self.prismatic:
            return self.lo + self.offset, self.hi + self.offset
        return self.d, self.d


def _identity() -> list[list[float]]:
    return [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]


@dataclass
class Robot:
    name: str
    modified: bool
    length_unit: str
    links: list[Link]
    base: list[list[float]] = field(default_factory=_identity)
    tool: list[list[float]] = field(default_factory=_identity)
    path: str = ""

    def reach(self) -> float:
        return sum(abs(l.a) + max(abs(v) for v in l.d_range()) for l in self.links)


def _fail(path: str, where: str, problem: str):
    raise RobotError(f"{path}: {where}: {problem}")


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _number(path, where, v) -> float:
    if not _is_number(v):
        _fail(path, where, "expected a number")
    try:
        v = float(v)
    except OverflowError:  # an integer beyond the double range
        _fail(path, where, "expected a finite number")
    if not math.isfinite(v):
        _fail(path, where, "expected a finite number")
    return v


def _word(path, where, v, words):
    if not isinstance(v, str) or v not in words:
        _fail(path, where, "expected one of " + ", ".join(words))
    return v


def _key_text(k) -> str:
    """A key as a message shows it: bytes outside printable ASCII as \\xNN, at most 64 (as the
    C++ loader, host/robot/kh_robot.cpp key_text)."""
    b = k.encode("utf-8", "surrogateescape")
    out = "".join(chr(c) if 0x20 <= c < 0x7f else f"\\x{c:02x}" for c in b[:64])
    return out + ("..." if len(b) > 64 else "")


def _matrix(path, where, m) -> list[list[float]]:
    if not isinstance(m, list) or len(m) != 4 or \
            any(not isinstance(r, list) or len(r) != 4 for r in m):
        _fail(path, where, "expected 4 rows of 4 numbers")
    out = [[_number(path, f"{where}[{i}][{j}]", m[i][j]) for j in range(4)] for i in range(4)]
    if any(abs(out[3][j] - (1.0 if j == 3 else 0.0)) > 1e-9 for j in range(4)):
        _fail(path, where, "last row must be 0 0 0 1")
    r = [row[:3] for row in out[:3]]
    ortho = max(abs(sum(r[k][i] * r[k][j] for k in range(3)) - (1.0 if i == j else 0.0))
                for i in range(3) for j in range(3))
    det = (r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1])
           - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
           + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]))
    if ortho > 1e-6 or abs(det - 1.0) > 1e-6:
        _fail(path, where, "rotation part is not orthonormal with determinant +1")
    return out


def _link(path, i, raw, deg) -> Link:
    at = f"links[{i}]"
    if not isinstance(raw, dict):
        _fail(path, at, "expected a mapping")
    for k in raw:
        if k not in _LINK_KEYS:
            _fail(path, f"{at}.{_key_text(k)}", "unknown key")
    if "joint" not in raw:
        _fail(path, f"{at}.joint", "missing")
    prismatic = _word(path, f"{at}.joint", raw["joint"], ("revolute", "prismatic")) == "prismatic"
    for k in raw:
        if k == "d" and prismatic:
            _fail(path, f"{at}.d", "not allowed for a prismatic joint (d = q + offset)")
        if k == "theta" and not prismatic:
            _fail(path, f"{at}.theta", "not allowed for a revolute joint (theta = q + offset)")
    ang = math.pi / 180.0 if deg else 1.0
    num = {k: _number(path, f"{at}.{k}", raw[k]) if k in raw else 0.0
           for k in ("a", "alpha", "d", "theta", "offset")}
    link = Link(prismatic=prismatic, a=num["a"], alpha=num["alpha"] * ang, d=num["d"],
                theta=num["theta"] * ang,
                offset=num["offset"] if prismatic else num["offset"] * ang)
    if "limits" not in raw:
        if prismatic:
            _fail(path, f"{at}.limits", "missing")
        return link
    lim = raw["limits"]
    if not isinstance(lim, list) or len(lim) != 2 or not all(_is_number(v) for v in lim):
        _fail(path, f"{at}.limits", "expected [lower, upper]")
    lo, hi = (_number(path, f"{at}.limits", v) for v in lim)
    if lo > hi:
        _fail(path, f"{at}.limits", "lower > upper")
    scale = 1.0 if prismatic else ang
    link.lo, link.hi = lo * scale, hi * scale
    return link


MAX_DEPTH = 32  # collections within collections; a robot file needs 3 (host/robot/kh_robot.cpp kMaxDepth)


def _scan(text: str):
    """(the start of the first collection nested deeper than MAX_DEPTH or None, whether a second
    document follows), from the event stream of at most two documents, as the C++ loader reads
    it. The stream needs no recursion: building the nodes of a deep file would exhaust Python's
    stack."""
    depth = docs = 0
    for ev in yaml.parse(text, Loader=_Loader):
        if isinstance(ev, (yaml.SequenceStartEvent, yaml.MappingStartEvent)):
            depth += 1
            if depth > MAX_DEPTH:
                return ev.start_mark, False
        elif isinstance(ev, (yaml.SequenceEndEvent, yaml.MappingEndEvent)):
            depth -= 1
        elif isinstance(ev, yaml.DocumentStartEvent):
            docs += 1
        elif isinstance(ev, yaml.DocumentEndEvent) and docs == 2:
            break
    return None, docs > 1


def parse(text: str, path: str = "<string>") -> Robot:
    try:
        deep, two = _scan(text)
        if deep is None and not two:
            doc = yaml.load(text, Loader=_Loader)
    except yaml.YAMLError as e:
        reason = " ".join(str(e).split())
        _fail(path, "(top)", f"not valid YAML: {reason}")
    if deep is not None:
        _fail(path, "(top)", f"nested deeper than {MAX_DEPTH} levels at line {deep.line + 1}, "
                             f"column {deep.column + 1}")
    if two:
        _fail(path, "(top)", "not valid YAML: more than one document")
    if not isinstance(doc, dict):
        _fail(path, "(top)", "expected a mapping")
    for k in doc:
        if k not in _TOP_KEYS:
            _fail(path, _key_text(k), "unknown key")
    if "name" not in doc:
        _fail(path, "name", "missing")
    name = doc["name"]
    if not isinstance(name, str):
        _fail(path, "name", "expected a string")
    if not re.fullmatch(r"[A-Za-z0-9_-]+", name):
        _fail(path, "name", "expected letters, digits, '_' or '-'")
    modified = _word(path, "convention", doc.get("convention", "standard"),
                     ("standard", "modified")) == "modified"
    deg = _word(path, "angle_unit", doc.get("angle_unit", "rad"), ("rad", "deg")) == "deg"
    unit = doc.get("length_unit", "m")
    if not isinstance(unit, str):
        _fail(path, "length_unit", "expected a string")
    if "links" not in doc:
        _fail(path, "links", "missing")
    raw_links = doc["links"]
    if not isinstance(raw_links, list) or not 1 <= len(raw_links) <= MAX_LINKS:
        _fail(path, "links", f"expected a list of 1 to {MAX_LINKS} links")
    links = [_link(path, i, l, deg) for i, l in enumerate(raw_links)]
    robot = Robot(name=name, modified=modified, length_unit=unit, links=links, path=path)
    if "base" in doc:
        robot.base = _matrix(path, "base", doc["base"])
    if "tool" in doc:
        robot.tool = _matrix(path, "tool", doc["tool"])
    return robot


def load(path: str) -> Robot:
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise RobotError(f"{path}: (top): cannot read the file ({e.strerror})") from None
    except UnicodeDecodeError:
        raise RobotError(f"{path}: (top): not valid YAML: not UTF-8 text") from None
    return parse(text, path)


def builtin_names() -> list[str]:
    return sorted(f[:-5] for f in os.listdir(ROBOT_DIR) if f.endswith(".yaml"))


def load_any(file_or_name: str) -> Robot:
    """A file, or the name of a built-in robot (specs/robots/<name>.yaml)."""
    if os.path.exists(file_or_name) or "/" in file_or_name or \
            not re.fullmatch(r"[A-Za-z0-9_-]+", file_or_name):
        return load(file_or_name)
    p = os.path.join(ROBOT_DIR, file_or_name + ".yaml")
    if not os.path.exists(p):
        raise RobotError(f"unknown robot '{file_or_name}' (built-in: "
                         + ", ".join(builtin_names()) + ")")
    return load(p)
