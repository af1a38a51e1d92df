"""``udssc-bench score | compare | leaderboard | export``."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from udssc_bench.cli.common import CliError, require
from udssc_bench.system import cpu_count

RESULTS = Path("leaderboard/results")
BOARD = Path("leaderboard")
DEGENERATE = BOARD / "references" / "degenerate.json"


def main_score(args: argparse.Namespace) -> dict:
    require("onnxruntime", "leaderboard", "udssc-bench score")
    require("torch", "train", "udssc-bench score (.safetensors policies are the built-in CNN)")
    from udssc_bench.scoring.fields import FieldError
    from udssc_bench.scoring.protocol import TRACK_IDS, track_observations
    from udssc_bench.scoring.results import claim, write_result
    from udssc_bench.scoring.score import score_submission
    from udssc_bench.scoring.submission import SubmissionError, load_submission

    try:  # every field checked and the results path claimed before any episode
        sub = load_submission(args.submission, TRACK_IDS, track_observations(), args.baseline)
        if args.twins_only:
            return _add_twins(sub, args)
        claim(Path(args.out), sub.name, args.replace)
        old = _carried_result(args.carry, sub.name) if args.carry else None
    except (SubmissionError, FieldError) as exc:
        raise CliError(str(exc)) from None
    from udssc_bench.scoring.environment import CONSTRAINTS, mismatches

    differ = mismatches()
    if differ:
        print(
            f"warning: scoring outside the pinned environment ({CONSTRAINTS.name}: "
            f"{'; '.join(differ)}); the board's numbers reproduce in it: pip install -c "
            f"{CONSTRAINTS} -e '.[leaderboard,train]'. The result records the differences.",
            file=sys.stderr,
        )
    rows = 3 * len(sub.tracks)  # nominal, twin, safety seeds (a kept track skips two at once)
    with _bar(rows, f"score {sub.name}") as bar:
        result = score_submission(
            sub, args.workers, args.backend, args.ray_address, old, progress=bar.update
        )
    if args.carry:
        kept = result.get("carried_provenance", {}).get("tracks", [])
        played = [t for t in result["tracks"] if t not in kept]
        print(
            f"udssc-bench score: kept {', '.join(kept) or 'no track'} from {args.carry}; "
            f"played {', '.join(played) or 'no track'}",
            file=sys.stderr,
        )
    path = write_result(result, Path(args.out), replace=args.replace)
    return result | {"written": str(path)}


def _bar(total: int, desc: str):
    """A progress bar on stderr (stdout stays the command's output), one step per track part
    played: a policy's nominal episodes, its twin's or its safety seeds', each with IDM's where
    not played yet."""
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit="part", file=sys.stderr, dynamic_ncols=True)


def _carried_result(folder: str, name: str) -> dict:
    """The entry's result in an earlier protocol's results folder (``--carry``), checked."""
    from udssc_bench.scoring.fields import FieldError
    from udssc_bench.scoring.protocol import PROTOCOL_ID
    from udssc_bench.scoring.results import ResultsError, read_results, results_path

    path = results_path(Path(folder), name)
    if not path.is_file():
        raise FieldError(f"--carry {folder}: no result of {name!r} there ({path.name})")
    try:
        old = read_results(path, None)
    except ResultsError as exc:
        raise FieldError(str(exc)) from None
    if old["protocol"] == PROTOCOL_ID:
        raise FieldError(f"--carry {folder}: {path.name} is already of {PROTOCOL_ID}")
    return old


def _add_twins(sub, args: argparse.Namespace) -> dict:
    """``score --twins-only``: the robustness twins added to the entry's existing result."""
    from udssc_bench.scoring.results import ResultsError, read_results, results_path, write_result
    from udssc_bench.scoring.score import add_twins

    path = results_path(Path(args.out), sub.name)
    if not path.is_file():
        raise CliError(f"--twins-only: {sub.name} has no result in {args.out} yet; score it first")
    try:
        result = add_twins(read_results(path), sub, args.workers, args.backend, args.ray_address)
    except (ResultsError, ValueError) as exc:
        raise CliError(str(exc)) from None
    written = write_result(result, Path(args.out), replace=True)
    return result | {"written": str(written)}


def _print_score(res: dict) -> None:
    print(f"{res['submission']['name']} ({res['protocol']}) → {res['written']}")
    for env, t in res["tracks"].items():
        if t["status"] != "ok":
            print(f"  {env}: DISQUALIFIED — {t['reason']}")
            continue
        print(
            f"  {env}: mean return {t['mean_return']:.1f} [{t['ci95'][0]:.1f}, "
            f"{t['ci95'][1]:.1f}], IDM {t['idm_mean_return']:.1f}, "
            f"{100 * t['improvement_over_idm']:+.1f}%, collisions {t['collisions']}, "
            f"TTC min {t['ttc_min_s']:.2f} s"
        )
        twin = t.get("twin")
        if twin and twin["status"] == "ok":
            from udssc_bench.evaluation.stats import paired_text

            print(
                f"    perturbed twin: {twin['mean_return']:.1f}, "
                f"IDM {twin['idm_mean_return']:.1f}, drop {paired_text(twin['drop'])}"
            )
        elif twin:
            print(f"    perturbed twin: {twin['status'].upper()} — {twin['reason']}")


def main_compare(args: argparse.Namespace) -> dict:
    from udssc_bench.scoring.fields import FieldError
    from udssc_bench.scoring.leaderboard import compare
    from udssc_bench.scoring.results import ResultsError, read_results, results_path

    def load(p: str) -> dict:
        path = Path(p)
        if not path.is_file():
            try:
                path = results_path(RESULTS, p)
            except FieldError as exc:
                raise CliError(f"no results file {p!r}, and {exc}") from None
        if not path.is_file():
            raise CliError(f"no results file {p} (nor {path})")
        try:
            return read_results(path, None)
        except ResultsError as exc:
            raise CliError(str(exc)) from None

    a, b = load(args.a), load(args.b)
    try:
        tracks = compare(a, b)
    except ValueError as exc:
        raise CliError(str(exc)) from exc
    return {"a": a["submission"]["name"], "b": b["submission"]["name"], "tracks": tracks}


def _print_compare(res: dict) -> None:
    for env, t in res["tracks"].items():
        verdict = "significant" if t["significant"] else "not significant"
        print(
            f"{env}: {res['a']} − {res['b']} = {t['mean_difference']:+.1f} "
            f"[{t['ci95'][0]:+.1f}, {t['ci95'][1]:+.1f}], p = {t['p_value']:.3f} "
            f"({verdict}, {t['n']} paired seeds)"
        )


def _track_list(text: str) -> tuple[str, ...]:
    """``--tracks a,b``: the protocol's track ids named, each checked."""
    from udssc_bench.scoring.protocol import TRACK_IDS

    tracks = tuple(t.strip() for t in text.split(",") if t.strip())
    for t in tracks:
        if t not in TRACK_IDS:
            raise CliError(f"--tracks: unknown track {t!r}; choose from {', '.join(TRACK_IDS)}")
    return tracks


def main_leaderboard(args: argparse.Namespace) -> dict:
    from udssc_bench.scoring.leaderboard import build

    if args.action == "baselines":
        from udssc_bench.scoring.baselines import DESCRIPTIONS, write_entry, write_idm

        root = Path(args.submissions)
        made = [write_idm(root)]
        from udssc_bench.scoring.protocol import TRACK_IDS

        policies = {}
        for item in args.policy:
            track, sep, path = item.partition("=")
            if not sep or track not in TRACK_IDS:
                raise CliError(
                    f"--policy {item!r}: give TRACK=PATH with a track of {', '.join(TRACK_IDS)}"
                )
            policies[track] = Path(path)
        if policies:
            text = args.description or DESCRIPTIONS.get(args.entry)
            if text is None:
                raise CliError(
                    f"--entry {args.entry}: give its --description (known entries: "
                    f"{', '.join(DESCRIPTIONS)})"
                )
            from udssc_bench.scoring.protocol import PROTOCOL_SHIELDS

            if args.entry_shield not in PROTOCOL_SHIELDS:
                raise CliError(
                    f"--entry-shield {args.entry_shield!r}: choose one of "
                    f"{', '.join(PROTOCOL_SHIELDS)} (the protocol's)"
                )
            made.append(write_entry(root, policies, args.entry, text, args.entry_shield))
        return {"written": [str(m) for m in made]}

    if args.action == "pictures":
        require("matplotlib", "train", "udssc-bench leaderboard pictures")
        from udssc_bench.scoring.leaderboard import load_results
        from udssc_bench.scoring.pictures import draw_pictures
        from udssc_bench.scoring.protocol import TRACK_IDS

        tracks = _track_list(args.tracks) if args.tracks else TRACK_IDS
        made = draw_pictures(load_results(Path(args.results)), Path(args.out), tracks)
        return {"written": [str(p) for p in made]}

    if args.action == "degenerate":
        from udssc_bench.scoring.score import score_degenerate

        path = Path(args.degenerate)
        if args.rows:
            from udssc_bench.evaluation.degenerate import DEGENERATE
            from udssc_bench.scoring.protocol import TRACK_IDS
            from udssc_bench.scoring.score import degenerate_rows

            names = tuple(n.strip() for n in args.rows.split(",") if n.strip())
            unknown = [n for n in names if n not in DEGENERATE]
            if unknown or not path.is_file():
                raise CliError(
                    f"--rows: unknown policy {unknown[0]!r}; known: {', '.join(DEGENERATE)}"
                    if unknown
                    else f"--rows: no {path} yet; score the degenerate policies first"
                )
            with _bar(2 * len(names) * len(TRACK_IDS), "degenerate") as bar:
                result = degenerate_rows(
                    json.loads(path.read_text()),
                    names,
                    args.workers,
                    args.backend,
                    args.ray_address,
                    progress=bar.update,
                )
        elif args.twins_only:
            from udssc_bench.scoring.protocol import TRACK_IDS
            from udssc_bench.scoring.score import degenerate_twins

            tracks = _track_list(args.tracks) if args.tracks else TRACK_IDS
            if not path.is_file():
                raise CliError(f"--twins-only: no {path} yet; score the degenerate policies first")
            result = degenerate_twins(
                json.loads(path.read_text()), tracks, args.workers, args.backend, args.ray_address
            )
        else:
            old = None
            if args.carry:
                carry = Path(args.carry)
                if not carry.is_file():
                    raise CliError(f"--carry {carry}: no such file (an earlier protocol's scores)")
                old = json.loads(carry.read_text())
            from udssc_bench.evaluation.degenerate import DEGENERATE
            from udssc_bench.scoring.protocol import TRACK_IDS
            from udssc_bench.scoring.score import degenerate_kept

            rows = 2 * len(DEGENERATE) * (len(TRACK_IDS) - len(degenerate_kept(old)))
            with _bar(rows, "degenerate") as bar:
                result = score_degenerate(
                    args.workers, args.backend, args.ray_address, old, progress=bar.update
                )
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(result, indent=2, sort_keys=True) + "\n")
        return {"written": [str(path)]}

    from udssc_bench.scoring.results import ResultsError

    try:
        stale = build(
            Path(args.results),
            Path(args.out),
            check=args.check,
            references=Path(args.references),
            degenerate=Path(args.degenerate),
        )
    except ResultsError as exc:
        raise CliError(str(exc)) from None
    if args.check and stale:
        raise CliError(f"stale: {', '.join(map(str, stale))}; run `udssc-bench leaderboard build`")
    return {"written" if not args.check else "checked": [str(p) for p in stale]}


def main_export(args: argparse.Namespace) -> dict:
    require("torch", "train", "udssc-bench export")
    require("onnx", "leaderboard", "udssc-bench export")
    from udssc_bench.evaluation.policies import PolicyFileError
    from udssc_bench.export import export

    try:
        return export(Path(args.policy), Path(args.out), args.stem)
    except PolicyFileError as exc:
        raise CliError(str(exc)) from exc


def register(sub) -> None:
    """Add ``score``, ``compare``, ``leaderboard`` and ``export`` to the sub-parsers."""
    sc = sub.add_parser(
        "score",
        help="score a submission folder under the current protocol",
        description="Play the submission and IDM on the protocol's fixed seeds "
        "for every track it enters; write the results JSON.",
    )
    sc.add_argument("submission", help="folder with submission.toml")
    sc.add_argument("--out", default=str(RESULTS), help=f"results folder (default: {RESULTS})")
    sc.add_argument("--workers", type=int, default=cpu_count(), help="rollout processes")
    sc.add_argument("--backend", choices=["local", "ray"], default="local")
    sc.add_argument("--ray-address", default=None)
    sc.add_argument(
        "--replace",
        action="store_true",
        help="score an entry again: replace the results file of the same name",
    )
    sc.add_argument(
        "--baseline",
        action="store_true",
        help="score one of the project's own baseline rows (their names — idm, the degenerate "
        "policies, the references — are reserved)",
    )
    sc.add_argument(
        "--carry",
        default=None,
        metavar="DIR",
        help="an earlier protocol's results folder (e.g. leaderboard/results/protocol-v3): the "
        "tracks unchanged since then keep the entry's result there, if scored from the same "
        "files; the others are played",
    )
    sc.add_argument(
        "--twins-only",
        action="store_true",
        help="add the robustness twins to the entry's existing result (same files only)",
    )
    sc.add_argument("--json", action="store_true", help="print JSON")
    sc.set_defaults(func=main_score, show=_print_score)

    co = sub.add_parser(
        "compare",
        help="paired comparison of two scored entries",
        description="Per track: the per-seed difference A − B, its 95% bootstrap "
        "interval and a sign-flip p-value.",
    )
    co.add_argument("a", help="results JSON (or an entry name in leaderboard/results)")
    co.add_argument("b", help="results JSON (or an entry name)")
    co.add_argument("--json", action="store_true", help="print JSON")
    co.set_defaults(func=main_compare, show=_print_compare)

    lb = sub.add_parser(
        "leaderboard",
        help="build leaderboard/README.md and index.html",
        description="build: the published table and site from the results files; "
        "pictures: the entry pages' pictures (plays each entry's first seed); "
        "baselines: write the reference submission folders; degenerate: score "
        "the degenerate policies on every track (what a broken policy "
        "scores).",
    )
    lb.add_argument(
        "action",
        choices=["build", "pictures", "baselines", "degenerate"],
        help="build the site, draw its pictures (plays episodes), write the reference "
        "submissions, or score the degenerate policies",
    )
    lb.add_argument(
        "--submissions",
        default="baselines/submissions",
        help="where `baselines` writes the reference submission folders",
    )
    lb.add_argument("--entry", default="es-seed", help="baselines: the trained entry's name")
    lb.add_argument(
        "--description",
        default=None,
        help="baselines: the trained entry's text (default: the reference entry's own)",
    )
    lb.add_argument(
        "--policy",
        action="append",
        default=[],
        metavar="TRACK=PATH",
        help="baselines: a track's ES policy (repeat per track)",
    )
    lb.add_argument(
        "--entry-shield",
        default="none",
        metavar="SHIELD",
        help="baselines: the safety layer the trained entry declares on every track it enters "
        "(udssc_bench.shields; default: none)",
    )
    lb.add_argument("--results", default=str(RESULTS), help="results folder")
    lb.add_argument("--out", default=str(BOARD), help="where README.md and index.html go")
    lb.add_argument("--check", action="store_true", help="fail if the files are stale")
    lb.add_argument(
        "--references",
        default="baselines/references",
        help="evaluate results of privileged references to list",
    )
    lb.add_argument(
        "--degenerate",
        default=str(DEGENERATE),
        help=f"degenerate-policy scores (default: {DEGENERATE})",
    )
    lb.add_argument(
        "--twins-only",
        action="store_true",
        help="degenerate: add the robustness twins to the existing scores",
    )
    lb.add_argument(
        "--rows",
        default=None,
        metavar="NAMES",
        help="degenerate: score only these policies (comma-separated, e.g. cap4) on every "
        "track, nominal and twin, into the existing scores",
    )
    lb.add_argument(
        "--carry",
        default=None,
        metavar="FILE",
        help="degenerate: an earlier protocol's scores, whose tracks unchanged since then are kept",
    )
    lb.add_argument(
        "--tracks",
        default=None,
        help="degenerate --twins-only, pictures: only these tracks, comma-separated (default: all)",
    )
    lb.add_argument("--workers", type=int, default=cpu_count(), help="rollout processes")
    lb.add_argument("--backend", choices=["local", "ray"], default="local")
    lb.add_argument("--ray-address", default=None)
    lb.add_argument("--json", action="store_true", help="print JSON")
    lb.set_defaults(func=main_leaderboard, show=lambda r: print(json.dumps(r)))

    ex = sub.add_parser("export", help="a trained policy.safetensors → ONNX + safetensors")
    ex.add_argument("policy", help="a policy.safetensors written by udssc-bench train")
    ex.add_argument("--out", required=True, help="folder to write into")
    ex.add_argument("--stem", default="policy", help="file name stem (default: policy)")
    ex.add_argument("--json", action="store_true", help="print JSON")
    ex.set_defaults(
        func=main_export, show=lambda r: print(f"wrote {r['onnx']} and {r['safetensors']}")
    )
