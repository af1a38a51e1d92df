"""FollowerStopper through the learners' interface on udssc-v2 (4 agents): does the privileged
reference keep its headroom when it decides every 1 s (as policies do) instead of every 0.1 s,
and when its correction passes the α-blend with IDM?

Prints one JSON object: per (α, decision interval, U) the returns on seeds 0–9 and the paired
difference against IDM on the same seeds. Run from the repository root:
``python baselines/headroom/interface/fs_interface.py > baselines/headroom/interface/fs.json``.
"""

from __future__ import annotations

import json
import sys

import numpy as np

import udssc_bench
from udssc_bench.evaluation.rollout import run_episode, zero_policy
from udssc_bench.evaluation.stats import paired_difference
from udssc_bench.provenance import provenance
from udssc_bench.references import ReferenceController

SEEDS = range(10)
CELLS = [
    (1.0, 0.1, 6.0),
    (1.0, 1.0, 6.0),
    (1.0, 1.0, 5.0),
    (1.0, 1.0, 7.0),
    (0.3, 1.0, 6.0),
    (0.7, 1.0, 6.0),
]
"""(α, decision interval [s], command speed U [m/s])"""


def returns(alpha: float, interval: float, u: float | None) -> list[float]:
    env = udssc_bench.make("udssc-v2", alpha=alpha, action_interval_s=interval)
    try:
        policy = zero_policy if u is None else ReferenceController(env, "followerstopper", u)
        return [run_episode(env, policy, seed=s, alpha=alpha).episode_return for s in SEEDS]
    finally:
        env.close()


def main() -> None:
    idm = returns(0.0, 1.0, None)
    rows = []
    for alpha, interval, u in CELLS:
        r = returns(alpha, interval, u)
        rows.append(
            {
                "alpha": alpha,
                "interval_s": interval,
                "u_mps": u,
                "returns": r,
                "mean": float(np.mean(r)),
                "vs_idm": paired_difference(r, idm),
            }
        )
        print(alpha, interval, u, rows[-1]["mean"], rows[-1]["vs_idm"]["mean"], file=sys.stderr)
    print(
        json.dumps(
            {
                "idm": idm,
                "idm_mean": float(np.mean(idm)),
                "cells": rows,
                "seeds": list(SEEDS),
                **provenance(),
            },
            indent=1,
        )
    )


if __name__ == "__main__":
    main()
