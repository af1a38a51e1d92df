"""udssc-v2 with 4 agents, the headroom map's refinement: can a privileged reference reach the
5 % the design asks for?

Three tries, each a FollowerStopper (FS) at α = 1 deciding every 0.1 s:

1. **U on a finer grid.** The map tuned U over 3, 4, 5, 6, 7, 8, 10, 12, 15 m/s on 5 tuning
   seeds and chose 6. Here U ∈ {4, 4.5, 5, 5.5, 6} plays 20 tuning seeds (100000–100019),
   paired against IDM on the same seeds. The best U then plays the protocol's seeds 0–29.
2. **Junction courtesy** (gap creation at the junctions): an agent that has priority stops short
   of the conflict point while a foe that must yield to it waits within 10 m of its stop line,
   for at most 6 s per junction. The foes are SUMO's own (``getJunctionFoes``, 40 m ahead).
3. **Lane-change courtesy** (gap creation at the lane drops and forced lane changes): an agent
   treats a vehicle in the next lane that wants to move into its lane for its route (SUMO's
   strategic lane-change request) as its leader while that vehicle is at most 20 m ahead, and so
   opens the gap it needs.
4. **Jam absorption** (``udssc-bench evaluate --policy absorb``, :mod:`udssc_bench.references`,
   metering written for the city's queues): U capped so that the agent meets the queue ahead
   as it clears.

2, 3 and 4 play the protocol's seeds 0–29 at the best U from 1. Every row is paired against IDM on
its own seeds, with a 95 % bootstrap interval; its flow terms and traffic figures are the means
over its seeds. Writes one JSON object to stdout. From the repository root:
``bash baselines/headroom/refine-4agents/run.sh`` (about 10 minutes on 2 cores).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from concurrent.futures import ProcessPoolExecutor

import numpy as np

import udssc_bench
from udssc_bench.drivers import follower_stopper_speed
from udssc_bench.evaluation.rollout import run_episode, zero_policy
from udssc_bench.evaluation.stats import paired_difference
from udssc_bench.provenance import provenance
from udssc_bench.references import ReferenceController

ENV_ID = "udssc-v2"
U_GRID = (4.0, 4.5, 5.0, 5.5, 6.0)
"""FollowerStopper set speeds tried on the tuning seeds [m/s]"""
TUNE_SEEDS = list(range(100_000, 100_020))
EVAL_SEEDS = list(range(30))
JUNCTION_REACH_M = 40.0
FOE_WAITING_M = 10.0
"""a foe this near its stop line and slower than 1 m/s is waiting for the agent [m]"""
MAX_COURTESY_S = 6.0
LANE_REACH_M = 20.0
BRAKE_MPS2 = 1.5
STOP_SHORT_M = 4.0
LCA_LEFT, LCA_RIGHT, LCA_STRATEGIC = 2, 4, 8
"""SUMO's lane-change state bits (``libsumo.vehicle.getLaneChangeState``)"""


class Courtesy:
    """FollowerStopper at set speed ``u`` [m/s], plus one courtesy rule (``"none"``,
    ``"junction"`` or ``"lane"``; see the module's docstring); one per env."""

    def __init__(self, env, u: float, rule: str) -> None:
        self.env, self.u, self.rule = env, u, rule
        self.yielding_s: dict[str, float] = {}
        self.cooldown_s: dict[str, float] = {}
        self.courtesy_steps = 0
        self._episode = None

    def __call__(self, obs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        env = self.env
        if self._episode != env.seed_used or env.sim_steps == 0:
            self.yielding_s, self.cooldown_s, self._episode = {}, {}, env.seed_used
        dt = env.config.step_length_s
        out = {}
        for agent, (v, v_lead, gap) in env.follow_state().items():
            if self.rule == "lane":
                gap, v_lead = self._lane_changer(agent, gap, v_lead)
            v_cmd = follower_stopper_speed(gap, v_lead, v, self.u)
            if self.rule == "junction":
                v_cmd = min(v_cmd, self._junction_cap(agent, dt))
            out[agent] = np.array([(v_cmd - v) / dt], dtype=np.float32)
        return out

    def _junction_cap(self, agent: str, dt: float) -> float:
        """The speed [m/s] that stops the agent short of a conflict where a foe waits for it."""
        if self.cooldown_s.get(agent, 0.0) > 0.0:
            self.cooldown_s[agent] -= dt
            return math.inf
        index, speeds = self.env.view.index, self.env.view.speeds
        for foe, ego_dist, foe_dist, *_, ego_yields, foe_yields in self.env.sim.junction_foes(
            agent, JUNCTION_REACH_M
        ):
            i = index.get(foe)
            waiting = i is not None and speeds[i] < 1.0 and foe_dist < FOE_WAITING_M
            if foe_yields and not ego_yields and waiting and ego_dist > 1.0:
                self.courtesy_steps += 1
                self.yielding_s[agent] = self.yielding_s.get(agent, 0.0) + dt
                if self.yielding_s[agent] > MAX_COURTESY_S:
                    self.yielding_s[agent], self.cooldown_s[agent] = 0.0, 5.0
                return math.sqrt(2.0 * BRAKE_MPS2 * max(ego_dist - STOP_SHORT_M, 0.0))
        self.yielding_s[agent] = 0.0
        return math.inf

    def _lane_changer(self, agent: str, gap: float, v_lead: float) -> tuple[float, float]:
        """Gap [m] and speed [m/s] of the nearer of the leader and a vehicle that wants into
        the agent's lane ahead of it."""
        veh = self.env.sim.api.vehicle
        for neighbours, wants, towards in (
            (veh.getLeftLeaders, LCA_RIGHT, -1),
            (veh.getRightLeaders, LCA_LEFT, 1),
        ):
            for other, dist in neighbours(agent, False):
                if dist > LANE_REACH_M:
                    continue
                state = veh.getLaneChangeState(other, towards)[0]
                if state & wants and state & LCA_STRATEGIC and max(dist, 0.0) < gap:
                    gap, v_lead = max(dist, 0.0), veh.getSpeed(other)
                    self.courtesy_steps += 1
        return gap, v_lead


def play(job: tuple[str, float, list[int]]) -> dict:
    """Play one policy (``idm``, a courtesy rule or ``absorb`` at U) on seeds; its returns and
    figures."""
    rule, u, seeds = job
    env = udssc_bench.make(ENV_ID, action_interval_s=0.1)
    try:
        if rule == "idm":
            policy = zero_policy
        elif rule == "absorb":
            policy = ReferenceController(env, "absorb", u_mps=u)
        else:
            policy = Courtesy(env, u, rule)
        alpha = 0.0 if rule == "idm" else 1.0
        episodes = [run_episode(env, policy, seed=s, alpha=alpha) for s in seeds]
    finally:
        env.close()
    first = episodes[0]
    terms = {k: float(np.mean([e.reward_terms[k] for e in episodes])) for k in first.reward_terms}
    metrics = {k: float(np.mean([e.metrics[k] for e in episodes])) for k in first.metrics}
    return {
        "policy": rule,
        "u_mps": None if rule == "idm" else u,
        "seeds": seeds,
        "returns": [e.episode_return for e in episodes],
        "reward_terms": terms,
        "metrics": metrics,
        "collisions": sum(len(e.collisions) for e in episodes),
        "courtesy_steps": getattr(policy, "courtesy_steps", 0),
    }


def paired(row: dict, idm: dict) -> dict:
    """``row`` with its paired difference against IDM on the same seeds, in points and in %."""
    p = paired_difference(row["returns"], idm["returns"])
    base = float(np.mean(idm["returns"]))
    return {**row, "vs_idm": p, "gain_pct": 100.0 * p["mean"] / base}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--workers", type=int, default=2, help="processes (default: 2)")
    args = ap.parse_args()
    # one job per (policy, 5 seeds) so that two workers stay busy
    chunks = [TUNE_SEEDS[i : i + 5] for i in range(0, len(TUNE_SEEDS), 5)]
    jobs = [("idm", 0.0, c) for c in chunks] + [("none", u, c) for u in U_GRID for c in chunks]
    with ProcessPoolExecutor(args.workers) as pool:
        parts = list(pool.map(play, jobs))
        tune = [merge(parts[i : i + len(chunks)]) for i in range(0, len(parts), len(chunks))]
        idm_tune, fs_tune = tune[0], [paired(r, tune[0]) for r in tune[1:]]
        best = max(fs_tune, key=lambda r: r["vs_idm"]["mean"])["u_mps"]
        print(f"tuned U = {best} m/s", file=sys.stderr)
        chunks = [EVAL_SEEDS[i : i + 5] for i in range(0, len(EVAL_SEEDS), 5)]
        rules = ("idm", "none", "junction", "lane", "absorb")
        parts = list(pool.map(play, [(r, best, c) for r in rules for c in chunks]))
    evals = [merge(parts[i : i + len(chunks)]) for i in range(0, len(parts), len(chunks))]
    idm_eval = evals[0]
    references = [paired(r, idm_eval) for r in evals[1:]]
    for row in fs_tune + references:
        print(row["policy"], row["u_mps"], f"{row['gain_pct']:+.2f} %", file=sys.stderr)
    out = {
        "env": ENV_ID,
        "n_agents": 4,
        "tuning": {"seeds": TUNE_SEEDS, "idm": idm_tune, "followerstopper": fs_tune},
        "tuned_u_mps": best,
        "evaluation": {
            "seeds": EVAL_SEEDS,
            "idm": idm_eval,
            "references": references,
        },
        "command": f"python baselines/headroom/refine-4agents/refine.py --workers {args.workers}",
        **provenance(),
    }
    print(json.dumps(out, indent=1))


def merge(parts: list[dict]) -> dict:
    """One policy's rows over consecutive seed chunks as one row (means weighted by seeds)."""
    n = [len(p["seeds"]) for p in parts]
    avg = lambda key: {  # noqa: E731
        k: float(np.average([p[key][k] for p in parts], weights=n)) for k in parts[0][key]
    }
    return {
        "policy": parts[0]["policy"],
        "u_mps": parts[0]["u_mps"],
        "seeds": [s for p in parts for s in p["seeds"]],
        "returns": [r for p in parts for r in p["returns"]],
        "reward_terms": avg("reward_terms"),
        "metrics": avg("metrics"),
        "collisions": sum(p["collisions"] for p in parts),
        "courtesy_steps": sum(p["courtesy_steps"] for p in parts),
    }


if __name__ == "__main__":
    main()
