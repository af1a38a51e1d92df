"""The published leaderboard site, opened in a real browser (headless Chromium): every page loads,
no link or image is broken, and the tables hold the rows the results files say."""

import json
from pathlib import Path

from browser import browser, parsed

from udssc_bench.scoring.protocol import PROTOCOL_ID

SITE = Path(__file__).resolve().parent.parent / "leaderboard"
PAGES = sorted(SITE.glob("*.html")) + sorted((SITE / "entries").glob("*.html"))


def test_every_page_loads_and_nothing_is_broken(tmp_path):
    assert len(PAGES) >= 3 and (SITE / "protocol.html") in PAGES
    ids = {}
    for page in PAGES:
        dom, p = parsed(page, tmp_path)
        assert "<h1>" in dom and PROTOCOL_ID in dom, page
        ids[page.resolve()] = p.ids
        for src in p.images:
            img = (page.parent / src).resolve()
            assert img.is_file() and img.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", (page, src)
        for href in p.links:
            assert not href.startswith(("http:", "https:", "//")), (page, href)  # no externals
            target, _, frag = href.partition("#")
            path = (page.parent / target).resolve() if target else page.resolve()
            assert path.exists(), (page, href)
            if frag:
                if path not in ids:
                    ids[path] = parsed(path, tmp_path)[1].ids
                assert frag in ids[path], (page, href)


def test_tables_hold_the_expected_rows(tmp_path):
    from udssc_bench.scoring.leaderboard import load_results, ranked
    from udssc_bench.scoring.protocol import COMPOSITE_IDS, TRACK_IDS, TRACKS
    from udssc_bench.scoring.safety import unranked
    from udssc_bench.scoring.site import picture_names, shield_picture

    results = load_results(SITE / "results")
    _, index = parsed(SITE / "index.html", tmp_path)
    composite, *tracks = index.tables[: 1 + len(TRACK_IDS)]
    pixel = {r["submission"]["name"] for r in results if set(r["tracks"]) & set(COMPOSITE_IDS)}
    assert pixel and len(pixel) < len(results)  # the state-only entry is ranked per track only
    assert {row[1] for row in composite[1:]} == pixel
    for tid, rows in zip(TRACK_IDS, tracks, strict=True):
        names = [r["submission"]["name"] for r in ranked(results, tid)]
        names += [r["submission"]["name"] for r, _ in unranked(results, tid)]
        assert [row[1] for row in rows[1:]] == names, tid  # ranked (IDM among them), then not
        assert [row[0] for row in rows[1:]] == [
            *map(str, range(1, len(ranked(results, tid)) + 1)),
            *["–"] * len(unranked(results, tid)),
        ]
    robust = index.tables[1 + len(TRACK_IDS)]
    twins = [
        (tid, r) for tid in TRACK_IDS for r in ranked(results, tid) if "twin" in r["tracks"][tid]
    ]
    assert robust[0][:4] == ["track", "entry", "nominal", "twin"]
    assert [(row[0], row[1]) for row in robust[1:]] == [
        (t, r["submission"]["name"]) for t, r in twins
    ]
    degenerate = json.loads((SITE / "references" / "degenerate.json").read_text())
    deg_rows = index.tables[2 + len(TRACK_IDS)]
    assert len(deg_rows) - 1 == sum(len(v) for v in degenerate["tracks"].values())
    for r in results:
        _, entry = parsed(SITE / "entries" / f"{r['submission']['name']}.html", tmp_path)
        seed_tables = [t for t in entry.tables if t and t[0][:2] == ["seed", "return"]]
        # one per track, a row per seed: 10 on the loops, 30 in the city
        expected = [len(TRACKS[tid].seeds) for tid in TRACK_IDS if tid in r["tracks"]]
        assert [len(t) - 1 for t in seed_tables] == expected
        # both pictures of every scored track are committed (the build leaves out missing ones)
        ok = [t for t in TRACK_IDS if r["tracks"].get(t, {}).get("status") == "ok"]
        name = r["submission"]["name"]
        wanted = [Path(f).name for t in ok for f in picture_names(name, t)]
        # and the twin episode with and without a shield, where one was drawn
        wanted += [Path(f).name for t in ok if (SITE / (f := shield_picture(name, t))).exists()]
        assert sorted(entry.images) == sorted(wanted), name
    es_seed = (SITE / "entries" / "es-seed.html").read_text()
    assert "es-seed-circle-v0-twin-shield.png" in es_seed  # the collision the shield prevents


def test_a_screenshot_of_the_index(tmp_path):
    shot = tmp_path / "index.png"
    browser(SITE / "index.html", f"--screenshot={shot}", "--window-size=1280,900", tmp=tmp_path)
    data = shot.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 50_000  # a rendered page, not blank
