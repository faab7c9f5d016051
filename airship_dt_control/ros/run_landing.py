"""The main job: one landing with simulator, controller and recorder as separate processes.

``run_landing [--scenario F] [--controller dt|baseline|pkg.mod:factory] [--run-name N]
[--realtime] [--timeout S] [--command-timeout S] [--output-dir bags]``

Starts the recorder, the controller and the simulator (``python -m`` with this interpreter),
each with ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST and a ROS_DOMAIN_ID of the run's own (the
user's ROS_DOMAIN_ID when set); the simulator waits until the controller and the recorder
subscribe, runs lock-step (or real time with --realtime) and exits at touchdown. In lock-step the
simulator waits for the first command without a limit and for each later one at most
``--command-timeout`` seconds of wall time (default 30 s with the DT controller, whose cycles
can be long, 2 s otherwise; 0: wait for ever, the run then never depends on wall time) before
it holds the last command. Then the
controller and the recorder get SIGINT, the bag is read back and ``<bag>/summary.json``,
``trajectory.png`` and ``actuators.png`` are written beside it, and a summary printed.

Exit status: 0 touchdown within the scenario's touchdown limits; 1 touchdown outside them or
no touchdown (time limit); 3 wall-clock timeout; 4 a process failed.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import math
import os
import signal
import subprocess
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from airship_sim.bag.reader import BagReader
from airship_sim.scenario import Scenario, load_scenario

__all__ = ["main", "ros_env", "summarize_bag"]

REPO = Path(__file__).resolve().parents[2]
CONFIG = REPO / "msg_configs"
EXIT_OK, EXIT_LIMITS, EXIT_TIMEOUT, EXIT_PROCESS = 0, 1, 3, 4


def ros_env(domain: int | None = None) -> dict[str, str]:
    """The environment of the stack's processes: localhost discovery, the run's domain."""
    env = dict(os.environ)
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    env.pop("ROS_STATIC_PEERS", None)
    if domain is not None:
        env["ROS_DOMAIN_ID"] = str(domain)
    elif not env.get("ROS_DOMAIN_ID"):
        env["ROS_DOMAIN_ID"] = str(5 + os.getpid() % 90)
    env["PYTHONUNBUFFERED"] = "1"
    env["PYTHONPATH"] = os.pathsep.join([str(REPO), env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    return env


def _percentile(values: Sequence[float], q: float) -> float:
    if not values:
        return math.nan
    s = sorted(values)
    i = min(max(q / 100.0 * (len(s) - 1), 0.0), len(s) - 1)
    lo = int(math.floor(i))
    hi = min(lo + 1, len(s) - 1)
    return s[lo] + (s[hi] - s[lo]) * (i - lo)


#: the actuators of summary.json's ``saturated_time_s``
SATURATED = ("side_swivel", "side_lever", "rear_lever", "elevator")


def _finite(text: str) -> float | None:
    try:
        v = float(text)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


def _des(store: Any, msg: Any) -> Any:
    """A bag message deserialized (rosbags' typed message)."""
    return store.deserialize_cdr(msg.data, msg.msgtype)


def summarize_bag(bag: str | os.PathLike[str], scenario: Scenario) -> dict[str, Any]:
    """Figures of a recorded landing: touchdown figures (the events topic); controller cycle
    times (its diagnostics: cycle_ms) and its planned landing time ``landing_time_planned_s``
    [s] (its diagnostics' last finite ``landing_time_planned``, else the scenario's landing
    time); ``actuator_limits_exceeded``, the commands the controller sent outside the
    actuator limits (the simulator's count, before its clamp; in a bag without it, the
    recorded commands outside the limits), ``saturated_time_s`` {side_swivel, side_lever,
    rear_lever, elevator} [s] each actuator spent at a limit and ``swivel_rate_limited_time_s``
    [s] the side swivel spent at its rate limit (the simulator's totals; None in a bag
    without them); sim time (/clock); messages recorded / dropped (the recorder's
    counters)."""
    from rosbags.typesys import Stores, get_typestore

    from airship_sim.ros.messages import (
        COMMAND_NAMES,
        CommandLimits,
    )

    store = get_typestore(Stores.ROS2_JAZZY)
    reader = BagReader(bag)
    limits = CommandLimits.from_scenario_limits(scenario.actuator_limits)
    touchdown: dict[str, Any] | None = None
    events: list[dict[str, Any]] = []
    cycle_ms: list[float] = []
    planned: float | None = None
    exceeded = 0
    clock_ns = 0
    clock_monotonic = True
    counts = {name: info.message_count for name, info in reader.topics.items()}
    last_sim_diag: Any = None
    for msg in reader.messages():
        if msg.topic == "/airship/events":
            ev = json.loads(_des(store, msg).data)
            events.append(ev)
            if ev.get("event") == "touchdown":
                touchdown = ev
        elif msg.topic == "/controller/diagnostics":
            d = _des(store, msg)
            for st in d.status:
                for kv in st.values:
                    if kv.key == "cycle_ms":
                        cycle_ms.append(float(kv.value))
                    elif kv.key == "landing_time_planned":
                        v = _finite(kv.value)
                        planned = planned if v is None else v
        elif msg.topic == "/airship/actuator_cmd":
            js = _des(store, msg)
            vals = dict(zip(js.name, js.position, strict=False))
            for n in COMMAND_NAMES:
                lo, hi = limits.range_of(n)
                v = float(vals.get(n, math.nan))
                if not (lo - 1e-9 <= v <= hi + 1e-9):
                    exceeded += 1
                    break
        elif msg.topic == "/airship/sim_diagnostics":
            last_sim_diag = msg
        elif msg.topic == "/clock":
            c = _des(store, msg).clock
            ns = int(c.sec) * 10**9 + int(c.nanosec)
            clock_monotonic = clock_monotonic and ns >= clock_ns
            clock_ns = max(clock_ns, ns)
    sim_counts: dict[str, int] = {}
    sim_values: dict[str, str] = {}
    if last_sim_diag is not None:  # the simulator's counters as of its last tick
        d = _des(store, last_sim_diag)
        for st in d.status:
            for kv in st.values:
                sim_values[kv.key] = kv.value
                if kv.key in ("commands_clamped", "commands_ignored", "command_timeouts",
                              "stale_commands", "malformed_commands", "state_republished"):
                    sim_counts[kv.key] = int(kv.value)
    if "actuator_limits_exceeded" in sim_values:
        exceeded = int(sim_values["actuator_limits_exceeded"])
    saturated: dict[str, float] | None = None
    if all(f"saturated_time_{k}_s" in sim_values for k in SATURATED):
        saturated = {k: float(sim_values[f"saturated_time_{k}_s"]) for k in SATURATED}
    rate_limited = (float(sim_values["swivel_rate_limited_time_s"])
                    if "swivel_rate_limited_time_s" in sim_values else None)
    custom = reader.metadata.get("custom_data") or {}
    td = touchdown or {}
    return {
        "scenario": scenario.name,
        "touchdown": touchdown is not None,
        "within_limits": bool(td.get("within_limits", False)),
        "violations": td.get("violations", ["no touchdown"] if touchdown is None else []),
        "touchdown_sink_rate_mps": td.get("sink_rate_mps"),
        "touchdown_along_track_error_m": td.get("along_track_error_m"),
        "touchdown_ground_speed_mps": td.get("ground_speed_mps"),
        "touchdown_pitch_deg": td.get("pitch_deg"),
        "landing_time_s": td.get("landing_time_s"),
        "landing_time_planned_s": (planned if planned is not None
                                   else float(scenario.landing.landing_time)),
        "loop_wall_time_s": td.get("wall_time_s"),
        "actuator_limits_exceeded": exceeded,
        "saturated_time_s": saturated,
        "swivel_rate_limited_time_s": rate_limited,
        "controller_cycle_ms_p50": _percentile(cycle_ms, 50.0),
        "controller_cycle_ms_p99": _percentile(cycle_ms, 99.0),
        "controller_cycle_ms_mean": sum(cycle_ms) / len(cycle_ms) if cycle_ms else math.nan,
        "controller_cycles": len(cycle_ms),
        "sim_time_s": clock_ns * 1e-9,
        "clock_monotonic": clock_monotonic,
        "events": [e.get("event") for e in events],
        "messages_recorded": reader.message_count,
        "messages_dropped": int(custom.get("messages_dropped", 0)),
        "simulator_counts": sim_counts,
        "topic_counts": counts,
    }


def _start(module: str, args: list[str], env: dict[str, str], log: Path) -> subprocess.Popen[Any]:
    f = open(log, "w", encoding="utf-8")  # noqa: SIM115 - closed when the process is reaped
    return subprocess.Popen([sys.executable, "-m", module, "--ros-args", *args], env=env,
                            cwd=str(REPO), stdout=f, stderr=subprocess.STDOUT)


def _stop(proc: subprocess.Popen[Any], timeout: float = 20.0) -> int:
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
    try:
        return proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        return proc.wait()


def _fmt(v: Any) -> str:
    if isinstance(v, dict):
        return ", ".join(f"{k} {_fmt(x)}" for k, x in v.items())
    return f"{v:.3f}" if isinstance(v, float) else str(v)


def main(argv: Sequence[str] | None = None) -> int:
    """Console script ``run_landing`` (see the module docstring)."""
    ap = argparse.ArgumentParser(prog="run_landing", description=__doc__.split("\n")[0])
    ap.add_argument("--scenario", default="", help="scenario YAML (default: the default landing)")
    ap.add_argument("--controller", default="dt",
                    help="dt | baseline | package.module:factory (default dt)")
    ap.add_argument("--run-name", default="", help="bag folder name (default run_<UTC time>)")
    ap.add_argument("--output-dir", default="bags", help="folder of the bag folders")
    ap.add_argument("--realtime", action="store_true", help="wall-clock rate, not lock-step")
    ap.add_argument("--timeout", type=float, default=1800.0, help="wall-clock limit [s]")
    ap.add_argument("--command-timeout", type=float, default=None,
                    help="lock-step: wall time to wait for a command before holding the last "
                         "[s] (default 30 with --controller dt, else 2; 0: wait for ever)")
    ap.add_argument("--no-plot", action="store_true", help="skip the PNG plots")
    a = ap.parse_args(argv)
    command_timeout = a.command_timeout
    if command_timeout is None:
        command_timeout = 30.0 if a.controller == "dt" else 2.0
    if not 0.0 <= command_timeout <= 3600.0:
        ap.error("--command-timeout must be in [0, 3600] s")

    from airship_sim.ros.simulator_node import portable_scenario_path, resolve_scenario

    scen_path = resolve_scenario(a.scenario).resolve()
    try:
        scenario = load_scenario(scen_path)
    except Exception as exc:
        print(f"run_landing: error: scenario {scen_path}: {exc}", file=sys.stderr)
        return 2
    run = a.run_name or dt.datetime.now(dt.UTC).strftime("run_%Y%m%d_%H%M%S")
    out_dir = Path(a.output_dir).resolve()
    bag = out_dir / run
    if bag.exists():
        print(f"run_landing: error: {bag} exists; choose another --run-name", file=sys.stderr)
        return 2
    out_dir.mkdir(parents=True, exist_ok=True)
    logs = out_dir / f".{run}.logs"
    logs.mkdir(exist_ok=True)
    env = ros_env()
    print(f"run_landing: scenario {scenario.name}, controller {a.controller}, "
          f"{'real time' if a.realtime else 'lock-step'}, ROS_DOMAIN_ID={env['ROS_DOMAIN_ID']}",
          flush=True)
    wall0 = time.monotonic()
    rec = _start("airship_sim.ros.recorder_node",
                 ["--params-file", str(CONFIG / "recorder.yaml"), "-p", f"output_dir:={out_dir}",
                  "-p", f"run_name:={run}", "-p", "discovery_period_s:=0.05"], env,
                 logs / "recorder.log")
    ctl = _start("airship_dt_control.ros.controller_node",
                 ["--params-file", str(CONFIG / "controller.yaml"),
                  "-p", f"controller:={a.controller}", "-p", f"scenario:={scen_path}",
                  "-p", "wait_for:=['/airship/actuator_cmd:2', '/controller/diagnostics:1']"],
                 env,
                 logs / "controller.log")
    wait_for = "['/airship/odom:2', '/airship/actuators:2', '/airship/wind:2', " \
               "'/airship/actuator_cmd:2', '/controller/diagnostics:1', '/airship/events:1']"
    sim = _start("airship_sim.ros.simulator_node",
                 ["--params-file", str(CONFIG / "simulator.yaml"), "-p", f"scenario:={scen_path}",
                  "-p", f"mode:={'realtime' if a.realtime else 'lockstep'}",
                  "-p", f"wait_for:={wait_for}", "-p", "ready_timeout_s:=600.0",
                  "-p", f"command_timeout_s:={float(command_timeout)!r}"], env,
                 logs / "simulator.log")
    code = EXIT_OK
    message = ""
    try:
        while sim.poll() is None:
            if time.monotonic() - wall0 > a.timeout:
                code, message = EXIT_TIMEOUT, f"timeout: no touchdown within {a.timeout:g} s wall"
                break
            for name, p in (("controller", ctl), ("recorder", rec)):
                if p.poll() is not None and code == EXIT_OK:
                    code = EXIT_PROCESS
                    message = f"the {name} exited early (code {p.returncode}); see {logs}"
            if code != EXIT_OK:
                break
            time.sleep(0.05)
    except KeyboardInterrupt:
        code, message = EXIT_PROCESS, "interrupted"
    wall = time.monotonic() - wall0
    codes = {"simulator": _stop(sim), "controller": _stop(ctl), "recorder": _stop(rec, 60.0)}
    if code == EXIT_OK and codes["simulator"] != 0:
        code, message = EXIT_PROCESS, f"the simulator exited with {codes['simulator']}; see {logs}"
    if not (bag / "metadata.yaml").is_file():
        print(f"run_landing: error: no bag at {bag} ({message or 'recorder failed'}); "
              f"logs in {logs}", file=sys.stderr)
        return code or EXIT_PROCESS
    summary = summarize_bag(bag, scenario)
    summary.update(run=run, bag=str(bag), controller=a.controller,
                   scenario_file=portable_scenario_path(scen_path),
                   mode="realtime" if a.realtime else "lockstep", wall_time_s=wall,
                   command_timeout_s=command_timeout,
                   exit_codes=codes, domain_id=int(env["ROS_DOMAIN_ID"]))
    st = summary["sim_time_s"]
    loop = summary.get("loop_wall_time_s")
    # realtime factor of the landing itself: sim time / wall time from tick 0 to touchdown
    # (the simulator's figure); the job's wall_time_s also holds start-up and discovery
    summary["realtime_factor"] = st / loop if loop else (st / wall if wall > 0 else math.nan)
    plots: list[str] = []
    if not a.no_plot:
        try:
            from airship_sim.bag.plot import plot_bag

            plots = [str(p) for p in plot_bag(bag, bag)]
        except Exception as exc:
            print(f"run_landing: warning: plot failed: {exc}", file=sys.stderr)
    summary["plots"] = plots
    if code == EXIT_OK:
        if not summary["touchdown"]:
            code, message = EXIT_LIMITS, f"no touchdown (events: {summary['events']})"
        elif not summary["within_limits"]:
            code, message = EXIT_LIMITS, ("touchdown outside the limits: "
                                          + ", ".join(summary["violations"]))
    summary["exit_code"] = code
    summary["message"] = message or "landed within the touchdown limits"
    (bag / "summary.json").write_text(json.dumps(summary, indent=2, default=str) + "\n",
                                      encoding="utf-8")
    keys = ("touchdown_sink_rate_mps", "touchdown_along_track_error_m",
            "touchdown_ground_speed_mps", "touchdown_pitch_deg", "landing_time_s",
            "landing_time_planned_s", "actuator_limits_exceeded", "saturated_time_s",
            "swivel_rate_limited_time_s", "controller_cycle_ms_p50", "controller_cycle_ms_p99",
            "sim_time_s", "wall_time_s", "realtime_factor", "messages_recorded",
            "messages_dropped")
    for k in keys:
        print(f"  {k:32s} {_fmt(summary[k])}")
    print(f"bag: {bag}\nsummary: {bag / 'summary.json'}")
    for plot in plots:
        print(f"plot: {plot}")
    print(f"run_landing: {summary['message']}", file=sys.stderr if code else sys.stdout)
    return code


if __name__ == "__main__":
    sys.exit(main())
