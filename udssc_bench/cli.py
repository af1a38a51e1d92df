"""``udssc-bench``: the command line. Env flags are generated from the config dataclasses, so
``--help`` documents every knob with its unit; each command's work lives in a ``main_*`` function
that tests call directly."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from dataclasses import MISSING, fields
from typing import Any

from udssc_bench.config import ConfigError, EnvConfig
from udssc_bench.registry import ENVS, config_class, resolve
from udssc_bench.sim.connection import cpu_count


class CliError(Exception):
    """A user error on the command line: printed without a traceback, exit status 2."""


# Config flags -----------------------------------------------------------------------------------
def _config_fields() -> dict[str, Any]:
    """Every config field of every registered env, by name (first definition wins for help)."""
    out: dict[str, Any] = {}
    for env_cls in ENVS.values():
        for f in fields(env_cls.config_class):
            out.setdefault(f.name, f)
    return out


def add_flags(group, flag_fields: dict[str, Any], defaults_shown: bool = True) -> None:
    """One ``--flag`` per dataclass field (``help`` from its metadata); unset flags are None."""
    for name, f in flag_fields.items():
        flag = "--" + name.replace("_", "-")
        default = f.default if f.default is not MISSING else None
        help_text = f.metadata.get("help", "") + (
            f" (default: {default})" if defaults_shown else ""
        )
        if isinstance(default, bool):
            group.add_argument(flag, dest=name, action=argparse.BooleanOptionalAction,
                               default=None, help=help_text)  # fmt: skip
        else:
            kind = type(default) if default is not None else float
            group.add_argument(flag, dest=name, type=kind, default=None, help=help_text,
                               metavar=kind.__name__.upper())  # fmt: skip


def add_config_flags(parser: argparse.ArgumentParser, skip: Sequence[str] = ()) -> None:
    """The env config flags; unset flags keep the scene's default."""
    group = parser.add_argument_group(
        "env config", "scene settings (default: the scene's own, shown for Circle)"
    )
    add_flags(group, {k: f for k, f in _config_fields().items() if k not in skip})


def config_from_args(env_id: str, args: argparse.Namespace) -> EnvConfig:
    """The env config that the parsed flags describe (validated; unknown keys for the scene
    raise)."""
    cls = config_class(env_id)
    own = {f.name for f in fields(cls)}
    given = {k: v for k, v in vars(args).items() if k in _config_fields() and v is not None}
    foreign = sorted(set(given) - own)
    if foreign:
        flags = ", ".join("--" + k.replace("_", "-") for k in foreign)
        raise CliError(f"{flags} do(es) not apply to {resolve(env_id)}")
    return cls.from_kwargs(**given)


# Commands ---------------------------------------------------------------------------------------
def main_evaluate(args: argparse.Namespace) -> dict:
    """Evaluate IDM (α = 0) over seeded episodes; returns the result object."""
    from tqdm import tqdm

    from udssc_bench.provenance import provenance
    from udssc_bench.registry import make
    from udssc_bench.rollout import run_episode, zero_policy
    from udssc_bench.scoring.stats import mean_ci95

    env_id = resolve(args.env)
    cfg = config_from_args(env_id, args)
    if cfg.alpha != 0.0:
        raise CliError(
            f"--alpha {cfg.alpha} needs a policy to give the correction a₊; the trainer is not "
            "released yet, so evaluate supports the IDM baseline only: use --alpha 0"
        )
    if args.episodes < 1:
        raise CliError("--episodes must be ≥ 1")
    env = make(env_id, config=cfg)
    results = []
    try:
        seeds = range(args.seed, args.seed + args.episodes)
        for seed in tqdm(seeds, desc=f"{env_id} α={cfg.alpha}", unit="ep", disable=args.json):
            results.append(run_episode(env, zero_policy, seed))
    finally:
        env.close()
    returns = [r.episode_return for r in results]
    mean, lo, hi = mean_ci95(returns)
    result = {
        "env": env_id,
        "policy": "idm",
        "alpha": cfg.alpha,
        "episodes": len(results),
        "seeds": list(seeds),
        "mean_return": mean,
        "ci95": [lo, hi],
        "returns": returns,
        "collisions": sum(r.collided for r in results),
        "mean_speed_mps": sum(r.mean_speed_mps for r in results) / len(results),
        "config": cfg.to_dict(),
        "command": "udssc-bench " + " ".join(sys.argv[1:]),
        **provenance(),
    }
    if args.out:
        from pathlib import Path

        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
    return result


def _print_evaluation(res: dict) -> None:
    lo, hi = res["ci95"]
    print(f"{res['env']}  policy={res['policy']}  α={res['alpha']}  episodes={res['episodes']}")
    print(f"  mean return {res['mean_return']:.1f}   95% CI [{lo:.1f}, {hi:.1f}]")
    print("  per episode: " + ", ".join(f"{r:.1f}" for r in res["returns"]))
    print(f"  collisions {res['collisions']}   mean speed {res['mean_speed_mps']:.2f} m/s")
    print(f"  SUMO {res['sumo_version']}, udssc-bench {res['udssc_bench_version']}")


def main_train(args: argparse.Namespace) -> dict:
    """Train a shared-parameter ES policy; returns the final evaluation and the run folder."""
    import json as _json

    from udssc_bench.es.strategy import ESConfig
    from udssc_bench.es.train import TrainConfig, train

    env_id = resolve(args.env)
    if args.alpha is None:
        args.alpha = 0.7  # the seed's best α
    env_kwargs = config_from_args(env_id, args).to_dict()
    given = {k for k, v in vars(args).items() if k in _config_fields() and v is not None}
    env_kwargs = {k: v for k, v in env_kwargs.items() if k in given}  # record what was asked
    es_kwargs = {f.name: getattr(args, f.name) for f in fields(ESConfig)
                 if getattr(args, f.name, None) is not None}  # fmt: skip
    try:
        es = ESConfig(**es_kwargs)
    except ValueError as exc:
        raise CliError(str(exc)) from exc
    if args.iterations < 1 or args.workers < 1:
        raise CliError("--iterations and --workers must be ≥ 1")
    cfg = TrainConfig(
        env=env_id, env_config=env_kwargs, es=es, iterations=args.iterations,
        workers=args.workers, seed=args.seed, backend=args.backend, ray_address=args.ray_address,
        out=args.out, resume=args.resume, checkpoint_every=args.checkpoint_every,
        eval_episodes=args.eval_episodes, progress=not args.json,
    )  # fmt: skip
    try:
        out = train(cfg)
    except (FileExistsError, ImportError) as exc:
        raise CliError(str(exc)) from exc
    meta = _json.loads((out / "policy.json").read_text())
    return {"run_dir": str(out), "iteration": meta["iteration"], "evaluation": meta["evaluation"]}


def _print_train(res: dict) -> None:
    ev = res["evaluation"]
    print(f"run folder: {res['run_dir']}  (policy.safetensors, metrics.jsonl, learning_curve.png)")
    if ev:
        lo, hi = ev["policy_ci95"]
        print(f"policy  mean return {ev['policy_mean']:.1f}  95% CI [{lo:.1f}, {hi:.1f}]  "
              f"collisions {ev['collisions']}")  # fmt: skip
        lo, hi = ev["idm_ci95"]
        print(f"IDM     mean return {ev['idm_mean']:.1f}  95% CI [{lo:.1f}, {hi:.1f}]")
        print(f"improvement over IDM: {100 * ev['improvement_over_idm']:+.1f}% "
              f"(seeds {ev['seeds'][0]}…{ev['seeds'][-1]}, paired)")  # fmt: skip


def main_bench(args: argparse.Namespace) -> list[dict]:
    """Run the speed benchmark on each requested scene."""
    from udssc_bench.bench import bench_scene

    envs = [resolve(e.strip()) for e in args.env.split(",") if e.strip()]
    return [bench_scene(e, repeats=args.repeats) for e in envs]


def main_networks(args: argparse.Namespace) -> list[str]:
    """Rebuild the committed networks from their sources."""
    from udssc_bench.sim.networks import rebuild_all

    return [str(p) for p in rebuild_all()]


# Parser -----------------------------------------------------------------------------------------
def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="udssc-bench",
        description="Mixed-autonomy traffic control from pixels on SUMO: Circle, Cross, UDSSC.",
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    env_help = f"env id or short name: {', '.join(ENVS)}"

    ev = sub.add_parser("evaluate", help="episode returns of a driver with a 95%% interval",
                        description="Play seeded episodes and report the mean return with a "
                        "95%% t-interval. Episode i uses seed SEED + i.")  # fmt: skip
    ev.add_argument("--env", default="circle", help=env_help)
    ev.add_argument("--episodes", type=int, default=5, help="number of episodes (default: 5)")
    ev.add_argument("--seed", type=int, default=0, help="seed of the first episode (default: 0)")
    ev.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    ev.add_argument("--out", default=None, help="also write the JSON result to this file")
    add_config_flags(ev)
    ev.set_defaults(func=main_evaluate, show=_print_evaluation)

    tr = sub.add_parser("train", help="train a shared-parameter ES policy (local pool or Ray)",
                        description="OpenAI-style ES on one env: every controlled vehicle shares "
                        "one CNN. Writes a run folder with config, metrics, checkpoints "
                        "(safetensors) and a learning curve.")  # fmt: skip
    tr.add_argument("--env", default="circle", help=env_help)
    tr.add_argument("--iterations", type=int, default=50, help="ES iterations (default: 50)")
    tr.add_argument("--workers", type=int, default=cpu_count(),
                    help=f"rollout processes (default: cores = {cpu_count()})")  # fmt: skip
    tr.add_argument("--seed", type=int, default=0, help="run seed (default: 0)")
    tr.add_argument("--out", default=None, help="run folder (default: runs/<env>-a<α>-s<seed>)")
    tr.add_argument("--resume", action="store_true", help="continue from the last checkpoint")
    tr.add_argument("--backend", choices=["local", "ray"], default="local",
                    help="local process pool (default) or Ray actors")  # fmt: skip
    tr.add_argument("--ray-address", default=None, help="existing Ray cluster (default: local)")
    tr.add_argument(
        "--checkpoint-every", type=int, default=5, help="iterations between checkpoints"
    )
    tr.add_argument("--eval-episodes", type=int, default=5,
                    help="final evaluation episodes of θ and of IDM, seeds 0, 1, …")  # fmt: skip
    tr.add_argument("--json", action="store_true", help="print JSON (no progress bar)")
    from udssc_bench.es.strategy import ESConfig

    add_flags(tr.add_argument_group("ES", "evolution-strategy hyper-parameters"),
              {f.name: f for f in fields(ESConfig)})  # fmt: skip
    add_config_flags(tr)
    tr.set_defaults(func=main_train, show=_print_train)

    be = sub.add_parser("bench", help="speed figures against bare SUMO, measured side by side",
                        description="Per core: bare SUMO steps/s on the same scene, env "
                        "sim-steps/s (random policy), raster agent-frames/s, ratios.")  # fmt: skip
    be.add_argument("--env", default="circle,cross", help="comma-separated env ids")
    be.add_argument("--repeats", type=int, default=3, help="best of N repeats (default: 3)")
    be.add_argument("--json", action="store_true", help="print JSON instead of a table")
    be.set_defaults(func=main_bench, show=_print_bench)

    ne = sub.add_parser("networks", help="rebuild networks/ from their plain-XML sources",
                        description="Rewrite the plain XML of every committed network and "
                        "rebuild its .net.xml with the pinned netconvert.")  # fmt: skip
    ne.add_argument("--json", action="store_true", help="print JSON")
    ne.set_defaults(func=main_networks, show=lambda paths: print("\n".join(paths)))
    return parser


def _print_bench(rows: list[dict]) -> None:
    from udssc_bench.bench import format_table

    print(format_table(rows))


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        result = args.func(args)
    except (CliError, ConfigError) as exc:
        print(f"udssc-bench {args.command}: error: {exc}", file=sys.stderr)
        return 2
    if getattr(args, "json", False):
        print(json.dumps(result, indent=2))
    else:
        args.show(result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
