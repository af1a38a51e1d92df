"""What a result file records about the machine (pure logic: no SUMO)."""

import udssc_bench.provenance as prov


def test_numpy_simd_names_the_widest_level_numpy_dispatches_to(monkeypatch):
    table = {"SSE42": True, "AVX2": True, "AVX512_SKX": False}
    monkeypatch.setattr(prov, "numpy_cpu_features", lambda: table)
    assert prov.numpy_simd() == "AVX2"
    table["AVX512_SKX"] = True
    assert prov.numpy_simd() == "AVX512_SKX"
    monkeypatch.setattr(prov, "numpy_cpu_features", lambda: {"AVX2": False})
    assert prov.numpy_simd() == "baseline"


def test_provenance_records_this_machines_simd_level():
    level = prov.numpy_simd()
    assert prov.provenance()["numpy_simd"] == level
    assert level == "baseline" or prov.numpy_cpu_features()[level]


def test_carried_tracks_keep_where_they_were_scored_simd_level_included():
    from udssc_bench.scoring.score import _carried_provenance

    old = {"protocol": "protocol-v3", "git_commit": "abc", "sumo_version": "1.28.0"}
    old |= {"udssc_bench_version": "0.1.0", "numpy_simd": "AVX2"}
    carried = _carried_provenance(old, ["circle-v0"])
    assert carried == {**old, "tracks": ["circle-v0"]}
    del old["numpy_simd"]  # a file scored before the field existed
    assert _carried_provenance(old, ["circle-v0"])["numpy_simd"] is None
