"""The scoring protocol cut to each track's first seeds, for the tests of scoring's mechanics
(determinism, disqualification, twins, where results are written).

Those tests check what scoring does with a track's seeds, not how many there are; playing all
of them cost CI about five CPU-minutes. What the protocol's seeds are is checked on the real
definitions (tests/test_protocol.py), and the committed results are scored on all of them.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from dataclasses import replace

import pytest

SHORT_SEEDS = 3
"""seeds per track in the tests that use :func:`short_protocol`"""
SHORT_SAFETY_SEEDS = 2
"""fresh safety seeds (protocol-v5's rule) in those tests"""


@contextlib.contextmanager
def short_protocol(n_seeds: int = SHORT_SEEDS) -> Iterator[None]:
    """Within: every protocol track plays only its first ``n_seeds`` seeds (the scorer, its
    IDM cache and the results checks all read the same ``TRACKS``)."""
    from udssc_bench.scoring import protocol

    with pytest.MonkeyPatch.context() as mp:
        for tid, t in list(protocol.TRACKS.items()):
            mp.setitem(protocol.TRACKS, tid, replace(t, seeds=t.seeds[:n_seeds]))
        mp.setattr(protocol, "SAFETY_SEEDS", protocol.SAFETY_SEEDS[:SHORT_SAFETY_SEEDS])
        yield
