"""The verdict at the end of a training run: the final policy against IDM on held-out seeds,
nominal and on the scene's robustness twin, as one table (``verdict.json`` in the run folder).

Held-out seeds are :data:`VERDICT_SEED_BASE` + 0, 1, …: disjoint from the protocols' evaluation
seeds (0–29), the validation seeds (500 000 + k), the headroom's tuning seeds (100 000 + k) and the
ES training seeds (1 000 000 + …), and the same for every run of a scene, so two runs' verdicts
compare. The twin's levels are the leaderboard's (:func:`udssc_bench.perturbations.presets.
twin_levels`). Every figure is paired by seed: the policy and IDM play the same episodes.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from udssc_bench.evaluation.pool import Task, ThetaMsg
from udssc_bench.evaluation.stats import conflict_rate, improvement, paired_difference
from udssc_bench.evaluation.verdict_seeds import VERDICT_SEED_BASE
from udssc_bench.perturbations.presets import twin_levels_for


def verdict_seeds(n: int) -> list[int]:
    """The first ``n`` held-out seeds."""
    return [VERDICT_SEED_BASE + k for k in range(n)]


def _condition(pol: list, idm: list) -> dict[str, Any]:
    """One condition's row from the policy's and IDM's task results on the same seeds."""
    ret = [r.episode_return for r in pol]
    base = [r.episode_return for r in idm]
    gain = paired_difference(ret, base)

    def metric(rows: list, key: str) -> float | None:
        vals = [r.extra["metrics"].get(key) for r in rows]
        vals = [v for v in vals if v is not None and not math.isnan(v)]
        return float(np.mean(vals)) if vals else None

    return {
        "policy_mean": float(np.mean(ret)),
        "idm_mean": float(np.mean(base)),
        "gain": gain,
        "gain_share": improvement(float(np.mean(ret)), float(np.mean(base))),
        "above_idm": int(sum(a > b for a, b in zip(ret, base, strict=True))),
        "mean_speed_mps": [metric(pol, "mean_speed_mps"), metric(idm, "mean_speed_mps")],
        "throughput_veh_per_h": [
            metric(pol, "throughput_veh_per_h"),
            metric(idm, "throughput_veh_per_h"),
        ],
        "conflict_rate_s_per_agent_h": [
            conflict_rate([r.extra["metrics"] for r in pol]),
            conflict_rate([r.extra["metrics"] for r in idm]),
        ],
        "collisions": [int(sum(r.collided for r in pol)), int(sum(r.collided for r in idm))],
        "holds": bool(gain["ci95"][0] > 0 and not any(r.collided for r in pol)),
    }


def verdict_twin(env_cfg) -> tuple[tuple[str, Any], ...]:
    """The twin's levels a verdict plays for a run of config ``env_cfg``, as sorted (field,
    value) pairs: sensor and actuation faults with open traffic (the city's ``traffic="open"``
    and every open-road scene), the ``all`` preset on a closed scene."""
    return tuple(sorted(twin_levels_for(env_cfg).items()))


def run_verdict(pool, theta: np.ndarray, n_seeds: int, env_cfg) -> dict[str, Any]:
    """θ (deterministic) and IDM on ``n_seeds`` held-out seeds, nominal and twin, on ``pool``
    (a worker pool of the run's env, config ``env_cfg``, and network). IDM is the unshielded
    host (an α = 0 episode is never shielded). A run behind a shield also plays the shield's
    own driver (floor it behind the same shield, :data:`~udssc_bench.evaluation.builtin.
    SHIELD_DRIVER`) and pairs the policy against it (``vs_shield_driver`` per condition): a
    gain over IDM that floor it behind the shield matches is the shield's, not the policy's."""
    from udssc_bench.evaluation.builtin import SHIELD_DRIVER

    seeds = verdict_seeds(n_seeds)
    twin = verdict_twin(env_cfg)
    shielded = getattr(env_cfg, "shield", "none") != "none"
    pool.set_theta(ThetaMsg(-1, theta))
    kinds = ("theta", "idm", "builtin") if shielded else ("theta", "idm")
    tasks = [
        Task(kind, s, perturb=p, name=SHIELD_DRIVER if kind == "builtin" else "")
        for p in ((), twin)
        for kind in kinds
        for s in seeds
    ]
    res = pool.run(tasks)
    n, k = len(seeds), len(kinds)
    out: dict[str, Any] = {"seeds": seeds, "twin_levels": dict(twin)}
    for i, cond in enumerate(("nominal", "twin")):
        rows = res[i * k * n : (i + 1) * k * n]
        out[cond] = _condition(rows[:n], rows[n : 2 * n])
        if shielded:
            driver = [r.episode_return for r in rows[2 * n :]]
            out[cond]["vs_shield_driver"] = paired_difference(
                [r.episode_return for r in rows[:n]], driver
            )
            out[cond]["shield_driver_mean"] = float(np.mean(driver))
    if shielded:
        out["shield"] = env_cfg.shield
    return out


def _pair(v: list, fmt: str) -> str:
    return " / ".join("–" if x is None else format(x, fmt) for x in v)


def format_verdict(v: dict[str, Any]) -> str:
    """The verdict as a plain-text table (policy / IDM where a figure has both)."""
    s = v["seeds"]
    head = f"verdict on {len(s)} held-out seeds ({s[0]}…{s[-1]}), paired against IDM:"
    cols = ("", "vs IDM [95 % CI]", "above IDM", "speed m/s", "throughput veh/h",
            "conflicts s/agent-h", "collisions", "holds")  # fmt: skip
    rows = [cols]
    for name in ("nominal", "twin"):
        c = v[name]
        g = c["gain"]
        share = "" if c["gain_share"] is None else f" ({100 * c['gain_share']:+.1f} %)"
        rows.append(
            (
                name,
                f"{g['mean']:+.1f} [{g['ci95'][0]:+.1f}, {g['ci95'][1]:+.1f}]{share}",
                f"{c['above_idm']} of {len(s)}",
                _pair(c["mean_speed_mps"], ".3f"),
                _pair(c["throughput_veh_per_h"], ".0f"),
                _pair(c["conflict_rate_s_per_agent_h"], ".1f"),
                _pair(c["collisions"], "d"),
                "yes" if c["holds"] else "no",
            )
        )
    widths = [max(len(r[k]) for r in rows) for k in range(len(cols))]
    lines = ["  ".join(x.ljust(w) for x, w in zip(r, widths, strict=True)) for r in rows]
    tail = [
        "holds: the paired interval lies above zero and the policy never collided "
        "(policy / IDM in the other columns)"
    ]
    if v.get("shield"):
        for name in ("nominal", "twin"):
            g = v[name]["vs_shield_driver"]
            tail.append(
                f"{name}: vs the shield's own driver (floor it behind shield={v['shield']}): "
                f"{g['mean']:+.1f} [{g['ci95'][0]:+.1f}, {g['ci95'][1]:+.1f}]"
            )
    return "\n".join([head, *lines, *tail])


def verdict_levels(v: dict[str, Any]) -> tuple[tuple[float, str], ...]:
    """The nominal verdict as horizontal lines of a learning curve."""
    n, c = len(v["seeds"]), v["nominal"]
    return (
        (c["idm_mean"], f"IDM, verdict ({n} held-out seeds)"),
        (c["policy_mean"], f"final policy, verdict ({n} held-out seeds)"),
    )
