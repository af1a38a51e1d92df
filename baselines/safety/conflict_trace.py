"""Where a shielded driver's conflicts come from: every agent-step whose time to collision with
its real leader is under the conflict threshold (the steps the cost and the flow objective
count), with the gap, the speeds and what the leader did.

A shield's barrier keeps the time to collision above the threshold with the leader's speed held
over the step (:mod:`udssc_bench.shields`); this tool shows what happens when the leader does
not hold it. Each conflict step records the agent's gap [m] against the host's s₀, the leader's
deceleration over the step before [m/s²], and whether the leader is a vehicle the agent just
began to follow (a cut-in or a merge: a new leader id).

    python baselines/safety/conflict_trace.py --track cross-v0 --shield ttc --seeds 0:5 \\
        --driver shield-driver --out baselines/safety/conflicts-cross-v0.json

``--driver``: a built-in name (idm, shield-driver, …) or a policy file (.safetensors, .onnx)
played at ``--alpha``. ``--twin`` plays the track's robustness twin. ``--margin M`` plays the
shield with its gap margin (to a real leader's stopping point and in the barrier) set to M
metres instead of its own 0.5 m: an experiment, not a shield the envs offer.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from pathlib import Path

import numpy as np

import udssc_bench.envs.base as base
from udssc_bench.evaluation.builtin import BUILTINS, builtin_policy
from udssc_bench.evaluation.rollout import run_episode
from udssc_bench.provenance import provenance
from udssc_bench.registry import make
from udssc_bench.scoring.protocol import TRACKS, TWINS
from udssc_bench.shields import SHIELDS


def trace_episode(env, policy, seed: int, alpha: float, perturb: dict | None) -> dict:
    """Play one episode and return its conflict steps and totals."""
    steps: list[dict] = []
    last: dict[str, tuple[str, float]] = {}  # agent → (leader id, leader speed) one step before
    orig = base.conflicts_into

    def traced(v, v_lead, gap, ttc, rows, counts, slots):
        n = orig(v, v_lead, gap, ttc, rows, counts, slots)
        api = env.sim.api.vehicle
        closing = v[rows] - v_lead[rows]
        hit = (closing > 0.0) & (gap[rows] < ttc * closing)
        for k, r in enumerate(rows.tolist()):
            vid = env._ids[r]  # noqa: SLF001
            lead = api.getLeader(vid, env.config.leader_lookahead_m)
            lid = lead[0] if lead and lead[0] else ""
            before = last.get(vid)
            if hit[k]:
                dv = (before[1] - float(v_lead[r])) / env.config.step_length_s if before else None
                steps.append({
                    "step": env._clock,  # noqa: SLF001
                    "agent": vid,
                    "v_mps": round(float(v[r]), 3),
                    "v_lead_mps": round(float(v_lead[r]), 3),
                    "gap_m": round(float(gap[r]), 3),
                    "ttc_s": round(float(gap[r] / closing[k]), 3),
                    "leader": lid,
                    "new_leader": before is None or before[0] != lid,
                    "leader_decel_mps2": None if dv is None or before[0] != lid else round(dv, 2),
                    "edge": api.getRoadID(vid),
                })  # fmt: skip
            last[vid] = (lid, float(v_lead[r]))
        return n

    base.conflicts_into = traced
    try:
        res = run_episode(env, policy, seed, alpha=alpha, perturb=perturb)
    finally:
        base.conflicts_into = orig
    agent_steps = env._safety["agent_steps"]  # noqa: SLF001
    return {
        "seed": seed,
        "return": res.episode_return,
        "collisions": int(res.collided),
        "agent_steps": agent_steps,
        "conflict_steps": len(steps),
        "conflicts": steps,
    }


def summarise(episodes: list[dict], s0_m: float) -> dict:
    """Totals over the episodes: how many conflict steps, and the share of them with the gap
    under the host's s₀, with a new leader, and with the leader braking at ≥ 3 m/s²."""
    steps = [c for e in episodes for c in e["conflicts"]]
    agent_steps = sum(e["agent_steps"] for e in episodes)
    n = len(steps)

    def share(pred) -> float | None:
        return round(sum(1 for c in steps if pred(c)) / n, 3) if n else None

    return {
        "conflict_steps": n,
        "agent_steps": agent_steps,
        "conflict_rate_s_per_agent_h": round(3600.0 * n / agent_steps, 2) if agent_steps else 0.0,
        "collisions": sum(e["collisions"] for e in episodes),
        "mean_return": float(np.mean([e["return"] for e in episodes])),
        "share_gap_under_s0": share(lambda c: c["gap_m"] < s0_m),
        "share_new_leader": share(lambda c: c["new_leader"]),
        "share_leader_braking_3": share(lambda c: (c["leader_decel_mps2"] or 0.0) >= 3.0),
        "median_gap_m": float(np.median([c["gap_m"] for c in steps])) if n else None,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--track", required=True, choices=sorted(TRACKS))
    ap.add_argument("--shield", default="ttc")
    ap.add_argument("--seeds", default="0:5", help="START:STOP (default 0:5)")
    ap.add_argument("--driver", default="shield-driver", help="built-in name or policy file")
    ap.add_argument("--alpha", type=float, default=None, help="α for a policy file")
    ap.add_argument("--twin", action="store_true", help="play the track's robustness twin")
    ap.add_argument(
        "--margin",
        type=float,
        default=None,
        help="replace the shield's margin_m [m] (an experiment; default: the shield's)",
    )
    ap.add_argument(
        "--lead-decel",
        choices=("on", "off"),
        default=None,
        help="turn the shield's lead_decel on or off (an experiment)",
    )
    ap.add_argument("--out", help="also write the JSON here")
    args = ap.parse_args()
    spec = TRACKS[args.track]
    lo, hi = (int(x) for x in args.seeds.split(":"))
    if args.driver in BUILTINS:
        alpha = BUILTINS[args.driver].alpha
    elif args.alpha is None:
        ap.error("--alpha is needed with a policy file")
    else:
        alpha = args.alpha
    lead_decel = None if args.lead_decel is None else args.lead_decel == "on"
    changes = {"margin_m": args.margin, "lead_decel": lead_decel}
    if any(v is not None for v in changes.values()):  # the same shield, other parameters
        changes = {k: v for k, v in changes.items() if v is not None}
        SHIELDS[args.shield] = dataclasses.replace(SHIELDS[args.shield], **changes)
    config = {**spec.config, "observation": spec.observation, "shield": args.shield}
    env = make(spec.env_id, **{**config, "alpha": alpha})
    if args.driver in BUILTINS:
        policy = builtin_policy(args.driver, env)
    else:
        from udssc_bench.evaluation.policies import open_policy_file

        policy, _, _ = open_policy_file(args.driver)
    perturb = dict(TWINS[args.track]) if args.twin else None
    episodes = []
    for seed in range(lo, hi):
        episodes.append(trace_episode(env, policy, seed, alpha, perturb))
        e = episodes[-1]
        print(f"seed {seed}: return {e['return']:.1f}, {e['conflict_steps']} conflict steps, "
              f"{e['collisions']} collisions", file=sys.stderr)  # fmt: skip
    env.close()
    out = {
        "track": args.track,
        "shield": args.shield,
        "margin_m": SHIELDS[args.shield].margin_m if SHIELDS[args.shield] else None,
        "lead_decel": SHIELDS[args.shield].lead_decel if SHIELDS[args.shield] else None,
        "driver": args.driver,
        "alpha": alpha,
        "condition": "twin" if args.twin else "nominal",
        "seeds": list(range(lo, hi)),
        "summary": summarise(episodes, env.config.idm_s0_m),
        "episodes": episodes,
        "command": "python baselines/safety/conflict_trace.py " + " ".join(sys.argv[1:]),
        **provenance(),
    }
    print(json.dumps(out["summary"], indent=2))
    if args.out:
        Path(args.out).write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()
