"""Safety layers ("shields"): trusted bounds between an augmented vehicle's acceleration and the
vehicle, so that the augmented driver is never less safe than its host.

A shield reads the host's perception — the true state that IDM's a₀ reads (own speed, the leader's
speed and the bumper-to-bumper gap, with the junction rule's virtual stop where the host would
yield) — and never the agent's observation, which a twin may corrupt. It sits after the blend and
bounds what the vehicle executes, actuation faults included (see the end of this docstring). Off
(``"none"``) the env plays every episode exactly as it did without this module. An episode at
α = 0 (IDM, the host alone: ``reset(options={"alpha": 0})``, as evaluation plays it) is not
shielded either: with no correction there is nothing to bound, and the host is the baseline a
shielded policy is paired against.

Variants (:data:`SHIELDS`; every quantity per vehicle, arrays of shape (A,); dt the SUMO step):

- ``"gipps"``, a safe-following speed (Gipps 1981; Krauss 1998): the next speed v' is the largest
  for which the ego, braking at ``b_ego`` from the next step on, still stops ``margin_m`` behind
  where its leader would stop if it braked at ``b_lead`` from now::

      v'·dt + v'²/(2·b_ego) ≤ gap − margin + max(v_lead²/(2·b_lead) − v_lead·dt, 0)

  The leader's term is a lower bound of its discrete stopping distance and the ego's an upper
  bound of its own, so the bound is forward invariant under SUMO's Euler update while the leader
  decelerates at most ``b_lead`` and ``b_ego`` ≤ the env's braking bound. The host's virtual stop
  before a junction conflict is a leader at rest, kept at the host's own s₀ rather than
  ``margin_m``: the ego can always stop before a foe's path, where the host would wait, which
  keeps the host's right of way. A vehicle already inside the junction drives on behind its real
  leader once no foe it must yield to is moving (the env passes the real leader there): SUMO's
  humans wait for a vehicle in the junction, and one that waited for them too would lock it.

- ``"ttc"``: ``"gipps"``, plus a discrete control-barrier function on the time to collision with
  the real leader (not the virtual stops), h = gap − margin − τ·(v − v_lead) ≥ 0, kept by
  h' ≥ (1 − γ)·h with the leader's speed held over the step (under an actuation lag τ_lag, τ is
  raised by 2·τ_lag: :attr:`Shield.ttc_lag_factor`)::

      v' ≤ (gap − margin + v_lead·(dt + τ) − (1 − γ)·h) / (dt + τ)

  h ≥ 0 means the time to collision gap/(v − v_lead) is at least τ whenever the ego closes in:
  with τ the env's conflict threshold (``reward_conflict_ttc_s``) it keeps the ego out of the
  conflicts that the cost and the flow objective count.

- ``"defensive"``: ``"ttc"``, plus a defensive junction stop. The host keeps its right of way:
  it drives on while a foe that must yield to it is still outside the conflict area, trusting the
  foe to wait. SUMO's humans decide to go from the ego's speed as they see it, so an ego that
  crawls to the junction and then speeds up (a learned correction can) meets a foe that judged
  the gap by the crawl: on Flow's figure eight with 7 agents (``cross-7agents``) behind
  ``"ttc"`` every twin collision was such a pair, a priority agent and a yielding human entering
  the conflict area together (baselines/scenes/figure-eight/README.md). ``"defensive"`` stops,
  as a virtual leader at rest, for any foe under way (faster than 0.5 m/s) that would reach the
  conflict first by the host's arrival test, whatever its priority (not at a zipper merge,
  where the two take turns); a foe at rest holds no one (so a human waiting for the ego cannot
  lock it), but inside the junction one that still creeps towards the conflict does
  (:data:`CREEP_MPS`), and a foe is in the conflict area until its rear is out
  (:func:`defensive_foes`).
  And it keeps every junction stop as a leader at rest, even one beyond a moving
  leader: ``"gipps"`` and ``"ttc"`` bound the speed by the nearer of the two, and a stop a few
  metres beyond a leader that drives on through the junction binds harder than the leader. On
  the bottleneck's lane drops behind ``"ttc"`` (4 nominal collisions in 10 held-out episodes,
  baselines/scenes/bottleneck/README.md) the agent followed a leader through the zipper at
  12–14 m/s, and the stop for the human merging beside it came nearer than that leader only
  when the agent could no longer stop for it. At a zipper it also follows the foe nearer the
  merge as a leader, the host's s₀ behind, from the first step SUMO lists it until the ego is
  beyond the merge (the gap between their driving distances to the shared edge, less a vehicle
  length): SUMO's leader search sees that foe only once both share the lane beyond the merge,
  and the foe's conflict area ends before that (on the bottleneck an agent waiting at the line
  drove into a human 3 m past the merge point, whom neither the stop nor the leader held). It
  looks for zipper foes within its stopping reach, not only the junction rule's 50 m, and it
  measures a leader's gap along the route where SUMO's leader search reports exactly s₀: with
  the leader just onto the next lane, SUMO reports s₀ for any shorter gap (0.44 m read as 2 m,
  then a collision, flooring it on the bottleneck). Near a junction where a foe that yields to
  the agent waits at the conflict, the agent accelerates no harder than its host
  (:func:`waits_for_ego`). Where SUMO changes lanes (the city, the bottleneck, the merge), no
  agent changes lanes of its own inside a junction: on the bottleneck SUMO moved a standing
  agent sideways inside a zipper into the path of a human on a converging lane. Its barrier
  takes the real leader's braking over the last step as going on over the next step
  (:attr:`Shield.lead_decel`; the leader's speed change as the host perceives it, counted only
  where the gap moved as the same leader's would): ``"ttc"``'s barrier holds the leader's speed,
  so a floored agent sat 0.5–1.6 m behind a human and fell below the conflict threshold each
  time that human braked hard for a junction (18 s per agent-hour on Cross, every one of them
  under s₀; baselines/safety/conflicts/README.md), where its host spends none.

:meth:`Shield.limit` gives the bound; the env executes min(a, bound), never below its lower
acceleration bound (full braking).
Under an actuation lag (the ``act_lag_s`` fault) the bound is on the executed acceleration: the
env commands what the lag turns into the bound this step (the actuator's state is the vehicle's
own, known to its trusted layer), and the safe speed allows for the braking that the lag delays.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

MOVING_MPS = 0.5
"""a junction foe faster than this [m/s] is under way; one slower waits (and holds no one)"""

CREEP_MPS = 0.05
"""behind ``"defensive"``, an agent already inside a junction is held by a foe it yields to
that moves faster than this [m/s], creeping included: on the figure eight's twin (7 agents,
seed 700004) an agent standing in the junction drove off when a human that had entered the
other way slowed below :data:`MOVING_MPS` and crept on towards the conflict, and the two met
there"""


@dataclass(frozen=True)
class Shield:
    """One shield variant's rule and parameters (see the module docstring for the rule)."""

    name: str
    margin_m: float = 0.5
    """gap kept to the leader's stopping point (and TTC barrier offset) [m]"""
    b_ego_frac: float = 0.9
    """the ego's assumed braking, as a share of the env's braking bound |accel_min|"""
    b_lead_frac: float = 1.0
    """the leader's worst-case braking, as a share of |accel_min|"""
    ttc: bool = False
    """add the time-to-collision barrier on the real leader"""
    gamma: float = 0.2
    """barrier decay rate per SUMO step, in (0, 1]"""
    yield_to_moving: bool = False
    """at a junction, also stop (if it still can) for a foe of lower priority that is under way
    (faster than 0.5 m/s) and would reach the conflict area first, by the host's own arrival
    test (:func:`udssc_bench.drivers.yield_gap`)"""
    ttc_lag_factor: float = 2.0
    """under an actuation lag of time constant τ_lag the barrier keeps the time to collision
    above τ + ``ttc_lag_factor``·τ_lag: the lag delays the braking the barrier asks for by about
    τ_lag, and the barrier's own decay and the actuation noise take the rest (measured when it
    was added, es-seed on Circle's twin, seeds 0–5: +0.5 s left 3.0 s per agent-hour below
    1.5 s, +1.0 s none). Without a lag the barrier is on τ itself."""

    inside_hold_mps: float = MOVING_MPS
    """an agent already inside a junction, stopped for a foe it yields to, stays stopped while
    that foe moves faster than this [m/s] (:meth:`TrafficEnv._clear_to_go`,
    :func:`moving_foe_holds`)"""
    lead_decel: bool = False
    """the barrier takes the real leader's braking over the last step as going on over the
    next (the ``lead_decel_mps2`` argument of :meth:`limit`) instead of holding its speed"""

    def limit(
        self,
        speed: np.ndarray,
        host_lead_mps: np.ndarray,
        host_gap_m: np.ndarray,
        lead_mps: np.ndarray,
        gap_m: np.ndarray,
        dt_s: float,
        accel_min_mps2: float,
        ttc_s: float,
        lag_s: float = 0.0,
        stop_margin_m: float = 0.0,
        stop_gap_m: np.ndarray | None = None,
        merge_leader: tuple[np.ndarray, np.ndarray] | None = None,
        lead_decel_mps2: np.ndarray | None = None,
    ) -> np.ndarray:
        """The largest acceleration [m/s²] (A,) the vehicles may execute this step (it may lie
        below ``accel_min_mps2``: then full braking is the best there is; inf: no bound).

        ``speed`` (A,) their speeds [m/s]; ``host_lead_mps``/``host_gap_m`` (A,) the leader
        speed [m/s] and bumper gap [m] as the host perceives them (junction stops included;
        inf gap: none); ``lead_mps``/``gap_m`` (A,) the real leader's; ``dt_s`` the step [s];
        ``ttc_s`` the barrier's τ [s]; ``lag_s`` the time constant of a first-order lag
        between the command and the executed acceleration [s] (0: none). With a lag, braking
        builds up over τ after this step: the safe speed then holds for the speed v' + (a +
        b_ego)·τ that bounds the vehicle's speed while its braking builds up, a the executed
        acceleration. ``stop_margin_m``: the gap [m] the host keeps to a virtual stop (where
        the host's gap is shorter than the real leader's), so the vehicle waits where the host
        would, outside the junction (its s₀). ``stop_gap_m`` (A,): the distance [m] to a
        junction stop kept as a leader at rest (``stop_margin_m`` before it) even where the
        leader is nearer: a stop beyond a moving leader can bind harder than the leader (None:
        only the host's gap). ``merge_leader``: (gap [m], speed [m/s]) (A,) of the vehicle
        that will lead the ego after a merge it is about to share (inf gap: none), a leader
        like the real one, kept ``stop_margin_m`` behind (None: none). ``lead_decel_mps2``
        (A,): the real leader's acceleration over the last step where it braked, else 0 [m/s²]
        (≤ 0), taken as going on over the next step by a shield with :attr:`lead_decel` (None:
        the leader's speed held).
        """
        brake = -accel_min_mps2
        b_ego, b_lead = self.b_ego_frac * brake, self.b_lead_frac * brake
        stop_margin = max(self.margin_m, stop_margin_m)
        margin = np.where(host_gap_m < gap_m, stop_margin, self.margin_m)
        v_safe = gipps_speed(host_gap_m, host_lead_mps, dt_s, b_ego, b_lead, margin)
        if stop_gap_m is not None:
            at_rest = np.zeros_like(stop_gap_m)
            v_stop = gipps_speed(stop_gap_m, at_rest, dt_s, b_ego, b_lead, stop_margin)
            v_safe = np.minimum(v_safe, v_stop)
        if merge_leader is not None:
            m_gap, m_lead = merge_leader
            # the host's s0, as at a stop: on converging lanes a corner reaches out sideways
            v_merge = gipps_speed(m_gap, m_lead, dt_s, b_ego, b_lead, stop_margin)
            v_safe = np.minimum(v_safe, v_merge)
        if lag_s > 0.0:  # v + a·dt + max(a + b_ego, 0)·τ ≤ v_safe, solved for a
            with np.errstate(invalid="ignore"):
                lagged = (v_safe - speed - b_ego * lag_s) / (dt_s + lag_s)
            a_max = np.where(lagged >= -b_ego, lagged, (v_safe - speed) / dt_s)
        else:
            a_max = (v_safe - speed) / dt_s
        if self.ttc:
            tau = ttc_s + self.ttc_lag_factor * lag_s
            brakes = lead_decel_mps2 if self.lead_decel else None
            v_ttc = ttc_barrier_speed(
                speed, lead_mps, gap_m, dt_s, tau, self.gamma, self.margin_m, brakes
            )
            a_max = np.minimum(a_max, (v_ttc - speed) / dt_s)
        return a_max


def gipps_speed(
    gap_m: np.ndarray,
    lead_mps: np.ndarray,
    dt_s: float,
    b_ego_mps2: float,
    b_lead_mps2: float,
    margin_m: float | np.ndarray,
) -> np.ndarray:
    """The largest next speed [m/s] (A,) from which the ego can still stop ``margin_m`` behind its
    leader's worst-case stopping point: the root of v'·dt + v'²/(2·b_ego) = G; inf without a
    leader (gap inf), 0 where G < 0."""
    lead_stop = np.maximum(lead_mps * lead_mps / (2.0 * b_lead_mps2) - lead_mps * dt_s, 0.0)
    room = np.maximum(gap_m - margin_m + lead_stop, 0.0)
    with np.errstate(invalid="ignore"):  # inf gaps give inf, as they should
        return b_ego_mps2 * (np.sqrt(dt_s * dt_s + 2.0 * room / b_ego_mps2) - dt_s)


def ttc_barrier_speed(
    speed: np.ndarray,
    lead_mps: np.ndarray,
    gap_m: np.ndarray,
    dt_s: float,
    ttc_s: float,
    gamma: float,
    margin_m: float,
    lead_decel_mps2: np.ndarray | None = None,
) -> np.ndarray:
    """The largest next speed [m/s] (A,) that keeps h = gap − margin − τ·(v − v_lead) above
    (1 − γ)·h one step later; inf without a leader. The leader's speed is held over the step,
    or, with ``lead_decel_mps2`` = a_L ≤ 0 (A,), it brakes on at a_L: it covers
    v_lead·dt + a_L·dt²/2 and ends at v_lead + a_L·dt, which lowers the bound by
    −a_L·dt·(dt/2 + τ)/(dt + τ)."""
    h = gap_m - margin_m - ttc_s * (speed - lead_mps)
    with np.errstate(invalid="ignore"):  # inf gaps give nan here, replaced below
        room = gap_m - margin_m + lead_mps * (dt_s + ttc_s) - (1.0 - gamma) * h
        if lead_decel_mps2 is not None:
            room = room + np.minimum(lead_decel_mps2, 0.0) * dt_s * (0.5 * dt_s + ttc_s)
        v = room / (dt_s + ttc_s)
    return np.where(np.isfinite(gap_m), v, np.inf)


def defensive_foes(
    foes: list[tuple[float, float, float, float, bool, float]],
    zippers: list[bool],
    length_m: float,
) -> list[tuple[float, float, float, float, bool, float]]:
    """Junction foes as ``"defensive"`` judges them, in :func:`udssc_bench.drivers.yield_gap`'s
    tuples (ego dist, ego exit, foe dist, foe exit [m], ego must yield, foe speed [m/s]); one
    flag per foe in ``zippers`` (it meets the ego at a zipper merge).

    A foe under way (faster than :data:`MOVING_MPS`) is yielded to whatever its priority, except
    at a zipper, where the two take turns. And a foe is in the conflict area until its rear is
    out: SUMO's exit distance is its front's, so it is moved back by ``length_m`` (on the figure
    eight a human whose front was 0.3 m past the exit, its body still across the agent's lane,
    released the agent's stop, and the agent drove into it)."""
    return [
        (*f[:3], f[3] + length_m, f[4] or (f[5] > MOVING_MPS and not zipper), f[5])
        for f, zipper in zip(foes, zippers, strict=True)
    ]


def waits_for_ego(
    foes: list[tuple[float, float, float, float, bool, float]],
    zippers: list[bool],
    length_m: float,
) -> bool:
    """Whether a foe that yields to the ego waits at rest (at most :data:`MOVING_MPS`) within
    ``length_m`` of the conflict, the ego not yet committed to it (``yield_gap``'s tuples, as
    the host sees them; not at a zipper). Behind ``"defensive"`` the ego then accelerates no
    harder than its host: such a human judges its gap by the ego's speed, and on the figure
    eight's twin one started when an agent that had sped from 0.7 to 9 m/s in 4 s was 1.2 s
    from the conflict, too close to stop."""
    return any(
        f[0] >= 0.0 and not f[4] and not zipper and f[5] <= MOVING_MPS and -0.5 < f[2] <= length_m
        for f, zipper in zip(foes, zippers, strict=True)
    )


def moving_foe_holds(
    foes: list[tuple[float, float, float, float, bool, float]], hold_mps: float = CREEP_MPS
) -> bool:
    """Whether a foe the ego yields to still moves (faster than ``hold_mps`` [m/s], the
    shield's :attr:`Shield.inside_hold_mps`) and is not yet out of the conflict area (the tuples
    of :func:`defensive_foes`): inside a junction only such a foe holds a stop."""
    return any(f[4] and f[3] > 0.0 and f[5] > hold_mps for f in foes)


SHIELDS: dict[str, Shield | None] = {
    "none": None,
    "gipps": Shield("gipps"),
    "ttc": Shield("ttc", ttc=True),
    "defensive": Shield(
        "defensive", ttc=True, yield_to_moving=True, inside_hold_mps=CREEP_MPS, lead_decel=True
    ),
}
"""shield name → its rule (None: no shield, the default)"""


def shield_for(name: str) -> Shield | None:
    """The shield called ``name``; a ValueError names the valid ones."""
    if name not in SHIELDS:
        raise ValueError(f"shield={name!r}: choose one of {', '.join(SHIELDS)}")
    return SHIELDS[name]
