"""Hostile fields: a submission's text never chooses a path or another entry's place.

Each row of the table edits one field of an otherwise valid ``submission.toml``; the scorer must
refuse it with a one-line message naming the field and the rule, before any episode, and write
nothing anywhere. Results files read by ``leaderboard build`` and ``compare`` get the same care.
"""

import json
import os
from pathlib import Path

import pytest
from onnx_models import raster_model
from short_protocol import short_protocol

from udssc_bench.cli import main
from udssc_bench.scoring.fields import FieldError, check_name, check_text
from udssc_bench.scoring.protocol import TRACK_IDS
from udssc_bench.scoring.results import ResultsError, read_results, results_path
from udssc_bench.scoring.submission import SubmissionError, load_submission

BASE = {
    "name": "t",
    "authors": ["Tester"],
    "contact": "t@example.org",
    "description": "test entry",
    "licence": "MIT",
}
TRACK = {"alpha": 0.0, "policy": "zero.onnx"}


def toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return json.dumps(v)  # a TOML basic string: JSON's escapes (\\uXXXX) are TOML's
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    return repr(v)


def write_toml(d: Path, top: dict, track: dict, extra: str = "") -> None:
    lines = [f"{k} = {toml_value(v)}" for k, v in top.items()]
    lines += ["", "[tracks.circle-v0]"] + [f"{k} = {toml_value(v)}" for k, v in track.items()]
    (d / "submission.toml").write_text("\n".join(lines) + "\n" + extra)


@pytest.fixture(scope="module")
def onnx_file(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("model") / "zero.onnx"
    raster_model(path, "zero")
    return path


def make(tmp_path: Path, onnx_file: Path, top=None, track=None, extra="") -> Path:
    d = tmp_path / "sub"
    d.mkdir()
    (d / "zero.onnx").write_bytes(onnx_file.read_bytes())
    write_toml(d, {**BASE, **(top or {})}, {**TRACK, **(track or {})}, extra)
    return d


HOSTILE = [
    # (what, top-level edits, track edits, extra TOML, expected message)
    ("path-like name", {"name": "../../escape"}, {}, "", "name '../../escape' is not a slug"),
    ("absolute name", {"name": "/tmp/owned"}, {}, "", "is not a slug"),
    ("reserved name", {"name": "idm"}, {}, "", "reserved for the project's own baseline"),
    ("reserved degenerate", {"name": "park"}, {}, "", "reserved"),
    ("over-long name", {"name": "a" * 300}, {}, "", "is not a slug: use 1–64"),
    ("empty name", {"name": ""}, {}, "", "is not a slug"),
    ("dot name", {"name": ".."}, {}, "", "is not a slug"),
    ("upper-case name", {"name": "MyEntry"}, {}, "", "is not a slug"),
    ("NUL in name", {"name": "a\x00b"}, {}, "", "is not a slug"),
    ("RTL override in name", {"name": "evil\u202egnp"}, {}, "", "is not a slug"),
    ("name not a string", {"name": 42}, {}, "", "name must be a string, not int"),
    ("NUL in description", {"description": "a\x00b"}, {}, "", r"control character U\+0000"),
    ("ANSI escape in licence", {"licence": "MIT\x1b[31m"}, {}, "", r"control character U\+001B"),
    ("RTL mark in author", {"authors": ["A\u200fB"]}, {}, "", "right-to-left mark"),
    ("RTL override", {"description": "x\u202eyz"}, {}, "", "invisible"),
    ("HTML", {"description": "<script>alert(1)</script>"}, {}, "", "HTML markup"),
    ("HTML in contact", {"contact": "<img src=x>"}, {}, "", "contact holds HTML"),
    ("authors not a list", {"authors": "me"}, {}, "", "authors must be a non-empty list"),
    ("too many authors", {"authors": [f"a{i}" for i in range(21)]}, {}, "", "at most 20"),
    ("author not a string", {"authors": [3]}, {}, "", r"authors\[0\] must be a string"),
    ("over-long contact", {"contact": "c" * 201}, {}, "", "contact has 201 characters"),
    ("over-long description", {"description": "d" * 3000}, {}, "", "at most 2000"),
    ("empty licence", {"licence": "  "}, {}, "", "licence is empty"),
    ("unknown key", {"homepage": "x"}, {}, "", "unknown key 'homepage'"),
    ("unknown track key", {}, {"script": "x"}, "", r"\[tracks.circle-v0\]: unknown key 'script'"),
    ("boolean alpha", {}, {"alpha": True}, "", "alpha must be a number, not bool"),
    ("string alpha", {}, {"alpha": "0.5"}, "", "alpha must be a number, not str"),
    ("policy not a string", {}, {"policy": 7}, "", "policy must be a string"),
    (
        "duplicate track",
        {},
        {},
        '\n[tracks.circle-v0]\nalpha = 0.5\npolicy = "zero.onnx"\n',
        "not valid TOML",
    ),
    (
        "unknown track",
        {},
        {},
        '\n[tracks."../x"]\nalpha = 0.5\npolicy = "zero.onnx"\n',
        "unknown track '../x'",
    ),
]


@pytest.mark.parametrize("what, top, track, extra, message", HOSTILE, ids=[h[0] for h in HOSTILE])
def test_hostile_fields_are_refused_before_scoring(
    tmp_path, onnx_file, what, top, track, extra, message
):
    d = make(tmp_path, onnx_file, top, track, extra)
    with pytest.raises(SubmissionError, match=message) as err:
        load_submission(d, TRACK_IDS)
    assert "\n" not in str(err.value)  # one line


def test_a_folder_with_thousands_of_files_is_refused(tmp_path, onnx_file):
    d = make(tmp_path, onnx_file)
    for i in range(2000):
        (d / f"f{i}").touch()
    with pytest.raises(SubmissionError, match="holds more than 64 files"):
        load_submission(d, TRACK_IDS)


def test_reserved_names_pass_only_for_the_operators_baselines(tmp_path, onnx_file):
    d = make(tmp_path, onnx_file, {"name": "idm"})
    assert load_submission(d, TRACK_IDS, allow_reserved=True).name == "idm"


def snapshot(root: Path) -> dict[str, tuple]:
    """Every path under ``root`` with its size and modification time."""
    out = {}
    for dirpath, dirs, files in os.walk(root):
        for n in dirs + files:
            p = Path(dirpath) / n
            st = p.lstat()
            out[str(p.relative_to(root))] = (st.st_size, st.st_mtime_ns)
    return out


@pytest.mark.parametrize("name", ["../../escape", "/tmp/udssc-owned", "idm", "x" * 300])
def test_score_refuses_and_writes_nothing_anywhere(tmp_path, onnx_file, name, capsys):
    root = tmp_path / "root"
    (root / "a" / "b").mkdir(parents=True)
    sub = make(root / "a" / "b", onnx_file, {"name": name})
    out = root / "a" / "b" / "results"
    before = snapshot(root)
    assert main(["score", str(sub), "--out", str(out), "--workers", "1"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("udssc-bench score: error: submission.toml: name") and "\n" not in err
    assert snapshot(root) == before
    assert not Path("/tmp/udssc-owned.json").exists()


def test_score_does_not_replace_an_entry_unless_told(tmp_path, onnx_file, capsys):
    sub = make(tmp_path, onnx_file, {"name": "taken"})
    out = tmp_path / "results"
    out.mkdir()
    (out / "taken.json").write_text("{}")
    before = snapshot(tmp_path)
    assert main(["score", str(sub), "--out", str(out), "--workers", "1"]) == 2
    err = capsys.readouterr().err
    assert "an entry named 'taken' already exists" in err and "pass --replace" in err
    assert snapshot(tmp_path) == before


# with test_submission's scorings in one process: IDM's Circle episodes are played once there
@pytest.mark.xdist_group("scored")
def test_score_writes_only_its_results_file_inside_out(tmp_path, onnx_file):
    root = tmp_path / "root"
    root.mkdir()
    sub = make(root, onnx_file, {"name": "fresh.entry_1"})
    out = root / "results"
    before = snapshot(root)
    with short_protocol():
        assert main(["score", str(sub), "--out", str(out), "--workers", "2", "--json"]) == 0
    after = snapshot(root)
    added = set(after) - set(before)
    assert added == {"results", "results/fresh.entry_1.json"}
    assert {k: v for k, v in after.items() if k in before} == before  # nothing else changed
    assert read_results(out / "fresh.entry_1.json", TRACK_IDS)["tracks"]["circle-v0"]["status"]


def test_names_and_text_rules():
    assert check_name("my-controller.v2_1") == "my-controller.v2_1"
    for bad in ("-x", "_x", "a/b", "a\\b", "é", "a b", "x" * 65):
        with pytest.raises(FieldError):
            check_name(bad)
    assert check_text("line one\nline two\tok", "description", 100, multiline=True)
    with pytest.raises(FieldError, match="control character"):
        check_text("line one\nline two", "contact", 100)
    assert check_text("a < b and c > d", "description", 100)  # comparison, not markup


def test_results_paths_stay_inside(tmp_path):
    assert results_path(tmp_path, "ok").parent == tmp_path.resolve()
    for bad in ("../x", "/etc/passwd", "a/../../b", ""):
        with pytest.raises(FieldError):
            results_path(tmp_path, bad)


def good_results() -> dict:
    path = Path(__file__).resolve().parent.parent / "leaderboard" / "results" / "idm.json"
    return json.loads(path.read_text())


@pytest.mark.parametrize(
    "what, edit, message",
    [
        ("name differs from the file", lambda r: r["submission"].update(name="other"), "differs"),
        ("path-like name", lambda r: r["submission"].update(name="../x"), "not a slug"),
        (
            "NaN return",
            lambda r: r["tracks"]["circle-v0"]["returns"].__setitem__(0, float("nan")),
            r"returns\[0\]=nan must be a finite number",
        ),
        (
            "unknown track",
            lambda r: r["tracks"].update({"../../x": {"status": "ok"}}),
            "unknown key '../../x'",
        ),
        ("bad status", lambda r: r["tracks"]["circle-v0"].update(status="great"), "status must be"),
        ("HTML description", lambda r: r["submission"].update(description="<b>x</b>"), "HTML"),
        ("not an object", lambda r: r.clear() or r.update(x=1), "protocol must be a string"),
    ],
)
def test_broken_results_files_are_named_in_one_line(tmp_path, what, edit, message):
    r = good_results()
    edit(r)
    path = tmp_path / "idm.json"
    path.write_text(json.dumps(r))
    with pytest.raises(ResultsError, match=message) as err:
        read_results(path, TRACK_IDS)
    assert str(err.value).startswith(f"results file {path}:") and "\n" not in str(err.value)


def with_twin(r: dict) -> dict:
    """A results dict whose circle-v0 track carries a well-formed robustness twin."""
    t = r["tracks"]["circle-v0"]
    twin = {k: v for k, v in t.items() if k != "twin"}
    twin = json.loads(json.dumps(twin))
    twin["vs_idm"] = {"mean": 0.0, "ci95": [0.0, 0.0]}
    twin["drop"] = {"mean": -3.0, "ci95": [-4.0, -2.0]}
    t["twin"] = twin
    return r


@pytest.mark.parametrize(
    "edit, message",
    [
        (lambda t: t.update(seeds=list(range(1, 11))), "twin.seeds differ"),
        (lambda t: t.pop("drop"), "twin.drop must be a table"),
        (lambda t: t["drop"].update(ci95=[float("nan"), 1.0]), "must be a finite number"),
        (lambda t: t.update(twin=dict(t)), "a twin has no twin"),
        (lambda t: t.update(status="fine"), "status must be"),
    ],
)
def test_broken_robustness_twins_are_named_in_one_line(tmp_path, edit, message):
    path = tmp_path / "idm.json"
    path.write_text(json.dumps(with_twin(good_results())))
    assert read_results(path, TRACK_IDS)["tracks"]["circle-v0"]["twin"]["drop"]["mean"] == -3.0
    r = with_twin(good_results())
    edit(r["tracks"]["circle-v0"]["twin"])
    path.write_text(json.dumps(r))
    with pytest.raises(ResultsError, match=message) as err:
        read_results(path, TRACK_IDS)
    assert "\n" not in str(err.value)


def test_leaderboard_build_and_compare_refuse_a_broken_results_file(tmp_path, capsys):
    res = tmp_path / "results"
    res.mkdir()
    (res / "idm.json").write_text(json.dumps(good_results()))
    (res / "bad.json").write_text("{not json")
    board = tmp_path / "board"
    assert main(["leaderboard", "build", "--results", str(res), "--out", str(board)]) == 2
    err = capsys.readouterr().err
    assert "bad.json: is not valid JSON" in err and err.count("\n") == 1
    assert not board.exists()
    assert main(["compare", str(res / "bad.json"), str(res / "idm.json")]) == 2
    assert "bad.json: is not valid JSON" in capsys.readouterr().err
    assert main(["compare", "../../no-such-entry", str(res / "idm.json")]) == 2
    assert "is not a slug" in capsys.readouterr().err


def test_alpha_and_observation_come_from_the_file_when_not_given(tmp_path, onnx_file):
    import onnx

    d = tmp_path / "sub"
    d.mkdir()
    model = onnx.load(str(onnx_file))
    for key, value in (("alpha", "0.7"), ("observation", "raster"), ("env_id", "circle-v0")):
        model.metadata_props.add(key=f"udssc_bench.{key}", value=value)
    onnx.save(model, str(d / "zero.onnx"))
    write_toml(d, BASE, {"policy": "zero.onnx"})
    assert load_submission(d, TRACK_IDS).tracks["circle-v0"].alpha == 0.7
    (d / "plain.onnx").write_bytes(onnx_file.read_bytes())  # records nothing
    write_toml(d, BASE, {"policy": "plain.onnx"})
    with pytest.raises(SubmissionError, match="needs alpha: plain.onnx records no training α"):
        load_submission(d, TRACK_IDS)


def test_only_unchanged_tracks_keep_an_earlier_protocols_result(tmp_path):
    """score --carry: every protocol-v5 track (protocol-v6 added tracks, it changed none)
    keeps the old result of the same policy file at the same α behind the same shield, whatever
    else the folder changed; a track now declared behind another shield does not, nor does an
    older protocol's result, another file or another α."""
    from udssc_bench.scoring.protocol import CARRIED
    from udssc_bench.scoring.score import carried_tracks

    d = tmp_path / "t"
    d.mkdir()
    raster_model(d / "zero.onnx", "zero")
    write_toml(d, BASE, TRACK)
    sub = load_submission(d, TRACK_IDS)
    row = {**good_results()["tracks"]["udssc-v2"], "alpha": 0.0}
    old = {
        "protocol": CARRIED["circle-v0"],
        "submission": sub.meta(),
        "tracks": {"circle-v0": row, "udssc-v2": row, "udssc-v1": row},
        "timing": {"circle-v0": {"ms_per_decision": 2.0}},
    }
    city = "\n[tracks.udssc-v2]\n" + "\n".join(f"{k} = {toml_value(v)}" for k, v in TRACK.items())
    write_toml(d, {**BASE, "description": "now with the city"}, TRACK, city + "\n")
    sub = load_submission(d, TRACK_IDS)  # submission.toml changed, zero.onnx did not
    kept = carried_tracks(old, sub)
    assert set(kept) == {"circle-v0", "udssc-v2"}
    assert kept["circle-v0"]["scored_under"] == "protocol-v5"
    assert kept["circle-v0"]["timing"] == {"ms_per_decision": 2.0}
    assert kept["circle-v0"]["returns"] == row["returns"]
    assert carried_tracks({**old, "protocol": "protocol-v4"}, sub) == {}
    other = {**old, "submission": {**sub.meta(), "files_sha256": {"zero.onnx": "0" * 64}}}
    assert carried_tracks(other, sub) == {}
    assert (
        set(carried_tracks({**old, "tracks": {"circle-v0": {**row, "alpha": 0.5}}}, sub)) == set()
    )
    write_toml(d, {**BASE, "description": "now with the city"}, TRACK, city + '\nshield = "ttc"\n')
    shielded = load_submission(d, TRACK_IDS)
    assert shielded.tracks["udssc-v2"].shield == "ttc"
    assert set(carried_tracks({**old, "submission": shielded.meta()}, shielded)) == {"circle-v0"}
    # the city was scored behind ttc already: the same shield carries, another does not
    behind = {**old, "submission": shielded.meta()}
    behind["tracks"] = {**old["tracks"], "udssc-v2": {**row, "shield": "ttc"}}
    assert set(carried_tracks(behind, shielded)) == {"circle-v0", "udssc-v2"}
    behind["tracks"]["udssc-v2"] = {**row, "shield": "gipps"}
    assert set(carried_tracks(behind, shielded)) == {"circle-v0"}


@pytest.mark.parametrize(
    "track, under, provenance, message",
    [
        ("udssc-v2", "protocol-v3", True, "only a track unchanged since an earlier protocol"),
        ("circle-v0", "protocol-v5", False, "without carried_provenance"),
        ("circle-v0", "protocol-v5", True, None),
    ],
)
def test_a_results_file_may_keep_old_results_only_for_unchanged_tracks(
    tmp_path, track, under, provenance, message
):
    r = good_results()
    r["tracks"][track]["scored_under"] = under
    kept = [t for t in r["tracks"] if "scored_under" in r["tracks"][t] and t != track]
    r["carried_provenance"] = {"protocol": under, "tracks": kept + [track] * provenance}
    path = tmp_path / "idm.json"
    path.write_text(json.dumps(r))
    if message is None:
        assert read_results(path, TRACK_IDS)["tracks"][track]["scored_under"] == under
    else:
        with pytest.raises(ResultsError, match=message):
            read_results(path, TRACK_IDS)


@pytest.mark.parametrize(
    "carry, message",
    [
        ("missing", "no result of 'mine' there"),
        ("current", "is already of protocol-v"),
        ("broken", "must hold a JSON object"),
    ],
)
def test_score_carry_refuses_before_any_episode(tmp_path, onnx_file, carry, message, capsys):
    from udssc_bench.scoring.protocol import PROTOCOL_ID

    sub = make(tmp_path, onnx_file, {"name": "mine"})
    old = tmp_path / "old"
    old.mkdir()
    if carry == "current":
        r = good_results()
        r["submission"]["name"], r["protocol"] = "mine", PROTOCOL_ID
        (old / "mine.json").write_text(json.dumps(r))
    elif carry == "broken":
        (old / "mine.json").write_text("[1, 2]")
    out = tmp_path / "results"
    before = snapshot(tmp_path)
    assert main(["score", str(sub), "--out", str(out), "--carry", str(old), "--workers", "1"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("udssc-bench score: error: ") and message in err and "\n" not in err
    assert snapshot(tmp_path) == before


def test_a_track_kept_with_its_safety_block_plays_no_fresh_seeds():
    # protocol-v6 keeps protocol-v5's safety blocks (the rule and its seeds are the same): the
    # kept track is returned as it is, nothing played (a pool is never asked for)
    from udssc_bench.evaluation.pool import Task
    from udssc_bench.scoring.score import with_safety

    kept = good_results()["tracks"]["circle-v0"]
    assert "safety" in kept
    calls = []
    out = with_safety(
        kept, "circle-v0", Task("file", 0, alpha=0.0), 0, progress=lambda: calls.append(1)
    )
    assert out is kept and calls == [1]
