"""Bus interfaces of generated cores: per variant of each core whose manifest is given,
DIR/kh_axi_<x>/kh_axi_<x>.v (the core behind AXI4-Lite control and AXI4-Stream data), .h and .md
(its registers and item layout), .json (the wrapper's own description: the core's directory,
item words, latency, id), and the HLS flow's kh_top_<x>.c/.h and run_hls.tcl (hls_top.py);
DIR/kh_axi_regs.h and .md, the register map they share; the index of the wrappers, per wrapped
module <m>: DIR/wrappers.json (m -> name, the wrapper's module and file stem; dir, relative to
DIR; id, its ID register's value) and DIR/wrappers.cmake (KH_AXI_<m>_NAME, _DIR, _SYMBOL: its C names' prefix, _TOP: the HLS
top's name)."""
from __future__ import annotations

import json
import os

from .. import abi, emit, registry
from ..manifest import CoreDesc
from . import axi, hls_top

HELP = "AXI4-Lite/AXI4-Stream wrappers and register maps of generated cores"


def add_arguments(p) -> None:
    p.add_argument("cores", nargs="+", help="generated cores' manifests (build/gen/<family>/<core>/manifest.json) "
                                            "or their directories")


def generate(args) -> int:
    os.makedirs(args.out, exist_ok=True)
    common = emit.banner("rtl_gen/wrap/axi.py", {"registers": "REGS"})
    emit.write(os.path.join(args.out, "kh_axi_regs.h"), axi.emit_regs_header(common))
    emit.write(os.path.join(args.out, "kh_axi_regs.md"), axi.emit_regs_markdown(common))
    cmake, index = [], {}
    hls = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "hls")
    for mp in args.cores:
        try:
            desc = CoreDesc.read(mp)
            fam = registry.family(desc.kind)
        except (OSError, ValueError, KeyError, TypeError) as e:
            raise emit.GenError(f"{mp}: not a generated core's manifest ({e})") from None
        core_dir = os.path.abspath(mp if os.path.isdir(mp) else os.path.dirname(mp))
        spec = desc.generated_by.splitlines()
        for v, var in desc.variants.items():
            top = var.module
            ins = [(p.name, p.width) for p in var.inputs()]
            outs = [(p.name, p.width) for p in var.outputs()]
            for what, ports in (("input item", ins), ("result", outs)):
                # the driver's and the HLS tops' buffers are sized by these limits
                if len(ports) > abi.limit("KH_ITEM_MAX_FIELDS") or axi.item_words(ports) > abi.limit("KH_ITEM_MAX_WORDS"):
                    raise emit.GenError(f"{mp}: {top}: a {what} of {len(ports)} fields in {axi.item_words(ports)} "
                                        f"words; a bus wrapper takes at most {abi.limit('KH_ITEM_MAX_FIELDS')} fields "
                                        f"in {abi.limit('KH_ITEM_MAX_WORDS')} words")
            banner = emit.banner(os.path.relpath(mp), {"core": top, "variant": v,
                                                       "core spec": next((x for x in spec if x.startswith("spec")), "")})
            d = os.path.join(args.out, top)
            os.makedirs(d, exist_ok=True)
            n = axi.axi_name(top)
            emit.write(os.path.join(d, f"{n}.v"), axi.emit_wrapper(top, ins, outs, var.latency, banner))
            emit.write(os.path.join(d, f"{n}.h"), axi.emit_header(top, ins, outs, var.latency, banner))
            emit.write(os.path.join(d, f"{n}.md"), axi.emit_markdown(top, ins, outs, var.latency, banner))
            item = fam.package.hls_item(desc, v) if hasattr(fam.package, "hls_item") else None
            if item:  # the HLS top needs the family's item in hls/top/kh_items.h
                decls, call = item
                emit.write_files(d, hls_top.emit(desc.header, decls, call, top, n, banner, hls, core_dir))
            emit.write(os.path.join(d, f"{n}.json"), json.dumps(
                {"module": n, "core": top, "variant": v,
                 # for tools: the core's own directory (its modules, for verilator -y), relative to d
                 "core_dir": os.path.relpath(core_dir, os.path.abspath(d)),
                 "in_words": axi.item_words(ins), "out_words": axi.item_words(outs),
                 "latency": var.latency, "id": axi.core_id(top), "generated_by": banner}, indent=1) + "\n")
            index[top] = {"name": n, "dir": os.path.relpath(d, args.out), "id": axi.core_id(top)}
            cmake += [f"set(KH_AXI_{top}_NAME {n})", f"set(KH_AXI_{top}_DIR {os.path.abspath(d)})",
                      f"set(KH_AXI_{top}_SYMBOL {n.upper()}_)", f"set(KH_AXI_{top}_TOP {hls_top.top_name(n)})"]
    emit.write(os.path.join(args.out, "wrappers.cmake"), "\n".join(cmake) + "\n")
    emit.write(os.path.join(args.out, "wrappers.json"), json.dumps(index, indent=1, sort_keys=True) + "\n")
    return 0
