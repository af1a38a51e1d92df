"""``udssc-bench``: the command line. Each command group is a module of this package whose handler
(``main_*``, called directly by tests) imports heavy dependencies only when it runs, so
``udssc-bench --help`` and the commands of the base install need no extra."""

from __future__ import annotations

import argparse
import json
import shlex
import sys
from collections.abc import Sequence
from pathlib import Path

from udssc_bench.cli.common import CliError
from udssc_bench.config import ConfigError

__all__ = ["CliError", "build_parser", "main", "main_to_file"]


def build_parser() -> argparse.ArgumentParser:
    from udssc_bench.cli import headroom, plots, robustness, run, scoring, tools, train
    from udssc_bench.cli.common import Parser

    parser = Parser(
        prog="udssc-bench",
        description="Mixed-autonomy traffic control from pixels on SUMO: Circle, Cross, UDSSC.",
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    run.register(sub)
    train.register(sub)
    scoring.register(sub)
    tools.register(sub)
    plots.register(sub)
    headroom.register(sub)
    robustness.register(sub)
    return parser


def resume_command(args: argparse.Namespace, argv: Sequence[str]) -> str:
    """The command that continues an interrupted one: ``train`` gains ``--resume`` and its run
    folder; ``sweep`` and ``ablate`` resume from their folders; ``score`` starts over."""
    argv = list(argv)
    if args.command == "train":
        if "--out" not in argv:
            argv += ["--out", str(_run_dir(args))]
        if "--resume" not in argv:
            argv.append("--resume")
    return shlex.join(["udssc-bench", *argv])


def _run_dir(args: argparse.Namespace):
    """The run folder a ``train`` invocation writes: ES's or PPO's."""
    if getattr(args, "algo", "es") == "ppo":
        from udssc_bench.cli.train import ppo_config_from_args
        from udssc_bench.ppo.config import run_dir

        return run_dir(ppo_config_from_args(args))
    from udssc_bench.cli.train import train_config_from_args
    from udssc_bench.es.config import run_dir

    return run_dir(train_config_from_args(args))


def main(argv: Sequence[str] | None = None) -> int:
    from udssc_bench.interrupts import Interrupted

    parser = build_parser()
    argv = sys.argv[1:] if argv is None else list(argv)
    args = parser.parse_args(argv)
    args.invocation = shlex.join(["udssc-bench", *argv])  # recorded with results
    try:
        result = args.func(args)
    except (CliError, ConfigError) as exc:
        print(f"udssc-bench {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except (Interrupted, KeyboardInterrupt) as exc:
        saved = exc.saved if isinstance(exc, Interrupted) else "nothing was written"
        print(
            f"\nudssc-bench {args.command}: interrupted: {saved}.\n"
            f"To continue: {resume_command(args, argv)}",
            file=sys.stderr,
        )
        return 130
    if getattr(args, "json", False):
        print(json.dumps(result, indent=2))
    else:
        args.show(result)
    return 0


def main_to_file(argv: Sequence[str], out: str | Path) -> int:
    """:func:`main` with ``argv`` and ``--json``, its JSON written to the file ``out`` (the
    board scripts' result files): the exit status, 0 on success. Progress and errors stay on
    stderr."""
    import contextlib

    with Path(out).open("w") as f, contextlib.redirect_stdout(f):
        return main([*argv, "--json"])


if __name__ == "__main__":
    sys.exit(main())
