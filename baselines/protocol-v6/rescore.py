"""protocol-v6's board, from the repository root: protocol-v5's results archived, every entry
carried (each protocol-v5 track keeps its result, safety block and shield pairing: its
episodes are the same bit for bit), IDM and the new entries played on the three new tracks,
the degenerate rows played there too, the entry pages' pictures drawn for those tracks.

All in one process, through the CLI, so IDM's and the shield's driver's episodes on each track
are played once and reused by every entry (they are the same bit for bit).

    python baselines/protocol-v6/rescore.py [--workers 2] [--only NAME,...]
"""

from __future__ import annotations

import argparse
import shutil
import time
from pathlib import Path

from udssc_bench.cli import main, main_to_file
from udssc_bench.scoring.protocol import CARRIED as KEPT_TRACKS
from udssc_bench.scoring.protocol import TRACK_IDS

OUT = Path("baselines/protocol-v6")
RESULTS = Path("leaderboard/results")
ARCHIVE = RESULTS / "protocol-v5"
DEGENERATE = Path("leaderboard/references/degenerate.json")
DEGENERATE_ARCHIVE = Path("leaderboard/references/protocol-v5/degenerate.json")
CARRIED = ("idm", "es-seed", "es-randomized", "ppo-state", "es-city", "ppo-clone", "ppo-es",
           "dagger-es", "es-seed-ttc", "dagger-es-ttc", "es-city-ttc", "ppo-state-ttc")  # fmt: skip
NEW = ("es-scenes-ttc",)
NEW_TRACKS = tuple(t for t in TRACK_IDS if t not in KEPT_TRACKS)
"""the tracks protocol-v6 added: the only ones whose pictures are drawn again"""


def archive() -> None:
    """protocol-v5's results and degenerate rows, copied once into their archive folders."""
    if not ARCHIVE.exists():
        ARCHIVE.mkdir(parents=True)
        for f in sorted(RESULTS.glob("*.json")):
            shutil.copy2(f, ARCHIVE / f.name)
    if not DEGENERATE_ARCHIVE.exists():
        DEGENERATE_ARCHIVE.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(DEGENERATE, DEGENERATE_ARCHIVE)


def run_cli(argv: list[str], out: Path) -> None:
    """``udssc-bench ARGV`` with its JSON written to ``out``; stops on a failure."""
    t0 = time.perf_counter()
    rc = main_to_file(argv, out)
    print(f"{' '.join(argv[:2])}: rc {rc}, {time.perf_counter() - t0:.0f} s", flush=True)
    if rc:
        raise SystemExit(rc)


def score(name: str, workers: int) -> None:
    argv = ["score", f"baselines/submissions/{name}", "--replace", "--workers", str(workers)]
    if name in CARRIED:
        argv += ["--carry", str(ARCHIVE)]
    if name == "idm":
        argv += ["--baseline"]
    run_cli(argv, OUT / f"score-{name}.json")


def run() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--only", default="", help="comma-separated entry names (default: all)")
    ap.add_argument("--no-degenerate", action="store_true", help="keep the degenerate rows")
    args = ap.parse_args()
    archive()
    names = [n for n in (*CARRIED, *NEW) if not args.only or n in args.only.split(",")]
    for name in names:
        score(name, args.workers)
    if not args.no_degenerate:
        argv = ["leaderboard", "degenerate", "--carry", str(DEGENERATE_ARCHIVE)]
        run_cli([*argv, "--workers", str(args.workers)], OUT / "degenerate.json")
    main(["leaderboard", "pictures", "--tracks", ",".join(NEW_TRACKS)])
    main(["leaderboard", "build"])


if __name__ == "__main__":
    run()
