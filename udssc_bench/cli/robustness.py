"""``udssc-bench robustness``: policies and IDM under each perturbation preset."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from udssc_bench.cli.common import ENV_HELP, CliError, require
from udssc_bench.registry import resolve
from udssc_bench.system import cpu_count


def _policies(specs: list[str]) -> dict[str, Path]:
    out: dict[str, Path] = {}
    for spec in specs:
        label, sep, path = spec.partition("=")
        if not sep or not label or not path:
            raise CliError(
                f"--policy {spec!r}: write LABEL=PATH (e.g. nominal=run/policy.safetensors)"
            )
        if label in out or label == "idm":
            raise CliError(f"--policy: label {label!r} is taken (labels must differ, not 'idm')")
        p = Path(path)
        if not p.is_file():
            raise CliError(f"--policy {label}: no file {p}")
        out[label] = p
    return out


def main_robustness(args: argparse.Namespace) -> dict:
    """Play every condition; write robustness.json, robustness.md and robustness.png."""
    from tqdm import tqdm

    from udssc_bench.provenance import provenance
    from udssc_bench.robustness import CONDITIONS, plot, robustness, table

    env_id = resolve(args.env)
    if not args.policy:
        raise CliError("give at least one --policy LABEL=PATH")
    policies = _policies(args.policy)
    conditions = tuple(c.strip() for c in args.conditions.split(",") if c.strip())
    unknown = [c for c in conditions if c not in CONDITIONS]
    if unknown:
        raise CliError(f"--conditions: {unknown[0]!r} is not one of {', '.join(CONDITIONS)}")
    if args.seeds < 2 or args.workers < 1:
        raise CliError("--seeds needs ≥ 2 (an interval) and --workers ≥ 1")
    seeds = list(range(args.seeds))
    bar = tqdm(
        total=len(conditions), desc=f"{env_id} robustness", unit="condition", disable=args.json
    )
    try:
        res = robustness(
            env_id, policies, conditions, seeds, args.workers, progress=lambda c: bar.update()
        )
    except ValueError as exc:
        raise CliError(str(exc)) from None
    finally:
        bar.close()
    res["policies"] = {k: str(v) for k, v in policies.items()}
    res.update({"command": args.invocation, **provenance()})
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "robustness.json").write_text(json.dumps(res, indent=2) + "\n")
    (out / "robustness.md").write_text(table(res))
    require("matplotlib", "train", "udssc-bench robustness (its picture)")
    plot(res, out / "robustness.png")
    res["out"] = str(out)
    return res


def _show(res: dict) -> None:
    from udssc_bench.robustness import table

    print(table(res))
    print(f"robustness.json, robustness.md and robustness.png in {res['out']}")


def register(sub) -> None:
    """Add ``robustness`` to the sub-parsers."""
    ro = sub.add_parser(
        "robustness",
        help="policies and IDM under each perturbation preset (paired, fixed seeds)",
        description="For each condition (nominal and the presets of "
        "udssc_bench.perturbations.presets), play every --policy and IDM on seeds 0…N−1 "
        "in the same perturbed env; report each policy's return, its paired difference to "
        "IDM and its drop from nominal with 95 % intervals, and the paired difference "
        "between the policies. α and the observation type come from the policy files.",
    )
    ro.add_argument("--env", default="circle", help=ENV_HELP)
    ro.add_argument(
        "--policy",
        action="append",
        default=[],
        metavar="LABEL=PATH",
        help="a policy file with its label; repeat for more (the first is the reference)",
    )
    ro.add_argument(
        "--conditions",
        default="nominal,humans,models,sensor,actuation,scene,all",
        help="comma-separated (default: nominal and every preset)",
    )
    ro.add_argument("--seeds", type=int, default=10, help="seeds 0…N−1 per condition (default: 10)")
    ro.add_argument(
        "--workers",
        type=int,
        default=cpu_count(),
        help=f"rollout processes (default: {cpu_count()})",
    )
    ro.add_argument("--out", required=True, help="output folder")
    ro.add_argument("--json", action="store_true", help="print JSON")
    ro.set_defaults(func=main_robustness, show=_show)
