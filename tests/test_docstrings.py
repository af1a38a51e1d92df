"""Docstrings say what the code does; measured figures live in result files and the pages made
from them. A confidence interval written into a docstring goes stale with the next run, so this
test fails on one (pure source analysis: nothing is imported or run)."""

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent / "udssc_bench"
# an interval as the tools print one: signed on both ends ("[+32.7, +41.1]"), or a mean with
# its unsigned interval ("971.7 [962.1, 982.5]")
INTERVAL = re.compile(r"\[[+−-]\d+(\.\d+)?, [+−-]\d+(\.\d+)?\]|\d+\.\d+ \[\d+\.\d+, \d+\.\d+\]")


def docstrings():
    for path in sorted(ROOT.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef):
                doc = ast.get_docstring(node)
                if doc:
                    yield path.relative_to(ROOT.parent), getattr(node, "name", "module"), doc


def test_no_docstring_quotes_a_confidence_interval():
    found = [
        f"{path}:{name}: {m.group(0)}"
        for path, name, doc in docstrings()
        for m in INTERVAL.finditer(doc)
    ]
    assert not found, (
        "measured intervals in docstrings (move them to a result file):\n" + "\n".join(found)
    )


def test_the_pattern_finds_what_the_tools_print():
    assert INTERVAL.search("scores +30.1 [+12.1, +41.7] on seeds 0–29")
    assert INTERVAL.search("IDM 972.5 [962.1, 982.5]")
    assert not INTERVAL.search("bounded to [−5, 3] m/s²; ranks in [−0.5, 0.5]")
