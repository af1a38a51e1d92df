"""The package's import graph (module-level and lazy imports alike): no cycles, and imports run
one way, downwards, as DESIGN.md lays out. Pure source analysis: nothing is imported or run."""

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent / "udssc_bench"


def _graph() -> dict[str, set[str]]:
    mods = {}
    for p in ROOT.rglob("*.py"):
        name = ".".join(p.relative_to(ROOT.parent).with_suffix("").parts).removesuffix(".__init__")
        mods[name] = p

    def owner(name):
        while name and name not in mods:
            name = name.rpartition(".")[0]
        return name

    graph = {m: set() for m in mods}
    for m, p in mods.items():
        for node in ast.walk(ast.parse(p.read_text())):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                names = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
            else:
                continue
            for n in names:
                if n.startswith("udssc_bench") and (o := owner(n)) and o != m:
                    graph[m].add(o)
    return graph


GRAPH = _graph()

# Each group may import only itself and the groups below it (the package root, which holds the
# version and the public API, is imported by provenance only).
LAYERS = [
    ("base", ("config", "rewards", "drivers", "kernels", "system", "interrupts", "raster", "sim",
              "atomic", "observations", "shields", "envs.meter", "envs.actions", "envs.roster",
              "envs.city_traffic", "envs.city_routes", "perturbations", "errors",
              "markdown_block")),
    ("envs", ("envs",)),
    ("registry", ("registry", "wrappers", "gymnasium_env")),
    ("evaluation", ("evaluation", "nets", "references", "provenance", "runs")),
    ("tools", ("es", "ppo", "scoring", "replay", "bench", "ablate", "export", "plots",
               "headroom", "robustness", "bench_train", "warmstart", "scene_report")),
    ("cli", ("cli",)),
]  # fmt: skip


def _layer(module: str) -> int:
    rel = module.removeprefix("udssc_bench").lstrip(".")
    best = None
    for k, (_, prefixes) in enumerate(LAYERS):
        for pre in prefixes:
            matches = rel == pre or rel.startswith(pre + ".")
            if matches and (best is None or len(pre) > best[1]):
                best = (k, len(pre))
    assert best is not None, f"{module} belongs to no layer"
    return best[0]


def test_no_import_cycles():
    def visit(node, path, seen):
        for nxt in GRAPH[node]:
            assert nxt not in path, " → ".join([*path[path.index(nxt) :], nxt])
            if nxt not in seen:
                seen.add(nxt)
                visit(nxt, [*path, nxt], seen)

    for start in GRAPH:
        visit(start, [start], {start})


@pytest.mark.parametrize("module", sorted(m for m in GRAPH if m != "udssc_bench"))
def test_imports_run_downwards(module):
    for dep in GRAPH[module]:
        if dep == "udssc_bench":
            assert module == "udssc_bench.provenance", f"{module} imports the package root"
            continue
        assert _layer(dep) <= _layer(module), f"{module} imports {dep}, a layer above it"


def test_trainer_and_scoring_meet_only_in_evaluation():
    for m, deps in GRAPH.items():
        if m.startswith("udssc_bench.es"):
            assert not any(d.startswith("udssc_bench.scoring") for d in deps), m
        if m.startswith("udssc_bench.scoring"):
            assert not any(d.startswith("udssc_bench.es") for d in deps), m
        if m.startswith(("udssc_bench.observations", "udssc_bench.sim")):
            assert not any(d.startswith("udssc_bench.envs") for d in deps), m


def _private_env_reads(path: Path) -> list[str]:
    """``<something named env>._name`` attribute reads in a module's source."""
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if not (isinstance(node, ast.Attribute) and node.attr.startswith("_")):
            continue
        if node.attr.startswith("__"):
            continue
        base = node.value
        name = base.id if isinstance(base, ast.Name) else getattr(base, "attr", "")
        if name == "env" or name.endswith("_env"):
            out.append(f"{path.name}:{node.lineno} {name}.{node.attr}")
    return out


def test_only_the_view_reads_the_env_inside():
    """Observations, agent views, references and tools read an env through ``env.view``
    (udssc_bench/envs/view.py), never through its private attributes."""
    allowed = {ROOT / "envs" / "view.py", ROOT / "envs" / "base.py"}
    reads = [
        r for p in sorted(ROOT.rglob("*.py")) if p not in allowed for r in _private_env_reads(p)
    ]
    assert not reads, reads
    assert _private_env_reads(ROOT / "envs" / "view.py")  # the check does see such reads
