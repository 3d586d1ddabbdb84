"""A CORDIC core as a dataflow graph (hdl/modulo.py), built at any initiation interval: the
arithmetic of the pipelined core (verilog.py) operation by operation, bit-exact with
hls/primitives/kh_cordic.c.

Operations, each one register stage of the pipeline:
  pre     the quadrant pre-rotation (vectoring) or the pi pre-rotation (rotation), and the
          first iteration's add/subtract controls
  it      iters_per_stage iterations: shift, add/subtract, the next controls from the new sign;
          its shift amounts and arctangent constants are the operation's parameters, so a unit
          shared by several iterations takes them from the phase (a multiplexer of wired shifts
          for a few, a barrel shifter for many)
  gadd    one adder of the gain's CSD tree: (a >>> sa) +/- (b >>> sb)
  round   the output rounding
At II = 1 the graph is the pipeline: one unit per operation, and the same latency. At II = the
number of iterations, one iteration unit runs them all, as the folded core does.

Covered: circular vectoring and rotation with the CSD, binomial or no gain compensation. The
hyperbolic core and the multiplier gain are built by verilog.py only.
"""
from __future__ import annotations

from ...hdl import delay
from ...hdl.modulo import Graph, Kind, Node, Unit, Val, copy_kind, emit_core
from ...hdl.signal import clog2, lit, place, round_shift, sext
from .spec import Cordic
from .verilog import Ports

MUX_SHIFTS = 4   # up to this many distinct shifts in a unit: a multiplexer of wired shifts


class SpecError(ValueError):
    pass


def supported(c: Cordic) -> bool:
    return c.mode in ("cv", "cr") and c.gain in ("csd", "binomial", "none")


def _tree_width(c: Cordic) -> int:
    return c.IW + 2


def _addsub(U: Unit, out: str, a: str, b: str, sub: str, width: int) -> None:
    """out = sub ? a - b : a + b on one carry chain ({a, 1} + {b ^ sub, sub})."""
    U.wire(f"    wire [{width}:0] {out}_c = {{{a}, 1'b1}} + {{{b} ^ {{{width}{{{sub}}}}}, {sub}}};")
    U.wire(f"    wire signed [{width - 1}:0] {out} = {out}_c[{width}:1];")


def _controls(c: Cordic, d: str) -> dict:
    """Subtract controls of the x, y and z adders of an iteration whose direction is d."""
    ox, oy = {"cv": ("+", "-"), "cr": ("-", "+")}[c.mode]
    oz = "+" if c.mode == "cv" else "-"
    f = {"+": f"!({d})", "-": f"({d})"}
    return {"x": f[ox], "y": f[oy], "z": f[oz]}


def _shifted(U: Unit, c: Cordic, base: str, v: str, k: int) -> str:
    """v >>> (the k-th shift of the operation in each phase)."""
    shifts = {p["s"][k] for p in (o.params for o in U.ops)}
    if len(shifts) <= MUX_SHIFTS:
        return U.by_slot(base, c.IW, lambda p: f"{v} >>> {p['s'][k]}", signed=True)
    sw = clog2(max(shifts) + 1)
    sh = U.by_slot(base + "_n", sw, lambda p: f"{sw}'d{p['s'][k]}")
    U.wire(f"    wire signed [{c.IW - 1}:0] {U.t(base)} = {v} >>> {sh};")
    return U.t(base)


def _delay(widths: tuple) -> float:
    """Every unit of a CORDIC graph is, on its longest path, one add/subtract of its widest
    operand (the pre-rotation's negation, an iteration, a gain-tree adder, the rounding's
    increment): the iteration's measured delay, which the simpler ones do not exceed."""
    return delay.addsub(max(widths))


def _kind_pre(c: Cordic) -> Kind:
    IW, ZW, G = c.IW, c.ZW, c.G

    def build(U: Unit) -> None:
        t = U.t
        x, y = U.arg(0), U.arg(1)
        px, py = t("px"), t("py")
        U.wire(f"    wire signed [{IW - 1}:0] {px} = {place(x, c.W, IW, G)};")
        U.wire(f"    wire signed [{IW - 1}:0] {py} = {place(y, c.W, IW, G)};")
        if c.mode == "cv":
            xn, yn = f"{px}[{IW - 1}]", f"{py}[{IW - 1}]"
            X = f"!{xn} ? {px} : (!{yn} ? {py} : -{py})"
            Y = f"!{xn} ? {py} : (!{yn} ? -{px} : {px})"
            Z = (f"!{xn} ? {lit(ZW, 0, signed=True)} : (!{yn} ? {lit(ZW, c.pi_half_z, signed=True)} : "
                 f"{lit(ZW, -c.pi_half_z, signed=True)})")
            U.wire(f"    wire signed [{IW - 1}:0] {t('X')} = {X};")
            U.wire(f"    wire signed [{IW - 1}:0] {t('Y')} = {Y};")
            U.wire(f"    wire signed [{ZW - 1}:0] {t('Z')} = {Z};")
            d = f"!{t('Y')}[{IW - 1}]"
            # atan2(0, 0) is defined as 0: the iterations alone would sum the whole atan table
            U.reg(6, f"({x} == {c.W}'d0) && ({y} == {c.W}'d0)")
        else:
            pz = t("pz")
            U.wire(f"    wire signed [{ZW - 1}:0] {pz} = {place(U.arg(2), c.AW, ZW, c.AG)};")
            hi, lo = t("hi"), t("lo")
            U.wire(f"    wire {hi} = {pz} > {lit(ZW, c.pi_half_z, signed=True)};")
            U.wire(f"    wire {lo} = {pz} < {lit(ZW, -c.pi_half_z, signed=True)};")
            U.wire(f"    wire signed [{IW - 1}:0] {t('X')} = ({hi} || {lo}) ? -{px} : {px};")
            U.wire(f"    wire signed [{IW - 1}:0] {t('Y')} = ({hi} || {lo}) ? -{py} : {py};")
            U.wire(f"    wire signed [{ZW - 1}:0] {t('Z')} = {hi} ? {pz} - {lit(ZW, c.pi_z, signed=True)} : "
                   f"({lo} ? {pz} + {lit(ZW, c.pi_z, signed=True)} : {pz});")
            d = f"!{t('Z')}[{ZW - 1}]"
        U.reg(0, t("X"))
        U.reg(1, t("Y"))
        U.reg(2, t("Z"))
        for j, (v, e) in enumerate(_controls(c, d).items()):
            U.reg(3 + j, e, clear=v == "z")

    ins = (True, True) if c.mode == "cv" else (True, True, True)
    outs = (True, True, True, False, False, False) + ((False,) if c.mode == "cv" else ())
    return Kind("pre", 1, ins, outs, build, delay=_delay)


def _binomial_step(U: Unit, c: Cordic, k: int, v: str, base: str, out: str) -> None:
    """out = v, less v >>> (2 s + 1) in the phases whose k-th iteration has a binomial step."""
    IW = c.IW
    e = v
    if any(p.params["b"][k] for p in U.ops):
        bt = U.by_slot(base, IW, lambda p: f"{v} >>> {2 * p['s'][k] + 1}" if p["b"][k] else f"{IW}'sd0",
                       signed=True)
        e = f"{v} - {bt}"
    U.wire(f"    wire signed [{IW - 1}:0] {out} = {e};")


def _kind_it(c: Cordic, k_iters: int) -> Kind:
    """k_iters chained iterations; operands x, y, z and the first one's controls sx, sy, sz;
    outputs the same for the next. Parameters: s (shifts), a (arctangents), b (binomial steps)."""
    IW, ZW = c.IW, c.ZW

    def build(U: Unit) -> None:
        t = U.t
        X, Y, Z = U.arg(0), U.arg(1), U.arg(2)
        sub = {"x": U.arg(3), "y": U.arg(4), "z": U.arg(5)}
        need_y, need_z = U.used(1) or U.used(3), U.used(2) or U.used(3)
        for k in range(k_iters):
            last = k == k_iters - 1
            tag = t(f"i{k}")
            if k > 0:
                d = f"!{Z}[{ZW - 1}]" if c.mode == "cr" else f"!{Y}[{IW - 1}]"
                sub = _controls(c, d)
            ys = _shifted(U, c, f"i{k}ys", Y, k)
            _addsub(U, f"{tag}_x", X, ys, sub["x"], IW)
            oY = oZ = None
            if not last or need_y:
                xs = _shifted(U, c, f"i{k}xs", X, k)
                _addsub(U, f"{tag}_y", Y, xs, sub["y"], IW)
                oY = f"{tag}_Y"
            if not last or need_z:
                at = U.by_slot(f"i{k}at", ZW, lambda p: lit(ZW, p["a"][k], signed=True), signed=True)
                _addsub(U, f"{tag}_Z", Z, at, sub["z"], ZW)
                oZ = f"{tag}_Z"
            for v, o in (("x", f"{tag}_X"), ("y", oY)):
                if o is not None:
                    _binomial_step(U, c, k, f"{tag}_{v}", f"i{k}b{v}", o)
            X, Y, Z = f"{tag}_X", oY, oZ
        U.reg(0, X)
        if U.used(1):
            U.reg(1, Y)
        if U.used(2):
            U.reg(2, Z)
        if U.used(3):
            d = f"!{Z}[{ZW - 1}]" if c.mode == "cr" else f"!{Y}[{IW - 1}]"
            for j, (v, e) in enumerate(_controls(c, d).items()):
                # z's control equals x's: cleared on rst too it stays a cell of its own, next
                # to its adder (Yosys would merge equal registers)
                U.reg(3 + j, e, clear=v == "z")

    return Kind(f"it{k_iters}", 1, (True, True, True, False, False, False),
                (True, True, True, False, False, False), build, delay=_delay)


def _kind_itxy(c: Cordic) -> Kind:
    """A vectoring iteration's x and y only (z_copy): operands x, y and their controls sx, sy;
    outputs the same for the next iteration. In vectoring the z adder's control equals x's
    (_controls), so the z update (_kind_itz) takes a copy of sx."""
    IW = c.IW

    def build(U: Unit) -> None:
        X, Y, tag = U.arg(0), U.arg(1), U.t("i0")
        need_y = any(U.used(j) for j in (1, 2, 3))   # the last iteration makes x only
        _addsub(U, f"{tag}_x", X, _shifted(U, c, "i0ys", Y, 0), U.arg(2), IW)
        _binomial_step(U, c, 0, f"{tag}_x", "i0bx", f"{tag}_X")
        U.reg(0, f"{tag}_X")
        if need_y:
            _addsub(U, f"{tag}_y", Y, _shifted(U, c, "i0xs", X, 0), U.arg(3), IW)
            _binomial_step(U, c, 0, f"{tag}_y", "i0by", f"{tag}_Y")
            U.reg(1, f"{tag}_Y")
            ctl = _controls(c, f"!{tag}_Y[{IW - 1}]")
            U.reg(2, ctl["x"])
            U.reg(3, ctl["y"])

    return Kind("itxy", 1, (True, True, False, False), (True, True, False, False), build, delay=_delay)


def _kind_itz(c: Cordic) -> Kind:
    """A vectoring iteration's z: z +/- its arctangent, on the copy of the iteration's x
    control (z_copy). Parameter a (the arctangent)."""
    ZW = c.ZW

    def build(U: Unit) -> None:
        at = U.by_slot("at", ZW, lambda p: lit(ZW, p["a"][0], signed=True), signed=True)
        _addsub(U, U.t("nz"), U.arg(0), at, U.arg(1), ZW)
        U.reg(0, U.t("nz"))

    return Kind("itz", 1, (True, False), (True,), build, delay=_delay)


def _kind_gadd(c: Cordic) -> Kind:
    TW = _tree_width(c)

    def build(U: Unit) -> None:
        ops = []
        for i, key in ((0, "sa"), (1, "sb")):
            e = U.t(f"e{i}")
            # extended as a signed wire first: >>> of a concatenation would shift in zeros
            U.wire(f"    wire signed [{TW - 1}:0] {e} = {sext(U.arg(i), U.in_width(i), TW)};")
            ops.append(U.by_slot(f"s{i}", TW, lambda p: e if p[key] == 0 else f"{e} >>> {p[key]}", signed=True))
        a, b = ops
        subs = {o.params["sub"] for o in U.ops}
        if len(subs) == 1:
            U.reg(0, f"{a} {'-' if subs.pop() else '+'} {b}")
        else:
            _addsub(U, U.t("g"), a, b, U.by_slot("gs", 1, lambda p: f"1'b{p['sub']}"), TW)
            U.reg(0, U.t("g"))

    return Kind("gadd", 1, (True, True), (True,), build, delay=_delay)


def _kind_round(c: Cordic, mw: int) -> Kind:
    G, ow = c.G, c.out_width

    def build(U: Unit) -> None:
        t = U.t
        if c.mode == "cv":
            g = t("g")
            U.wire(f"    wire signed [{mw - 1}:0] {g} = {sext(U.arg(0), U.in_width(0), mw)};")
            round_shift(U.lines, g, mw, G, ow, t("mag"), t("rm"), c.rounding)
            if c.AG > 0:
                round_shift(U.lines, U.arg(1), c.ZW, c.AG, c.AW, t("ang"), t("ra"), c.rounding)
            else:
                U.wire(f"    wire [{c.AW - 1}:0] {t('ang')} = {U.arg(1)};")
            U.reg(0, t("mag"))
            U.reg(1, f"{U.arg(2)} ? {c.AW}'d0 : {t('ang')}")
        else:
            for j, v in enumerate("xy"):
                g = t(f"g{v}")
                U.wire(f"    wire signed [{mw - 1}:0] {g} = {sext(U.arg(j), U.in_width(j), mw)};")
                round_shift(U.lines, g, mw, G, ow, t(f"r{v}"), t(f"rr{v}"), c.rounding)
                U.reg(j, t(f"r{v}"))

    if c.mode == "cv":
        return Kind("round", 1, (True, True, False), (False, True), build, delay=_delay)
    return Kind("round", 1, (True, True), (True, True), build, delay=_delay)


def z_copy_supported(c: Cordic) -> bool:
    """Whether subgraph can split the angle update off the iterations (z_copy): vectoring (the
    direction comes from y, z only follows), one iteration per stage."""
    return c.mode == "cv" and c.ips == 1


def kinds(c: Cordic, z_copy: bool = False) -> dict:
    """The unit kinds of a CORDIC graph of this spec, by name (with z_copy, also the kinds of
    subgraph's z_copy form)."""
    if not supported(c):
        raise SpecError(f"{c.name}: a {c.mode} core with gain '{c.gain}' has no dataflow description")
    ks = {"pre": _kind_pre(c), "gadd": _kind_gadd(c)}
    if z_copy:
        ks.update(itxy=_kind_itxy(c), itz=_kind_itz(c), zcp=copy_kind("zcp"))
    for k in {min(c.ips, c.N - j) for j in range(0, c.N, c.ips)}:
        ks[f"it{k}"] = _kind_it(c, k)
    ks["round"] = _kind_round(c, _tree_width(c) if c.gain in ("csd", "binomial") else c.IW)
    return ks


def subgraph(c: Cordic, tag: str, ins: tuple, z_copy: bool = False) -> tuple[list, tuple]:
    """The nodes of one CORDIC operation on the values ins ((x, y) for vectoring, (x, y, theta)
    for rotation, of the core's input widths), every name prefixed with tag; and the names of
    its results ((magnitude, angle) or (x, y)).

    z_copy (z_copy_supported; the kinds of kinds(c, z_copy=True)): each iteration's angle
    update is a node of its own, a cycle behind its x and y, on a kept copy of the direction bit
    (zcp). In a pipeline whose angles leave for other logic, the z chain is placed apart from
    the x/y chain; a direction bit's one register between them was then the critical path (ik8
    at II 1, 136.43 MHz: 4.25 ns of routing to the z adder 92 columns away). The copy makes it
    two hops, and the arithmetic is the same."""
    IW, ZW = c.IW, c.ZW
    T = lambda n: f"{tag}{n}"  # noqa: E731
    nodes = []
    pre_outs = [Val(T("x0"), IW, True), Val(T("y0"), IW, True), Val(T("z0"), ZW, True),
                Val(T("sx0"), 1), Val(T("sy0"), 1), Val(T("sz0"), 1)] + ([Val(T("zin"), 1)] if c.mode == "cv" else [])
    nodes.append(Node(T("pre"), "pre", tuple(ins), tuple(pre_outs)))
    j, st = 0, 0
    x, y, z, sx, sy, sz = T("x0"), T("y0"), T("z0"), T("sx0"), T("sy0"), T("sz0")
    if z_copy and not z_copy_supported(c):
        raise SpecError(f"{c.name}: the angle update splits off a vectoring core of one iteration per stage only")
    while z_copy and j < c.N:
        last = j + 1 == c.N
        outs = (Val(T(f"x{j + 1}"), IW, True),) + \
            ((None, None, None) if last else (Val(T(f"y{j + 1}"), IW, True), Val(T(f"sx{j + 1}"), 1),
                                              Val(T(f"sy{j + 1}"), 1)))
        nodes.append(Node(T(f"it{j}"), "itxy", (x, y, sx, sy), outs,
                          {"s": (c.shifts[j],), "b": (c.binom[j],)}))
        nodes.append(Node(T(f"dz{j}"), "zcp", (sx,), (Val(T(f"dz{j}"), 1),)))
        nodes.append(Node(T(f"iz{j}"), "itz", (z, T(f"dz{j}")), (Val(T(f"z{j + 1}"), ZW, True),),
                          {"a": (c.atan[j],)}))
        x, y, z, sx, sy = (T(f"{v}{j + 1}") for v in ("x", "y", "z", "sx", "sy"))
        j += 1
    while j < c.N:
        k = min(c.ips, c.N - j)
        st += 1
        last = j + k == c.N
        need_y = not last or c.mode == "cr"
        need_z = not last or c.mode == "cv"
        outs = (Val(T(f"x{st}"), IW, True), Val(T(f"y{st}"), IW, True) if need_y else None,
                Val(T(f"z{st}"), ZW, True) if need_z else None) + \
            ((None, None, None) if last else (Val(T(f"sx{st}"), 1), Val(T(f"sy{st}"), 1), Val(T(f"sz{st}"), 1)))
        params = {"s": tuple(c.shifts[j:j + k]), "a": tuple(c.atan[j:j + k]), "b": tuple(c.binom[j:j + k])}
        nodes.append(Node(T(f"it{j}"), f"it{k}", (x, y, z, sx, sy, sz), outs, params))
        x, y, z = T(f"x{st}"), (T(f"y{st}") if need_y else None), (T(f"z{st}") if need_z else None)
        sx, sy, sz = T(f"sx{st}"), T(f"sy{st}"), T(f"sz{st}")
        j += k
    gained = [("x", x)] if c.mode == "cv" else [("x", x), ("y", y)]
    roots = {}
    if c.gain in ("csd", "binomial"):
        TW = _tree_width(c)
        for v, src in gained:
            # leaves (value, shift, sign); each level adds neighbours, an odd one waits
            t = [((src, sh), sg) for sh, sg in c.csd]
            lev = 0
            while len(t) > 1:
                nt = []
                for q in range(0, len(t), 2):
                    if q + 1 == len(t):
                        nt.append(t[q])
                        continue
                    (a, sa), (b, sb) = t[q], t[q + 1]
                    if sa < 0 and sb > 0:
                        (a, sa), (b, sb) = (b, sb), (a, sa)
                    name = T(f"g{v}{lev}_{q // 2}")
                    nodes.append(Node(name, "gadd", (a[0], b[0]), (Val(name, TW, True),),
                                      {"sa": a[1], "sb": b[1], "sub": int(sa != sb)}))
                    nt.append(((name, 0), sa if sa == sb else 1))
                t = nt
                lev += 1
            (root, rsh), rsg = t[0]
            if rsg < 0 or rsh:
                raise SpecError(f"{c.name}: a one-digit CSD gain has no graph yet")
            roots[v] = root
    else:
        roots = dict(gained)
    if c.mode == "cv":
        res = (T("mag"), T("ang"))
        nodes.append(Node(T("round"), "round", (roots["x"], z, T("zin")),
                          (Val(res[0], c.out_width), Val(res[1], c.AW, True))))
    else:
        res = (T("rx"), T("ry"))
        nodes.append(Node(T("round"), "round", (roots["x"], roots["y"]),
                          (Val(res[0], c.out_width, True), Val(res[1], c.out_width, True))))
    return nodes, res


def graph(c: Cordic) -> Graph:
    """The core on its own: inputs and outputs named as its ports without s_ / m_."""
    inputs = [Val(n[2:], w, True) for n, w in Ports.inputs(c)]
    nodes, res = subgraph(c, "", tuple(v.name for v in inputs))
    outs = [n[2:] for n, _ in Ports.outputs(c)]
    return Graph(inputs, nodes, list(zip(outs, res)), kinds(c), f"CORDIC {c.name}")


def iteration_ops(c: Cordic) -> int:
    return -(-c.N // c.ips)
