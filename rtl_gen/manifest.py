"""The manifest of a generated core: what every consumer (the bus wrapper generator, CMake, the
cosimulations, scripts/synth.py, the CLI) needs to know of it, in one format.

A core is one kernel of one family built from one spec (and robot): kind and name, the C header
of its constants, and its variants (pipelined, folded, ...). A variant is one Verilog top module:
its sources, data ports, latency (cycles from the accepting input handshake to m_valid) and II
(cycles between accepted inputs at full rate: 1 for a pipeline, the cycles of one item for a core
that takes one at a time). Both are measured by the cosimulations against these numbers.

Written as <core dir>/manifest.json (and manifest.cmake, the same facts for CMake); read with
CoreDesc.read here, host/cli/manifest.hpp in C++. Every generator command also keeps
<out>/index.json, the cores it wrote there (name -> kind and directory), so that a consumer given
only the output directory finds them without a search. Nothing else is the format: a consumer
reads a field, never rebuilds a name or guesses a key. The family's own facts (spec fields,
constants) are under params; a kernel whose configuration a host loads at run time (the DH and
floating-point DH chains) names that file in config."""
from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass, field

SCHEMA = "kinhls-core/1"
FILE = "manifest.json"
CMAKE_FILE = "manifest.cmake"


@dataclass
class Port:
    name: str
    dir: str            # "in" (s_<name>, a field of the input item) or "out" (m_<name>)
    width: int
    signed: bool = False  # two's complement

    def __post_init__(self):
        if self.dir not in ("in", "out") or self.width < 1:
            raise ValueError(f"port {self.name}: direction {self.dir!r}, width {self.width}")


@dataclass
class Variant:
    module: str
    sources: list[str]  # file names in the core's directory (the top module's among them)
    latency: int
    ii: int
    ports: list[Port]
    operators: dict[str, int] = field(default_factory=dict)  # the generator's own count, if it keeps one
    layout: str = ""    # the item layout the ports follow (rtl_gen/layout.py; kh_<layout>_layout in C)
    clock_mhz: float = 0  # the clock its operations were chained for (hdl/delay.py); 0: none
    take_wait: int = 0  # cycles an idle core may hold an offered item before it takes it (a core
                        # whose phase counters run free takes an item when the phase comes to 0)

    def inputs(self) -> list[Port]:
        return [p for p in self.ports if p.dir == "in"]

    def outputs(self) -> list[Port]:
        return [p for p in self.ports if p.dir == "out"]


def header_name(kind: str, name: str) -> str:
    """The C header of a core's constants, in its directory: kh_<kind>_<name>.h."""
    return f"kh_{kind}_{name}.h"


def c_symbol(kind: str, name: str) -> str:
    """The prefix of the C names a core's header defines: KH_<KIND>_<NAME>."""
    return f"KH_{kind.upper()}_{name.upper()}"


@dataclass
class CoreDesc:
    kind: str           # the family (rtl_gen/registry.py)
    name: str           # the core's name: its directory, the tag of its modules and C symbols
    variants: dict[str, Variant]
    header: str = ""    # the C header of its constants, in the core's directory (header_name)
    symbol: str = ""    # the prefix of the C names that header defines (c_symbol: KH_CORDIC_CV8, ...)
    params: dict = field(default_factory=dict)
    config: str = ""    # the run-time configuration a host loads (JSON, in the core's directory), if any
    generated_by: str = ""
    schema: str = SCHEMA

    def __post_init__(self):
        self.header = self.header or header_name(self.kind, self.name)
        self.symbol = self.symbol or c_symbol(self.kind, self.name)

    def to_json(self) -> str:
        return json.dumps(asdict(self), indent=1) + "\n"

    @classmethod
    def from_dict(cls, d: dict) -> "CoreDesc":
        if d.get("schema") != SCHEMA:
            raise ValueError(f"not a {SCHEMA} manifest (schema {d.get('schema')!r})")
        variants = {v: Variant(**{**x, "ports": [Port(**p) for p in x["ports"]]}) for v, x in d["variants"].items()}
        return cls(**{**d, "variants": variants})

    @classmethod
    def read(cls, path: str) -> "CoreDesc":
        """The manifest at path (a manifest.json, or the core directory that holds it)."""
        if os.path.isdir(path):
            path = os.path.join(path, FILE)
        with open(path) as f:
            return cls.from_dict(json.load(f))

    def to_cmake(self, core_dir: str) -> str:
        """The same facts as CMake variables KH_CORE_<name>_*: DIR, KIND, HEADER, SYMBOL, VARIANTS, and per
        variant <v>_MODULE, <v>_SOURCES (absolute paths), <v>_LATENCY, <v>_II, <v>_TAKE_WAIT; the params that are
        numbers, strings or flat lists as P_<key>."""
        p = f"KH_CORE_{self.name}"
        L = [f"# {line}" for line in self.generated_by.splitlines()]
        L += [f"set({p}_DIR {os.path.abspath(core_dir)})", f'set({p}_KIND "{self.kind}")',
              f'set({p}_HEADER "{self.header}")', f'set({p}_SYMBOL "{self.symbol}")', f'set({p}_CONFIG "{self.config}")',
              f"set({p}_VARIANTS {' '.join(self.variants)})"]
        for v, x in self.variants.items():
            srcs = " ".join(os.path.join(os.path.abspath(core_dir), s) for s in x.sources)
            L += [f'set({p}_{v}_MODULE "{x.module}")', f"set({p}_{v}_SOURCES {srcs})",
                  f"set({p}_{v}_LATENCY {x.latency})", f"set({p}_{v}_II {x.ii})",
                  f"set({p}_{v}_TAKE_WAIT {x.take_wait})"]
        for k, val in sorted(self.params.items()):
            if isinstance(val, bool):
                L.append(f"set({p}_P_{k} {'ON' if val else 'OFF'})")
            elif isinstance(val, (int, str)):
                L.append(f'set({p}_P_{k} "{val}")')
            elif isinstance(val, list) and all(isinstance(x, (int, str)) for x in val):
                L.append(f"set({p}_P_{k} {' '.join(str(x) for x in val)})")
        return "\n".join(L) + "\n"


def ports(inputs, outputs, signed=None) -> list[Port]:
    """Ports from the (name, width) pairs of the inputs and of the outputs; signed: port name ->
    two's complement (Layout.signed)."""
    sg = signed or {}
    return [Port(n, "in", w, sg.get(n, False)) for n, w in inputs] + \
        [Port(n, "out", w, sg.get(n, False)) for n, w in outputs]


def layout_ports(lay, p: dict) -> list[Port]:
    """The ports of a core whose items follow layout lay (rtl_gen/layout.py), parameters p."""
    return ports(*lay.ports(p), lay.signed(p))


INDEX = "index.json"
CORES = "cores.json"   # `rtl_gen all`'s index of every family's cores


def read_cores(gen_dir: str) -> dict[str, tuple[str, CoreDesc]]:
    """Every core `rtl_gen all` wrote into gen_dir: name -> (its directory, its manifest); {} when
    gen_dir has no index (nothing generated there yet)."""
    p = os.path.join(gen_dir, CORES)
    if not os.path.exists(p):
        return {}
    with open(p) as f:
        index = json.load(f)
    return {name: (os.path.join(gen_dir, x["dir"]), CoreDesc.read(os.path.join(gen_dir, x["dir"])))
            for name, x in sorted(index.items())}


def read_index(out_dir: str) -> dict:
    """The cores a generator wrote into out_dir: name -> {"kind", "dir" (relative to out_dir)}."""
    p = os.path.join(out_dir, INDEX)
    if not os.path.exists(p):
        return {}
    with open(p) as f:
        return json.load(f)


def write(desc: CoreDesc, core_dir: str, writer) -> None:
    """The manifest and its CMake form into core_dir, and the core into its parent's index, through
    writer(path, text)."""
    writer(os.path.join(core_dir, FILE), desc.to_json())
    writer(os.path.join(core_dir, CMAKE_FILE), desc.to_cmake(core_dir))
    out = os.path.dirname(os.path.abspath(core_dir))
    index = read_index(out)
    index[desc.name] = {"kind": desc.kind, "dir": os.path.basename(os.path.abspath(core_dir))}
    writer(os.path.join(out, INDEX), json.dumps(index, indent=1, sort_keys=True) + "\n")
