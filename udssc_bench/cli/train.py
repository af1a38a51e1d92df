"""``udssc-bench train | sweep | ablate``: ES (or, with ``--algo ppo``, PPO) training, the α
sweep, randomised ablations."""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import fields, replace
from pathlib import Path

from udssc_bench.cli.common import (
    ENV_HELP,
    CliError,
    HiddenGroup,
    _config_fields,
    add_config_flags,
    add_deprecated,
    add_flags,
    config_from_args,
    require,
)
from udssc_bench.es.config import TrainConfig
from udssc_bench.es.strategy import ESConfig
from udssc_bench.evaluation.verdict_seeds import DEFAULT_VERDICT_SEEDS, VERDICT_SEED_BASE
from udssc_bench.ppo.config import PPOConfig, PPOTrainConfig
from udssc_bench.registry import resolve
from udssc_bench.system import cpu_count
from udssc_bench.warmstart import (
    FRESH,
    START_TEXT,
    alpha_help,
    default_init_policy,
    is_shipped,
    shield_help,
    train_alpha,
    train_shield,
)


def run_fields(args: argparse.Namespace, alpha_default: float | None = None) -> dict:
    """What every trainer takes from the train flags: the env and its validated config, the run
    settings and the training preset (no trainer's own hyper-parameters). α: ``--alpha``, else
    ``alpha_default``, else the scene's training α (:func:`udssc_bench.warmstart.train_alpha`)."""
    env_id = resolve(args.env)
    if args.alpha is None:
        args.alpha = train_alpha(env_id) if alpha_default is None else alpha_default
    if hasattr(args, "init_policy") and getattr(args, "shield", None) is None:
        # train only (sweeps and ablations keep the env's); a resumed run keeps its own
        args.shield = _recorded_shield(args, env_id) or train_shield(env_id)
    env_cfg = config_from_args(env_id, args)  # validates every env flag for this scene
    env_kwargs = {k: v for k, v in vars(args).items() if k in _config_fields() and v is not None}
    if args.iterations < 1 or args.workers < 1:
        raise CliError("--iterations and --workers must be ≥ 1")
    if not getattr(args, "no_verdict", True) and args.verdict_seeds < 2:
        raise CliError(
            f"--verdict-seeds {args.verdict_seeds}: a paired interval needs at least 2 seeds; "
            "pass --no-verdict to skip the verdict"
        )
    randomize = getattr(args, "randomize", None)
    if randomize is not None:
        from udssc_bench.perturbations.presets import check_randomize

        check_randomize(randomize)  # an unknown preset fails here, not in a worker
    return {
        "env": env_id,
        "env_config": env_kwargs,
        "iterations": args.iterations,
        "workers": args.workers,
        "seed": args.seed,
        "out": args.out,
        "resume": args.resume,
        "checkpoint_every": args.checkpoint_every,
        "eval_episodes": args.eval_episodes,
        "progress": not args.json,
        "randomize": randomize,
        "init_policy": init_policy(args, env_id, env_cfg),
        "verdict_seeds": 0 if getattr(args, "no_verdict", True) else args.verdict_seeds,
    }


def _recorded_shield(args: argparse.Namespace, env_id: str) -> str | None:
    """With ``--resume``: the shield the run folder's config.json records ("none" for a run from
    before the scene trained behind one), so a resumed run goes on as it started; None when
    there is no such folder yet."""
    if not getattr(args, "resume", False):
        return None
    algo = "ppo-" if getattr(args, "algo", "es") == "ppo" else ""
    out = (
        Path(args.out) if args.out else Path("runs") / f"{env_id}-{algo}a{args.alpha}-s{args.seed}"
    )
    config = out / "config.json"
    if not config.is_file():
        return None
    recorded = json.loads(config.read_text()).get("train_config", {}).get("env_config", {})
    return recorded.get("shield", "none")


def init_policy(args: argparse.Namespace, env_id: str, env_cfg) -> str | None:
    """The policy file a run starts from: ``--init-policy``; ``none``: the seeded parameters;
    not given: the scene's shipped clone, if any (:mod:`udssc_bench.warmstart`). Commands
    without the flag (sweep, ablate) start from the seeded parameters."""
    if not hasattr(args, "init_policy"):
        return None
    if args.init_policy is None:
        require("torch", "train", "udssc-bench train")  # the clone's network is torch's
        path = default_init_policy(env_id, env_cfg)
        return None if path is None else str(path)
    return None if args.init_policy == FRESH else args.init_policy


def _say_start(cfg) -> None:
    """One line on stderr when a run starts from a shipped policy, or trains behind a shield,
    that no flag asked for."""
    if is_shipped(cfg.init_policy) and not cfg.resume:
        name = Path(cfg.init_policy).name
        print(
            f"udssc-bench: {cfg.env} starts from {START_TEXT.get(name, name)} "
            f"({name}) at α = {cfg.env_config['alpha']}; "
            "--init-policy none starts from the seeded parameters",
            file=sys.stderr,
        )
    shield = cfg.env_config.get("shield")
    if shield and shield != "none" and shield == train_shield(cfg.env) and not cfg.resume:
        print(
            f"udssc-bench: {cfg.env} trains behind shield={shield} (the scene's training "
            "default; --shield none trains without one)",
            file=sys.stderr,
        )


def train_config_from_args(
    args: argparse.Namespace, alpha_default: float | None = None
) -> TrainConfig:
    """The ES TrainConfig the train/sweep flags describe (validated)."""
    run = run_fields(args, alpha_default)
    es_kwargs = {
        f.name: getattr(args, f"es_{f.name}")
        for f in fields(ESConfig)
        if getattr(args, f"es_{f.name}", None) is not None
    }
    try:
        es = ESConfig(**es_kwargs)
    except ValueError as exc:
        raise CliError(str(exc)) from exc
    return TrainConfig(
        **run,
        es=es,
        backend=args.backend,
        ray_address=args.ray_address,
        rerun_every=getattr(args, "rerun_every", 0),
        validate_every=args.validate_every,
    )


def ppo_config_from_args(args: argparse.Namespace):
    """The PPO run the train flags describe (torchrl imported here)."""
    require("torchrl", "ppo", "udssc-bench train --algo ppo")

    run = run_fields(args)  # the env flags, α and run settings, validated
    if args.backend != "local":
        raise CliError("--algo ppo runs on this machine (TorchRL's collector): drop --backend")
    given = {
        f.name: getattr(args, f"ppo_{f.name}")
        for f in fields(PPOConfig)
        if getattr(args, f"ppo_{f.name}") is not None
    }
    return PPOTrainConfig(
        **run,
        ppo=PPOConfig(**given),
        time_budget_s=60.0 * args.time_budget_min if args.time_budget_min else None,
    )


def main_train(args: argparse.Namespace) -> dict:
    """Train a shared-parameter ES (or PPO) policy; returns the evaluation and the run folder."""
    if args.algo == "ppo":
        cfg = ppo_config_from_args(args)
        _say_start(cfg)
        from udssc_bench.ppo.train import train as train_ppo
        from udssc_bench.runs import CheckpointError

        try:
            out = train_ppo(cfg)
        except (FileExistsError, ValueError, CheckpointError) as exc:  # bad --init-policy too
            raise CliError(str(exc)) from None
        meta = json.loads((out / "policy.json").read_text())
        return {
            "run_dir": str(out),
            "iteration": meta["iteration"],
            "evaluation": meta["evaluation"],
            "verdict": _verdict(out) if cfg.verdict_seeds else None,
        }
    cfg = train_config_from_args(args)
    require("torch", "train", "udssc-bench train")
    _say_start(cfg)
    from udssc_bench.es.train import train
    from udssc_bench.evaluation.policy_files import PolicyFileError
    from udssc_bench.runs import CheckpointError

    try:
        out = train(cfg)
    except (FileExistsError, ImportError, CheckpointError, PolicyFileError) as exc:
        raise CliError(str(exc)) from None
    meta = json.loads((out / "policy.json").read_text())
    return {
        "run_dir": str(out),
        "iteration": meta["iteration"],
        "evaluation": meta["evaluation"],
        "verdict": _verdict(out) if cfg.verdict_seeds else None,
    }


def _print_train(res: dict) -> None:
    _print_final(res)
    if res.get("verdict"):
        from udssc_bench.evaluation.verdict import format_verdict

        print(format_verdict(res["verdict"]))
        print(f"(written to {Path(res['run_dir']) / 'verdict.json'})")


def _verdict(out: Path) -> dict | None:
    path = out / "verdict.json"
    return json.loads(path.read_text()) if path.is_file() else None


def _print_final(res: dict) -> None:
    ev = res["evaluation"]
    print(f"run folder: {res['run_dir']}  (policy.safetensors, metrics.jsonl, learning_curve.png)")
    if ev:
        lo, hi = ev["policy_ci95"]
        print(
            f"policy  mean return {ev['policy_mean']:.1f}  95% CI [{lo:.1f}, {hi:.1f}]  "
            f"collisions {ev['collisions']}"
        )
        lo, hi = ev["idm_ci95"]
        print(f"IDM     mean return {ev['idm_mean']:.1f}  95% CI [{lo:.1f}, {hi:.1f}]")
        print(
            f"improvement over IDM: {100 * ev['improvement_over_idm']:+.1f}% "
            f"(seeds {ev['seeds'][0]}…{ev['seeds'][-1]}, paired)"
        )


def main_sweep(args: argparse.Namespace) -> dict:
    """Train per α (``--trials`` seeds each), keep the best, table + heatmap."""
    require("torch", "train", "udssc-bench sweep")
    from udssc_bench.es.sweep import parse_alphas, sweep

    try:
        alphas = parse_alphas(args.alphas)
    except ValueError as exc:
        raise CliError(str(exc)) from exc
    if args.trials < 1:
        raise CliError("--trials must be ≥ 1")
    base = train_config_from_args(args, alpha_default=alphas[0])
    out = Path(args.out or f"sweeps/{base.env}")
    base = replace(base, out=None)
    return sweep(base, alphas, args.trials, out) | {"out": str(out)}


def _print_sweep(res: dict) -> None:
    from udssc_bench.es.sweep import format_table

    print(format_table(res))
    print(f"\ntable.md, sweep.json and heatmap.png in {res['out']}")


def main_ablate(args: argparse.Namespace) -> dict:
    """The randomised ablation study (see udssc_bench.ablate)."""
    require("torch", "train", "udssc-bench ablate")
    from udssc_bench.ablate import CANDIDATES, run_study, training_score_fn

    test = [t for t in args.test.split(",") if t]
    cands = [c for c in args.candidates.split(",") if c]
    envs = [resolve(e) for e in args.envs.split(",") if e]
    unknown = sorted((set(test) | set(cands)) - set(CANDIDATES))
    if unknown:
        raise CliError(f"unknown candidate(s) {unknown}; known: {', '.join(CANDIDATES)}")
    if args.runs < 2:
        raise CliError("--runs must be ≥ 2 for an interval")
    args.env = envs[0]
    base = replace(train_config_from_args(args), iterations=args.budget)
    out = Path(args.out or f"ablations/{'+'.join(test)}")
    res = run_study(
        test,
        cands,
        envs,
        args.runs,
        args.seed,
        out,
        training_score_fn(base, out),
        progress=not args.json,
    )
    return res | {"out": str(out)}


def _print_ablate(res: dict) -> None:
    from udssc_bench.ablate import report

    print(report(res))
    print(f"\nstudy.json, scores.jsonl, report.md and effects.png in {res['out']}")


def _add_run_flags(
    p: argparse.ArgumentParser, env_help: str, sweep: bool = False, train: bool = False
) -> None:
    p.add_argument("--env", default="circle", help=env_help)
    p.add_argument(
        "--iterations",
        type=int,
        default=50,
        metavar="N",
        help="ES generations or PPO collect-and-update rounds (default: 50)",
    )
    p.add_argument(
        "--workers",
        type=int,
        default=cpu_count(),
        metavar="N",
        help=f"rollout processes (default: cores = {cpu_count()})",
    )
    p.add_argument(
        "--backend",
        choices=["local", "ray"],
        default="local",
        help="local process pool (default) or Ray actors",
    )
    p.add_argument(
        "--ray-address", default=None, metavar="ADDR", help="existing Ray cluster (default: local)"
    )
    p.add_argument(
        "--checkpoint-every", type=int, default=5, metavar="K", help="checkpoint every K"
    )
    p.add_argument(
        "--eval-episodes",
        type=int,
        default=5,
        metavar="N",
        help="final evaluation of θ and IDM on seeds 0 … N-1 (default: 5)",
    )
    p.add_argument(
        "--validate-every",
        type=int,
        default=5,
        metavar="K",
        help="validate θ every K iterations, keep the best (0: the last)",
    )
    p.add_argument("--json", action="store_true", help="print JSON (no progress bar)")
    es = HiddenGroup(p, "es", "ES", "evolution-strategy hyper-parameters (--algo es)")
    add_flags(es, {f.name: f for f in fields(ESConfig)}, prefix="es_")
    for f in fields(ESConfig):  # the spellings before the es- prefix, for one release
        new = "--es-" + f.name.replace("_", "-")
        kind = type(f.default)
        add_deprecated(p, "--" + f.name.replace("_", "-"), new, f"es_{f.name}", kind)
    if sweep:  # --alphas sets α
        add_config_flags(p, skip=("alpha",))
    else:
        overrides = {"alpha": alpha_help()}
        if train:  # only train trains behind the scene's shield (run_fields)
            overrides["shield"] = shield_help()
        add_config_flags(p, overrides=overrides)


def register(sub) -> None:
    """Add ``train``, ``sweep`` and ``ablate`` to the sub-parsers."""
    env_help = ENV_HELP
    tr = sub.add_parser(
        "train",
        help="train a shared-parameter ES (or PPO) policy",
        description="Train one policy shared by every controlled vehicle: ES (default) or PPO "
        "(--algo ppo, the 'ppo' extra). Writes a run folder (config, metrics, checkpoints, "
        "policy, learning curve) and ends with a verdict against IDM on held-out seeds. α: 0.3 "
        "on udssc-v2 (from a shipped FollowerStopper clone), 0.7 elsewhere.",
    )
    tr.add_argument(
        "--algo",
        choices=["es", "ppo"],
        default="es",
        help="es (the seed's method, default) or ppo (TorchRL)",
    )
    tr.add_argument(
        "--time-budget-min",
        type=float,
        default=None,
        metavar="MIN",
        help="ppo: stop after this much wall time (default: none)",
    )
    add_flags(
        HiddenGroup(tr, "ppo", "PPO", "shared-parameter PPO hyper-parameters (--algo ppo)"),
        {f.name: f for f in fields(PPOConfig)},
        prefix="ppo_",
    )
    tr.add_argument("--seed", type=int, default=0, help="run seed (default: 0)")
    tr.add_argument("--out", default=None, help="run folder (default: runs/<env>-a<α>-s<seed>)")
    tr.add_argument("--resume", action="store_true", help="continue from the last checkpoint")
    tr.add_argument(
        "--randomize",
        default=None,
        metavar="PRESET",
        help="train on perturbed episodes: humans, sensor, actuation or all (ES: a draw per "
        "iteration; PPO: per reset; default: nominal)",
    )
    tr.add_argument(
        "--init-policy",
        default=None,
        metavar="PATH",
        help="fine-tune from this policy.safetensors of the same network; 'none': seeded "
        "parameters (default: the shipped clone on udssc-v2, else seeded)",
    )
    tr.add_argument(
        "--rerun-every",
        type=int,
        default=0,
        metavar="K",
        help="record a θ episode to <run>/rerun/ every K iterations",
    )
    tr.add_argument(
        "--verdict-seeds",
        type=int,
        default=DEFAULT_VERDICT_SEEDS,
        metavar="N",
        help=f"held-out seeds (from {VERDICT_SEED_BASE}) of the final verdict against IDM, "
        f"nominal and twin, into <run>/verdict.json (default: {DEFAULT_VERDICT_SEEDS})",
    )
    tr.add_argument("--no-verdict", action="store_true", help="skip the verdict")
    _add_run_flags(tr, env_help, train=True)
    tr.set_defaults(func=main_train, show=_print_train)

    sw = sub.add_parser(
        "sweep",
        help="Table I: train per α, best of --trials, evaluate",
        description="For each α: train --trials runs (seeds 0…), keep the best "
        "by its validation return (seeds disjoint from the evaluation seeds), "
        "report its evaluation on seeds 0…, and write table.md, sweep.json and "
        "the learning heatmap (iteration × α). Interrupted sweeps resume; a "
        "finished trial resumed with other --eval-episodes is re-evaluated.",
    )
    sw.add_argument("--alphas", default="0:1:0.1", help="start:stop:step or a list (0,0.5,0.7)")
    sw.add_argument("--trials", type=int, default=3, help="runs per α, best kept (default: 3)")
    sw.add_argument("--out", default=None, help="sweep folder (default: sweeps/<env>)")
    sw.set_defaults(func=main_sweep, show=_print_sweep, seed=0, resume=False, alpha=None)
    _add_run_flags(sw, env_help, sweep=True)

    from udssc_bench.ablate import CANDIDATES

    ab = sub.add_parser(
        "ablate",
        help="randomised test of trainer design choices",
        description="Each run trains twice with the same seed: with and without "
        "the tested change, the other candidates switched on at random (½). "
        "Reports the paired effect with a 95% interval and a sign-flip p-value "
        "next to the naive all-on vs all-off comparison. Candidates: "
        + "; ".join(f"{k} ({v[0]})" for k, v in CANDIDATES.items()),
    )
    ab.add_argument("--test", required=True, help="change(s) to test, comma-separated")
    ab.add_argument(
        "--candidates",
        default=",".join(CANDIDATES),
        help="all candidate changes, comma-separated (default: all)",
    )
    ab.add_argument("--envs", default="circle,cross", help="comma-separated env ids")
    ab.add_argument("--runs", type=int, default=12, help="paired runs per env (default: 12)")
    ab.add_argument("--budget", type=int, default=10, help="ES iterations per training")
    ab.add_argument("--seed", type=int, default=0, help="study seed (companions, run seeds)")
    ab.add_argument("--out", default=None, help="study folder (default: ablations/<test>)")
    ab.set_defaults(func=main_ablate, show=_print_ablate, resume=False, iterations=1)
    _add_run_flags(ab, env_help)
