"""The leaderboard's learned entries with and without a shield (:mod:`udssc_bench.shields`),
nominal and on the track's robustness twin, paired against IDM without one on the same seeds.

For each (entry, track) of ``--entries``: the entry's policy file (its ONNX export, as the board
scores it) at the entry's α on the track's config, under every shield, nominal and twin; IDM
(α = 0, no shield) nominal and twin. Each row: mean return, the paired difference to IDM with its
95 % bootstrap interval, the seeds above IDM, collisions, the conflict rate (agent-seconds below
the conflict TTC per agent-hour), mean speed and the share of agent-steps the shield lowered.

``python baselines/safety/entries.py --entries es-seed:circle-v0 --seeds 0:10 > out.json`` (from
the repository root; ``entries.sh`` beside this file runs the committed set).
"""

from __future__ import annotations

import argparse
import json
import sys
import tomllib
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

import udssc_bench
from udssc_bench.evaluation.policies import open_policy_file
from udssc_bench.evaluation.rollout import run_episode, zero_policy
from udssc_bench.evaluation.stats import conflict_rate, paired_difference
from udssc_bench.provenance import provenance
from udssc_bench.scoring.protocol import TRACKS, TWINS
from udssc_bench.shields import SHIELDS

SUBMISSIONS = Path("baselines/submissions")


def entry_track(entry: str, track: str) -> tuple[Path, float, str]:
    """The policy file, α and observation an entry's submission.toml gives for a track."""
    meta = tomllib.loads((SUBMISSIONS / entry / "submission.toml").read_text())
    t = meta["tracks"][track]
    return SUBMISSIONS / entry / t["policy"], float(t["alpha"]), TRACKS[track].observation


def play(job: tuple[str, str, str, str, int]) -> dict:
    """One episode: (entry or "idm", track, shield, condition, seed) → its figures."""
    entry, track, shield, condition, seed = job
    spec = TRACKS[track]
    cfg = {**spec.config, "observation": spec.observation, "shield": shield}
    if condition == "twin":
        cfg.update(TWINS[track])
    close = None
    if entry == "idm":
        policy, cfg["alpha"] = zero_policy, 0.0
    else:
        path, cfg["alpha"], _ = entry_track(entry, track)
        policy, _, close = open_policy_file(path)
    env = udssc_bench.make(spec.env_id, **cfg)
    try:
        r = run_episode(env, policy, seed)
    finally:
        env.close()
        if close:
            close()
    return {
        "job": list(job),
        "return": r.episode_return,
        "collided": r.collided,
        "mean_speed_mps": r.mean_speed_mps,
        "reward_terms": r.reward_terms,
        "metrics": r.metrics,
        "agent_steps": round(r.metrics["agent_s"] / env.config.step_length_s),
    }


def summarise(rows: list[dict], seeds: list[int]) -> list[dict]:
    """One row per (entry, track, shield, condition), paired against unshielded IDM."""
    by: dict = {}
    for r in rows:
        entry, track, shield, cond, seed = r["job"]
        by.setdefault((entry, track, shield, cond), {})[seed] = r
    out = []
    for (entry, track, shield, cond), per in sorted(by.items()):
        if entry == "idm" and shield != "none":
            continue
        eps = [per[s] for s in seeds]
        idm = by[("idm", track, "none", cond)]
        ret = [e["return"] for e in eps]
        base = [idm[s]["return"] for s in seeds]
        steps = sum(e["agent_steps"] for e in eps)
        out.append(
            {
                "entry": entry,
                "track": track,
                "shield": shield,
                "condition": cond,
                "return": float(np.mean(ret)),
                "vs_idm": paired_difference(ret, base),
                "above_idm": int(sum(a > b for a, b in zip(ret, base, strict=True))),
                "collisions": int(sum(e["collided"] for e in eps)),
                "conflict_rate_s_per_agent_h": conflict_rate([e["metrics"] for e in eps]),
                "mean_speed_mps": float(np.mean([e["mean_speed_mps"] for e in eps])),
                "idm_mean_speed_mps": float(np.mean([idm[s]["mean_speed_mps"] for s in seeds])),
                "conflict_term": float(np.mean([e["reward_terms"]["conflict"] for e in eps])),
                "shield_share": (
                    sum(e["metrics"]["shield_interventions"] for e in eps) / steps if steps else 0
                ),
            }
        )
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--entries", required=True, help="entry:track pairs, comma-separated")
    ap.add_argument("--seeds", default="0:10", help="first:stop of the episode seeds")
    ap.add_argument("--shields", default=",".join(SHIELDS))
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    lo, hi = (int(x) for x in args.seeds.split(":"))
    seeds = list(range(lo, hi))
    pairs = [tuple(p.split(":")) for p in args.entries.split(",")]
    jobs = []
    for entry, track in pairs:
        for cond in ("nominal", "twin"):
            for shield in args.shields.split(","):
                jobs += [(entry, track, shield, cond, s) for s in seeds]
    for track in sorted({t for _, t in pairs}):
        jobs += [("idm", track, "none", c, s) for c in ("nominal", "twin") for s in seeds]
    with ProcessPoolExecutor(args.workers) as pool:
        rows = list(pool.map(play, jobs))
    json.dump(
        {
            "entries": [list(p) for p in pairs],
            "seeds": seeds,
            "command": " ".join(["python", *sys.argv]),
            "summary": summarise(rows, seeds),
            "episodes": rows,
            **provenance(),
        },
        sys.stdout,
        indent=1,
    )


if __name__ == "__main__":
    main()
