"""Replay check: re-run the controller on a recorded bag's states, compare with its commands.

``replay_check BAG [--controller dt|baseline|pkg.mod:factory] [--scenario F] [--tolerance T]
[--max-cycles N]``

Reads /airship/odom, /airship/actuators, /airship/wind and /airship/events from the bag
(airship_sim.bag.reader; CDR deserialized with rclpy.serialization into the same message
classes the nodes use, so the conversions are the nodes' own), rebuilds each tick's model state
exactly as the controller node does, calls a fresh controller of the same kind in stamp order
(once per stamp: a state the simulator re-published while it waited counts once), and compares
its commands with the recorded /airship/actuator_cmd of the same stamp. Controller and
scenario default to what the bag's summary.json names (else dt / the default landing). Prints
the max absolute difference per entry; exit 0 when it is within ``--tolerance``, 1 otherwise,
2 on bad input.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from airship_sim.bag.errors import BagError
from airship_sim.bag.reader import BagReader
from airship_sim.ros import messages as m
from airship_sim.scenario import Scenario, load_scenario

from .controller_node import StatePairing, ballast_dropped, model_state
from .controllers import ControllerAdapter, build_controller, control_info

__all__ = ["main", "replay"]


def _deserializer() -> Any:
    from rclpy.serialization import deserialize_message

    from airship_sim.ros.common import import_message_type

    cache: dict[str, Any] = {}

    def des(data: bytes, msgtype: str) -> Any:
        if msgtype not in cache:
            cache[msgtype] = import_message_type(msgtype)
        return deserialize_message(data, cache[msgtype])

    return des


def replay(bag: str | Path, controller: str, scenario: Scenario,
           max_cycles: int | None = None) -> dict[str, Any]:
    """Re-run ``controller`` on the bag's states; the comparison as a dict (max_abs_diff per
    entry and overall, cycles compared, ticks without a recorded command)."""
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
    adapter = ControllerAdapter(build_controller(controller, scenario), path_every=0)
    period_ns = int(round(1e9 / scenario.control_rate_hz))
    dropped = False
    diffs = dict.fromkeys(m.COMMAND_NAMES, 0.0)
    compared = missing = 0
    for ns, parts in states:
        if max_cycles is not None and compared >= max_cycles:
            break
        body, act, wind = parts["odom"], parts["act"], parts["wind"]
        t = ns * 1e-9
        if not (body.finite() and act.finite()):
            continue
        dropped = ballast_dropped(scenario, t, -body.z_e,
                                  dropped or any(td <= t for td in drops))
        info = control_info(scenario, t, int(round(ns / period_ns)), dropped, *wind)
        res = adapter(t, model_state(body, act), info)
        rec = recorded.get(ns)
        if rec is None:
            missing += 1
            continue
        compared += 1
        for name, a, b in zip(m.COMMAND_NAMES, res.command.values(), rec.values(), strict=True):
            d = abs(a - b) if math.isfinite(a) and math.isfinite(b) else math.inf
            diffs[name] = max(diffs[name], d)
    return {"bag": str(reader.path), "controller": controller, "cycles_compared": compared,
            "states_without_command": missing, "max_abs_diff": max(diffs.values(), default=0.0),
            "max_abs_diff_by_entry": diffs}


def main(argv: Sequence[str] | None = None) -> int:
    """Console script ``replay_check`` (see the module docstring)."""
    ap = argparse.ArgumentParser(prog="replay_check", description=__doc__.split("\n")[0])
    ap.add_argument("bag", help="bag folder (with metadata.yaml)")
    ap.add_argument("--controller", default="", help="dt | baseline | package.module:factory")
    ap.add_argument("--scenario", default="", help="scenario YAML")
    ap.add_argument("--tolerance", type=float, default=1e-9, help="max |difference| allowed")
    ap.add_argument("--max-cycles", type=int, default=None, help="compare at most this many")
    a = ap.parse_args(argv)
    from airship_sim.ros.simulator_node import resolve_scenario

    summary: dict[str, Any] = {}
    sp = Path(a.bag) / "summary.json"
    if sp.is_file():
        summary = json.loads(sp.read_text(encoding="utf-8"))
    controller = a.controller or summary.get("controller") or "dt"
    scen = a.scenario or summary.get("scenario_file") or ""
    try:
        scenario = load_scenario(resolve_scenario(scen))
        result = replay(a.bag, controller, scenario, a.max_cycles)
    except (BagError, ValueError, OSError) as exc:
        print(f"replay_check: error: {exc}", file=sys.stderr)
        return 2
    if result["cycles_compared"] == 0:
        print(f"replay_check: error: no recorded command matches a state in {a.bag}",
              file=sys.stderr)
        return 2
    for k, v in result["max_abs_diff_by_entry"].items():
        print(f"  {k:16s} max |diff| {v:.3e}")
    ok = result["max_abs_diff"] <= a.tolerance
    print(f"replay_check: {result['cycles_compared']} cycles, max |diff| "
          f"{result['max_abs_diff']:.3e} {'<=' if ok else '>'} tolerance {a.tolerance:g}: "
          f"{'OK' if ok else 'MISMATCH'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
