"""Replay check: re-run the controller on a recorded bag's states, compare with its commands.

``replay_check BAG [--controller dt|baseline|pkg.mod:factory] [--scenario F]
[--tolerance T | --perturbations N --perturbation R --safety-factor F --seed S]
[--max-tolerance M] [--max-cycles N]``

Reads /airship/odom, /airship/actuators, /airship/wind and /airship/events from the bag
(airship_sim.bag.reader; CDR deserialized with rclpy.serialization into the same message
classes the nodes use, so the conversions are the nodes' own), rebuilds each tick's model
state exactly as the controller node does, calls a fresh controller of the same kind in stamp
order (once per stamp: a state the simulator re-published while it waited counts once), and
compares its commands with the recorded /airship/actuator_cmd of the same stamp, over every
cycle of the landing (``--max-cycles`` to stop earlier). Controller and scenario default to
what the bag's summary.json names (else dt / the default landing).

Tolerance. The bag's states are bits, the same on every machine; what differs between the
recording machine and the replaying one is the controller's arithmetic: glibc's libm picks
FMA/AVX variants of exp, sin, pow, ... per CPU (last-bit differences), OpenBLAS picks
CPU-specific kernels for np.linalg and matmul (other summation orders), NumPy dispatches
its own SIMD loops per CPU, and numba compiles the DT kernels for the host CPU (its cache is
keyed by CPU name and features: other vector widths, and other roundings wherever the
compiler may contract a multiply-add; the engine writes its derivative recurrences' fma
out, which rounds once on every CPU, but the libm calls remain).
These are differences of a few units in the last place inside the controller, amplified
by its own conditioning (Newton/KKT solves, the warm start carried from cycle to cycle).
So the tolerance is derived from the controller itself: the replay is run again
``--perturbations`` times (default 5) with every recorded state entry and the wind scaled by
(1 + r u), u uniform in [-1, 1] from a seeded generator (``--seed``), r log-spaced from
``--perturbation`` (default 1e-14, about 45 units in the last place) down to a tenth of it
(1e-15, about 5 units). The command changes this causes are not proportional to r: any
perturbation sends the solver's iterations down another path, which ends elsewhere within
its convergence tolerance, and that spread is what a different CPU causes too; the runs
sample it. The tolerance of each command entry is

    tol = F * (max over runs and cycles |u_perturbed - u_nominal| + eps * max |u_nominal|)

with F = ``--safety-factor`` (default 10: the largest of a few samples of the spread is not
its tail) and eps the double-precision machine epsilon (the second term: a few units in the
last place of an entry the perturbation does not move, such as a constant computed through
libm). The check passes when every entry's max |difference| from the recording is at most
its tolerance. A derived tolerance above ``--max-tolerance`` (default 1e-5, in the
commands' units: rad and 1) means that last-bit differences decide the landing (a discrete
switch within rounding of its threshold): the check cannot tell a reproduction from a
change and fails. ``--tolerance T`` instead compares against a fixed absolute T for every
entry (no perturbed runs; ``--tolerance 0`` for a bag recorded on this machine).

Prints, per entry, the max |difference|, the derived tolerance and the time [s] of the
worst cycle; exit 0 when within tolerance, 1 otherwise, 2 on bad input.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from airship_sim.bag.errors import BagError
from airship_sim.bag.reader import BagReader
from airship_sim.control import ControlInfo
from airship_sim.ros import messages as m
from airship_sim.scenario import Scenario, load_scenario

from .controller_node import StatePairing, ballast_dropped, model_state
from .controllers import ControllerAdapter, build_controller, control_info

__all__ = ["ReplayCycle", "compare", "derive_tolerance", "main", "max_change",
           "perturbation_sizes", "read_cycles", "replay", "run_controller"]

FloatArray = NDArray[np.float64]

#: largest relative size of the state perturbation (about 45 units in the last place); the
#: runs go log-spaced down to a tenth of it
DEFAULT_PERTURBATION = 1e-14
#: perturbed runs behind a derived tolerance
DEFAULT_PERTURBATIONS = 5
#: factor between the perturbed runs' largest command change and the tolerance
DEFAULT_SAFETY_FACTOR = 10.0
#: a derived tolerance above this (rad, 1) means the replay cannot be checked
DEFAULT_MAX_TOLERANCE = 1e-5
EPS = float(np.finfo(float).eps)


@dataclass(frozen=True)
class ReplayCycle:
    """One control tick of a bag: stamp [ns], model state (airship_sim.dynamics.STATE_NAMES,
    SI), the ControlInfo the node built, and the recorded command of that stamp (None when
    the bag has none)."""

    ns: int
    state: FloatArray
    info: ControlInfo
    recorded: m.ActuatorCommand | None


def _deserializer() -> Any:
    from rclpy.serialization import deserialize_message

    from airship_sim.ros.common import import_message_type

    cache: dict[str, Any] = {}

    def des(data: bytes, msgtype: str) -> Any:
        if msgtype not in cache:
            cache[msgtype] = import_message_type(msgtype)
        return deserialize_message(data, cache[msgtype])

    return des


def read_cycles(bag: str | Path, scenario: Scenario) -> list[ReplayCycle]:
    """The bag's control ticks in stamp order (states with non-finite entries left out)."""
    reader = BagReader(bag)
    des = _deserializer()
    recorded: dict[int, m.ActuatorCommand] = {}
    for msg in reader.messages(["/airship/actuator_cmd"]):
        ns, cmd = m.command_from_joint_state(des(msg.data, msg.msgtype))
        recorded.setdefault(ns, cmd)
    topics = [t for t in ("/airship/odom", "/airship/actuators", "/airship/wind",
                          "/airship/events") if t in reader.topics]
    states: list[tuple[int, Any]] = []
    drops: list[float] = []
    pairing = StatePairing()
    seen: set[int] = set()
    for msg in reader.messages(topics):
        obj = des(msg.data, msg.msgtype)
        if msg.topic == "/airship/events":
            ev = m.event_from_string(obj)
            if ev.get("event") == "ballast_drop":
                drops.append(float(ev["t"]))
            continue
        if msg.topic == "/airship/odom":
            ns, val = m.state_from_odometry(obj)
            kind = "odom"
        elif msg.topic == "/airship/actuators":
            ns, val = m.actuators_from_joint_state(obj)
            kind = "act"
        else:
            ns, ug, wg = m.wind_from_vector3(obj)
            kind, val = "wind", (ug, wg)
        if ns in seen:
            continue
        parts = pairing.add(ns, kind, val)
        if parts is not None:
            seen.add(ns)
            states.append((ns, parts))
    states.sort(key=lambda s: s[0])
    period_ns = int(round(1e9 / scenario.control_rate_hz))
    dropped = False
    cycles: list[ReplayCycle] = []
    for ns, parts in states:
        body, act, wind = parts["odom"], parts["act"], parts["wind"]
        t = ns * 1e-9
        if not (body.finite() and act.finite()):
            continue
        dropped = ballast_dropped(scenario, t, -body.z_e,
                                  dropped or any(td <= t for td in drops))
        info = control_info(scenario, t, int(round(ns / period_ns)), dropped, *wind)
        cycles.append(ReplayCycle(ns, model_state(body, act), info, recorded.get(ns)))
    return cycles


def perturbation_sizes(largest: float, n: int) -> list[float]:
    """The relative sizes of ``n`` perturbed runs: log-spaced from ``largest`` down to
    ``largest / 10`` (``[largest]`` for n = 1)."""
    if n <= 1:
        return [float(largest)] * max(n, 0)
    return [float(largest) * 10.0 ** (-k / (n - 1)) for k in range(n)]


def run_controller(cycles: Sequence[ReplayCycle], controller: str, scenario: Scenario,
                   perturbation: float = 0.0, seed: int = 0) -> FloatArray:
    """The commands (rows: cycles, columns: :data:`airship_sim.ros.messages.COMMAND_NAMES`)
    of a fresh ``controller`` called on every cycle in order; with ``perturbation`` r > 0
    each state entry and the wind are scaled by (1 + r u), u uniform in [-1, 1] drawn from
    ``numpy.random.default_rng(seed)``."""
    adapter = ControllerAdapter(build_controller(controller, scenario), path_every=0)
    rng = np.random.default_rng(seed) if perturbation > 0.0 else None
    out = np.empty((len(cycles), len(m.COMMAND_NAMES)))
    for i, c in enumerate(cycles):
        x, info = c.state, c.info
        if rng is not None:
            x = x * (1.0 + perturbation * rng.uniform(-1.0, 1.0, x.shape))
            du, dw = 1.0 + perturbation * rng.uniform(-1.0, 1.0, 2)
            info = dataclasses.replace(info, wind_u=info.wind_u * du, wind_w=info.wind_w * dw)
        res = adapter(c.ns * 1e-9, x, info)
        out[i] = list(res.command.values())
    return out


def _abs_diff(a: FloatArray, b: FloatArray) -> FloatArray:
    """|a - b| entry by entry; where either is not finite, 0 when both are the same value
    (both NaN, or the same infinity) and infinite otherwise."""
    with np.errstate(invalid="ignore"):
        d = np.abs(a - b)
    bad = ~(np.isfinite(a) & np.isfinite(b))
    same = (a[bad] == b[bad]) | (np.isnan(a[bad]) & np.isnan(b[bad]))
    d[bad] = np.where(same, 0.0, math.inf)
    return d


def max_change(nominal: FloatArray, perturbed: Sequence[FloatArray]) -> FloatArray:
    """The largest |perturbed - nominal| of each column (command entry) over the runs of
    ``perturbed`` and the rows (cycles); infinite where a run is not finite and the nominal
    is, or the reverse (see :func:`_abs_diff`)."""
    nominal = np.asarray(nominal, dtype=float)
    change = np.zeros(nominal.shape[1])
    for p in perturbed:
        d = _abs_diff(np.asarray(p, dtype=float), nominal)
        if d.size:
            change = np.maximum(change, d.max(axis=0))
    return change


def derive_tolerance(nominal: FloatArray, perturbed: Sequence[FloatArray],
                     safety_factor: float = DEFAULT_SAFETY_FACTOR) -> FloatArray:
    """The tolerance of each command entry (see the module docstring): ``safety_factor``
    times the sum of the entry's :func:`max_change` and eps times its largest finite
    magnitude. ``nominal`` and each of ``perturbed``: rows cycles, columns entries."""
    nominal = np.asarray(nominal, dtype=float)
    finite = np.where(np.isfinite(nominal), np.abs(nominal), 0.0)
    scale = finite.max(axis=0, initial=0.0)
    return np.asarray(safety_factor * (max_change(nominal, perturbed) + EPS * scale),
                      dtype=float)


def compare(cycles: Sequence[ReplayCycle], controller: str, scenario: Scenario, *,
            tolerance: float | None = None, perturbations: int = DEFAULT_PERTURBATIONS,
            perturbation: float = DEFAULT_PERTURBATION, seed: int = 0,
            safety_factor: float = DEFAULT_SAFETY_FACTOR,
            max_tolerance: float = DEFAULT_MAX_TOLERANCE) -> dict[str, Any]:
    """Re-run ``controller`` on ``cycles`` and compare with the recorded commands.

    With ``tolerance`` None the tolerance is derived (:func:`derive_tolerance` over
    ``perturbations`` runs of :func:`perturbation_sizes` ``(perturbation, perturbations)``,
    seeded ``seed``, ``seed + 1``, ...), else it is ``tolerance``
    for every entry. Returns a dict: cycles_compared, states_without_command,
    max_abs_diff (overall) and per entry (``max_abs_diff_by_entry``), the tolerance per
    entry (``tolerance_by_entry``), the perturbed runs' largest change per entry
    (``sensitivity_by_entry``, empty for a fixed tolerance), the time [s] of each entry's
    worst cycle (``worst_time_by_entry``), ``ill_conditioned`` (entries whose derived
    tolerance exceeds ``max_tolerance``) with ``ill_conditioned_from`` (the time [s] of the
    first cycle at which a perturbed run moved the entry by more than max_tolerance /
    safety_factor) and ``ok``."""
    nominal = run_controller(cycles, controller, scenario)
    have = np.array([c.recorded is not None for c in cycles], dtype=bool)
    rec = np.array([list(c.recorded.values()) if c.recorded is not None
                    else [math.nan] * len(m.COMMAND_NAMES) for c in cycles], dtype=float)
    rec = rec.reshape(len(cycles), len(m.COMMAND_NAMES))
    diff = _abs_diff(nominal[have], rec[have])
    names = list(m.COMMAND_NAMES)
    sensitivity: dict[str, float] = {}
    parted: dict[str, float] = {}
    if tolerance is None:
        runs = [run_controller(cycles, controller, scenario, r, seed + k)
                for k, r in enumerate(perturbation_sizes(perturbation, perturbations))]
        tol = derive_tolerance(nominal[have], [r[have] for r in runs], safety_factor)
        change = max_change(nominal[have], [r[have] for r in runs])
        sensitivity = {n: float(v) for n, v in zip(names, change, strict=True)}
        ill = [n for n, v in zip(names, tol, strict=True) if v > max_tolerance]
        # the first cycle at which a perturbed run moves each ill-conditioned entry beyond
        # max_tolerance / safety_factor (where the landings part)
        per_cycle = np.max([_abs_diff(r, nominal) for r in runs], axis=0)
        t_all = np.array([c.ns * 1e-9 for c in cycles])
        for j, n in enumerate(names):
            if n in ill:
                over = np.nonzero(per_cycle[:, j] > max_tolerance / safety_factor)[0]
                parted[n] = float(t_all[over[0]]) if over.size else math.nan
    else:
        tol = np.full(len(names), float(tolerance))
        ill = []
    max_by = diff.max(axis=0) if diff.size else np.zeros(len(names))
    times = np.array([c.ns * 1e-9 for c in cycles])[have]
    worst = {n: (float(times[int(np.argmax(diff[:, j]))]) if diff.size else math.nan)
             for j, n in enumerate(names)}
    ok = bool(np.all(max_by <= tol)) and not ill
    return {"controller": controller, "cycles_compared": int(have.sum()),
            "states_without_command": int((~have).sum()),
            "max_abs_diff": float(max_by.max(initial=0.0)),
            "max_abs_diff_by_entry": {n: float(v) for n, v in zip(names, max_by, strict=True)},
            "tolerance_by_entry": {n: float(v) for n, v in zip(names, tol, strict=True)},
            "sensitivity_by_entry": sensitivity, "worst_time_by_entry": worst,
            "derived": tolerance is None, "ill_conditioned": ill,
            "ill_conditioned_from": parted, "ok": ok}


def replay(bag: str | Path, controller: str, scenario: Scenario,
           max_cycles: int | None = None, **options: Any) -> dict[str, Any]:
    """:func:`compare` on the bag's cycles (the first ``max_cycles`` with a recorded command
    and the states between them, when given); ``options`` go to :func:`compare`."""
    cycles = read_cycles(bag, scenario)
    if max_cycles is not None:
        kept: list[ReplayCycle] = []
        n = 0
        for c in cycles:
            if n >= max_cycles:
                break
            kept.append(c)
            n += c.recorded is not None
        cycles = kept
    out = compare(cycles, controller, scenario, **options)
    out["bag"] = str(Path(bag))
    return out


def _parser() -> argparse.ArgumentParser:
    doc = __doc__ or ""
    body = doc.partition("\n\n")[2]       # the module docstring after its title line
    ap = argparse.ArgumentParser(prog="replay_check", description=body,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bag", help="bag folder (with metadata.yaml)")
    ap.add_argument("--controller", default="", help="dt | baseline | package.module:factory")
    ap.add_argument("--scenario", default="", help="scenario YAML")
    ap.add_argument("--tolerance", type=float, default=None,
                    help="a fixed max |difference| for every entry instead of the derived "
                         "tolerance (0: exact, for a bag recorded on this machine)")
    ap.add_argument("--perturbations", type=int, default=DEFAULT_PERTURBATIONS,
                    help=f"perturbed runs behind the derived tolerance "
                         f"(default {DEFAULT_PERTURBATIONS})")
    ap.add_argument("--perturbation", type=float, default=DEFAULT_PERTURBATION,
                    help=f"largest relative size r of the state perturbation; the runs go "
                         f"log-spaced down to r/10 "
                         f"(default {DEFAULT_PERTURBATION:g})")
    ap.add_argument("--safety-factor", type=float, default=DEFAULT_SAFETY_FACTOR,
                    help=f"F in tol = F (change + eps |u|) (default {DEFAULT_SAFETY_FACTOR:g})")
    ap.add_argument("--seed", type=int, default=0, help="seed of the perturbations (default 0)")
    ap.add_argument("--max-tolerance", type=float, default=DEFAULT_MAX_TOLERANCE,
                    help="a derived tolerance above this fails the check as ill-conditioned "
                         f"(default {DEFAULT_MAX_TOLERANCE:g})")
    ap.add_argument("--max-cycles", type=int, default=None,
                    help="compare at most this many cycles (default: the whole landing)")
    return ap


def main(argv: Sequence[str] | None = None) -> int:
    """Console script ``replay_check`` (see the module docstring)."""
    ap = _parser()
    a = ap.parse_args(argv)
    if a.perturbations < 1:
        ap.error(f"--perturbations must be at least 1, got {a.perturbations}")
    if not 0.0 < a.perturbation < 1e-6:
        ap.error(f"--perturbation must be in (0, 1e-6), got {a.perturbation:g}")
    if a.safety_factor < 1.0:
        ap.error(f"--safety-factor must be at least 1, got {a.safety_factor:g}")
    if a.tolerance is not None and not a.tolerance >= 0.0:
        ap.error(f"--tolerance must be at least 0, got {a.tolerance:g}")
    from airship_sim.ros.simulator_node import resolve_scenario

    summary: dict[str, Any] = {}
    sp = Path(a.bag) / "summary.json"
    if sp.is_file():
        summary = json.loads(sp.read_text(encoding="utf-8"))
    controller = a.controller or summary.get("controller") or "dt"
    scen = a.scenario or summary.get("scenario_file") or ""
    try:
        scenario = load_scenario(resolve_scenario(scen))
        result = replay(a.bag, controller, scenario, a.max_cycles, tolerance=a.tolerance,
                        perturbations=a.perturbations, perturbation=a.perturbation,
                        seed=a.seed, safety_factor=a.safety_factor,
                        max_tolerance=a.max_tolerance)
    except (BagError, ValueError, OSError) as exc:
        print(f"replay_check: error: {exc}", file=sys.stderr)
        return 2
    if result["cycles_compared"] == 0:
        print(f"replay_check: error: no recorded command matches a state in {a.bag}",
              file=sys.stderr)
        return 2
    how = (f"derived: {a.perturbations} runs at r = {a.perturbation / 10:g}.."
           f"{a.perturbation:g}, F = "
           f"{a.safety_factor:g}" if result["derived"] else "fixed")
    print(f"replay_check: {a.bag}, controller {controller}; tolerance {how}")
    sens = result["sensitivity_by_entry"]
    for k, v in result["max_abs_diff_by_entry"].items():
        tol = result["tolerance_by_entry"][k]
        extra = f"  (perturbed change {sens[k]:.3e})" if k in sens else ""
        print(f"  {k:16s} max |diff| {v:.3e} {'<=' if v <= tol else '> '} tolerance "
              f"{tol:.3e} at t = {result['worst_time_by_entry'][k]:.2f} s{extra}")
    if result["ill_conditioned"]:
        where = ", ".join(f"{k} from t = {v:.2f} s"
                          for k, v in result["ill_conditioned_from"].items())
        print(f"replay_check: ill-conditioned: a relative perturbation of at most "
              f"{a.perturbation:g} moves {where} by more than "
              f"{a.max_tolerance / a.safety_factor:g} (--max-tolerance / F): last-bit "
              f"differences change the landing, and the replay cannot tell a reproduction "
              f"from a change")
    ok = result["ok"]
    worst = max(result["max_abs_diff_by_entry"].items(), key=lambda kv: kv[1])[0]
    print(f"replay_check: {result['cycles_compared']} cycles, max |diff| "
          f"{result['max_abs_diff']:.3e} ({worst}), tolerance "
          f"{result['tolerance_by_entry'][worst]:.3e}: {'OK' if ok else 'MISMATCH'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
