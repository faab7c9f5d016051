"""The terminal descent: the feedback law that flies the DT landing's last metres.

The program of eqs. 10-13 is a whole-horizon plan re-solved from the current state;
close to the ground it cannot reject the gusts of the last seconds (flown by the
program to the ground, 29 of 50 light-turbulence landings met it before T, none of
them at a sink below 0.5 m/s; handed to this law at 6 m, or earlier when the terminal
phase's plan pitches the ship beyond 8 deg, 50 of 50 touch down below 0.5 m/s; on light
seeds 50-99 44 of 50, 49 with the stopping-distance handover and the guard on the pitch
2 s ahead, 50 with the lift-first allocation below). Once the lowest gear is below
``final_descent_height`` (after the ballast drop, when one is planned) or below the
height in which this law can still stop the sink (v lag + v^2 / (2 a) + margin,
``final_descent_stop_*``, lag the engines' time constant), on that pitch guard, or at
T_eff without a touchdown, the controller hands the ship to this law for good
(:class:`TerminalDescent`, a terminal phase in the sense of the issue: the end of the
horizon made well conditioned by taking it out of the plan).

The law sets the engines afresh each control cycle from the forces wanted in earth
axes (x_E forward along the track, up positive, N):

    F_up = W_h - (m + A33) (e + integral of e dt / (4 tau)) / tau,
    e = v_ref + dh/dt     (> 0: sinking slower than wanted; the integral, within
                           +-20 m, against the vertical gusts that carry the ship),
    F_x  = (m + A11) 2 w (v_c - v_g) + D,   v_c = -w (x_E - x_target) / 2 within +-v_lim,
    v_lim = min(v_max, sqrt(2 a_b |x_E - x_target|))

W_h the static heaviness after the drop [N], tau ``final_descent_time_constant``,
w ``final_descent_position_frequency`` (for small errors F_x is the PD with damping 1),
v_max ``final_descent_speed_cap``, a_b ``final_descent_braking`` (the speed from which the
weak braking can still stop at the point), v_g the ground speed, D the hull's axial drag
at the air-relative speed v_g - u_wind (fed forward: C_D0 V^(2/3) q).

Allocation. The rear engine, swivelled up, holds the pitch (the pendulum placed at
``final_descent_pitch_frequency``, plus an integral of the pitch over 10 s for the trim:
after the forward tank's drop the CG lies aft of the CV and the level ship needs the
rear engine's lift). The side pair makes the rest of the force, F - F_rear: its swivel
is commanded to the direction of that force, or of the opposite one with reversed thrust
(lever < 0) when the force points down, the thrust line kept at least
``final_descent_thrust_elevation`` (60 deg) above the horizontal, forwards or backwards:
lift first. Its lever is the least-squares fit of the force along the swivel's *actual*
thrust line phi = mu + theta, the lift weighted 3 to 1 (LIFT_WEIGHT; once the descent is
committed, below, the lift alone on any line more than 11.5 deg above the horizontal;
drifting away from the set distance more than ``final_descent_far_distance`` off, the
line kept ``final_descent_far_thrust_elevation`` above the horizontal instead, 40 deg:
cot 40 / cot 60 = 2.1 times the along-track force for the same lift. Session 9, scratch
``ana.py``: light seeds 0-49 50/46/23 -> 50/47/25, 50-99 50/43/17 -> 50/46/18, the
largest sink 0.37-0.38 m/s; the same rule also while closing on the point: 50/47/23 and
50/45/17, but sinks up to 0.47 m/s).
The swivel moves
at 5 deg/s; a lever computed for the commanded angle would, while the swivel slews, push
the ship down with the reversed thrust meant for braking; and a swivel sent to the
reversed direction nearest its range would brake with no lift at all (in calm air, with
the position loop at 0.2 rad/s, that crashed the ship at 0.58 m/s). With the elevation 0
the swivel goes to the wanted direction or its opposite, whichever fits better: a ship
pushed 50 m back by a head gust at 4 m gear height laid its thrust line down to 2 deg
for the forward push, the lift went with it and it touched down at 0.68 m/s (light seed
98); a ship that wanted to sink faster and to go forward was pushed back by reversed
thrust while its swivel slewed. Measured with the lag above (scratch ``ana.py``, sink at
most 0.5 m/s / within 5 m / within all limits): light seeds 0-49 49/21/16 -> 50/23/12,
seeds 50-99 49/12/7 -> 50/19/8, moderate 0-49 24/7/3 -> 41/9/2; 45 deg gave 50/21/10,
50/19/8 and 40/8/4. What it costs is along-track force: the ship touches down drifting
back at up to 3.4 m/s more often (the ground-speed limit, 1 m/s).

This is also why the along-track hold is weak: after the drop the level ship is
W_h = 0.98 kN heavy and the rear engine carries 0.71 kN of it for the trim, so the
side pair's thrust line holds about 0.27 kN of lift; tilted to its 120 deg limit it
pushes back with 0.16 kN, while a lull of 2 m/s in 20 s pushes the ship forward with
about (rho V + A11) du/dt = 1.1 kN (Froude-Krylov and added mass of the air). At level
pitch, with the rear engine trimming, no law does better on average: braking harder for
a while lifts more than the weight (the ship climbs) and must be paid back with less
lift later, so the mean backward force is at most tan 30 deg times the side pair's mean
lift, 0.16 kN; a nose-up pitch raises it by about 0.13 kN a degree.

The bound is one of level pitch, not of the ship. Reversed at a low swivel the side
pair pushes back with up to 3.6 kN and no lift; if the rear engine then carries the
whole heaviness, the ship hangs nose down (the tail lift's moment exceeds the drop's)
and a static balance of forces and moments allows about 0.3-0.5 kN of steady braking
at 2 deg nose down and 2.5 kN at 3 deg. What keeps a law from it is dynamics:
the side swivel needs 18 s at 5 deg/s between lifting (90 deg) and braking (0 deg),
and heave through the tail lift is non-minimum-phase at the car gear: a tail force F
lifts the CG by F / (m + A33) = 5.2e-5 m/s^2 per N but turns the nose down by
x_car x_rear F / (I + A55) = 9.0e-5 m/s^2 per N, so the car gear first drops. The rear
engine swivelled aft (0 deg, a pusher, lever
-50..100 %) would push back with up to 1.8 kN, but then no engine trims the pitch: the
pendulum (W z_G, about 7 kN m a degree) takes the drop's 26 kN m and the side pair's
lift moment, about 5 deg nose up. Measured (session 7, branch ``exp-rear-pusher``,
light seeds 0-23): 19 of 24 within 5 m (this law: 11), but the touchdown pitch was
4.6-10.8 deg (limit 5) and 9 of 24 touched down above 0.5 m/s; in calm air 4.5 deg
(target 2). Swivelling back to the pitch hold before the touchdown takes 18 s at
5 deg/s, and the ship drifts off again (11 of 24 within 5 m, 7 within all limits). Also
measured and dropped: the rear engine at 45 or 60 deg (its trim lift comes with a
forward push the side pair cannot cancel: 3 and 4 of 24), and a three-axis allocation of
both levers to the force and the pitch moment, the side swivel chosen on a grid (11 of
24; with a +-2.5 deg dead band on the pitch hold, so that it may hang nose down to
brake: 9 of 24; the side swivel held below 30 deg for a horizontal thrust, the rear
lifting alone: the sink is lost). Session 8: the pitch hold aimed at the ship's own
trim after the drop (the CG 0.27 m aft of the CV hangs it 3.9 deg nose up, so the rear
engine lifts less and the side pair more), capped at 3 and 4.5 deg: 8 of 24 within 5 m
against 10 (branch ``exp-nose-up``); the braking wanted clipped to what the 120 deg line
gives with the lift: 8 and, with the 3 deg trim, 6.

In light turbulence the program hands the ship over 2-40 m short of the set distance
at up to 2.9 m/s (it has traded height for braking). Of 50 light landings (session 6)
the 18-20 that end inside the capture radius are all within 5 m; the others end on a
timed drop that meets the ground early (18), or are set down by a gust while they wait
at the hover height (10-12), or end on the patience (2).

The sink reference (:func:`sink_reference`) times the touchdown. The ship follows the
air's along-track motion, so it is not held over the point but caught as it passes:
within the capture radius of the set distance it descends on the envelope
v_env(h) = min(v_f, v_0 + k h) (h the lowest gear's height); off the point it descends on
the envelope to ``final_descent_hover_height`` and waits there, climbing back to it
(time constant ``final_descent_hover_time_constant``, at most ``final_descent_climb_rate``)
when a gust has set it lower; from that height, once the ship will reach the point within
``final_descent_catch_window``, the sink is h |v_g| / |x_E - x_target| (at most
``final_descent_catch_rate``, or v_env if larger), so the gear meets the ground as the
ship reaches the point. After ``final_descent_patience`` seconds in the descent: the
envelope, wherever the ship is, unless it closes on the point within
``final_descent_patience_catch_window``: then the catch's timing, from any height. In gusts
a ship moving through the capture radius descends fast enough to meet the ground
``final_descent_pass_margin`` inside the radius' far edge (the pass timing).

Session 9 (scratch ``ana.py`` on light seeds 0-49; sink at most 0.5 m/s / within 5 m /
within all limits, 50/23/12 before): the wait used to hold whatever height the ship had,
and the timed drop began at any distance (a ship 80 m off crept down at 0.02 m/s), so each
gust and each drop abandoned set the ship lower until the ground met it far from the
point: 10 of 11 timed drops and 10 of 13 waits ended more than 5 m off, while all 18
touchdowns that ended in the capture radius were within 5 m. The wait that climbs back and
the catch window alone gave 49/25/11 with 27 ends on the patience; with the capture radius
at 6 m, 50/21/12. What the capture radius needs is fewer seconds near the ground, in which
the ship drifts with the air: an envelope of v_f 0.4, v_0 0.12, k 0.08 (0.12-0.24 m/s over
the last 1.5 m instead of 0.06-0.12) and a 6 m radius gave 50/31/16; 5 m and a patience of
200 s instead of 120 s, 49/38/18, every touchdown in the capture radius within 5 m. That
envelope touches down at about 0.12 m/s and breaks the calm landing's 0.1 m/s, so it is
the gusty one (``final_descent_gusty_*``): :class:`GustMeter` measures the rms of the air
data's deviations from their running mean (light turbulence reads 0.5-1 m/s in the hull's
mean, still air exactly 0), and the envelope is the calm one blended towards the gusty one
in proportion to that rms over ``final_descent_gust_reference``. Then the sink integral
stopped at the side lever's stops (an updraft that held the lever at its least had wound
it up, and the ship fell at 1.5 m/s after it: moderate 31/15/6 -> 41/18/6, light
49/38/18 -> 50/45/20). Two rules for a ship that leaves the radius: once the gear has been
below ``final_descent_commit_height`` in it, the envelope goes on to the ground wherever
the ship drifts (light seeds 3 and 42 were 8-12 cm up as they left it, climbed back to the
hover height and ended 113-150 m off; 50/44/20, seed 38 now committed at the radius' edge
and 6.4 m off); and a ship leaving the point is tested on the along-track error predicted
at touchdown, x_E - x_target + ``final_descent_capture_lead`` v_g (the envelope's time to
the ground), so that it does not begin a descent that ends outside the radius (50/44/23;
the same lead on closing ships lost within 5 m: 50/37/24). Committed, the side lever fits
the lift alone: the least-squares fit had traded the lift for a forward push and held
light seed 49 5-16 cm up for 12 s while a head gust carried it 30 m back (50/46/23, every
committed touchdown within 5 m; seeds 50-99 50/43/17, unchanged in the counts).

Session 10 (scratch ``anab.py``, light seeds 0-49 / 50-99, within 5 m, the error to 0.01 m;
46/46 before; every sink at most 0.5 m/s throughout): of the 8 landings still outside 5 m,
two were ships carried through the capture radius at 1.1-2.6 m/s that touched down on the
envelope 5.02 and 5.13 m past the point, and three ended on the patience 5.6-24.5 m off,
two of them closing on the point at 0.7-0.8 m/s when the envelope set them down. In gusts
(``pass_weight``, blended like the envelope; none in calm air, where the position loop holds
the ship over the point: with it the short calm landing touched down at 0.16 m/s instead of
0.075) a ship moving through the radius now sinks at least at the rate that meets the ground
``pass_margin`` inside the radius' far edge, if that rate is at most the envelope's or the
catch rate (margin 1 m 47/46, the largest sink 0.47 m/s; 2 m 47/47, 0.44 m/s; 3 m 45/47).
After the patience a ship closing on the point within ``patience_catch_window`` is timed to
meet the ground there, as the catch, from any height (window 10 s: 47/47; 40 s: 49/48; the
latest touchdown 371 s, within the scenario's 400 s). Left: one ship that drifted 199 m off,
one committed 10.8 m off, and a timed drop that met the ground 6.6 m short (light seeds 74,
3 and 73).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["BRANCHES", "DescentPlant", "DescentSettings", "GustMeter", "SinkEnvelope",
           "TerminalDescent", "sink_branch", "sink_reference"]

#: integral time of the pitch hold's trim integral [s]
PITCH_INTEGRAL_TIME = 10.0
#: weight of the lift against the along-track force in the side pair's allocation
LIFT_WEIGHT = 3.0
#: committed, the side lever fits the lift alone on a thrust line whose sine exceeds this
_LIFT_LINE_SINE = 0.2
#: ground speeds below this do not count as closing on the set distance [m/s]
_CLOSING_SPEED = 0.05
#: the cases of the sink reference (:func:`sink_branch`)
BRANCHES = ("patience", "committed", "pass", "capture", "closing", "catch", "descend", "wait")


@dataclass(frozen=True)
class SinkEnvelope:
    """The sink envelope v_env(h) = min(rate, touch_rate + slope h) [m/s, down], flown
    within ``capture`` [m] of the set distance (h the lowest gear's height [m]); a ship
    moving through that radius sinks at least ``pass_weight`` times the rate that meets
    the ground a margin inside its far edge (:func:`sink_branch`, the "pass" case)."""

    rate: float          # v_f, the envelope's cap [m/s]
    touch_rate: float    # v_0, the envelope at the ground [m/s]
    slope: float         # k, its growth with gear height [1/s]
    capture: float       # along-track radius of the envelope descent [m]
    pass_weight: float = 0.0  # share of the pass timing (0: none, calm air) [1]

    def at(self, gear_height: float) -> float:
        """v_env at the lowest gear's height [m] (0 below the ground) [m/s]."""
        return min(self.rate, self.touch_rate + self.slope * max(gear_height, 0.0))

    def time_to_ground(self, gear_height: float) -> float:
        """The time [s] the envelope takes from the gear height [m] to the ground: at the
        cap v_f down to h_f = (v_f - v_0) / k, then ln((v_0 + k h) / v_0) / k."""
        h = max(gear_height, 0.0)
        v0, k, vf = self.touch_rate, self.slope, self.rate
        if min(v0, vf) <= 0.0:
            return 0.0 if h == 0.0 else math.inf
        if k <= 0.0 or vf <= v0:
            return h / min(v0, vf)
        h_cap = (vf - v0) / k
        if h <= h_cap:
            return math.log((v0 + k * h) / v0) / k
        return (h - h_cap) / vf + math.log(vf / v0) / k

    def blend(self, other: SinkEnvelope, weight: float) -> SinkEnvelope:
        """Each number (1 - weight) of this one's plus weight of ``other``'s."""
        w = min(max(weight, 0.0), 1.0)

        def mix(a: float, b: float) -> float:
            return a + w * (b - a)

        return SinkEnvelope(mix(self.rate, other.rate), mix(self.touch_rate, other.touch_rate),
                            mix(self.slope, other.slope), mix(self.capture, other.capture),
                            mix(self.pass_weight, other.pass_weight))


class GustMeter:
    """The gustiness of the measured wind: the rms [m/s] of its deviations, along the
    track and vertical (earth axes), from their running means, both exponential averages
    over ``window`` [s]. Still air, or a steady wind, reads 0."""

    def __init__(self, window: float) -> None:
        if not window > 0.0:
            raise ValueError(f"gust window must be > 0 s, got {window!r}")
        self.window = window
        self._last: float | None = None
        self._mean = [0.0, 0.0]
        self._var = [0.0, 0.0]

    def update(self, t: float, wind_u: float, wind_w: float) -> float:
        """Take the wind measured at t [s] (earth axes [m/s]); return :attr:`level`."""
        if self._last is None:
            self._mean = [wind_u, wind_w]
        else:
            a = min(max(t - self._last, 0.0) / self.window, 1.0)
            for i, v in enumerate((wind_u, wind_w)):
                d = v - self._mean[i]
                self._mean[i] += a * d
                self._var[i] += a * (d * d - self._var[i])
        self._last = t
        return self.level

    @property
    def level(self) -> float:
        """sqrt(var_u + var_w) [m/s]."""
        return math.sqrt(self._var[0] + self._var[1])

    def envelope(self, s: DescentSettings) -> SinkEnvelope:
        """The envelope for the gustiness measured: ``s.calm`` blended towards
        ``s.gusty`` in proportion to level / gust_reference, wholly at and above it."""
        if s.gust_reference <= 0.0:
            return s.calm
        return s.calm.blend(s.gusty, self.level / s.gust_reference)


@dataclass(frozen=True)
class DescentSettings:
    """The terminal descent's settings (the ``final_descent_*`` keys of
    ``msg_configs/synthesis.yaml``; SI units)."""

    calm: SinkEnvelope             # the envelope in still air
    gusty: SinkEnvelope            # ... at and above gust_reference
    gust_reference: float          # measured gust rms of the gusty envelope (0: calm) [m/s]
    hover_height: float            # gear height at which it waits off the point [m]
    hover_time_constant: float     # of its return to that height, pushed down [s]
    climb_rate: float              # its largest climb back to that height [m/s]
    catch_rate: float              # largest sink of the timed drop from there [m/s]
    catch_window: float            # the drop starts this long before the point at most [s]
    commit_height: float           # below it in the capture radius: the envelope for good [m]
    capture_lead: float            # share of v_g x (time to the ground) in the capture test
                                   # of a ship leaving the set distance [1]
    pass_margin: float             # moving through the capture radius, the ground met this
                                   # far inside its far edge (the envelope's pass_weight) [m]
    patience: float                # after this long in the descent, the envelope [s]
    patience_catch_window: float   # ... or, closing, timed to the point from this long [s]
    time_constant: float           # tau of the sink-rate loop [s]
    position_frequency: float      # w of the along-track loop [rad/s]
    capture_frequency: float       # ... within the capture radius (at least w) [rad/s]
    speed_cap: float               # largest ground speed it commands [m/s]
    braking: float                 # deceleration its speed command assumes [m/s^2]
    pitch_gains: tuple[float, float]  # (k_theta [1/rad], k_q [s/rad]) of the rear lever
    thrust_elevation: float        # least elevation of the side pair's thrust line [rad]
    far_thrust_elevation: float    # ... while moving away beyond far_distance [rad]
    far_distance: float            # along-track distance of that rule [m]


@dataclass(frozen=True)
class DescentPlant:
    """What the law knows of the ship after the drop (SI, earth axes).

    mass_x, mass_z: m + A11, m + A33 [kg]; heaviness: static heaviness times g [N];
    pair_thrust, rear_thrust: full-lever static thrust of the side pair and of the rear
    engine [N]; drag_area: C_D0 V^(2/3) [m^2]; air_density [kg/m^3]; target: the set
    distance x_target [m]; swivel_range: the side pair's (min, max) [rad];
    rear_up: the rear engine's swivel when it lifts [rad]; lever_range: (min, max) [1].
    """

    mass_x: float
    mass_z: float
    heaviness: float
    pair_thrust: float
    rear_thrust: float
    drag_area: float
    air_density: float
    target: float
    swivel_range: tuple[float, float]
    rear_up: float
    lever_range: tuple[float, float]


def sink_reference(gear_height: float, along_track_error: float, ground_speed: float,
                   elapsed: float, s: DescentSettings,
                   envelope: SinkEnvelope | None = None, committed: bool = False) -> float:
    """The wanted sink rate v_ref [m/s, positive down] of the terminal descent.

    gear_height: the lowest gear's height above the field [m]; along_track_error:
    x_E - x_target [m]; ground_speed: dx_E/dt [m/s]; elapsed: time since the descent
    began [s]; envelope: the one for the gusts measured (:meth:`GustMeter.envelope`;
    None: ``s.calm``); committed: the gear has been below ``commit_height`` in the capture
    radius. See the module docstring and :func:`sink_branch`.
    """
    return sink_branch(gear_height, along_track_error, ground_speed, elapsed, s, envelope,
                       committed)[0]


def sink_branch(gear_height: float, along_track_error: float, ground_speed: float,
                elapsed: float, s: DescentSettings, envelope: SinkEnvelope | None = None,
                committed: bool = False) -> tuple[float, str]:
    """:func:`sink_reference` [m/s] and the case that gave it, one of :data:`BRANCHES`:
    ``patience`` (the envelope, the wait over; closing on the point within
    ``patience_catch_window``, timed to meet the ground there; moving through the capture
    radius, at least the pass timing), ``committed`` (the envelope, the gear once below
    ``commit_height`` in the capture radius), ``pass`` (moving through the capture radius in
    gusts, the sink that meets the ground ``pass_margin`` inside its far edge, times the
    envelope's ``pass_weight``, where that exceeds the envelope), ``capture`` (the envelope
    within the capture radius), ``closing`` (the envelope down to the hover height, closing on the
    point), ``catch`` (the timed drop from there, at most ``catch_window`` before the
    point), ``descend`` (the envelope down to the hover height, off the point) and
    ``wait`` (holding the hover height: climbing back to it, at most ``climb_rate``,
    when a gust has set the ship lower)."""
    env = s.calm if envelope is None else envelope
    h = max(gear_height, 0.0)
    rate = env.at(h)
    moving = abs(ground_speed) > _CLOSING_SPEED
    closing = along_track_error * ground_speed < 0.0 and moving
    passing = _pass_rate(h, along_track_error, ground_speed, s, env, rate)
    if elapsed >= s.patience:
        # the envelope wherever the ship is; but a ship closing on the point within the
        # patience catch window is timed to meet the ground there, and one moving through
        # the capture radius before its far edge
        if closing:
            arrival = abs(along_track_error) / abs(ground_speed)  # [s] to the set distance
            if (arrival <= s.patience_catch_window
                    and h / arrival <= max(rate, s.catch_rate)):
                return h / arrival, "patience"
        return (rate if passing is None else max(rate, passing)), "patience"
    if committed:
        return rate, "committed"
    if passing is not None:
        return (passing, "pass") if passing > rate else (rate, "capture")
    # the capture radius about the point where the envelope would meet the ground
    landing_error = along_track_error
    if _leaving(along_track_error, ground_speed):
        landing_error += s.capture_lead * ground_speed * env.time_to_ground(h)
    if abs(landing_error) <= env.capture:
        return rate, "capture"
    if h > s.hover_height:
        return rate, "closing" if closing else "descend"
    if closing:
        arrival = abs(along_track_error) / abs(ground_speed)  # [s] to the set distance
        if arrival <= s.catch_window:  # timed to meet the ground there
            return min(h / arrival, max(rate, s.catch_rate)), "catch"
    # moving away, nearly still or still far off: hold the hover height
    return max((h - s.hover_height) / s.hover_time_constant, -s.climb_rate), "wait"


def _leaving(along_track_error: float, ground_speed: float) -> bool:
    """Whether the ship moves away from the set distance (x_E - x_target [m] and the
    ground speed [m/s] of one sign)."""
    return along_track_error * ground_speed > 0.0


def _pass_rate(h: float, along_track_error: float, ground_speed: float, s: DescentSettings,
               env: SinkEnvelope, rate: float) -> float | None:
    """The pass timing [m/s, down] of a ship moving through the capture radius: pass_weight
    times the sink that meets the ground ``s.pass_margin`` inside the radius' far edge, when
    that is at most the envelope's ``rate`` or the catch rate; None when it does not apply
    (a ship carried through at 1-3 m/s touched down just beyond the edge on the envelope:
    light seeds 37 and 51, 5.02 and 5.13 m)."""
    if (env.pass_weight <= 0.0 or abs(ground_speed) <= _CLOSING_SPEED
            or abs(along_track_error) > env.capture):
        return None
    ahead = along_track_error if ground_speed > 0.0 else -along_track_error
    room = env.capture - ahead - s.pass_margin  # [m] along the motion
    if room <= 0.0:
        return None
    timed = env.pass_weight * h * abs(ground_speed) / room
    return timed if timed <= max(rate, s.catch_rate) else None


class TerminalDescent:
    """The terminal descent law (module docstring). Call :meth:`commands` once a
    control cycle: it carries its integrals from call to call."""

    def __init__(self, plant: DescentPlant, settings: DescentSettings) -> None:
        self.plant = plant
        self.settings = settings
        self.start: float | None = None    # time of the first call [s]
        self._last: float | None = None    # time of the last call [s]
        self._sink_integral = 0.0          # [m]
        self._lever_stop = 0               # -1 / +1: the side lever at its least / most
        self._pitch_integral = 0.0         # [rad s]
        self.last_sink_reference = math.nan  # [m/s], for reports and tests
        self.last_branch = ""                # its case (:func:`sink_branch`)
        self.last_envelope = settings.calm   # the envelope of the last call
        #: the gear has been below commit_height in the capture radius: the envelope to
        #: the ground wherever the ship goes (a ship 8 cm up that drifted out of the radius
        #: climbed back to the hover height and touched down 150 m off: light seed 42)
        self.committed = False

    def _clamp_lever(self, lever: float) -> float:
        """The side lever within its range [1]."""
        lo, hi = self.plant.lever_range
        return min(max(lever, lo), hi)

    def _line_fit(self, phi: float, f_x: float, f_up: float) -> tuple[float, float]:
        """The side lever whose thrust along the line phi (earth axes, from the forward
        horizontal) best gives the force (f_x, f_up) [N], the lift weighted by
        LIFT_WEIGHT, within the lever's range; and the weighted squared error [N^2]."""
        p = self.plant
        c, s_ = math.cos(phi), math.sin(phi)
        w2 = LIFT_WEIGHT * LIFT_WEIGHT
        lever = (f_x * c + w2 * f_up * s_) / (p.pair_thrust * (c * c + w2 * s_ * s_))
        lever = self._clamp_lever(lever)
        thrust = lever * p.pair_thrust
        return lever, (f_x - thrust * c) ** 2 + w2 * (f_up - thrust * s_) ** 2

    def commands(self, t: float, *, theta: float, q: float, x_e: float, side_swivel: float,
                 climb_rate: float, ground_speed: float, gear_height: float,
                 wind_u: float, envelope: SinkEnvelope | None = None) -> dict[str, float]:
        """Channel values at t (unclamped; the caller limits them to the actuators).

        theta [rad] pitch, q [rad/s] pitch rate, x_e [m] along-track position,
        side_swivel [rad] the side pair's actual swivel, climb_rate dh/dt [m/s],
        ground_speed dx_E/dt [m/s], gear_height [m] the lowest gear's height, wind_u
        [m/s] the along-track wind (earth axes; a head wind is negative), envelope the
        sink envelope for the gusts measured (:meth:`GustMeter.envelope`; None: the calm
        one). Returns
        ``mu``, ``lever``, ``elevator`` and ``rear_lever`` (the rear engine at
        ``plant.rear_up``).
        """
        p, s = self.plant, self.settings
        if self.start is None:
            self.start = t
        dt = 0.0 if self._last is None else max(t - self._last, 0.0)
        self._last = t
        err_x = x_e - p.target
        env = s.calm if envelope is None else envelope
        self.last_envelope = env
        if gear_height <= s.commit_height and abs(err_x) <= env.capture:
            self.committed = True
        v_ref, self.last_branch = sink_branch(gear_height, err_x, ground_speed,
                                              t - self.start, s, env, self.committed)
        self.last_sink_reference = v_ref
        err_v = v_ref + climb_rate  # > 0: sinking slower than wanted
        # conditional integration (anti-windup): not further into the side lever's stop,
        # or the integral wound up while a gust held the lever there drives the ship
        # after the gust (an updraft that lifted the ship at the least lever to 5 m
        # dropped it at 1.5 m/s once it ended: moderate seed 1)
        if not (self._lever_stop < 0 < err_v or err_v < 0 < self._lever_stop):
            self._sink_integral = min(max(self._sink_integral + err_v * dt, -20.0), 20.0)
        self._pitch_integral = min(max(self._pitch_integral + theta * dt, -2.0), 2.0)
        tau = s.time_constant
        f_up = p.heaviness - p.mass_z * (err_v + self._sink_integral / (4.0 * tau)) / tau
        w = s.position_frequency
        if abs(err_x) <= env.capture:
            w = max(w, s.capture_frequency)
        airspeed = ground_speed - wind_u  # along the track, air relative
        drag = 0.5 * p.air_density * p.drag_area * airspeed * abs(airspeed)
        # the PD written as a speed loop towards the set distance, the speed command
        # limited so that the weak braking can still stop the ship there
        v_lim = min(s.speed_cap, math.sqrt(2.0 * s.braking * abs(err_x)))
        v_cmd = min(max(-0.5 * w * err_x, -v_lim), v_lim)
        f_x = p.mass_x * 2.0 * w * (v_cmd - ground_speed) + drag
        # the rear engine lifts to hold the pitch; its force is taken off the side's
        k_th, k_q = s.pitch_gains
        rear_lever = k_th * (theta + self._pitch_integral / PITCH_INTEGRAL_TIME) + k_q * q
        rear_lift = rear_lever * p.rear_thrust * math.sin(p.rear_up + theta)
        rear_push = rear_lever * p.rear_thrust * math.cos(p.rear_up + theta)
        fx_side, fup_side = f_x - rear_push, f_up - rear_lift
        lo, hi = p.swivel_range
        psi = math.atan2(fup_side, fx_side)  # the wanted force's direction, earth axes
        elevation = s.thrust_elevation
        if (abs(err_x) > s.far_distance and _leaving(err_x, ground_speed)
                and not self.committed):
            # far off and drifting further: more along-track force for the same lift
            elevation = s.far_thrust_elevation
        if elevation > 0.0:
            # lift first: the thrust line along the wanted force, or against it (reversed
            # thrust) when that points down, at least `elevation` above the horizontal
            phi = psi if fup_side >= 0.0 else psi + math.pi
            phi = min(max(phi, elevation), math.pi - elevation)
            mu_cmd = min(max(phi - theta, lo), hi)
        else:
            # the wanted direction or its opposite (reversed thrust), whichever, within
            # the swivel's range, leaves the smaller force error (lift weighted)
            mu = psi - theta
            flip = mu + math.pi if mu < 0.0 else mu - math.pi
            best = math.inf
            for cand in (mu, flip):
                cand = min(max(cand, lo), hi)
                err = self._line_fit(cand + theta, fx_side, fup_side)[1]
                if err < best:
                    best, mu_cmd = err, cand
        # the lever for the swivel's actual angle
        line = side_swivel + theta  # the actual thrust line, earth axes
        if self.committed and math.sin(line) > _LIFT_LINE_SINE:
            # committed to the ground: the lift alone sets the lever (a forward push fitted
            # with it held a committed ship 5-16 cm up for 12 s while a head gust carried
            # it 30 m back: light seed 49)
            lever = self._clamp_lever(fup_side / (p.pair_thrust * math.sin(line)))
        else:
            lever = self._line_fit(line, fx_side, fup_side)[0]
        lo_lever, hi_lever = p.lever_range
        self._lever_stop = -1 if lever <= lo_lever else (1 if lever >= hi_lever else 0)
        return {"mu": mu_cmd, "lever": lever, "elevator": 0.0, "rear_lever": rear_lever}
