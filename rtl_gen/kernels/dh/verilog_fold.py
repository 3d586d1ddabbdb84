"""Folded DH forward-kinematics core for one robot: one rotation unit (eight shift-and-add
datapaths, one angle adder) stepped through the program of rtl_gen/kernels/dh/arith.py, one micro-rotation
per clock; bit-exact with hls/kernels/kh_dh_fk.c.

Per operation, in clocks:
  translation, quarter turn       1
  rotation by a joint angle       1 (offset) + n_red (2 pi steps) + 1 (pi pre-rotation)
                                  + N (iterations) + n_csd (gain terms, accumulated)
  rotation by a constant angle    N + n_csd (directions and pre-rotation from the program ROM)
The program (kind, axis, joint, constants) is a ROM indexed by the operation counter; the
component pair a rotation turns is selected by the axis, so one set of adders and shifters
serves every operation. Handshake: s_ready while idle; the pose stays on m_* until m_ready.
"""
from __future__ import annotations

from ...hdl.signal import clog2, lit, round_shift
from ...hdl.module import end_module, module_header, stream_ports

from .arith import (DhCore, OP_ADD_CONST, OP_ADD_JOINT, OP_ROT_CONST, OP_ROT_JOINT,
                 OP_ROT_QUARTER)
from .verilog_pipe import ports



COMPS = [[f"c{i}{'xyz'[k]}" for k in range(3)] for i in range(4)]   # the four vectors' x, y, z


def state_regs(c: DhCore, comp: str, acc: str, z: str, flags: str) -> list[str]:
    """The state machine and the words the folded and the bit-serial core hold, declared: the
    vectors' components (of type comp), the gain accumulators (acc), Z (z), the one-bit flags
    named in flags, the joint words and their out-of-range bits."""
    L = ["    localparam [1:0] S_IDLE = 2'd0, S_RUN = 2'd1, S_OUT = 2'd2;", "    reg [1:0] state;"]
    L += [f"    {comp} {', '.join(vec)};" for vec in COMPS]
    L.append(f"    {acc} " + ", ".join(f"a{i}u, a{i}v" for i in range(4)) + ";")
    L.append(f"    {z} z;")
    L.append(f"    reg {flags};")
    L += [f"    reg signed [{c.Wi - 1}:0] q{j};" for j in range(c.n_joints)]
    L.append(f"    reg [{c.n_joints - 1}:0] oor;")
    return L


def result_assigns(outp, oor: str) -> list[str]:
    """The handshakes and the result words of a core that holds one pose in o_data."""
    names = [nm for nm, _ in outp[:12]]
    return ["    assign s_ready = (state == S_IDLE);", "    assign m_valid = o_valid;",
            f"    assign {{{', '.join(reversed(names))}}} = o_data;", f"    assign m_oor = {oor};",
            "    assign m_oor_mask = oor;"]


def out_state_end() -> list[str]:
    """The end of the S_OUT state (the result held until m_ready, then back to S_IDLE), the
    state machine's default and the module's end, which the folded and bit-serial kernels share."""
    return ["                end else if (m_ready) begin", "                    o_valid <= 1'b0;",
            "                    state <= S_IDLE;", "                end", "            end",
            "            default: state <= S_IDLE;", "            endcase", "        end", "    end", *end_module()]


def op_cycles(c: DhCore) -> list[int]:
    out = []
    for op in c.ops:
        if op.kind == OP_ROT_JOINT:
            out.append(2 + c.joints[op.joint]["n_red"] + c.N + len(c.csd))
        elif op.kind == OP_ROT_CONST:
            out.append(c.N + len(c.csd))
        else:
            out.append(1)
    return out


def emit_fold(c: DhCore, tag: str, banner: str) -> tuple[str, int, int]:
    """(Verilog text, latency, clocks per pose without stalls): the latency counts from the
    input handshake to the output handshake; a pose also takes the idle clock that accepts it."""
    IW, Wi, Wo, N, n, ZW = c.IW, c.Wi, c.Wo, c.N, c.n_joints, c.ZW
    NC = len(c.csd)
    nops = len(c.ops)
    PW = clog2(nops + 1)
    CW = clog2(max(N, NC, 5) + 1)
    SW = clog2(max(N, max(s for s, _ in c.csd) + 1) + 1)
    top = f"kh_dh_{tag}_fold"
    ins, outp = ports(c)
    L = module_header(top, banner, stream_ports(ins, outp))
    cyc = op_cycles(c)
    total = 1 + sum(cyc) + 2
    L.append(f"    // robot '{c.robot.name}': {nops} operations, latency {total}, {total + 1} clocks per pose")
    comps = COMPS
    L += state_regs(c, f"reg signed [{IW - 1}:0]", f"reg signed [{IW - 1}:0]", f"reg signed [{ZW - 1}:0]",
                    "pre, o_valid")
    L.append("    localparam [2:0] P_START = 3'd0, P_RED = 3'd1, P_PRE = 3'd2, P_ITER = 3'd3, P_GAIN = 3'd4;")
    L.append("    reg [2:0] ph;")
    L.append(f"    reg [{PW - 1}:0] pc;")
    L.append(f"    reg [{CW - 1}:0] cnt;")
    L.append(f"    reg [{12 * Wo - 1}:0] o_data;")
    L += result_assigns(outp, "|oor")

    # ---- program ROM ------------------------------------------------------------------------
    L.append("    reg [2:0] r_kind;")
    L.append("    reg [1:0] r_axis, r_pre;")
    L.append("    reg [3:0] r_live;")
    SG = 1 << CW  # indexed by cnt: as many bits as cnt can name
    L.append(f"    reg [{SG - 1}:0] r_sigma;")
    L.append(f"    reg [{clog2(5) }:0] r_nred;")
    L.append(f"    reg signed [{IW - 1}:0] r_value;")
    L.append(f"    reg signed [{ZW - 1}:0] r_zoff;")
    L.append(f"    reg signed [{Wi - 1}:0] r_q;")
    L.append("    always @(*) begin")
    L.append("        r_kind = 3'd7; r_axis = 2'd0; r_pre = 2'd0; r_live = 4'd0;")
    L.append(f"        r_sigma = {SG}'d0; r_nred = {clog2(5) + 1}'d0; r_value = {lit(IW, 0, signed=True)};")
    L.append(f"        r_zoff = {lit(ZW, 0, signed=True)}; r_q = {lit(Wi, 0, signed=True)};")
    L.append("        case (pc)")
    for k, op in enumerate(c.ops):
        a = [f"r_kind = 3'd{op.kind};", f"r_axis = 2'd{op.axis};"]
        if op.kind in (OP_ROT_CONST, OP_ROT_QUARTER):
            a.append(f"r_pre = 2'd{op.pre};")
        if op.kind in (OP_ROT_JOINT, OP_ROT_CONST):
            a.append(f"r_live = 4'd{op.live};")
        if op.kind == OP_ROT_CONST:
            a.append(f"r_sigma = {SG}'d{op.sigma & ((1 << N) - 1)};")
        if op.kind == OP_ROT_JOINT:
            jt = c.joints[op.joint]
            a += [f"r_nred = {clog2(5) + 1}'d{jt['n_red']};", f"r_zoff = {lit(ZW, jt['offset'], signed=True)};",
                  f"r_q = q{op.joint};"]
        if op.kind == OP_ADD_CONST:
            a.append(f"r_value = {lit(IW, op.value, signed=True)};")
        if op.kind == OP_ADD_JOINT:
            a.append(f"r_q = q{op.joint};")
            a.append(f"r_value = {lit(IW, c.joints[op.joint]['offset'], signed=True)};")
        L.append(f"            {PW}'d{k}: begin {' '.join(a)} end")
    L.append("            default: ;")
    L.append("        endcase")
    L.append("    end")
    # iteration tables: shift of the gain term, its sign, the angle table
    L.append(f"    reg [{SW - 1}:0] r_csh;")
    L.append("    reg r_cneg;")
    L.append(f"    reg signed [{ZW - 1}:0] r_atan;")
    L.append("    always @(*) begin")
    L.append(f"        r_csh = {SW}'d0; r_cneg = 1'b0; r_atan = {lit(ZW, 0, signed=True)};")
    L.append("        case (cnt)")
    for k in range(max(N, NC)):
        a = []
        if k < NC:
            a += [f"r_csh = {SW}'d{c.csd[k][0]};", f"r_cneg = 1'b{1 if c.csd[k][1] < 0 else 0};"]
        if k < N:
            a.append(f"r_atan = {lit(ZW, c.atan[k], signed=True)};")
        L.append(f"            {CW}'d{k}: begin {' '.join(a)} end")
    L.append("            default: ;")
    L.append("        endcase")
    L.append("    end")

    # ---- datapath ---------------------------------------------------------------------------
    jrot = f"(r_kind == 3'd{OP_ROT_JOINT})"
    crot = f"(r_kind == 3'd{OP_ROT_CONST})"
    L.append(f"    wire iter_now = (ph == P_ITER) || (ph == P_START && {crot});")
    L.append("    wire gain_now = (ph == P_GAIN);")
    L.append(f"    wire pre_now = {jrot} ? pre : r_pre[0];")
    L.append("    wire flip = iter_now && (cnt == 0) && pre_now;  // ones'-complement pre-rotation")
    L.append(f"    wire sig = {jrot} ? !z[{ZW - 1}] : r_sigma[cnt];")
    L.append(f"    wire [{SW - 1}:0] sh = gain_now ? r_csh : cnt[{SW - 1}:0];" if SW <= CW else
             f"    wire [{SW - 1}:0] sh = gain_now ? r_csh : {{{{{SW - CW}{{1'b0}}}}, cnt}};")
    for i in range(4):
        x, y, zc = comps[i]
        L.append(f"    wire signed [{IW - 1}:0] u{i} = (r_axis == 2'd0) ? {y} : ((r_axis == 2'd1) ? {zc} : {x});")
        L.append(f"    wire signed [{IW - 1}:0] v{i} = (r_axis == 2'd0) ? {zc} : ((r_axis == 2'd1) ? {x} : {y});")
        L.append(f"    wire signed [{IW - 1}:0] u{i}f = u{i} ^ {{{IW}{{flip}}}};")
        L.append(f"    wire signed [{IW - 1}:0] v{i}f = v{i} ^ {{{IW}{{flip}}}};")
        L.append(f"    wire signed [{IW - 1}:0] u{i}s = u{i}f >>> sh;")
        L.append(f"    wire signed [{IW - 1}:0] v{i}s = v{i}f >>> sh;")
        # iteration: u -= sigma v>>j, v += sigma u>>j; gain: acc += sign * (x >> shift)
        L.append(f"    wire signed [{IW - 1}:0] bu{i} = gain_now ? (cnt == 0 ? {lit(IW, 0, signed=True)} : a{i}u) : u{i}f;")
        L.append(f"    wire signed [{IW - 1}:0] bv{i} = gain_now ? (cnt == 0 ? {lit(IW, 0, signed=True)} : a{i}v) : v{i}f;")
        L.append(f"    wire signed [{IW - 1}:0] tu{i} = gain_now ? u{i}s : v{i}s;")
        L.append(f"    wire signed [{IW - 1}:0] tv{i} = gain_now ? v{i}s : u{i}s;")
        L.append(f"    wire subu{i} = gain_now ? r_cneg : sig;")
        L.append(f"    wire subv{i} = gain_now ? r_cneg : !sig;")
        L.append(f"    wire signed [{IW - 1}:0] nu{i} = subu{i} ? bu{i} - tu{i} : bu{i} + tu{i};")
        L.append(f"    wire signed [{IW - 1}:0] nv{i} = subv{i} ? bv{i} - tv{i} : bv{i} + tv{i};")
    # angle path
    L.append(f"    wire signed [{ZW - 1}:0] zq = {{{{{ZW - Wi}{{r_q[{Wi - 1}]}}}}, r_q}};")
    L.append(f"    wire signed [{ZW - 1}:0] z_start = (zq <<< {c.AG}) + r_zoff;")
    L.append(f"    wire signed [{ZW - 1}:0] z_red = (z > {lit(ZW, c.pi_z, signed=True)}) ? z - {lit(ZW, c.two_pi_z, signed=True)} : "
             f"((z < {lit(ZW, -c.pi_z, signed=True)}) ? z + {lit(ZW, c.two_pi_z, signed=True)} : z);")
    L.append(f"    wire z_hi = z > {lit(ZW, c.pi_half_z, signed=True)};")
    L.append(f"    wire z_lo = z < {lit(ZW, -c.pi_half_z, signed=True)};")
    L.append(f"    wire signed [{ZW - 1}:0] z_pre = z_hi ? z - {lit(ZW, c.pi_z, signed=True)} : (z_lo ? z + {lit(ZW, c.pi_z, signed=True)} : z);")
    L.append(f"    wire signed [{ZW - 1}:0] z_it = sig ? z - r_atan : z + r_atan;")
    # translations
    L.append(f"    wire signed [{IW - 1}:0] pa = (r_axis == 2'd0) ? c0x : ((r_axis == 2'd1) ? c0y : c0z);")
    L.append(f"    wire signed [{IW - 1}:0] qd = {{{{{IW - Wi}{{r_q[{Wi - 1}]}}}}, r_q}};")
    sh = f"(qd <<< {c.LSH})" if c.LSH >= 0 else f"(qd >>> {-c.LSH})"
    L.append(f"    wire signed [{IW - 1}:0] addend = (r_kind == 3'd{OP_ADD_JOINT}) ? {sh} + r_value : r_value;")
    L.append(f"    wire signed [{IW - 1}:0] psum = pa + addend;")
    # rounding of the outputs
    rnd = []
    for i, k in [(0, 0), (0, 1), (0, 2)] + [(1 + a, k) for k in range(3) for a in range(3)]:
        round_shift(L, comps[i][k], IW, c.OS, Wo, f"o{i}{k}_o", f"o{i}{k}")
        rnd.append(f"o{i}{k}_o")

    def write_back(indent: int) -> list[str]:
        """The live vectors' turned pair <- (nu, nv), the pair chosen by the axis."""
        sp, out = " " * indent, []
        for i in range(4):
            x, y, zc = comps[i]
            out.append(f"{sp}if (r_live[{i}]) begin")
            for ax, (uu, vv) in enumerate([(y, zc), (zc, x), (x, y)]):
                out.append(f"{sp}    if (r_axis == 2'd{ax}) begin {uu} <= nu{i}; {vv} <= nv{i}; end")
            out.append(f"{sp}end")
        return out

    # ---- control and state ------------------------------------------------------------------
    oor_bits = [f"($signed(s_q{j}) < {lit(Wi, jt['lo'], signed=True)}) | ($signed(s_q{j}) > {lit(Wi, jt['hi'], signed=True)})"
                for j, jt in enumerate(c.joints)]
    L.append(f"    wire [{n - 1}:0] s_oor = {{{', '.join(reversed(oor_bits))}}};")
    L.append("    always @(posedge clk) begin")
    L.append("        if (rst) begin")
    L.append("            state <= S_IDLE;")
    L.append("            o_valid <= 1'b0;")
    L.append("        end else begin")
    L.append("            case (state)")
    L.append("            S_IDLE: if (s_valid) begin")
    for j in range(n):
        L.append(f"                q{j} <= s_q{j};")
    L.append("                oor <= s_oor;")
    for i in range(4):
        for k in range(3):
            L.append(f"                {comps[i][k]} <= {lit(IW, c.init[i][k], signed=True)};")
    L.append(f"                pc <= {PW}'d0;")
    L.append("                ph <= P_START;")
    L.append(f"                cnt <= {CW}'d0;")
    L.append(f"                state <= (|s_oor) ? S_OUT : S_RUN;  // out of range: no program, a zero pose")
    L.append("            end")
    L.append("            S_RUN: begin")
    L.append(f"                if (pc == {PW}'d{nops}) begin")
    L.append("                    state <= S_OUT;")
    L.append(f"                end else if (r_kind == 3'd{OP_ADD_CONST} || r_kind == 3'd{OP_ADD_JOINT}) begin")
    L.append("                    case (r_axis)")
    for k in range(3):
        L.append(f"                    2'd{k}: {comps[0][k]} <= psum;")
    L.append("                    default: ;")
    L.append("                    endcase")
    L.append(f"                    pc <= pc + {PW}'d1;")
    L.append(f"                end else if (r_kind == 3'd{OP_ROT_QUARTER}) begin")
    for i in range(4):
        x, y, zc = comps[i]
        for ax, (uu, vv) in enumerate([(y, zc), (zc, x), (x, y)]):
            L.append(f"                    if (r_axis == 2'd{ax}) begin")
            L.append(f"                        case (r_pre)")
            L.append(f"                        2'd1: begin {uu} <= ~{vv}; {vv} <= {uu}; end")
            L.append(f"                        2'd2: begin {uu} <= ~{uu}; {vv} <= ~{vv}; end")
            L.append(f"                        default: begin {uu} <= {vv}; {vv} <= ~{uu}; end")
            L.append("                        endcase")
            L.append("                    end")
    L.append(f"                    pc <= pc + {PW}'d1;")
    L.append("                end else begin  // a rotation")
    L.append(f"                    if (ph == P_START && {jrot}) begin")
    L.append("                        z <= z_start;")
    L.append(f"                        ph <= (r_nred != 0) ? P_RED : P_PRE;")
    L.append(f"                        cnt <= {CW}'d0;")
    L.append("                    end else if (ph == P_RED) begin")
    L.append("                        z <= z_red;")
    L.append(f"                        if ({{{{{CW - (clog2(5) + 1)}{{1'b0}}}}, r_nred}} == cnt + {CW}'d1) ph <= P_PRE;"
             if CW > clog2(5) + 1 else
             f"                        if (r_nred[{CW - 1}:0] == cnt + {CW}'d1) ph <= P_PRE;")
    L.append(f"                        cnt <= cnt + {CW}'d1;")
    L.append("                    end else if (ph == P_PRE) begin")
    L.append("                        z <= z_pre;")
    L.append("                        pre <= z_hi | z_lo;")
    L.append("                        ph <= P_ITER;")
    L.append(f"                        cnt <= {CW}'d0;")
    L.append("                    end else if (iter_now) begin")
    L.append("                        z <= z_it;")
    L += write_back(24)
    L.append(f"                        if (cnt == {CW}'d{N - 1}) begin")
    L.append("                            ph <= P_GAIN;")
    L.append(f"                            cnt <= {CW}'d0;")
    L.append("                        end else begin")
    L.append("                            ph <= P_ITER;")
    L.append(f"                            cnt <= cnt + {CW}'d1;")
    L.append("                        end")
    L.append("                    end else begin  // P_GAIN: accumulate one CSD term of 1/K")
    for i in range(4):
        L.append(f"                        a{i}u <= nu{i};")
        L.append(f"                        a{i}v <= nv{i};")
    L.append(f"                        if (cnt == {CW}'d{NC - 1}) begin")
    L += write_back(28)
    L.append(f"                            pc <= pc + {PW}'d1;")
    L.append("                            ph <= P_START;")
    L.append(f"                            cnt <= {CW}'d0;")
    L.append("                        end else begin")
    L.append(f"                            cnt <= cnt + {CW}'d1;")
    L.append("                        end")
    L.append("                    end")
    L.append("                end")
    L.append("            end")
    L.append("            S_OUT: begin")
    L.append("                if (!o_valid) begin")
    L.append(f"                    o_data <= (|oor) ? {12 * Wo}'d0 : {{{', '.join(reversed(rnd))}}};")
    L.append("                    o_valid <= 1'b1;")
    L += out_state_end()
    return "\n".join(L) + "\n", total, total + 1
