"""Compile a traced model into a numba kernel: the spectral model (eq. 9).

The traced graph (:class:`~.model.TracedModel`) is laid out as rows of a
coefficient array, one per node plus hidden partner rows (the cosine of a
sine, 1 + w^2 of a tangent, x^2 + y^2 of an arc tangent) and the quadrature
rows of running costs. The generator writes two functions:

``_init_consts``
    once per call: every node constant over the call (literals, parameters
    and functions of them only: the mass matrix inverse of a segment, say)
    at order 0, with its derivatives;
``_jet``
    every step: the time-varying nodes order by order, each by its
    recurrence in :mod:`._recurrences`, and ``X(k+1) = F(k) / (k+1)``;
    the last order p only for the nodes that the polynomials of switching
    conditions and events need (the states' order p comes from order p-1);
``_jet_d``
    when sensitivities are asked for, after ``_jet`` (the primal spectra do
    not depend on their derivatives) and once a step's branches are settled
    (the driver calls it after the step size and the switches' branches, see
    :func:`._driver._step`): the derivatives of the time-varying
    nodes that depend on a state or a parameter, order by order; at each
    order the directions are covered by groups of lanes (12, 8 or 4 wide,
    widest first), each chunk of the recurrence written once per width so
    that its derivative recurrences (:mod:`._duals`) inline.

Chains of linear nodes (sums, differences, negations, products and quotients by a
node constant over the step) whose intermediates have one linear consumer and are
no output are written as one expression of their root (:func:`_fusion_plan`): the
same arithmetic, operation for operation, without storing the intermediate spectra
and derivatives (``AIRSHIP_DT_FUSE=1`` turns it on; off by default, see
``_FUSE_LINEAR``). Switches of parameters only
take their branch in ``_init_consts`` and are left out of the step's zero search.

The kernel module is the text of :mod:`._driver` followed by these functions
and the layout constants; the derivative recurrences it calls are those of
:mod:`._duals` (generated from the templates of :mod:`._recurrences`).
The module is written under the kernel cache directory
with a name that hashes its whole text (so a change of the model, of the
driver or of the recurrences gives a new module), and numba caches its
compiled code beside it: a second process loads it without recompiling.
The directory is ``$AIRSHIP_DT_CACHE_DIR`` or ``~/.cache/airship_dt_control``.
"""

from __future__ import annotations

import hashlib
import importlib.util
import math
import os
import re
import sys
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any

import numba
import numba.core.config

from ._recurrences import WIDTHS, _expand
from .errors import ModelDefinitionError
from .model import TracedModel

__all__ = ["Kernel", "build_kernel", "kernel_cache_dir", "slp_vectorize"]

_HERE = Path(__file__).resolve().parent
_CHUNK_NODES = int(os.environ.get("AIRSHIP_DT_CHUNK", "24"))
#: chains of linear nodes fused into one expression (``AIRSHIP_DT_FUSE=1``: on). Off by
#: default: measured 2026-12-12 it makes the landing's DT about 10 % faster but the
#: compiled RK4 comparator (the same generated code at order 0) about 22 % faster, so
#: the DT/RK4 ratios drop (landing 3.9x -> 3.5x at 1e-8, 25.7x -> 22.4x at 1e-12)
_FUSE_LINEAR = os.environ.get("AIRSHIP_DT_FUSE", "0") == "1"
_LOADED: dict[str, ModuleType] = {}
#: a derivative recurrence called on all nd directions
_DUAL_CALL = re.compile(r"\b(\w+_d)\(c, d, nd, ")
#: a bare integer argument of a generated recurrence call
_INT_ARG = re.compile(r"(?<=[(, ])(-?\d+)(?=[,)])")


@contextmanager
def slp_vectorize() -> Iterator[None]:
    """LLVM's SLP vectoriser on while a kernel compiles.

    numba leaves it off by default (``NUMBA_SLP_VECTORIZE``); the derivative
    recurrences are written as lane blocks of independent scalar chains
    (:mod:`._recurrences`) that only it packs into SIMD operations. numba reads
    the setting when it optimises a compiled library, so it applies to the
    kernel functions compiled inside this context (the first call of an entry
    point; a kernel loaded from the disk cache was compiled that way). It
    changes no arithmetic: without fast-math flags the vectoriser may not
    reassociate."""
    cfg: Any = numba.core.config
    old = getattr(cfg, "SLP_VECTORIZE", 0)
    cfg.SLP_VECTORIZE = 1
    try:
        yield
    finally:
        cfg.SLP_VECTORIZE = old


def kernel_cache_dir() -> Path:
    """Where kernel modules and numba's compiled code are kept."""
    env = os.environ.get("AIRSHIP_DT_CACHE_DIR")
    base = Path(env) if env else Path.home() / ".cache" / "airship_dt_control"
    return base / "kernels"


@dataclass(frozen=True)
class Kernel:
    """A compiled model: the kernel module and its layout."""

    module: ModuleType
    path: Path
    n_rows: int
    n_states: int       # model states
    n_quadratures: int  # running-cost integrals
    n_params: int       # inputs + parameters
    n_switches: int
    n_events: int
    from_cache: bool

    @property
    def n_integrated(self) -> int:
        return self.n_states + self.n_quadratures


def _lit(v: float) -> str:
    if math.isnan(v):
        return "math.nan"
    if math.isinf(v):
        return "math.inf" if v > 0 else "-math.inf"
    return repr(float(v))


#: the operations of a time-varying node that are linear in its time-varying
#: argument (the other argument, if any, constant over the step)
_LINEAR = ("add", "sub", "neg", "mul", "div")


@dataclass(frozen=True)
class FusionPlan:
    """The chains of linear nodes written as one expression each.

    ``fused`` are the time-varying linear nodes (sums, differences, negations,
    products and quotients by a node constant over the step) that have one
    consumer, itself linear, and are no output of the kernel: their spectra
    and derivatives are never stored, the expression of their consumer reads
    their arguments instead. ``roots`` are the linear nodes that stay rows and
    inline at least one fused node."""

    fused: frozenset[int]
    roots: frozenset[int]


def _is_linear(tm: TracedModel, i: int) -> bool:
    g = tm.graph
    op = g.op[i]
    if g.level[i] == 0 or op not in _LINEAR:
        return False
    if op == "mul":
        return g.level[g.args[i][0]] == 0 or g.level[g.args[i][1]] == 0
    if op == "div":
        return g.level[g.args[i][1]] == 0
    return True


def _fusion_plan(tm: TracedModel) -> FusionPlan:
    """Which linear nodes are inlined into their consumer (see :class:`FusionPlan`)."""
    g = tm.graph
    n = len(g)
    consumers: list[set[int]] = [set() for _ in range(n)]
    for i in range(n):
        for a in g.args[i]:
            consumers[a].add(i)
    kept = {*tm.state_nodes, *tm.param_nodes, tm.time_node, *tm.rhs_nodes, *tm.cost_nodes,
            *tm.event_nodes, *(g.args[s][0] for s in tm.switch_nodes)}
    linear = [_is_linear(tm, i) for i in range(n)]
    fused = frozenset(
        i for i in range(n)
        if linear[i] and i not in kept and len(consumers[i]) == 1
        and linear[next(iter(consumers[i]))])
    if not _FUSE_LINEAR:
        return FusionPlan(fused=frozenset(), roots=frozenset())
    roots = frozenset(i for i in range(n) if linear[i] and i not in fused
                      and any(a in fused for a in g.args[i]))
    return FusionPlan(fused=fused, roots=roots)


def _linear_code(tm: TracedModel, plan: FusionPlan, root: int,
                 seeded: list[bool]) -> tuple[str, list[str]]:
    """The primal statement of a fused root at order k and its derivatives' lines.

    Each fused node is written as the very expression its recurrence (and its
    derivative recurrence) evaluates, with its arguments' expressions in place
    of their rows: the arithmetic is the unfused kernel's, operation for
    operation, only the intermediate spectra are not stored. The derivative
    lines hold ``@`` lane markers (expanded per group width as the templates
    of :mod:`._recurrences` are)."""
    g = tm.graph
    temps: list[str] = []   # primal values the derivative lines need
    temp_of: dict[int, str] = {}

    def varying(i: int) -> tuple[int, int]:
        """(time-varying argument, constant argument or -1) of linear node i."""
        a = g.args[i]
        if g.op[i] == "mul":
            return (a[1], a[0]) if g.level[a[0]] == 0 else (a[0], a[1])
        return a[0], a[1]

    def prim(i: int) -> str:
        if i not in plan.fused and i != root:
            return f"c[{i}, k]"
        op, a = g.op[i], g.args[i]
        if op == "add":
            return f"({prim(a[0])} + {prim(a[1])})"
        if op == "sub":
            return f"({prim(a[0])} - {prim(a[1])})"
        if op == "neg":
            return f"(-{prim(a[0])})"
        x, s = varying(i)
        return f"({prim(x)} {'*' if op == 'mul' else '/'} c[{s}, 0])"

    def prim_value(i: int) -> str:
        """A name (or row) holding node i's primal at order k, for the duals."""
        if i not in plan.fused:
            return f"c[{i}, k]"
        if i not in temp_of:
            temp_of[i] = f"p{i}"
            temps.append(f"    p{i} = {prim(i)}")
        return temp_of[i]

    def dual(i: int) -> str:
        if not seeded[i]:
            return "0.0"
        if i not in plan.fused and i != root:
            return f"d[{i}, k, @]"
        op, a = g.op[i], g.args[i]
        if op == "add":
            return f"({dual(a[0])} + {dual(a[1])})"
        if op == "sub":
            return f"({dual(a[0])} - {dual(a[1])})"
        if op == "neg":
            return f"(-{dual(a[0])})"
        x, s = varying(i)
        if op == "mul":   # scale_d: d[a] * c[s, 0] + c[a] * d[s, 0]
            if not seeded[s]:
                return f"({dual(x)} * c[{s}, 0])"
            return f"({dual(x)} * c[{s}, 0] + {prim_value(x)} * d[{s}, 0, @])"
        # div_const_d: (d[a] - w d[b, 0]) / b0
        if not seeded[s]:
            return f"({dual(x)} / c[{s}, 0])"
        w = f"c[{i}, k]" if i == root else prim_value(i)
        return f"(({dual(x)} - {w} * d[{s}, 0, @]) / c[{s}, 0])"

    primal = f"    c[{root}, k] = {prim(root)}"
    lanes = f"    d[{root}, k, @] = {dual(root)}"
    return primal, [*temps, lanes]


def _generate(tm: TracedModel) -> tuple[str, int, int]:
    """Source of the model-specific part of a kernel; (source, n_rows, n_switches)."""
    g = tm.graph
    n = len(g)
    rows = n
    # sin/cos pairs: one row each, computed together
    partner: dict[int, int] = {}
    by_arg: dict[tuple[str, int], int] = {}
    for i, op in enumerate(g.op):
        if op in ("sin", "cos"):
            by_arg[(op, g.args[i][0])] = i
    for i, op in enumerate(g.op):
        if op in ("sin", "cos") and i not in partner:
            other = "cos" if op == "sin" else "sin"
            j = by_arg.get((other, g.args[i][0]))
            if j is None:
                j = rows
                rows += 1
            partner[i] = j
            partner[j] = i
    hidden: dict[int, int] = {}
    for i, op in enumerate(g.op):
        if op in ("tan", "tanh", "atan", "atan2"):
            hidden[i] = rows
            rows += 1
    quad_rows = list(range(rows, rows + len(tm.cost_nodes)))
    rows += len(tm.cost_nodes)

    # the switches of the step: a switch constant over the call (its condition a
    # function of parameters only) takes its branch once, in _init_consts, and has
    # no zero to look for
    switches = [node for node in tm.switch_nodes if g.level[node] != 0]
    switch_index = {node: j for j, node in enumerate(switches)}
    sw_cond_rows = [g.args[node][0] for node in switches]

    # a node's derivatives are identically zero unless it depends on a state or
    # a parameter (the seeds); those of the others are never computed
    seeded = [False] * n
    for i, op in enumerate(g.op):
        seeded[i] = op in ("state", "param") or any(seeded[j] for j in g.args[i])

    def cone(targets: list[int]) -> set[int]:
        """The time-varying nodes whose last order the last order of targets needs."""
        need: set[int] = set()
        stack = list(targets)
        while stack:
            r = stack.pop()
            if r in need or g.level[r] == 0 or g.op[r] in ("state", "time"):
                continue
            need.add(r)
            stack.extend(g.args[r])
        return need

    # the orders 0..p-1 of every node give the states' orders 1..p; the last order
    # p of the other nodes is needed only where a polynomial of a switching
    # condition or an event is evaluated (and, for the derivatives, where a
    # terminal event's time is differentiated): only that cone is computed
    top_p = cone([*sw_cond_rows, *tm.event_nodes])
    top_d = cone(list(tm.event_nodes))

    # the time-varying square of each node that has one (x|x| = sgn x^2 reuses it)
    square_of: dict[int, int] = {}
    for i, op in enumerate(g.op):
        if op == "square" and g.level[i] != 0:
            square_of.setdefault(g.args[i][0], i)

    init_lines: list[str] = []
    jet_blocks: list[list[str]] = []
    dual_blocks: list[list[str]] = []
    jet_rows: list[tuple[int, ...]] = []   # the graph nodes each block computes
    dual_rows: list[tuple[int, ...]] = []
    done_pairs: set[int] = set()

    def emit(level0: bool, primal: str, dual: str, pre: str | None = None,
             covers: tuple[int, ...] | None = None) -> None:
        kk = "0" if level0 else "k"
        # row numbers go in as int64, not as literals: numba would compile a
        # specialisation of the recurrence for every distinct literal argument
        primal = _INT_ARG.sub(r"I64(\1)", primal.replace("@K", kk))
        dual = _INT_ARG.sub(r"I64(\1)", dual.replace("@K", kk))
        ind = "    "
        if level0:
            init_lines.append(ind + primal)
            if seeded[i]:
                init_lines.append(ind + "if nd > 0:")
                init_lines.append(ind + "    " + dual)
            return
        jet_blocks.append([ind + pre] if pre is not None else [])
        jet_blocks[-1].append(ind + primal)
        jet_rows.append(covers or (i,))
        if seeded[i]:
            dual_blocks.append([ind + dual])
            dual_rows.append(covers or (i,))

    plan = _fusion_plan(tm)
    for i, op in enumerate(g.op):
        lv0 = g.level[i] == 0
        a = g.args[i]
        if op in ("time", "state", "param") or i in plan.fused:
            continue
        if i in plan.roots:  # a chain of linear nodes: one expression
            primal, lane_lines = _linear_code(tm, plan, i, seeded)
            jet_blocks.append([primal])
            jet_rows.append((i,))
            if seeded[i]:
                dual_blocks.append(lane_lines)
                dual_rows.append((i,))
            continue
        if op == "const":
            init_lines.append(f"    c[{i}, 0] = {_lit(g.value[i])}")
            continue
        if op in ("add", "sub"):
            emit(lv0, f"{op}(c, {i}, {a[0]}, {a[1]}, @K)",
                 f"{op}_d(c, d, nd, {i}, {a[0]}, {a[1]}, @K)")
        elif op == "neg":
            emit(lv0, f"neg(c, {i}, {a[0]}, @K)", f"neg_d(c, d, nd, {i}, {a[0]}, @K)")
        elif op == "mul":
            x, y = a
            if not lv0 and g.level[y] == 0:
                emit(False, f"scale(c, {i}, {x}, {y}, @K)",
                     f"scale_d(c, d, nd, {i}, {x}, {y}, @K)")
            elif not lv0 and g.level[x] == 0:
                emit(False, f"scale(c, {i}, {y}, {x}, @K)",
                     f"scale_d(c, d, nd, {i}, {y}, {x}, @K)")
            else:
                emit(lv0, f"mul(c, {i}, {x}, {y}, @K)", f"mul_d(c, d, nd, {i}, {x}, {y}, @K)")
        elif op == "div":
            x, y = a
            fn = "div_const" if (lv0 or g.level[y] == 0) else "div"
            emit(lv0, f"{fn}(c, {i}, {x}, {y}, @K)", f"{fn}_d(c, d, nd, {i}, {x}, {y}, @K)")
        elif op in ("square", "sqrt", "exp", "log"):
            emit(lv0, f"{op}(c, {i}, {a[0]}, @K)", f"{op}_d(c, d, nd, {i}, {a[0]}, @K)")
        elif op == "pow":
            al = _lit(g.value[i])
            emit(lv0, f"power(c, {i}, {a[0]}, {al}, @K)",
                 f"power_d(c, d, nd, {i}, {a[0]}, {al}, @K)")
        elif op in ("sin", "cos"):
            if i in done_pairs:
                continue
            s_row, c_row = (i, partner[i]) if op == "sin" else (partner[i], i)
            done_pairs.update((s_row, c_row))
            emit(lv0, f"sincos(c, {s_row}, {c_row}, {a[0]}, @K)",
                 f"sincos_d(c, d, nd, {s_row}, {c_row}, {a[0]}, @K)", covers=(s_row, c_row))
        elif op in ("tan", "tanh"):
            sg = "1.0" if op == "tan" else "-1.0"
            emit(lv0, f"tan_like(c, {i}, {hidden[i]}, {a[0]}, {sg}, @K)",
                 f"tan_like_d(c, d, nd, {i}, {hidden[i]}, {a[0]}, {sg}, @K)")
        elif op == "atan":
            emit(lv0, f"atan(c, {i}, {hidden[i]}, {a[0]}, @K)",
                 f"atan_d(c, d, nd, {i}, {hidden[i]}, {a[0]}, @K)")
        elif op == "atan2":
            emit(lv0, f"atan2(c, {i}, {hidden[i]}, {a[0]}, {a[1]}, @K)",
                 f"atan2_d(c, d, nd, {i}, {hidden[i]}, {a[0]}, {a[1]}, @K)")
        elif op == "sgnsq":
            if lv0:
                emit(True, f"sgnsq(c, {i}, {a[0]}, 1.0 if c[{a[0]}, 0] >= 0.0 else -1.0, 0)",
                     f"sgnsq_d(c, d, nd, {i}, {a[0]}, 1.0 if c[{a[0]}, 0] >= 0.0 else -1.0, 0)")
            else:
                j = switch_index[i]
                sq = square_of.get(a[0], n)
                if sq < i and (i not in top_d or sq in top_d):
                    # the derivatives of x^2 at this order are already there
                    dual = f"sgnsq_sq_d(c, d, nd, {i}, {sq}, sw[{j}], k)"
                else:
                    dual = f"sgnsq_d(c, d, nd, {i}, {a[0]}, sw[{j}], k)"
                emit(False, f"sgnsq(c, {i}, {a[0]}, sw[{j}], k)", dual,
                     pre=f"if k == 0: sw[{j}] = choose_sign(c[{a[0]}, 0], sw[{j}], lock[{j}])")
        elif op == "where":
            cnd, x, y = a
            if lv0:
                sgn = f"1.0 if c[{cnd}, 0] > 0.0 else -1.0"
                emit(True, f"select(c, {i}, {x}, {y}, {sgn}, 0)",
                     f"select_d(c, d, nd, {i}, {x}, {y}, {sgn}, 0)")
            else:
                j = switch_index[i]
                emit(False, f"select(c, {i}, {x}, {y}, sw[{j}], k)",
                     f"select_d(c, d, nd, {i}, {x}, {y}, sw[{j}], k)",
                     pre=f"if k == 0: sw[{j}] = choose_sign(c[{cnd}, 0], sw[{j}], lock[{j}])")
        else:  # pragma: no cover - every op of expr.OPS is handled above
            raise ModelDefinitionError(f"no recurrence for operation {op!r} (node {i})")

    state_rows = [*tm.state_nodes, *quad_rows]
    rhs_rows = [*tm.rhs_nodes, *tm.cost_nodes]
    upd: list[str] = []
    for s_row, f_row in zip(state_rows, rhs_rows, strict=True):
        upd.append(f"        c[{s_row}, k + 1] = c[{f_row}, k] * inv")
    # the states' next order, X(k+1) = F(k) / (k+1), as the last block of the
    # derivatives' chunks (so per group of lanes, like the recurrences)
    dual_blocks.append(["    inv = 1.0 / (k + 1)", *(
        f"    integ_d(c, d, nd, I64({s_row}), I64({f_row}), inv, k)"
        for s_row, f_row in zip(state_rows, rhs_rows, strict=True))])
    dual_rows.append(())

    nev = len(tm.event_nodes)
    needs_last = 1 if (nev or switches) else 0

    # numba's compile time grows faster than linearly with a function's size:
    # the recurrence is split into chunk functions of a few dozen nodes each
    chunk_src: list[str] = []

    def chunks(blocks: list[list[str]], name: str, args: str,
               size: int = _CHUNK_NODES) -> list[str]:
        calls = []
        for n_chunk, start in enumerate(range(0, len(blocks), size)):
            body_lines = [ln for blk in blocks[start:start + size] for ln in blk]
            chunk_src.extend(["", "", "@njit(cache=True)",
                              f"def {name}{n_chunk}({args}):", *body_lines])
            calls.append(f"{name}{n_chunk}({args})")
        return calls

    calls = chunks(jet_blocks, "_jet_part", "c, k, sw, lock")
    tcalls = chunks([b for b, r in zip(jet_blocks, jet_rows, strict=True) if top_p & set(r)],
                    "_jet_top_part", "c, k, sw, lock")
    # the derivatives: every chunk once per lane-group width (its recurrences
    # called at that width, so that they are small enough to be inlined), and
    # the directions covered by groups, widest first
    top_blocks = [b for b, r in zip(dual_blocks, dual_rows, strict=True) if top_d & set(r)]

    def at_width(blocks: list[list[str]], w: int) -> list[list[str]]:
        # a call of a derivative recurrence at width w, or a fused chain's
        # lines with lane markers written out for the w lanes
        return [[out for ln in b for out in (
            _expand(ln, w) if "@" in ln else [_DUAL_CALL.sub(rf"\g<1>{w}(c, d, m, ", ln)])]
            for b in blocks]

    def group_calls(calls: list[str], ind: str) -> list[str]:
        return [f"{ind}{cl.replace('(c, d, m, k,', '(c, d, np.uint64(m), k,')}"
                for cl in calls]

    def by_groups(blocks: list[list[str]], name: str, ind: str) -> list[str]:
        """Calls of the chunks of blocks on every group of lanes."""
        if not blocks:
            return []
        calls = {w: chunks(at_width(blocks, w), f"{name}{w}_", "c, d, m, k, sw")
                 for w in WIDTHS}
        lines = [f"{ind}m = 0"]
        for w in WIDTHS:
            lines += [f"{ind}while nd - m >= {w}:", *group_calls(calls[w], ind + "    "),
                      f"{ind}    m += {w}"]
        return lines

    dcalls = by_groups(dual_blocks, "_jet_d_part", "        ")
    dtcalls = by_groups(top_blocks, "_jet_d_top_part", "    ")

    i64 = "dtype=np.int64"
    src = [
        "",
        "# ==== generated for this model ====",
        f"N_ROWS = {rows}",
        f"NX = {len(state_rows)}",
        f"NX_CTRL = {tm.n_states}",
        f"TIME_ROW = {tm.time_node}",
        f"STATE_ROWS = np.array({state_rows!r}, {i64})",
        f"PARAM_ROWS = np.array({list(tm.param_nodes)!r}, {i64})",
        f"NSW = {len(switches)}",
        f"SW_ROWS = np.array({sw_cond_rows!r}, {i64})",
        f"NEV = {nev}",
        f"EV_ROWS = np.array({list(tm.event_nodes)!r}, {i64})",
        "EV_DIR = np.zeros(NEV, dtype=np.int64)",
        "EV_TERM = np.zeros(NEV, dtype=np.int64)",
        f"KMAX_EXTRA = {needs_last}",
        "I64 = np.int64",
        "",
        "",
        "@njit(cache=True)",
        "def _init_consts(c, d, nd):",
        *(init_lines or ["    pass"]),
        *chunk_src,
        "",
        "",
        "@njit(cache=True)",
        "def _jet(c, order, sw, lock):",
        "    for k in range(order):",
        *("        " + cl for cl in calls),
        "        inv = 1.0 / (k + 1)",
        *upd,
        "    k = order",
        *("    " + cl for cl in tcalls),
        "",
        "",
        "@njit(cache=True)",
        "def _jet_d(c, d, nd, order, sw):",
        "    for k in range(order):",
        *dcalls,
        "    k = order",
        *dtcalls,
        "",
    ]
    return "\n".join(src), rows, len(switches)


def build_kernel(tm: TracedModel, event_dirs: tuple[int, ...] = (),
                 event_terminal: tuple[bool, ...] = ()) -> Kernel:
    """Generate, write (once) and import the kernel module of a traced model."""
    body, n_rows, n_sw = _generate(tm)
    nev = len(tm.event_nodes)
    body += (f"EV_DIR = np.array({list(event_dirs)!r}, dtype=np.int64)\n"
             f"EV_TERM = np.array({[int(b) for b in event_terminal]!r}, dtype=np.int64)\n")
    if len(event_dirs) != nev or len(event_terminal) != nev:
        raise ValueError("one direction and one terminal flag per event are needed")
    driver = (_HERE / "_driver.py").read_text()
    recs = (_HERE / "_recurrences.py").read_text() + (_HERE / "_duals.py").read_text()
    text = driver + body
    digest = hashlib.sha256(
        (text + recs + numba.__version__ + sys.version).encode()).hexdigest()[:24]
    name = f"dtk_{digest}"
    cache = kernel_cache_dir()
    cache.mkdir(parents=True, exist_ok=True)
    path = cache / f"{name}.py"
    from_cache = path.exists() and (cache / "__pycache__").is_dir() and any(
        (cache / "__pycache__").glob(f"{name}.*"))
    if not path.exists():
        fd, tmp = tempfile.mkstemp(dir=cache, prefix=f".{name}", suffix=".tmp")
        with os.fdopen(fd, "w") as fh:
            fh.write(text)
        os.replace(tmp, path)
    module = _LOADED.get(name)
    if module is None:
        spec = importlib.util.spec_from_file_location(name, path)
        if spec is None or spec.loader is None:  # pragma: no cover
            raise ImportError(f"cannot load the kernel module {path}")
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
        _LOADED[name] = module
    return Kernel(module=module, path=path, n_rows=n_rows, n_states=tm.n_states,
                  n_quadratures=len(tm.cost_nodes), n_params=tm.n_params,
                  n_switches=n_sw, n_events=nev, from_cache=from_cache)
