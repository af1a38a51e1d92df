"""What each shield (:mod:`udssc_bench.shields`) costs IDM and the privileged references, and
whether a policy that floors it can collide under it: every scored track's dynamics, nominal and
on its robustness twin.

Drivers (one episode per seed, the same seeds for every driver, shield and condition):

- ``idm``: α = 0 (the host alone; a shield still bounds what the augmented vehicle executes);
- ``floor-full``: α = 1, a₊ = +3 m/s² every decision (always floors it);
- ``floor``: the degenerate row, α = 0.7, a₊ = +3 (:mod:`udssc_bench.evaluation.degenerate`);
- ``followerstopper`` (U = 4.5 m/s) and, in the city, ``absorb``: privileged references at α = 1
  deciding every 0.1 s, played nominal only (where the issue asks for their cost).

Each row holds the mean return, the paired difference to the same driver without a shield, the
paired difference to IDM without a shield, collisions, the conflict rate (agent-seconds below the
conflict TTC per agent-hour), mean speed and the share of agent-steps where the shield lowered the
acceleration. Observation: the state vector (dynamics do not depend on what the agents observe).

``python baselines/safety/shield_cost.py --track circle-v0 --seeds 0:10 > circle.json`` (from the
repository root; ``run.sh`` beside this file runs every track). ``--add-to circle.json`` plays
only the episodes that file lacks (a shield added since; the others are the same bit for bit)
and keeps the earlier run's command and provenance under ``earlier``; ``--again defensive``
plays that shield's episodes again too (a shield amended since).
"""

from __future__ import annotations

import argparse
import json
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

import udssc_bench
from udssc_bench.evaluation.builtin import builtin_policy
from udssc_bench.evaluation.rollout import run_episode
from udssc_bench.evaluation.stats import paired_difference
from udssc_bench.provenance import provenance
from udssc_bench.scoring.protocol import TRACKS
from udssc_bench.shields import SHIELDS

DRIVERS = {  # name → (α, decision interval [s] or None for the env's)
    "idm": (0.0, None),
    "floor-full": (1.0, None),
    "floor": (0.7, None),
    "followerstopper": (1.0, 0.1),
    "absorb": (1.0, 0.1),
}
NOMINAL_ONLY = ("followerstopper", "absorb")


def config_for(track: str, shield: str, condition: str, driver: str) -> dict:
    """The env config of one cell: the track's, on the state vector, with the shield, the twin's
    levels and the driver's α and decision interval."""
    from udssc_bench.scoring.protocol import TWINS

    spec = TRACKS[track]
    alpha, interval = DRIVERS[driver]
    cfg = {**spec.config, "observation": "state", "shield": shield, "alpha": alpha}
    if interval is not None:
        cfg["action_interval_s"] = interval
    if condition == "twin":
        cfg.update(TWINS[track])
    return cfg


def play(job: tuple[str, str, str, str, int]) -> dict:
    """One episode: (track, shield, condition, driver, seed) → its figures."""
    track, shield, condition, driver, seed = job
    env = udssc_bench.make(TRACKS[track].env_id, **config_for(track, shield, condition, driver))
    if driver == "floor-full":
        full = np.full(1, 3.0, dtype=np.float32)
        policy = lambda obs: dict.fromkeys(obs, full)  # noqa: E731
    else:
        policy = builtin_policy(driver, env)
    r = run_episode(env, policy, seed)
    env.close()
    m = r.metrics
    return {
        "job": list(job),
        "return": r.episode_return,
        "collided": r.collided,
        "conflict_agent_s": m["conflict_agent_s"],
        "agent_s": m["agent_s"],
        "agent_steps": round(m["agent_s"] / env.config.step_length_s),
        "shield_interventions": m["shield_interventions"],
        "mean_speed_mps": r.mean_speed_mps,
        "sim_steps": r.sim_steps,
    }


def summarise(rows: list[dict], seeds: list[int]) -> list[dict]:
    """One entry per (shield, condition, driver), paired against the unshielded driver and IDM."""
    by = {}
    for r in rows:
        _, shield, cond, driver, seed = r["job"]
        by.setdefault((shield, cond, driver), {})[seed] = r
    out = []
    for (shield, cond, driver), per in sorted(by.items()):
        eps = [per[s] for s in seeds]
        ret = [e["return"] for e in eps]
        bare = by.get(("none", cond, driver))
        idm = by.get(("none", cond, "idm"))
        agent_s = sum(e["agent_s"] for e in eps)
        steps = sum(e["agent_steps"] for e in eps)
        out.append(
            {
                "shield": shield,
                "condition": cond,
                "driver": driver,
                "return": float(np.mean(ret)),
                "vs_unshielded": paired_difference(ret, [bare[s]["return"] for s in seeds]),
                "vs_idm": paired_difference(ret, [idm[s]["return"] for s in seeds]),
                "collisions": sum(e["collided"] for e in eps),
                "conflict_rate_s_per_agent_h": (
                    sum(e["conflict_agent_s"] for e in eps) / (agent_s / 3600.0) if agent_s else 0.0
                ),
                "mean_speed_mps": float(np.mean([e["mean_speed_mps"] for e in eps])),
                "shield_share": sum(e["shield_interventions"] for e in eps) / steps if steps else 0,
            }
        )
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--track", required=True, choices=sorted(TRACKS))
    ap.add_argument("--seeds", default="0:10", help="first:stop of the episode seeds")
    ap.add_argument("--drivers", default="idm,floor-full,floor,followerstopper")
    ap.add_argument("--twin-drivers", default="idm,floor-full,floor")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument(
        "--add-to",
        metavar="FILE",
        help="an earlier output of this script for the same track and seeds: play only the "
        "episodes it lacks (a shield added since) and write it out again with them",
    )
    ap.add_argument(
        "--again",
        default="",
        metavar="SHIELD,...",
        help="with --add-to: play these shields' episodes again (a shield amended since)",
    )
    args = ap.parse_args()
    if args.again and not args.add_to:
        ap.error("--again replays episodes of an --add-to file: give --add-to FILE")
    lo, hi = (int(x) for x in args.seeds.split(":"))
    seeds = list(range(lo, hi))
    jobs = [
        (args.track, shield, cond, driver, seed)
        for cond, drivers in (("nominal", args.drivers), ("twin", args.twin_drivers))
        for driver in drivers.split(",")
        if driver
        for shield in SHIELDS
        for seed in seeds
    ]
    kept, earlier = [], []
    if args.add_to:
        old = json.loads(Path(args.add_to).read_text())
        if old["track"] != args.track or old["seeds"] != seeds:
            sys.exit(f"{args.add_to} holds {old['track']} on seeds {old['seeds']}, not these")
        again = set(filter(None, args.again.split(",")))
        if again - set(SHIELDS):
            ap.error(f"--again {args.again}: choose from {', '.join(SHIELDS)}")
        kept = [e for e in old["episodes"] if e["job"][1] not in again]
        have = {tuple(e["job"]) for e in kept}
        jobs = [j for j in jobs if j not in have]
        skip = ("summary", "episodes", "earlier")
        earlier = [*old.get("earlier", []), {k: v for k, v in old.items() if k not in skip}]
    with ProcessPoolExecutor(args.workers) as pool:
        rows = kept + list(pool.map(play, jobs))
    json.dump(
        {
            "track": args.track,
            "seeds": seeds,
            "command": " ".join(["python", *sys.argv]),
            "summary": summarise(rows, seeds),
            "episodes": rows,
            **provenance(),
            **({"earlier": earlier} if earlier else {}),
        },
        sys.stdout,
        indent=1,
    )


if __name__ == "__main__":
    main()
