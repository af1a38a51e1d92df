"""The efficiency figures beside every score (pure logic, no SUMO): paired per seed against
IDM, shown as shares of IDM's mean, checked as untrusted input when read back."""

from types import SimpleNamespace

import pytest

from udssc_bench.scoring.fields import FieldError
from udssc_bench.scoring.results import _check_efficiency
from udssc_bench.scoring.score import efficiency
from udssc_bench.scoring.twins import efficiency_cell


def episodes(**metrics):
    n = len(next(iter(metrics.values())))
    return [
        SimpleNamespace(extra={"metrics": {k: v[i] for k, v in metrics.items()}}) for i in range(n)
    ]


def test_efficiency_pairs_each_figure_by_seed_and_skips_what_an_episode_lacks():
    mine = episodes(throughput_veh_per_h=[980.0, 990.0, 1000.0], mean_speed_mps=[3.0, 3.1, 3.2])
    idm = episodes(throughput_veh_per_h=[1000.0, 1000.0, 1010.0], mean_speed_mps=[3.0, 3.0, 3.0])
    mine[0].extra["metrics"]["mean_travel_time_s"] = None  # open traffic only: absent here
    idm[0].extra["metrics"]["mean_travel_time_s"] = None
    eff = efficiency(mine, idm)
    assert set(eff) == {"throughput_veh_per_h", "mean_speed_mps"}
    thr = eff["throughput_veh_per_h"]
    assert thr["policy"] == [980.0, 990.0, 1000.0] and thr["idm"] == [1000.0, 1000.0, 1010.0]
    assert thr["vs_idm"]["mean"] == pytest.approx(-40 / 3)
    lo, hi = thr["vs_idm"]["ci95"]
    assert lo <= -40 / 3 <= hi < 0


def test_the_cell_shows_shares_of_idm_and_flags_a_throughput_loss():
    t = {
        "efficiency": {
            "throughput_veh_per_h": {
                "policy": [98.0, 98.0],
                "idm": [100.0, 100.0],
                "vs_idm": {"mean": -2.0, "ci95": [-3.0, -1.0]},
            },
            "fuel_g_per_km": {
                "policy": [99.0, 101.0],
                "idm": [100.0, 100.0],
                "vs_idm": {"mean": 0.0, "ci95": [-1.0, 1.0]},
            },
        }
    }
    assert efficiency_cell(t) == ("throughput -2.0 % [-3.0, -1.0] ↓ · fuel/km +0.0 % [-1.0, +1.0]")
    assert efficiency_cell({}) == "–"  # scored before the figures were recorded


@pytest.mark.parametrize(
    "eff, message",
    [
        ([], "must be a table"),
        ({"speed_of_light": {}}, "unknown key"),
        ({"mean_speed_mps": {"policy": [1.0], "idm": [1.0, 2.0]}}, "one number per seed"),
        (
            {"mean_speed_mps": {"policy": [1.0, "x"], "idm": [1.0, 2.0]}},
            r"policy\[1\]",
        ),
        ({"mean_speed_mps": {"policy": [1.0, 2.0], "idm": [1.0, 2.0]}}, "vs_idm must be a table"),
    ],
)
def test_a_results_files_efficiency_table_is_checked(eff, message):
    with pytest.raises(FieldError, match=message):
        _check_efficiency(eff, "tracks.circle-v0", 2)


def test_the_scoring_environment_names_each_package_off_its_pin(tmp_path):
    from udssc_bench.scoring.environment import CONSTRAINTS, mismatches, pins, scoring_environment

    assert pins()["libsumo"] == "1.28.0" and pins()["torch"] == "2.13.0"
    here = scoring_environment()
    assert len(here["constraints_sha256"]) == 12 and here["pinned"] == (not here["differences"])
    other = tmp_path / "constraints.txt"
    other.write_text(
        CONSTRAINTS.read_text()
        .replace("libsumo==1.28.0", "libsumo==1.27.0")
        .replace("numpy==", "# numpy==")
        + "no-such-package-udssc==1.0\n"
    )
    diff = mismatches(other)
    assert "libsumo installed 1.28.0, pinned 1.27.0" in diff
    assert "no-such-package-udssc not installed, pinned 1.0" in diff
    assert not any(d.startswith("numpy") for d in diff)  # a commented pin is no pin
