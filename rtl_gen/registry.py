"""The kernel families: one table that the command line, CMake (through the manifests), the
cosimulation lists and scripts/synth.py iterate. A family is a package under rtl_gen/kernels/ with

    HELP, SPECS       its command's help and the arguments `make rtl` and CMake give it
    add_arguments(p)  optional: its command's options (argparse), besides --out; without it, one
                      core per spec file named on the command line (emit.spec_files_argument)
    generate(args)    writes its cores under args.out, one directory and manifest each; 0 or 2
                      (emit.per_spec(load, build) for one core per spec file)
    hls_item(desc, v) optional: the HLS top's declarations and item call for a core's variant
                      (a family without it gets bus wrappers but no HLS tops)

docs/adding_a_kernel.md lists the files a new family touches."""
from __future__ import annotations

from dataclasses import dataclass
from types import ModuleType

from . import emit
from .kernels import arm2, biped, cordic, dh, fp, fpdh


@dataclass(frozen=True)
class Family:
    name: str           # the command (python3 -m rtl_gen <name>) and the manifests' kind
    package: ModuleType
    gen_dir: str        # its directory under build/gen
    graph: bool = False  # its specs take "ii": its command takes --ii (emit.ii_argument)

    @property
    def help(self) -> str:
        return self.package.HELP

    @property
    def specs(self) -> list[str]:
        return self.package.SPECS

    def add_arguments(self, p) -> None:
        getattr(self.package, "add_arguments", emit.spec_files_argument)(p)
        if self.graph:
            emit.ii_argument(p)

    def generate(self, args) -> int:
        return emit.with_ii(self.package.generate)(args)


FAMILIES = [Family("cordic", cordic, "cordic", True), Family("biped", biped, "biped", True),
            Family("dh", dh, "dh", True),
            Family("fp", fp, "fp", True), Family("fpdh", fpdh, "fpdh"), Family("arm2", arm2, "arm2")]
BY_NAME = {f.name: f for f in FAMILIES}


def family(kind: str) -> Family:
    try:
        return BY_NAME[kind]
    except KeyError:
        raise KeyError(f"no kernel family '{kind}' (there are {', '.join(BY_NAME)})") from None
