"""protocol-v5's board, from the repository root: every protocol-v4 entry carried (its track
episodes are the same bit for bit) with its fresh safety seeds played, and the shielded entries
(the same policy files behind the ttc shield) scored in full.

All in one process, through the CLI, so IDM's and the shield's driver's episodes on each track
are played once and reused by every entry (they are the same bit for bit).

    python baselines/protocol-v5/rescore.py [--workers 2] [--only NAME,...]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from udssc_bench.cli import main, main_to_file

OUT = Path("baselines/protocol-v5")
ARCHIVE = "leaderboard/results/protocol-v4"
CARRIED = ("idm", "es-seed", "es-randomized", "ppo-state", "es-city", "ppo-clone", "ppo-es",
           "dagger-es")  # fmt: skip
SHIELDED = ("es-seed-ttc", "dagger-es-ttc", "es-city-ttc", "ppo-state-ttc")


def score(name: str, workers: int) -> None:
    argv = ["score", f"baselines/submissions/{name}", "--replace", "--workers", str(workers)]
    if name in CARRIED:
        argv += ["--carry", ARCHIVE]
    if name == "idm":
        argv += ["--baseline"]
    t0 = time.perf_counter()
    rc = main_to_file(argv, OUT / f"score-{name}.json")
    print(f"{name}: rc {rc}, {time.perf_counter() - t0:.0f} s", flush=True)
    if rc:
        raise SystemExit(rc)


def run() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--only", default="", help="comma-separated entry names (default: all)")
    args = ap.parse_args()
    names = [n for n in (*CARRIED, *SHIELDED) if not args.only or n in args.only.split(",")]
    for name in names:
        score(name, args.workers)
    main(["leaderboard", "build"])


if __name__ == "__main__":
    run()
