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
