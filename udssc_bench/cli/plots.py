"""``udssc-bench plot timespace``: the picture of one episode (beside IDM with ``--compare``);
``udssc-bench plot scene``: the scene from above at one moment (the env's ``render()``)."""

from __future__ import annotations

import argparse
import copy
from pathlib import Path

from udssc_bench.cli.common import (
    ENV_HELP,
    add_config_flags,
    add_fs_u_flag,
    config_from_args,
    require,
    resolve_policy,
)
from udssc_bench.registry import resolve


def episode_pictures(
    env_id: str,
    args: argparse.Namespace,
    policy: str,
    seed: int,
    compare: str | None,
    out: Path,
    labels: tuple[str | None, str | None] = (None, None),
    compare_shield: str | None = None,
) -> Path:
    """Play ``policy`` (and ``compare``) on ``seed`` and draw the scene's picture to ``out``;
    ``labels`` name them in the picture (default: the policy name or file stem);
    ``compare_shield``: the compared run's shield (default: the same config)."""
    require("matplotlib", "train", "udssc-bench plot")
    from udssc_bench.plots import plot_episode, record_trace
    from udssc_bench.registry import make

    specs = [policy] + ([compare] if compare else [])
    runs, intervals = [], []
    for k, spec in enumerate(specs):
        a = copy.copy(args)
        if k:
            a.alpha = None  # the compared policy takes its own α
        factory, label = resolve_policy(spec, env_id, a)
        name = Path(spec).stem if spec.endswith((".onnx", ".safetensors")) else spec
        runs.append((factory, labels[k] or name, a.alpha))
        if k == 0 and getattr(args, "observation", None) is None:
            args.observation = getattr(a, "observation", None)  # as the policy file records
        # each run at its own decision interval (a privileged reference decides every 0.1 s)
        intervals.append(getattr(a, "action_interval_s", None))
    cfg = config_from_args(env_id, args)
    configs = [cfg if k == 0 or compare_shield is None else cfg.replace(shield=compare_shield)
               for k in range(len(runs))]  # fmt: skip
    configs = [
        c if dt is None else c.replace(action_interval_s=dt)
        for c, dt in zip(configs, intervals, strict=True)
    ]
    traces = []
    for k, (factory, label, alpha) in enumerate(runs):
        env = make(env_id, config=configs[k])  # one live env at a time (libsumo)
        shield = "" if configs[k].shield == "none" else f", shield {configs[k].shield}"
        try:
            traces.append(
                record_trace(env, factory(env), seed, f"{label} (α = {alpha:g}{shield})", alpha)
            )
        finally:
            env.close()
    return plot_episode(traces, out)


def main_plot(args: argparse.Namespace) -> dict:
    env_id = resolve(args.env)
    out = episode_pictures(
        env_id,
        args,
        args.policy,
        args.seed,
        args.compare,
        Path(args.out),
        (args.label, args.compare_label),
        args.compare_shield,
    )
    return {"env": env_id, "seed": args.seed, "out": str(out)}


def main_scene(args: argparse.Namespace) -> dict:
    """Play IDM (α = 0) for ``args.steps`` env steps from ``args.seed`` and write the scene's
    ``render()`` (agents red) as a PNG."""
    import cv2
    import numpy as np

    from udssc_bench.registry import make

    env_id = resolve(args.env)
    cfg = config_from_args(env_id, args).replace(alpha=0.0)  # plain IDM
    env = make(env_id, config=cfg, render_mode="rgb_array")
    try:
        env.reset(seed=args.seed)
        for _ in range(args.steps):
            if not env.agents:
                break
            env.step({a: np.zeros(1, np.float32) for a in env.agents})
        image = env.render()
    finally:
        env.close()
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(out), image[:, :, ::-1]):
        raise OSError(f"could not write {out}: give --out a writable path ending in .png")
    return {"env": env_id, "seed": args.seed, "steps": args.steps, "out": str(out)}


def register(sub) -> None:
    """Add ``plot`` to the sub-parsers."""
    pl = sub.add_parser(
        "plot",
        help="pictures of an episode (time–space diagram, speed map)",
        description="Draw one seeded episode: on Circle and Cross a time–space "
        "diagram (position along the road against time, coloured by speed; on "
        "Cross the junction passes marked), in the city a speed map of the "
        "network over six windows of the episode.",
    )
    kinds = pl.add_subparsers(dest="kind", required=True, metavar="KIND")
    ts = kinds.add_parser("timespace", help="the time–space diagram (a speed map in the city)")
    ts.add_argument("--env", default="circle", help=ENV_HELP)
    ts.add_argument(
        "--policy",
        default="idm",
        help="idm, a degenerate or reference policy, or a trained .safetensors/.onnx "
        "(default: idm)",
    )
    ts.add_argument(
        "--compare",
        default=None,
        metavar="POLICY",
        help="another policy on the same seed, drawn beside it (e.g. idm)",
    )
    ts.add_argument(
        "--compare-shield",
        default=None,
        metavar="SHIELD",
        help="the compared policy's shield (udssc_bench.shields; default: --shield's), e.g. "
        "the same policy with --shield ttc --compare-shield none",
    )
    add_fs_u_flag(ts)
    ts.add_argument("--label", default=None, help="the policy's name in the picture")
    ts.add_argument("--compare-label", default=None, help="the compared policy's name")
    ts.add_argument("--seed", type=int, default=0, help="episode seed (default: 0)")
    ts.add_argument("--out", default="timespace.png", help="PNG to write (default: timespace.png)")
    ts.add_argument("--json", action="store_true", help="print JSON")
    add_config_flags(ts)
    ts.set_defaults(func=main_plot, show=lambda r: print(f"wrote {r['out']}"))
    sc = kinds.add_parser(
        "scene",
        help="the scene from above after some IDM steps (agents red)",
        description="Play IDM for --steps env steps from --seed and write the scene from "
        "above: roads grey, humans white, the augmented vehicles red.",
    )
    sc.add_argument("--env", default="circle", help=ENV_HELP)
    sc.add_argument("--seed", type=int, default=0, help="episode seed (default: 0)")
    sc.add_argument(
        "--steps", type=int, default=30, help="env steps played first, 1 s each (default: 30)"
    )
    sc.add_argument("--out", default="scene.png", help="PNG to write (default: scene.png)")
    sc.add_argument("--json", action="store_true", help="print JSON")
    add_config_flags(sc)
    sc.set_defaults(func=main_scene, show=lambda r: print(f"wrote {r['out']}"))
