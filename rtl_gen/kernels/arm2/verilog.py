"""Verilog of the planar two-link arm (arith.py): two bare CORDIC rotation cores (kernels/cordic)
and the sum between them, free-running behind the output FIFO with credits (hdl.pipeline)."""
from __future__ import annotations

from ...hdl.module import end_module, module_header, stream_ports
from ...layout import layout as item_layout
from ...hdl.pipeline import StallPipe, credit_fifo, valid_chain
from ...hdl.signal import lit, sext
from ..cordic import verilog as cordic_verilog
from .arith import Arm2


LAYOUT = item_layout("arm2")


def layout_params(a: Arm2) -> dict:
    return {"angle_frac": a.AF, "out_width": a.out_width}


def ports(a: Arm2) -> tuple[list[tuple[str, int]], list[tuple[str, int]]]:
    """(name, width) of the data ports: the joint angles in, the tool point out (rtl_gen/layout.py)."""
    return LAYOUT.ports(layout_params(a))


def emit_pipe(a: Arm2, banner: str) -> tuple[dict[str, str], int]:
    """{file name: text} of the pipelined kernel and its two cores, and its latency (cycles from
    the accepting handshake to m_valid)."""
    r2, lat2 = cordic_verilog.emit_pipelined(a.rot2, banner, bare=True)
    r1, lat1 = cordic_verilog.emit_pipelined(a.rot1, banner, bare=True)
    top = f"kh_arm2_{a.name}_pipe"
    ins, outs = ports(a)
    W2o, W1, Wo = a.rot2.out_width, a.rot1.W, a.out_width
    L = module_header(top, banner, stream_ports(ins, outs))
    fifo, latency = credit_fifo(2 * Wo, lat2 + 1 + lat1, "v1", "{x1, y1}", "{m_x, m_y}")
    L += fifo
    # q1 waits for the first rotation and the sum: lat2 + 1 free-running registers; the sum
    # a + L1 in the second core's width (W1 > W2's out_width - 1: a sign extension; it fits, arith.py)
    P = StallPipe()
    q1d = P.delay("q1", a.AW, "s_q1", lat2 + 1)
    P.reg("u", W1, f"{sext('a2', W2o, W1)} + {lit(W1, a.L1)}")
    P.reg("w", W1, sext("b2", W2o, W1))
    L += ["    wire en = 1'b1;  // the stages run free: the output FIFO's credits hold the source off",
          "    wire v2, v1;", f"    wire [{W2o - 1}:0] a2, b2;", f"    wire [{Wo - 1}:0] x1, y1;"]
    L += P.decls()
    L.append(f"    kh_cordic_{a.rot2.name}_core rot2 (.clk(clk), .rst(rst), .en(en), .i_valid(acc), "
             f".s_x({lit(a.rot2.W, a.L2)}), .s_y({lit(a.rot2.W, 0)}), .s_theta(s_q2), .o_valid(v2), "
             f".m_x(a2), .m_y(b2));")
    L += valid_chain(1, "v2", name="vs", en=None)
    L += P.always()
    L.append(f"    kh_cordic_{a.rot1.name}_core rot1 (.clk(clk), .rst(rst), .en(en), .i_valid(vs[0]), "
             f".s_x(u), .s_y(w), .s_theta({q1d}), .o_valid(v1), .m_x(x1), .m_y(y1));")
    L += end_module()
    files = {f"kh_cordic_{a.rot2.name}_core.v": r2, f"kh_cordic_{a.rot1.name}_core.v": r1, f"{top}.v": "\n".join(L) + "\n"}
    return files, latency
