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


def add_flags(group, flag_fields: dict[str, Any], defaults: dict[str, str] | None = None) -> None:
    """One ``--flag`` per dataclass field (``help`` from its metadata); unset flags are None.
    ``defaults`` holds the text shown as each flag's default (else the field's default)."""
    for name, f in flag_fields.items():
        flag = "--" + name.replace("_", "-")
        default = f.default if f.default is not MISSING else None
        shown = (defaults or {}).get(name, str(default))
        help_text = f.metadata.get("help", "") + f" (default: {shown})"
        if isinstance(default, bool):
            group.add_argument(flag, dest=name, action=argparse.BooleanOptionalAction,
                               default=None, help=help_text)  # fmt: skip
        else:
            kind = type(default) if default is not None else float
            group.add_argument(flag, dest=name, type=kind, default=None, help=help_text,
                               metavar=kind.__name__.upper())  # fmt: skip


def scene_defaults(name: str, overrides: dict[str, Any] | None = None) -> str:
    """What a config flag defaults to on each registered scene, as ``--help`` shows it: one
    value, or ``env ids: value`` per group of scenes ("derived" for a field that follows from
    others; "–" where the scene has no such field)."""
    if overrides and name in overrides:
        return str(overrides[name])
    per: dict[str, list[str]] = {}
    for env_id, cls in ENVS.items():
        f = {x.name: x for x in fields(cls.config_class)}.get(name)
        value = "–" if f is None else "derived" if f.metadata.get("derived") else str(f.default)
        per.setdefault(value, []).append(env_id)
    if len(per) == 1:
        return next(iter(per))
    return "; ".join(f"{', '.join(ids)}: {v}" for v, ids in per.items())


def add_config_flags(
    parser: argparse.ArgumentParser, skip: Sequence[str] = (), overrides: dict | None = None
) -> None:
    """The env config flags; unset flags keep the scene's default (``overrides``: the command's
    own defaults, e.g. α = 0.7 for training)."""
    group = parser.add_argument_group(
        "env config", "scene settings; unset flags keep each scene's default (shown per scene)"
    )
    chosen = {k: f for k, f in _config_fields().items() if k not in skip}
    add_flags(group, chosen, {k: scene_defaults(k, overrides) for k in chosen})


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
def resolve_policy(spec: str, env_id: str, args: argparse.Namespace):
    """``idm``, a degenerate policy (``park``, ``crawl``, ``floor``, ``random``, ``zero``),
    ``followerstopper``, ``pi`` or a policy file (.safetensors of the built-in CNN, or .onnx) →
    (factory env → policy, label).

    Sets ``args.alpha`` (and for the references ``args.action_interval_s``) when not given and
    checks a file's raster shape against the env's.
    """
    from udssc_bench.evaluation.rollout import zero_policy
    from udssc_bench.references import REFERENCES, ReferenceController

    if spec == "idm":
        if args.alpha not in (None, 0.0):
            raise CliError("--policy idm is plain IDM (α = 0); drop --alpha or give a policy file")
        args.alpha = 0.0
        return (lambda env: zero_policy), "idm"
    from udssc_bench.evaluation.degenerate import DEGENERATE, EpisodeSeeded

    if spec in DEGENERATE:
        d = DEGENERATE[spec]
        if args.alpha not in (None, d.alpha):
            raise CliError(f"--policy {spec} is defined at α = {d.alpha}: drop --alpha")
        args.alpha = d.alpha
        return (lambda env: EpisodeSeeded(env, spec)), f"{spec} ({d.what})"
    if spec in REFERENCES:
        if args.alpha not in (None, 1.0):
            raise CliError(f"--policy {spec} commands the acceleration itself: use α = 1")
        if args.action_interval_s not in (None, 0.1):
            raise CliError(f"--policy {spec} decides every 0.1 s: drop --action-interval-s")
        args.alpha, args.action_interval_s = 1.0, 0.1
        return (lambda env: ReferenceController(env, spec)), f"{spec} (privileged state)"
    from pathlib import Path

    from udssc_bench.evaluation.policy_files import (
        PolicyFileError,
        check_origin,
        onnx_origin,
        origin_from_meta,
    )

    try:
        if Path(spec).suffix.lower() == ".onnx":  # any architecture: shapes checked when run
            from udssc_bench.evaluation.policy_files import OnnxPolicy, check_file

            check_file(Path(spec))
            act, origin = OnnxPolicy(Path(spec)).act, onnx_origin(Path(spec))
        else:
            from udssc_bench.evaluation.policies import load_policy

            policy, meta = load_policy(spec)
            act, origin = policy.act, origin_from_meta(meta)
            origin.setdefault("obs_size_px", policy.cfg.obs_size_px)
            origin.setdefault("obs_frames", policy.cfg.obs_frames)
        if args.alpha is None:
            if "alpha" not in origin:
                raise CliError(f"{spec}: give --alpha (the file records no training α)")
            args.alpha = float(origin["alpha"])
        cfg = config_from_args(env_id, args)
        warning = check_origin(origin, resolve(env_id), cfg.obs_size_px, cfg.obs_frames)
    except PolicyFileError as exc:
        raise CliError(f"{spec}: {exc}") from exc
    if warning:
        print(f"udssc-bench: warning: {warning}", file=sys.stderr)
    return (lambda env: act), str(spec)


def main_evaluate(args: argparse.Namespace) -> dict:
    """Evaluate a driver (IDM or a policy file) over seeded episodes; returns the result."""
    from tqdm import tqdm

    from udssc_bench.evaluation.rollout import run_episode
    from udssc_bench.evaluation.stats import mean_ci95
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
        "mean_speed_mps": sum(r.mean_speed_mps for r in results) / len(results),
        "reward_terms": _mean_dicts([r.reward_terms for r in results]),
        "metrics": _mean_dicts([r.metrics for r in results]),
        "config": cfg.to_dict(),
        "command": "udssc-bench " + " ".join(sys.argv[1:]),
        **provenance(),
    }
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
    print(f"  collisions {res['collisions']}   mean speed {res['mean_speed_mps']:.2f} m/s")
    terms = "  ".join(f"{k} {v:+.1f}" for k, v in res["reward_terms"].items())
    print(f"  reward terms (mean per episode): {terms}")
    shown = {k: v for k, v in res["metrics"].items() if k not in ("mean_speed_mps",)}
    print("  metrics (mean per episode): " + "  ".join(
        f"{k} {v:.4g}" if v is not None else f"{k} –" for k, v in shown.items()))  # fmt: skip
    print(f"  SUMO {res['sumo_version']}, udssc-bench {res['udssc_bench_version']}")


def main_bench(args: argparse.Namespace) -> list[dict]:
    """Run the speed benchmark on each requested scene."""
    from udssc_bench.bench import bench_scene

    envs = [resolve(e.strip()) for e in args.env.split(",") if e.strip()]
    try:
        counts = [int(n) for n in args.n_agents.split(",")] if args.n_agents else [None]
    except ValueError as exc:
        raise CliError(f"--n-agents {args.n_agents!r}: give comma-separated integers") from exc
    if args.rerun:
        from udssc_bench.bench import bench_recording

        return [bench_recording(e) for e in envs]
    return [bench_scene(e, repeats=args.repeats, **({} if n is None else {"n_agents": n}))
            for e in envs for n in counts]  # fmt: skip


def main_networks(args: argparse.Namespace) -> list[str]:
    """Rebuild the committed networks from their sources."""
    from udssc_bench.sim.networks import networks_root, rebuild_all

    paths = [str(p) for p in rebuild_all()]
    if args.picture:
        from udssc_bench.sim.picture import draw_udssc

        root = networks_root() / "udssc"
        pic = draw_udssc(root / "udssc.net.xml", root / "minicity.json", root / "udssc.png")
        paths.append(str(pic))
    return paths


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
    ev.add_argument("--policy", default="idm",
                    help="idm (α = 0); park, crawl, floor, random or zero (degenerate policies "
                    "at their own α, see udssc_bench.evaluation.degenerate); followerstopper "
                    "or pi (privileged references, α = 1); or a trained .safetensors/.onnx "
                    "(default: idm)")  # fmt: skip
    add_config_flags(ev)
    ev.set_defaults(func=main_evaluate, show=_print_evaluation)

    from udssc_bench.cli_es import add_es_commands
    from udssc_bench.cli_scoring import add_scoring_commands

    add_es_commands(sub, env_help)
    add_scoring_commands(sub)

    rp = sub.add_parser("replay", help="record one episode to a Rerun .rrd file",
                        description="Play one seeded episode and record the scene, every "
                        "vehicle, each agent's raster and the time series with Rerun.")  # fmt: skip
    rp.add_argument("--env", default="circle", help=env_help)
    rp.add_argument("--policy", default="idm",
                    help="idm, followerstopper, pi or a trained policy.safetensors")  # fmt: skip
    rp.add_argument("--seed", type=int, default=0, help="episode seed (default: 0)")
    rp.add_argument("--out", default="episode.rrd", help=".rrd file to write ('-': none)")
    rp.add_argument("--spawn", action="store_true", help="also open the Rerun viewer")
    rp.add_argument("--json", action="store_true", help="print JSON")
    add_config_flags(rp)
    rp.set_defaults(func=main_replay, show=lambda r: print(
        f"{r['env']} seed {r['seed']} ({r['policy']}): return {r['episode_return']:.1f} over "
        f"{r['env_steps']} steps → {r['out']}  (open with: rerun {r['out']})"))  # fmt: skip

    be = sub.add_parser("bench", help="speed figures against bare SUMO, measured side by side",
                        description="Per core: bare SUMO steps/s on the same scene, env "
                        "sim-steps/s (random policy), raster agent-frames/s, ratios.")  # fmt: skip
    be.add_argument("--env", default="circle,cross,udssc", help="comma-separated env ids")
    be.add_argument("--repeats", type=int, default=3, help="best of N repeats (default: 3)")
    be.add_argument("--n-agents", default=None, metavar="N[,N…]",
                    help="augmented vehicles per run, e.g. 1,4,16,32 (scaling table)")  # fmt: skip
    be.add_argument("--json", action="store_true", help="print JSON instead of a table")
    be.add_argument("--rerun", action="store_true",
                    help="measure env steps/s with and without Rerun recording")  # fmt: skip
    be.set_defaults(func=main_bench, show=_print_bench)

    ne = sub.add_parser("networks", help="rebuild networks/ from their plain-XML sources",
                        description="Rewrite the plain XML of every committed network and "
                        "rebuild its .net.xml with the pinned netconvert.")  # fmt: skip
    ne.add_argument("--json", action="store_true", help="print JSON")
    ne.add_argument("--picture", action="store_true", help="also redraw networks/udssc/udssc.png")
    ne.set_defaults(func=main_networks, show=lambda paths: print("\n".join(paths)))
    return parser


def _print_bench(rows: list[dict]) -> None:
    from udssc_bench.bench import format_table

    if rows and "recording_slowdown" in rows[0]:
        for r in rows:
            print(f"{r['env']}: {r['env_steps_per_s']:.0f} env steps/s plain, "
                  f"{r['env_steps_per_s_recording']:.0f} recording "
                  f"({r['recording_slowdown']:.2f}× the time), "
                  f"{r['rrd_bytes_per_env_step'] / 1024:.1f} KiB per step")  # fmt: skip
        return
    print(format_table(rows))


def resume_command(args: argparse.Namespace, argv: Sequence[str]) -> str:
    """The command that continues an interrupted one: ``train`` gains ``--resume`` and its run
    folder; ``sweep`` and ``ablate`` resume from their folders; ``score`` starts over."""
    import shlex

    argv = list(argv)
    if args.command == "train":
        from udssc_bench.cli_es import train_config_from_args
        from udssc_bench.es.train import run_dir

        if "--out" not in argv:
            argv += ["--out", str(run_dir(train_config_from_args(args)))]
        if "--resume" not in argv:
            argv.append("--resume")
    return shlex.join(["udssc-bench", *argv])


def main(argv: Sequence[str] | None = None) -> int:
    from udssc_bench.interrupts import Interrupted

    parser = build_parser()
    argv = sys.argv[1:] if argv is None else list(argv)
    args = parser.parse_args(argv)
    try:
        result = args.func(args)
    except (CliError, ConfigError) as exc:
        print(f"udssc-bench {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except (Interrupted, KeyboardInterrupt) as exc:
        saved = exc.saved if isinstance(exc, Interrupted) else "nothing was written"
        print(f"\nudssc-bench {args.command}: interrupted: {saved}.\n"
              f"To continue: {resume_command(args, argv)}", file=sys.stderr)  # fmt: skip
        return 130
    if getattr(args, "json", False):
        print(json.dumps(result, indent=2))
    else:
        args.show(result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
