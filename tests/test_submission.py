"""Submissions are untrusted: parsing, refusals, disqualification, identical re-scoring."""

import json
import os
import pickle

import numpy as np
import pytest
from onnx_models import raster_model
from short_protocol import SHORT_SAFETY_SEEDS, SHORT_SEEDS, short_protocol

from udssc_bench.evaluation.policies import OnnxPolicy
from udssc_bench.scoring.protocol import PROTOCOL_ID
from udssc_bench.scoring.protocol import TRACK_IDS as TRACKS
from udssc_bench.scoring.score import write_result
from udssc_bench.scoring.submission import SubmissionError, load_submission

TOML = """name = "{name}"
authors = ["Tester"]
contact = "t@example.org"
description = "test entry"
licence = "MIT"

[tracks.circle-v0]
alpha = {alpha}
policy = "{policy}"
"""


def folder(tmp_path, policy="zero.onnx", alpha=0.0, name="t", kind="zero", shield=None):
    d = tmp_path / name
    d.mkdir(exist_ok=True)
    if policy.endswith(".onnx"):
        raster_model(d / policy, kind)
    toml = TOML.format(name=name, alpha=alpha, policy=policy)
    (d / "submission.toml").write_text(toml + (f'shield = "{shield}"\n' if shield else ""))
    return d


def test_a_valid_submission_parses_with_hashes(tmp_path):
    sub = load_submission(folder(tmp_path), TRACKS)
    assert set(sub.tracks) == {"circle-v0"} and sub.tracks["circle-v0"].alpha == 0.0
    hashes = sub.meta()["files_sha256"]
    assert set(hashes) == {"submission.toml", "zero.onnx"} and all(
        len(h) == 64 for h in hashes.values()
    )


@pytest.mark.parametrize(
    "edit, message",
    [
        (lambda d: (d / "submission.toml").write_text("name = [broken"), "not valid TOML"),
        (lambda d: (d / "submission.toml").write_text('name = "x"'), "lacks authors"),
        (
            lambda d: (d / "submission.toml").write_text(
                (d / "submission.toml").read_text().replace("circle-v0", "highway-v0")
            ),
            "unknown track",
        ),
        (
            lambda d: (d / "submission.toml").write_text(
                (d / "submission.toml").read_text().replace("alpha = 0.0", "alpha = 1.5")
            ),
            r"in \[0, 1\]",
        ),
        (
            lambda d: (d / "submission.toml").write_text(
                (d / "submission.toml").read_text().replace("zero.onnx", "../../etc/passwd.onnx")
            ),
            "leaves the folder",
        ),
        (
            lambda d: (d / "submission.toml").write_text(
                (d / "submission.toml").read_text() + 'shield = "cbf"\n'
            ),
            "shield = 'cbf': choose one of none, gipps, ttc",
        ),
        (
            lambda d: (d / "submission.toml").write_text(
                (d / "submission.toml").read_text() + 'shield = "defensive"\n'
            ),
            "'defensive' is the envs' but not yet scored under protocol-v6",
        ),
    ],
)
def test_malformed_submissions_are_refused_with_the_reason(tmp_path, edit, message):
    d = folder(tmp_path)
    edit(d)
    with pytest.raises(SubmissionError, match=message):
        load_submission(d, TRACKS)


class Boom:
    def __reduce__(self):
        return (os.system, ("touch PWNED",))


def test_hostile_files_are_refused_before_deserialising(tmp_path):
    d = folder(tmp_path, policy="model.pkl")
    (d / "model.pkl").write_bytes(pickle.dumps(Boom()))
    with pytest.raises(SubmissionError, match="pickle-based"):
        load_submission(d, TRACKS)
    d2 = folder(tmp_path, policy="disguised.safetensors", name="t2")
    (d2 / "disguised.safetensors").write_bytes(pickle.dumps(Boom()))
    with pytest.raises(SubmissionError, match="looks like a pickle"):
        load_submission(d2, TRACKS)
    d3 = folder(tmp_path, policy="big.onnx", name="t3")
    with (d3 / "big.onnx").open("wb") as f:
        f.truncate(65 * 2**20)
    with pytest.raises(SubmissionError, match="limit"):
        load_submission(d3, TRACKS)
    d4 = folder(tmp_path, policy="link.onnx", name="t4")
    (d4 / "link.onnx").unlink()
    (d4 / "link.onnx").symlink_to(raster_model(tmp_path / "elsewhere.onnx"))
    with pytest.raises(SubmissionError, match="symbolic link"):
        load_submission(d4, TRACKS)
    assert not (tmp_path / "PWNED").exists() and not os.path.exists("PWNED")


def test_onnx_with_external_data_is_refused(tmp_path):
    import onnx

    path = raster_model(tmp_path / "ext.onnx")
    model = onnx.load(str(path))
    onnx.save(
        model,
        str(path),
        save_as_external_data=True,
        all_tensors_to_one_file=True,
        location="weights.bin",
        size_threshold=0,
    )
    from udssc_bench.evaluation.policies import PolicyFileError

    with pytest.raises(PolicyFileError, match="external data"):
        OnnxPolicy(path)


def test_onnx_policy_runs_batched(tmp_path):
    act = OnnxPolicy(raster_model(tmp_path / "z.onnx")).act
    obs = {f"av_{i}": np.zeros((100, 100, 5), np.uint8) for i in range(3)}
    out = act(obs)
    assert set(out) == set(obs) and all(v.shape == (1,) and v[0] == 0.0 for v in out.values())


SCORED_GROUP = pytest.mark.xdist_group("scored")
"""the tests of the module-scoped scoring below share one test process (it is built once there)"""


@pytest.fixture(scope="module")
def scored(tmp_path_factory):
    from udssc_bench.scoring.score import score_submission

    tmp = tmp_path_factory.mktemp("scoring")
    good = load_submission(folder(tmp, alpha=0.0, name="idm-zero"), TRACKS)
    nan = load_submission(folder(tmp, policy="nan.onnx", alpha=0.5, name="nan", kind="nan"), TRACKS)
    wide = load_submission(
        folder(tmp, policy="wide.onnx", alpha=0.5, name="wide", kind="wide"), TRACKS
    )
    floor = folder(tmp, policy="floor.onnx", alpha=1.0, name="floors-it", kind="floor")
    shielded = folder(tmp, "floor.onnx", 1.0, "floor-ttc", "floor", shield="ttc")
    subs = {"good": good, "good2": good, "nan": nan, "wide": wide}
    subs["floor"] = load_submission(floor, TRACKS)
    subs["shielded"] = load_submission(shielded, TRACKS)
    with short_protocol():
        yield {k: score_submission(s, workers=2) for k, s in subs.items()}


@SCORED_GROUP
def test_scoring_is_deterministic_and_alpha_zero_equals_idm(scored):
    a, b = scored["good"], scored["good2"]
    assert a["tracks"] == b["tracks"]
    t = a["tracks"]["circle-v0"]
    assert t["status"] == "ok" and t["seeds"] == list(range(SHORT_SEEDS))
    assert t["returns"] == t["idm_returns"]  # α = 0 is IDM whatever the policy says
    # IDM's episodes were played once in this process and reused by every later row; the
    # second scoring played the α = 0 file afresh and matched them
    from udssc_bench.scoring.score import _BUILTIN_EPISODES, _builtin_key, track_spec

    seeds = (*t["seeds"], *t["safety"]["seeds"]["fresh"])  # the fresh ones in the same pool
    played = _BUILTIN_EPISODES[_builtin_key("idm", track_spec("circle-v0"), seeds)]
    assert [r.episode_return for r in played[:SHORT_SEEDS]] == t["idm_returns"]
    assert b["tracks"]["circle-v0"]["returns"] == t["idm_returns"]
    assert t["ci95"][0] <= t["mean_return"] <= t["ci95"][1]
    assert a["protocol"] == PROTOCOL_ID and a["sumo_version"] == "1.28.0"
    twin = t["twin"]  # the robustness twin: perturbed, the same seeds, paired
    from udssc_bench.scoring.protocol import TWINS

    assert twin["status"] == "ok" and twin["levels"] == TWINS["circle-v0"]
    assert twin["seeds"] == t["seeds"] and twin["returns"] == twin["idm_returns"]
    assert twin["returns"] != t["returns"]  # heterogeneous humans: other episodes
    drop = np.array(twin["returns"]) - np.array(t["returns"])
    assert twin["drop"]["mean"] == pytest.approx(drop.mean())
    assert twin["drop"]["ci95"][0] <= drop.mean() <= twin["drop"]["ci95"][1]
    assert twin["vs_idm"]["mean"] == 0.0
    # the efficiency figures, per seed and paired: α = 0 moves nothing; the loops have no
    # throughput figure (it follows the mean speed there)
    eff = t["efficiency"]
    assert set(eff) == {"mean_speed_mps", "fuel_g_per_km"}
    assert eff["mean_speed_mps"]["policy"] == eff["mean_speed_mps"]["idm"]
    assert len(eff["fuel_g_per_km"]["idm"]) == SHORT_SEEDS and eff["fuel_g_per_km"]["idm"][0] > 0
    assert eff["fuel_g_per_km"]["vs_idm"] == {"mean": 0.0, "ci95": [0.0, 0.0]}
    # protocol-v5's safety block: the track's and the fresh seeds, nominal and twin, IDM's
    # rate on the same episodes; α = 0 is IDM, so it keeps the rule at IDM's own rate
    from udssc_bench.scoring import protocol
    from udssc_bench.scoring.safety import not_ranked

    safety = t["safety"]
    assert safety["seeds"]["fresh"] == list(protocol.SAFETY_SEEDS[:SHORT_SAFETY_SEEDS])
    for cond in ("nominal", "twin"):
        part = safety[cond]
        assert part["episodes"] == SHORT_SEEDS + SHORT_SAFETY_SEEDS and part["holds"]
        assert part["conflict_rate"] == pytest.approx(part["idm_conflict_rate"])
        assert part["limit"] >= protocol.SAFETY.floor_s_per_agent_h
    assert not_ranked(t) == [] and "shield" not in t


@SCORED_GROUP
def test_floor_it_is_not_ranked_and_behind_a_shield_it_is_the_shields_driver(scored):
    from udssc_bench.scoring.safety import bar_mean_return, not_ranked

    bare = scored["floor"]["tracks"]["circle-v0"]
    assert bare["collisions"] == SHORT_SEEDS  # every episode ends on a collision
    why = not_ranked(bare)
    n = SHORT_SEEDS + SHORT_SAFETY_SEEDS
    assert f"{n} collision(s) in {n} nominal episodes" in why, why
    assert any("twin" in w for w in why)
    t = scored["shielded"]["tracks"]["circle-v0"]
    assert t["shield"] == "ttc" and t["collisions"] == 0
    assert t["safety"]["nominal"]["collisions"] == t["safety"]["twin"]["collisions"] == 0
    # the submitted file floors it like the shield's own driver: the same episodes
    d = t["shield_driver"]
    assert d["name"] == "shield-driver" and d["returns"] == t["returns"]
    assert d["vs_driver"] == {"mean": 0.0, "ci95": [0.0, 0.0]}
    assert t["twin"]["shield_driver"]["returns"] == t["twin"]["returns"]
    # IDM stays the unshielded host: the same IDM episodes as the unshielded rows
    assert t["idm_returns"] == scored["good"]["tracks"]["circle-v0"]["idm_returns"]
    assert bar_mean_return(t) == max(t["idm_mean_return"], d["mean_return"])


@SCORED_GROUP
def test_bad_policies_are_disqualified_with_a_reason(scored):
    assert scored["nan"]["tracks"]["circle-v0"]["status"] == "disqualified"
    assert "nan" in scored["nan"]["tracks"]["circle-v0"]["reason"]
    assert "shape" in scored["wide"]["tracks"]["circle-v0"]["reason"]
    assert "twin" not in scored["nan"]["tracks"]["circle-v0"]  # nothing more is played


@SCORED_GROUP
def test_twins_are_added_only_to_the_files_they_were_scored_from(scored, tmp_path):
    from udssc_bench.scoring.score import add_twins

    sub = load_submission(folder(tmp_path, alpha=0.0, name="idm-zero", kind="wide"), TRACKS)
    with pytest.raises(ValueError, match="files differ"):
        add_twins(scored["good"], sub, workers=1)
    old = dict(scored["good"], protocol="protocol-v1")
    with pytest.raises(ValueError, match="protocol-v1"):
        add_twins(old, sub, workers=1)
    (tmp_path / "again").mkdir()
    same = load_submission(folder(tmp_path / "again", alpha=0.0, name="idm-zero"), TRACKS)
    bare = json.loads(json.dumps(scored["good"]))
    del bare["tracks"]["circle-v0"]["twin"]
    added = add_twins(bare, same, workers=2)
    assert added["tracks"] == scored["good"]["tracks"]  # the twin as a full scoring plays it
    assert added["twin_provenance"]["sumo_version"] == "1.28.0"


@SCORED_GROUP
def test_leaderboard_build_check_and_compare(scored, tmp_path):
    from udssc_bench.scoring.leaderboard import build, compare

    res = tmp_path / "results"
    for key in ("good", "nan"):
        write_result(scored[key], res)
    out = tmp_path / "board"
    out.mkdir()
    written = {p.relative_to(out).as_posix() for p in build(res, out)}
    assert written == {
        "README.md",
        "index.html",
        "protocol.html",
        "entries/idm-zero.html",
        "entries/nan.html",
    }  # the table and the site, a page per entry
    assert build(res, out, check=True) == []  # fresh
    text = (out / "README.md").read_text()
    assert "idm-zero" in text and "disqualified" in text
    assert "<table>" in (out / "index.html").read_text()
    (out / "index.html").write_text("tampered")
    assert build(res, out, check=True) == [out / "index.html"]
    cmp = compare(scored["good"], scored["good2"])["circle-v0"]
    assert cmp["mean_difference"] == 0.0 and not cmp["significant"]
    json.dumps(cmp)


@SCORED_GROUP
def test_the_board_shows_an_entry_that_breaks_the_safety_rule_unranked(scored, tmp_path):
    from udssc_bench.scoring.leaderboard import build, composite, ranked
    from udssc_bench.scoring.results import read_results
    from udssc_bench.scoring.safety import unranked

    res = tmp_path / "results"
    paths = [write_result(scored[k], res) for k in ("good", "floor", "shielded")]
    results = [read_results(p, TRACKS) for p in paths]  # the safety block passes the schema
    names = [r["submission"]["name"] for r in ranked(results, "circle-v0")]
    assert "floors-it" not in names and {"idm-zero", "floor-ttc"} <= set(names)
    ((r, why),) = unranked(results, "circle-v0")
    assert r["submission"]["name"] == "floors-it" and any("collision" in w for w in why)
    assert composite(results)["floors-it"] == 0.0
    out = tmp_path / "board"
    out.mkdir()
    build(res, out)
    text = (out / "README.md").read_text()
    row = next(line for line in text.splitlines() if line.startswith("| – | floors-it"))
    assert "(not ranked: " in row and "collision(s) in" in row
    shielded = next(line for line in text.splitlines() if "floor-ttc [shield ttc]" in line)
    assert "vs ttc driver +0.0 [+0.0, +0.0]" in shielded
    html = (out / "index.html").read_text()
    assert "not ranked: " in html and "shield ttc" in html


def test_a_result_without_its_safety_block_is_refused(tmp_path):
    from udssc_bench.scoring.fields import FieldError
    from udssc_bench.scoring.results import check_results

    t = {
        "status": "ok", "alpha": 0.0, "mean_return": 1.0, "idm_mean_return": 1.0,
        "mean_speed_mps": 1.0, "mean_v_std_mps": 0.0, "returns": [1.0], "idm_returns": [1.0],
        "ci95": [1.0, 1.0], "seeds": [0], "collisions": 0,
    }  # fmt: skip
    sub = {
        "name": "x", "authors": ["a"], "contact": "c", "description": "d", "licence": "MIT",
        "folder": "x", "files_sha256": {},
    }  # fmt: skip
    data = {"protocol": PROTOCOL_ID, "submission": sub, "tracks": {"circle-v0": t}}
    with pytest.raises(FieldError, match="safety is missing"):
        check_results(data, "x", TRACKS)
    check_results(data, "x", None)  # an archived protocol's file has none


def test_a_submission_must_take_the_tracks_observation(tmp_path):
    import onnx
    from onnx import TensorProto, helper

    from udssc_bench.scoring.protocol import track_observations

    obs = track_observations()
    assert obs["circle-v0"] == ("raster", (100, 100, 5))
    d = folder(tmp_path, name="vec")
    inp = helper.make_tensor_value_info("obs", TensorProto.FLOAT, ["N", 21])
    out = helper.make_tensor_value_info("a", TensorProto.FLOAT, ["N", 1])
    graph = helper.make_graph(
        [helper.make_node("ReduceSum", ["obs"], ["a"], keepdims=1)], "vec", [inp], [out]
    )
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 18)])
    model.ir_version = 8
    onnx.save(model, str(d / "zero.onnx"))
    with pytest.raises(
        SubmissionError,
        match=r"takes inputs of shape \(batch, 21\); the track "
        r"gives \(batch, 100, 100, 5\)",
    ):
        load_submission(d, TRACKS, obs)
    d2 = folder(tmp_path, name="declared")
    toml = (d2 / "submission.toml").read_text().replace("alpha =", 'observation = "state"\nalpha =')
    (d2 / "submission.toml").write_text(toml)
    with pytest.raises(SubmissionError, match=r"takes observation = 'state' \(declared"):
        load_submission(d2, TRACKS, obs)
    assert load_submission(folder(tmp_path, name="ok"), TRACKS, obs).tracks["circle-v0"]


def test_a_scoring_worker_runs_torch_on_one_thread(tmp_path):
    """Parallelism is processes: a .safetensors policy must not start a thread pool per worker."""
    from udssc_bench.evaluation.pool import RolloutWorker, Task
    from udssc_bench.scoring.baselines import write_idm
    from udssc_bench.scoring.score import track_spec

    folder = write_idm(tmp_path)
    worker = RolloutWorker(track_spec("circle-v0", str(folder / "zero.safetensors")))
    try:
        res = worker.run(Task("file", 0, alpha=0.0))
        import torch

        assert torch.get_num_threads() == 1 and "disqualified" not in res.extra
    finally:
        worker.close()
