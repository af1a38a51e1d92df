"""``udssc-bench headroom``: the city's headroom map, IDM against privileged references."""

from __future__ import annotations

import argparse
from pathlib import Path

from udssc_bench.cli.common import CliError, require


def main_headroom(args: argparse.Namespace) -> list[dict]:
    """Run (or resume) a design of cells; write the tables and the picture."""
    from udssc_bench.headroom import DESIGNS, plot, run_design, write_tables
    from udssc_bench.provenance import provenance

    if args.design not in DESIGNS:
        raise CliError(f"--design {args.design!r}: choose one of {', '.join(DESIGNS)}")
    if args.seeds < 2 or args.tune_seeds < 1 or args.workers < 1:
        raise CliError("--seeds needs ≥ 2 (an interval), --tune-seeds and --workers ≥ 1")
    cells = DESIGNS[args.design]()
    if args.only:
        wanted = [s.strip() for s in args.only.split(";") if s.strip()]
        unknown = [w for w in wanted if w not in {c.name for c in cells}]
        if unknown:
            raise CliError(f"--only: no cell named {unknown[0]!r} in design {args.design}")
        cells = [c for c in cells if c.name in wanted]
    out = Path(args.out)
    from udssc_bench.headroom import TUNE_SEED0

    seeds = list(range(args.seeds))
    tune = list(range(TUNE_SEED0, TUNE_SEED0 + args.tune_seeds))
    meta = {"design": args.design, "command": args.invocation, **provenance()}
    records = run_design(
        cells, out, seeds, tune, args.workers, run=not args.tables_only, played=meta
    )
    write_tables(records, out, meta)
    if records:
        require("matplotlib", "train", "udssc-bench headroom (its picture)")
        plot(records, out / "headroom.png")
    return records


def _show(records: list[dict]) -> None:
    for r in records:
        p = r["policies"]
        gains = ", ".join(f"{k} {v['gain']:+.1%}" for k, v in p.items() if k != "idm")
        print(
            f"{r['cell']}: IDM {p['idm']['return']:.1f}; {gains}"
            f"{'  (CI above 0)' if r['ci_above_zero'] else ''}"
        )


def register(sub) -> None:
    """Add ``headroom`` to the sub-parsers."""
    he = sub.add_parser(
        "headroom",
        help="the city's headroom map: IDM against privileged references in each cell of a design",
        description="For each cell of the design (a city configuration), tune "
        "FollowerStopper's U on tuning seeds, then play IDM, FollowerStopper, PI "
        "with saturation and jam absorption on the evaluation seeds 0…N−1; "
        "paired differences with 95 % intervals and traffic metrics go to "
        "OUT/cells.jsonl (resumable), headroom.csv, headroom.json, headroom.png.",
    )
    he.add_argument("--design", default="screen", help="which design of cells (default: screen)")
    he.add_argument(
        "--out",
        default="baselines/headroom/screen",
        help="output folder (default: baselines/headroom/screen)",
    )
    he.add_argument(
        "--seeds", type=int, default=10, help="evaluation seeds per policy and cell (default: 10)"
    )
    he.add_argument(
        "--tune-seeds",
        type=int,
        default=5,
        help="seeds for tuning FollowerStopper's U (default: 5)",
    )
    he.add_argument(
        "--workers",
        type=int,
        default=max(1, (__import__("os").cpu_count() or 1)),
        help="worker processes (default: one per core)",
    )
    he.add_argument(
        "--only",
        default=None,
        metavar="CELL[;CELL…]",
        help="run only these cells of the design (names as in cells.jsonl)",
    )
    he.add_argument(
        "--tables-only",
        action="store_true",
        help="play nothing: write the tables and the picture from the cells already in "
        "OUT/cells.jsonl",
    )
    he.add_argument("--json", action="store_true", help="print the records as JSON")
    he.set_defaults(func=main_headroom, show=_show)
