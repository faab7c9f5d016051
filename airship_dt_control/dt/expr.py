"""Traced expressions: the spectrum type a model is written over.

A model right-hand side f(t, x, u, p) is an ordinary Python function. Called on
floats it evaluates the equations; called on :class:`Expr` values it records a
directed acyclic graph of elementary operations (with common subexpressions
merged and constants folded). Each elementary operation has a differential
transformation (the paper's eqs. 1-3): a recurrence that gives the k-th
spectral coefficient of the result from the coefficients 0..k of its
arguments. :mod:`.codegen` turns the graph into a compiled recurrence, the
spectral model of eq. 9.

The functions of this module (:func:`sin`, :func:`sqrt`, :func:`sign_square`,
:func:`where`, ...) dispatch on their argument: on an :class:`Expr` they trace,
on a float they compute with :mod:`math`, on a NumPy array with NumPy. Physics
written with them therefore runs unchanged on floats and on spectra.

Operations that have no transformation (``abs``, comparisons, ``bool``,
``floor``, ...) raise :class:`~.errors.NonAnalyticOperationError` (a
``TypeError``) naming the operation and the analytic form to use instead.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .errors import NonAnalyticOperationError

__all__ = [
    "Expr",
    "Graph",
    "Scalar",
    "atan",
    "atan2",
    "cos",
    "exp",
    "log",
    "power",
    "sign_square",
    "sin",
    "sqrt",
    "square",
    "tan",
    "tanh",
    "where",
]

#: Operations of the graph, with their arity. Leaves: state, time, param, const.
OPS: dict[str, int] = {
    "state": 0, "time": 0, "param": 0, "const": 0,
    "add": 2, "sub": 2, "mul": 2, "div": 2, "neg": 1,
    "square": 1, "sqrt": 1, "exp": 1, "log": 1,
    "sin": 1, "cos": 1, "tan": 1, "tanh": 1, "atan": 1, "atan2": 2,
    "pow": 1,      # real constant exponent in Node.value
    "sgnsq": 1,    # x|x|, sign fixed over a step; the sign change is an event
    "where": 3,    # where(cond, a, b): a if cond > 0 else b; switch is an event
}

#: Operations whose branch is chosen at the start of a step and whose switch
#: (the zero of the first argument) ends the step: the engine never lets a
#: series cross a kink.
SWITCHING_OPS = ("sgnsq", "where")


@dataclass
class Graph:
    """The graph of one traced model: nodes in topological order.

    ``op[i]``, ``args[i]`` and ``value[i]`` describe node i; ``value`` is the
    constant of a ``const`` node, the exponent of ``pow``, or the index of a
    ``state`` / ``param`` leaf. ``level[i]`` is 0 for nodes constant within a
    step (literals, parameters and functions of them only) and 1 for nodes that
    vary with time.
    """

    op: list[str] = field(default_factory=list)
    args: list[tuple[int, ...]] = field(default_factory=list)
    value: list[float] = field(default_factory=list)
    level: list[int] = field(default_factory=list)
    _index: dict[tuple[Any, ...], int] = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.op)

    def node(self, op: str, args: tuple[int, ...] = (), value: float = 0.0) -> int:
        """Return the index of the node (op, args, value), adding it if new (CSE)."""
        if op in ("add", "mul") and args[0] > args[1]:
            args = (args[1], args[0])  # commutative: one canonical order
        key = (op, args, float(value))
        found = self._index.get(key)
        if found is not None:
            return found
        idx = len(self.op)
        self.op.append(op)
        self.args.append(args)
        self.value.append(float(value))
        if op in ("state", "time"):
            lvl = 1
        elif op in ("param", "const"):
            lvl = 0
        else:
            lvl = max(self.level[a] for a in args)
        self.level.append(lvl)
        self._index[key] = idx
        return idx

    def const(self, c: float) -> int:
        """Index of the literal constant c."""
        return self.node("const", (), float(c))

    def is_const(self, i: int) -> bool:
        return self.op[i] == "const"


Scalar = float | int | np.floating


def _noanalytic(what: str, instead: str) -> NonAnalyticOperationError:
    return NonAnalyticOperationError(
        f"the DT engine cannot transform {what}: it is not analytic on a traced "
        f"expression; {instead}"
    )


class Expr:
    """A traced value: one node of a :class:`Graph`.

    Supports ``+ - * /`` with constants and other expressions, ``**`` with an
    integer or real constant exponent (or an expression exponent, through
    exp and log), and the functions of this module.
    """

    __slots__ = ("g", "i")
    __array_priority__ = 1000.0

    def __init__(self, g: Graph, i: int) -> None:
        self.g = g
        self.i = i

    # -- helpers --------------------------------------------------------
    def _wrap(self, other: Any) -> Expr:
        if isinstance(other, Expr):
            if other.g is not self.g:
                raise ValueError("expressions from two different traced models were combined")
            return other
        if isinstance(other, (int, float, np.floating, np.integer)) and not isinstance(
            other, bool
        ):
            return Expr(self.g, self.g.const(float(other)))
        raise NonAnalyticOperationError(
            f"the DT engine cannot combine a traced expression with a value of type "
            f"{type(other).__name__!r}; use floats or traced expressions"
        )

    def _cval(self) -> float | None:
        return self.g.value[self.i] if self.g.op[self.i] == "const" else None

    # -- arithmetic ---------------------------------------------------------
    def __add__(self, other: Any) -> Expr:
        return _binary("add", self, self._wrap(other))

    def __radd__(self, other: Any) -> Expr:
        return _binary("add", self._wrap(other), self)

    def __sub__(self, other: Any) -> Expr:
        return _binary("sub", self, self._wrap(other))

    def __rsub__(self, other: Any) -> Expr:
        return _binary("sub", self._wrap(other), self)

    def __mul__(self, other: Any) -> Expr:
        return _binary("mul", self, self._wrap(other))

    def __rmul__(self, other: Any) -> Expr:
        return _binary("mul", self._wrap(other), self)

    def __truediv__(self, other: Any) -> Expr:
        return _binary("div", self, self._wrap(other))

    def __rtruediv__(self, other: Any) -> Expr:
        return _binary("div", self._wrap(other), self)

    def __neg__(self) -> Expr:
        c = self._cval()
        if c is not None:
            return Expr(self.g, self.g.const(-c))
        if self.g.op[self.i] == "neg":
            return Expr(self.g, self.g.args[self.i][0])
        return Expr(self.g, self.g.node("neg", (self.i,)))

    def __pos__(self) -> Expr:
        return self

    def __pow__(self, exponent: Any) -> Expr:
        return power(self, exponent)

    def __rpow__(self, base: Any) -> Expr:
        b = self._wrap(base)
        bc = b._cval()
        if bc is not None and bc > 0.0:
            return exp(self * math.log(bc))
        return exp(self * log(b))

    # -- what has no transformation ---------------------------------------------
    def __abs__(self) -> Expr:
        raise _noanalytic("abs()", "write x|x| as sign_square(x), or split the step "
                          "with where(x, x, -x)")

    def __bool__(self) -> bool:
        raise _noanalytic("a truth test (if/and/or/comparison result)",
                          "branch with where(cond, a, b), which switches at an event")

    def _compare(self, other: Any) -> bool:
        raise _noanalytic("a comparison (<, <=, >, >=)",
                          "branch with where(cond, a, b), which switches at an event")

    __lt__ = __le__ = __gt__ = __ge__ = _compare

    def __eq__(self, other: object) -> bool:
        raise _noanalytic("an equality test", "compare the float evaluation instead")

    def __ne__(self, other: object) -> bool:
        raise _noanalytic("an inequality test", "compare the float evaluation instead")

    __hash__ = object.__hash__

    def __float__(self) -> float:
        raise _noanalytic("float() conversion", "keep the value symbolic")

    def __int__(self) -> int:
        raise _noanalytic("int() conversion", "keep the value symbolic")

    def __floor__(self) -> Expr:
        raise _noanalytic("floor()", "no rounding is analytic")

    def __ceil__(self) -> Expr:
        raise _noanalytic("ceil()", "no rounding is analytic")

    def __round__(self, ndigits: int | None = None) -> Expr:
        raise _noanalytic("round()", "no rounding is analytic")

    def __trunc__(self) -> Expr:
        raise _noanalytic("trunc()", "no rounding is analytic")

    def __mod__(self, other: Any) -> Expr:
        raise _noanalytic("the modulo operator %", "no remainder is analytic")

    def __floordiv__(self, other: Any) -> Expr:
        raise _noanalytic("floor division //", "use / ")

    def __array_ufunc__(self, ufunc: Any, method: str, *inputs: Any, **kwargs: Any) -> Any:
        fn = _UFUNCS.get(ufunc.__name__) if method == "__call__" else None
        if fn is None:
            raise NonAnalyticOperationError(
                f"the DT engine cannot transform numpy.{ufunc.__name__} "
                f"({method}) on a traced expression; use the functions of "
                f"airship_dt_control.dt (sin, cos, sqrt, exp, log, atan2, ...)"
            )
        return fn(*inputs)

    def __repr__(self) -> str:
        return f"Expr({self.g.op[self.i]}#{self.i})"


def _binary(op: str, a: Expr, b: Expr) -> Expr:
    g = a.g
    ca, cb = a._cval(), b._cval()
    if ca is not None and cb is not None:  # constant folding
        if op == "add":
            return Expr(g, g.const(ca + cb))
        if op == "sub":
            return Expr(g, g.const(ca - cb))
        if op == "mul":
            return Expr(g, g.const(ca * cb))
        return Expr(g, g.const(ca / cb))
    if op == "add":
        if ca == 0.0:
            return b
        if cb == 0.0:
            return a
    elif op == "sub":
        if cb == 0.0:
            return a
        if ca == 0.0:
            return -b
        if a.i == b.i:
            return Expr(g, g.const(0.0))
    elif op == "mul":
        if ca == 0.0 or cb == 0.0:
            return Expr(g, g.const(0.0))
        if ca == 1.0:
            return b
        if cb == 1.0:
            return a
        if ca == -1.0:
            return -b
        if cb == -1.0:
            return -a
        if a.i == b.i:
            return Expr(g, g.node("square", (a.i,)))
    elif op == "div":
        if cb == 1.0:
            return a
        if ca == 0.0:
            return Expr(g, g.const(0.0))
        if cb is not None:
            return _binary("mul", a, Expr(g, g.const(1.0 / cb)))
    return Expr(g, g.node(op, (a.i, b.i)))


def _unary(op: str, a: Expr, fold: Callable[[float], float], value: float = 0.0) -> Expr:
    c = a._cval()
    if c is not None:
        return Expr(a.g, a.g.const(fold(c)))
    return Expr(a.g, a.g.node(op, (a.i,), value))


def _is_array(x: Any) -> bool:
    return isinstance(x, np.ndarray)


# --- the elementary functions, dispatching on the argument's type ----------------


def sqrt(x: Any) -> Any:
    """Square root; its recurrence needs x(0) > 0 on every step."""
    if isinstance(x, Expr):
        return _unary("sqrt", x, math.sqrt)
    return np.sqrt(x) if _is_array(x) else math.sqrt(x)


def exp(x: Any) -> Any:
    """Exponential."""
    if isinstance(x, Expr):
        return _unary("exp", x, math.exp)
    return np.exp(x) if _is_array(x) else math.exp(x)


def log(x: Any) -> Any:
    """Natural logarithm; needs x > 0."""
    if isinstance(x, Expr):
        return _unary("log", x, math.log)
    return np.log(x) if _is_array(x) else math.log(x)


def sin(x: Any) -> Any:
    """Sine (its recurrence is computed together with the cosine of x)."""
    if isinstance(x, Expr):
        return _unary("sin", x, math.sin)
    return np.sin(x) if _is_array(x) else math.sin(x)


def cos(x: Any) -> Any:
    """Cosine (its recurrence is computed together with the sine of x)."""
    if isinstance(x, Expr):
        return _unary("cos", x, math.cos)
    return np.cos(x) if _is_array(x) else math.cos(x)


def tan(x: Any) -> Any:
    """Tangent, through w' = x'(1 + w^2)."""
    if isinstance(x, Expr):
        return _unary("tan", x, math.tan)
    return np.tan(x) if _is_array(x) else math.tan(x)


def tanh(x: Any) -> Any:
    """Hyperbolic tangent, through w' = x'(1 - w^2)."""
    if isinstance(x, Expr):
        return _unary("tanh", x, math.tanh)
    return np.tanh(x) if _is_array(x) else math.tanh(x)


def atan(x: Any) -> Any:
    """Arc tangent, through w'(1 + x^2) = x'."""
    if isinstance(x, Expr):
        return _unary("atan", x, math.atan)
    return np.arctan(x) if _is_array(x) else math.atan(x)


def atan2(y: Any, x: Any) -> Any:
    """Four-quadrant arc tangent of y/x, through w'(x^2 + y^2) = x y' - y x'."""
    if isinstance(y, Expr) or isinstance(x, Expr):
        ref = y if isinstance(y, Expr) else x
        ye, xe = ref._wrap(y), ref._wrap(x)
        cy, cx = ye._cval(), xe._cval()
        if cy is not None and cx is not None:
            return Expr(ref.g, ref.g.const(math.atan2(cy, cx)))
        return Expr(ref.g, ref.g.node("atan2", (ye.i, xe.i)))
    if _is_array(y) or _is_array(x):
        return np.arctan2(y, x)
    return math.atan2(y, x)


def square(x: Any) -> Any:
    """x^2 (a self-convolution: half the work of a general product)."""
    if isinstance(x, Expr):
        return _unary("square", x, lambda c: c * c)
    return x * x


def sign_square(x: Any) -> Any:
    """x|x|: quadratic drag. On a step it is sign(x(t0)) x^2, analytic; the
    engine ends the step where x changes sign (an implicit event)."""
    if isinstance(x, Expr):
        return _unary("sgnsq", x, lambda c: c * abs(c))
    return x * np.abs(x) if _is_array(x) else x * abs(x)


def where(cond: Any, if_positive: Any, otherwise: Any) -> Any:
    """``if_positive`` where cond > 0, else ``otherwise``.

    On a step the branch is chosen from the sign of cond at the step's start
    and held; the engine ends the step where cond crosses zero (an implicit
    event), so saturations and rate limits switch exactly, never smoothed.
    """
    exprs = [v for v in (cond, if_positive, otherwise) if isinstance(v, Expr)]
    if exprs:
        ref = exprs[0]
        c, a, b = ref._wrap(cond), ref._wrap(if_positive), ref._wrap(otherwise)
        cc = c._cval()
        if cc is not None:
            return a if cc > 0.0 else b
        if a.i == b.i:
            return a
        return Expr(ref.g, ref.g.node("where", (c.i, a.i, b.i)))
    if _is_array(cond) or _is_array(if_positive) or _is_array(otherwise):
        return np.where(np.asarray(cond) > 0.0, if_positive, otherwise)
    return if_positive if cond > 0.0 else otherwise


def power(x: Any, exponent: Any) -> Any:
    """x ** exponent.

    An integer exponent becomes products (exact, valid through x = 0); a real
    constant exponent uses the power recurrence (needs x(0) != 0 on each step);
    an expression exponent becomes exp(exponent * log(x)).
    """
    if isinstance(exponent, Expr):
        if isinstance(x, Expr):
            return exp(exponent * log(x))
        return exponent.__rpow__(x)
    if not isinstance(x, Expr):
        return np.power(x, exponent) if _is_array(x) else x ** exponent
    if isinstance(exponent, (bool,)) or not isinstance(
        exponent, (int, float, np.integer, np.floating)
    ):
        raise NonAnalyticOperationError(
            f"the DT engine cannot raise a traced expression to a value of type "
            f"{type(exponent).__name__!r}"
        )
    e = float(exponent)
    c = x._cval()
    if c is not None:
        return Expr(x.g, x.g.const(c ** e))
    if e.is_integer() and abs(e) <= 64:
        n = int(e)
        if n == 0:
            return Expr(x.g, x.g.const(1.0))
        result = _int_power(x, abs(n))
        return 1.0 / result if n < 0 else result
    if e == 0.5:
        return sqrt(x)
    return Expr(x.g, x.g.node("pow", (x.i,), e))


def _int_power(x: Expr, n: int) -> Expr:
    """x^n for n >= 1 by binary powering (squares and products)."""
    if n == 1:
        return x
    half = _int_power(x, n // 2)
    sq = square(half)
    return sq * x if n % 2 else sq


_UFUNCS: dict[str, Callable[..., Any]] = {
    "sin": sin, "cos": cos, "tan": tan, "tanh": tanh, "arctan": atan,
    "arctan2": atan2, "exp": exp, "log": log, "sqrt": sqrt, "square": square,
    "add": lambda a, b: a + b, "subtract": lambda a, b: a - b,
    "multiply": lambda a, b: a * b, "true_divide": lambda a, b: a / b,
    "divide": lambda a, b: a / b, "negative": lambda a: -a,
    "power": power, "positive": lambda a: a,
}
