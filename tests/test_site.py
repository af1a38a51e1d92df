"""The published leaderboard site, opened in a real browser (headless Chromium): every page loads,
no link or image is broken, and the tables hold the rows the results files say."""

import json
import os
import shutil
import subprocess
from html.parser import HTMLParser
from pathlib import Path

import pytest

from udssc_bench.scoring.protocol import PROTOCOL_ID

SITE = Path(__file__).resolve().parent.parent / "leaderboard"
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
if CHROMIUM is None:
    if os.environ.get("CI"):
        raise RuntimeError("CI needs Chromium for the site test: apt-get install -y chromium")
    pytest.skip(
        "headless Chromium is not installed (apt-get install -y chromium)", allow_module_level=True
    )
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
PAGES = sorted(SITE.glob("*.html")) + sorted((SITE / "entries").glob("*.html"))


def browser(page: Path, *args: str, tmp: Path) -> str:
    """Chromium's DOM of a page after it loaded (its own parser and loader, not ours)."""
    proc = subprocess.run(
        [CHROMIUM, *FLAGS, f"--user-data-dir={tmp}", *args, page.as_uri()],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc.stdout


class Parse(HTMLParser):
    def __init__(self):
        super().__init__()
        self.links, self.images, self.ids, self.tables = [], [], set(), []
        self._rows = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        if tag == "a" and "href" in a:
            self.links.append(a["href"])
        if tag == "img":
            self.images.append(a.get("src", ""))
        if tag == "table":
            self._rows = []
        if tag == "tr" and self._rows is not None:
            self._rows.append([])

    def handle_data(self, data):
        if self._rows is not None and self._rows and data.strip():
            self._rows[-1].append(data.strip())

    def handle_endtag(self, tag):
        if tag == "table" and self._rows is not None:
            self.tables.append(self._rows)
            self._rows = None


def parsed(page, tmp):
    dom = browser(page, "--dump-dom", tmp=tmp)
    p = Parse()
    p.feed(dom)
    return dom, p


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
    from udssc_bench.scoring.site import picture_names, shield_picture

    results = load_results(SITE / "results")
    _, index = parsed(SITE / "index.html", tmp_path)
    composite, *tracks = index.tables[: 1 + len(TRACK_IDS)]
    pixel = {r["submission"]["name"] for r in results if set(r["tracks"]) & set(COMPOSITE_IDS)}
    assert pixel and len(pixel) < len(results)  # the state-only entry is ranked per track only
    assert {row[1] for row in composite[1:]} == pixel
    for tid, rows in zip(TRACK_IDS, tracks, strict=True):
        names = [r["submission"]["name"] for r in ranked(results, tid)]
        assert [row[1] for row in rows[1:]] == names, tid  # ranked, IDM among them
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
