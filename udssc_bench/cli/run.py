"""``udssc-bench evaluate`` and ``udssc-bench replay``: play seeded episodes of a driver."""

from __future__ import annotations

import argparse
import json

from udssc_bench.cli.common import (
    ENV_HELP,
    CliError,
    add_config_flags,
    add_fs_u_flag,
    config_from_args,
    require,
    resolve_policy,
)
from udssc_bench.registry import resolve


def main_evaluate(args: argparse.Namespace) -> dict:
    """Evaluate a driver (IDM or a policy file) over seeded episodes; returns the result."""
    from tqdm import tqdm

    from udssc_bench.evaluation.rollout import run_episode
    from udssc_bench.evaluation.stats import conflict_rate, mean_ci95
    from udssc_bench.provenance import provenance
    from udssc_bench.registry import make

    env_id = resolve(args.env)
    config_from_args(env_id, args)  # range errors first (e.g. α outside [0, 1])
    if args.policy == "idm" and args.alpha not in (None, 0.0):
        raise CliError(
            f"--alpha {args.alpha} needs a policy to give the correction a₊: pass --policy "
            "PATH (a trained policy.safetensors), or use --alpha 0 for the IDM baseline"
        )
    factory, label = resolve_policy(args.policy, env_id, args)
    cfg = config_from_args(env_id, args)
    if args.episodes < 1:
        raise CliError("--episodes must be ≥ 1")
    env = make(env_id, config=cfg)
    policy = factory(env)
    results = []
    try:
        seeds = range(args.seed, args.seed + args.episodes)
        for seed in tqdm(seeds, desc=f"{env_id} α={cfg.alpha}", unit="ep", disable=args.json):
            results.append(run_episode(env, policy, seed))
    finally:
        env.close()
    returns = [r.episode_return for r in results]
    mean, lo, hi = mean_ci95(returns)
    result = {
        "env": env_id,
        "policy": label,
        "alpha": cfg.alpha,
        "episodes": len(results),
        "seeds": list(seeds),
        "mean_return": mean,
        "ci95": [lo, hi],
        "returns": returns,
        "collisions": sum(r.collided for r in results),
        "conflict_rate_s_per_agent_h": conflict_rate([r.metrics for r in results]),
        "mean_speed_mps": sum(r.mean_speed_mps for r in results) / len(results),
        "reward_terms": _mean_dicts([r.reward_terms for r in results]),
        "metrics": _mean_dicts([r.metrics for r in results]),
        "config": cfg.to_dict(),
        "perturb": args.perturb,
        "command": args.invocation,
        **provenance(),
    }
    if args.plots:
        from pathlib import Path

        from udssc_bench.cli.plots import episode_pictures

        stem = Path(args.policy).stem if Path(args.policy).suffix else args.policy
        out = Path(args.plots) / f"{env_id}-{stem}-seed{args.seed}.png"
        compare = None if args.policy == "idm" else "idm"
        result["plots"] = [
            str(episode_pictures(env_id, args, args.policy, args.seed, compare, out))
        ]
    if args.out:
        from pathlib import Path

        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
    return result


def _mean_dicts(rows: list[dict]) -> dict:
    """Per key, the mean over ``rows`` of the values that are not None."""
    out = {}
    for key in rows[0]:
        vals = [r[key] for r in rows if r.get(key) is not None]
        out[key] = sum(vals) / len(vals) if vals else None
    return out


def main_replay(args: argparse.Namespace) -> dict:
    """Record one episode to a .rrd file (and/or a spawned viewer)."""
    require("rerun", "replay", "udssc-bench replay")
    from pathlib import Path

    from udssc_bench.registry import make
    from udssc_bench.replay import record_episode

    env_id = resolve(args.env)
    factory, label = resolve_policy(args.policy, env_id, args)
    env = make(env_id, config=config_from_args(env_id, args))
    try:
        out = None if args.out == "-" else Path(args.out)
        res = record_episode(env, factory(env), args.seed, out, spawn=args.spawn)
    finally:
        env.close()
    return {"env": env_id, "policy": label, "seed": args.seed, **res}


def _print_evaluation(res: dict) -> None:
    lo, hi = res["ci95"]
    print(f"{res['env']}  policy={res['policy']}  α={res['alpha']}  episodes={res['episodes']}")
    if res["episodes"] == 1:
        print("  (one episode: no interval; use --episodes ≥ 2)")
    print(f"  mean return {res['mean_return']:.1f}   95% CI [{lo:.1f}, {hi:.1f}]")
    print("  per episode: " + ", ".join(f"{r:.1f}" for r in res["returns"]))
    rate = res["conflict_rate_s_per_agent_h"]
    print(
        f"  collisions {res['collisions']}   conflict rate {rate:.1f} s per agent-hour"
        f" (TTC < {res['config']['reward_conflict_ttc_s']} s)   shield {res['config']['shield']}"
        f"   mean speed {res['mean_speed_mps']:.2f} m/s"
    )
    terms = "  ".join(f"{k} {v:+.1f}" for k, v in res["reward_terms"].items())
    print(f"  reward terms (mean per episode): {terms}")
    shown = {k: v for k, v in res["metrics"].items() if k not in ("mean_speed_mps",)}
    print(
        "  metrics (mean per episode): "
        + "  ".join(f"{k} {v:.4g}" if v is not None else f"{k} –" for k, v in shown.items())
    )
    from udssc_bench.perturbations import Perturbation

    active = Perturbation(**{k: res["config"][k] for k in Perturbation.fields()}).active()
    if active:
        print("  perturbed: " + ", ".join(f"{k}={v}" for k, v in active.items()))
    print(f"  SUMO {res['sumo_version']}, udssc-bench {res['udssc_bench_version']}")
    for path in res.get("plots", []):
        print(f"  picture: {path}")


def register(sub) -> None:
    """Add ``evaluate`` and ``replay`` to the sub-parsers."""
    ev = sub.add_parser(
        "evaluate",
        help="episode returns of a driver with a 95%% interval",
        description="Play seeded episodes and report the mean return with a "
        "95% t-interval. Episode i uses seed SEED + i.",
    )
    ev.add_argument("--env", default="circle", help=ENV_HELP)
    ev.add_argument("--episodes", type=int, default=5, help="number of episodes (default: 5)")
    ev.add_argument("--seed", type=int, default=0, help="seed of the first episode (default: 0)")
    ev.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    ev.add_argument("--out", default=None, help="also write the JSON result to this file")
    ev.add_argument(
        "--perturb",
        default=None,
        metavar="SPEC",
        help="stress the driver: a preset (humans, models, sensor, actuation, scene, all) "
        "and/or key=value levels, comma-separated, e.g. 'sensor,act_lag_s=1' "
        "(udssc_bench.perturbations; default: nominal)",
    )
    add_fs_u_flag(ev)
    ev.add_argument(
        "--plots",
        default=None,
        metavar="DIR",
        help="also draw the first episode (time–space diagram or speed map, IDM beside) into DIR",
    )
    ev.add_argument(
        "--policy",
        default="idm",
        help="idm (α = 0); park, crawl, floor, random or zero (degenerate policies "
        "at their own α, see udssc_bench.evaluation.degenerate); followerstopper "
        "or pi (privileged references, α = 1); or a trained .safetensors/.onnx "
        "(default: idm)",
    )
    add_config_flags(ev)
    ev.set_defaults(func=main_evaluate, show=_print_evaluation)

    rp = sub.add_parser(
        "replay",
        help="record one episode to a Rerun .rrd file",
        description="Play one seeded episode and record the scene, every "
        "vehicle, each agent's raster and the time series with Rerun.",
    )
    rp.add_argument("--env", default="circle", help=ENV_HELP)
    rp.add_argument(
        "--policy", default="idm", help="idm, followerstopper, pi or a trained policy.safetensors"
    )
    rp.add_argument("--seed", type=int, default=0, help="episode seed (default: 0)")
    rp.add_argument("--out", default="episode.rrd", help=".rrd file to write ('-': none)")
    rp.add_argument("--spawn", action="store_true", help="also open the Rerun viewer")
    rp.add_argument("--json", action="store_true", help="print JSON")
    add_config_flags(rp)
    rp.set_defaults(
        func=main_replay,
        show=lambda r: print(
            f"{r['env']} seed {r['seed']} ({r['policy']}): return {r['episode_return']:.1f} over "
            f"{r['env_steps']} steps → {r['out']}  (open with: rerun {r['out']})"
        ),
    )
