"""Headless Chromium for the site tests: a page's DOM as the browser built it, and its links,
pictures, ids and tables. Without Chromium the importing module is skipped (and CI fails)."""

import os
import shutil
import subprocess
from html.parser import HTMLParser
from pathlib import Path

import pytest

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
if CHROMIUM is None:
    if os.environ.get("CI"):
        raise RuntimeError("CI needs Chromium for the site tests: apt-get install -y chromium")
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
    """Links, pictures, ids and tables (rows of cell texts) of an HTML document."""

    def __init__(self):
        super().__init__()
        self.links, self.images, self.ids, self.tables, self.h1 = [], [], set(), [], []
        self._rows = None
        self._in_h1 = False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        if tag == "a" and "href" in a:
            self.links.append(a["href"])
        if tag == "img":
            self.images.append(a.get("src", ""))
        if tag == "h1":
            self._in_h1 = True
            self.h1.append("")
        if tag == "table":
            self._rows = []
        if tag == "tr" and self._rows is not None:
            self._rows.append([])

    def handle_data(self, data):
        if self._in_h1:
            self.h1[-1] += data
        if self._rows is not None and self._rows and data.strip():
            self._rows[-1].append(data.strip())

    def handle_endtag(self, tag):
        if tag == "h1":
            self._in_h1 = False
        if tag == "table" and self._rows is not None:
            self.tables.append(self._rows)
            self._rows = None


def parsed(page: Path, tmp: Path) -> tuple[str, Parse]:
    """The DOM of ``page`` as Chromium built it, and its parse."""
    dom = browser(page, "--dump-dom", tmp=tmp)
    p = Parse()
    p.feed(dom)
    return dom, p
