"""MkDocs hooks that build the generated half of the documentation site from the repository.

Generated at build time, never written by hand:

- ``envs/<id>.md``: every registered env's card (its module docstring) and config fields;
- ``reference/<module>.md``: the API reference (mkdocstrings reads the docstrings);
- ``results/<folder>/...``: every folder of ``baselines/`` with its README and tables, its
  pictures, and a row per run folder (config, final evaluation, verdict), read from the files;
- ``results/leaderboard.md``: the leaderboard's page (``leaderboard/README.md``, which
  ``udssc-bench leaderboard build`` writes from ``leaderboard/results/``), and the leaderboard's
  HTML site copied under ``leaderboard/``.

Links on every page are written as paths in the repository (so they work on GitHub too) and
rewritten here to the page that shows that path on the site; a path the site does not hold
becomes inline code.
"""

from __future__ import annotations

import json
import logging
import posixpath
import re
from dataclasses import fields
from pathlib import Path

from mkdocs.structure.files import File, Files

LOG = logging.getLogger("mkdocs.hooks.udssc")  # a warning here fails the strict build
ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"
STATIC = {".png", ".sh", ".py", ".toml", ".json", ".jsonl", ".csv", ".txt", ".log", ".html"}
MAX_STATIC_BYTES = 300_000  # larger result files stay in the repository
API = [
    ("udssc_bench", "the package: make, parallel_env and the registered ids"),
    ("udssc_bench.registry", "env ids and constructors"),
    ("udssc_bench.config", "the base env config: every field with its unit"),
    ("udssc_bench.drivers", "IDM and the human drivers"),
    ("udssc_bench.shields", "the safety layer"),
    ("udssc_bench.rewards", "the seed's reward and the flow objective"),
    ("udssc_bench.raster", "the ego-centric raster"),
    ("udssc_bench.observations", "observation types"),
    ("udssc_bench.perturbations", "faults and perturbations"),
    ("udssc_bench.perturbations.presets", "the perturbation presets and twins"),
    ("udssc_bench.wrappers", "wrappers (padding agents for vector envs)"),
    ("udssc_bench.gymnasium_env", "the single-agent Gymnasium face"),
    ("udssc_bench.references", "privileged reference controllers"),
    ("udssc_bench.evaluation.stats", "confidence intervals and paired statistics"),
    ("udssc_bench.evaluation.verdict", "the verdict at the end of training"),
    ("udssc_bench.es", "evolution strategies"),
    ("udssc_bench.es.lagrange", "the Lagrange multiplier of constrained ES"),
    ("udssc_bench.ppo", "shared-parameter PPO"),
    ("udssc_bench.scoring.protocol", "the scoring protocol: tracks, seeds, rules"),
    ("udssc_bench.scoring.submission", "submission folders and their checks"),
    ("udssc_bench.scoring.score", "scoring a submission"),
    ("udssc_bench.export", "exporting a policy to ONNX"),
    ("udssc_bench.replay", "Rerun recordings"),
]
LINK = re.compile(r"(!?)\[((?:[^\[\]]|\[[^\]]*\])*)\]\(([^()\s]+)(\s+\"[^\"]*\")?\)")
FENCE = re.compile(r"^(```|~~~)", re.M)

# page src_uri -> the repository folder its relative links start from
_ORIGIN: dict[str, str] = {}
# repository path -> site path, for every file the site holds
_SITE_PATH: dict[str, str] = {}


# Generated pages ------------------------------------------------------------------------------
def _rst_to_md(text: str) -> str:
    """The docstrings' reST roles as Markdown code spans (``x`` is already one)."""
    return re.sub(r":(?:mod|func|class|data|meth|attr):`~?([^`]+)`", r"`\1`", text)


def _env_page(env_id: str) -> str:
    import inspect

    from udssc_bench.registry import ALIASES, ENVS

    cls = ENVS[env_id]
    module = inspect.getmodule(cls)
    card = _rst_to_md(inspect.cleandoc(module.__doc__ or ""))
    short = [k for k, v in ALIASES.items() if v == env_id]
    title, _, body = card.partition("\n")
    scene = env_id.split("-v")[0]
    lines = [f"# `{env_id}`", "", title, ""]
    thumb = ROOT / "baselines" / "pictures" / f"scene-{scene}.png"
    if thumb.exists():
        lines += [f"![{env_id} from above](../../baselines/pictures/scene-{scene}.png)", ""]
        lines += [
            "The scene from above after 30 s of IDM from seed 0: humans white, the augmented "
            "vehicles red (`udssc-bench plot scene`).",
            "",
        ]
    if short:
        lines += [f"Short name on the command line: `{short[0]}`.", ""]
    lines += [body.strip(), "", "## Config fields", ""]
    lines += [
        f'`udssc_bench.make("{env_id}", **fields)`; each field is also a command-line flag '
        "(`--field-name`). Defaults are this scene's.",
        "",
        "| field | default | meaning |",
        "|---|---|---|",
    ]
    defaults = cls.config_class()
    for f in fields(cls.config_class):
        help_ = _rst_to_md(f.metadata.get("help", "")).replace("|", "\\|")
        value = getattr(defaults, f.name)
        lines.append(f"| `{f.name}` | `{value!r}` | {help_} |")
    lines.append("")
    return "\n".join(lines)


def _envs_index() -> str:
    from udssc_bench.registry import ENVS

    lines = ["# Environments", "", "Every registered env id, with its card:", ""]
    lines += ["| env id | scene |", "|---|---|"]
    import inspect

    for env_id, cls in ENVS.items():
        doc = inspect.getmodule(cls).__doc__ or ""
        first = _rst_to_md(doc.strip().splitlines()[0]).replace("|", "\\|")
        lines.append(f"| [`{env_id}`]({env_id}.md) | {first} |")
    return "\n".join(lines) + "\n"


def _api_page(module: str, what: str) -> str:
    return f"# `{module}`\n\n{what.capitalize()}.\n\n::: {module}\n"


def _api_index() -> str:
    lines = ["# API reference", "", "Generated from the docstrings.", ""]
    lines += ["| module | |", "|---|---|"]
    lines += [f"| [`{m}`]({m}.md) | {w} |" for m, w in API]
    return "\n".join(lines) + "\n"


def _run_rows(folder: Path) -> list[str]:
    """A row per run folder under ``folder`` (a folder with config.json and metrics.jsonl)."""
    rows = []
    for cfg_path in sorted(folder.rglob("config.json")):
        run = cfg_path.parent
        if not (run / "metrics.jsonl").exists():
            continue
        try:
            cfg = json.loads(cfg_path.read_text())
        except ValueError:
            continue
        train = cfg.get("train_config", {})
        env_cfg = cfg.get("env_config", {})
        lines = (run / "metrics.jsonl").read_text().splitlines()
        iters = sum(1 for line in lines if line.startswith('{"iteration"'))
        final = _final_eval(run)
        verdict = _verdict_cell(run)
        rel = run.relative_to(ROOT).as_posix()
        curve = run / "learning_curve.png"
        name = f"[`{run.relative_to(folder).as_posix()}`](../../{rel}/learning_curve.png)"
        if not curve.exists():
            name = f"`{run.relative_to(folder).as_posix()}`"
        alpha = env_cfg.get("alpha", train.get("env_config", {}).get("alpha", ""))
        rows.append(
            f"| {name} | `{train.get('env', env_cfg.get('env', ''))}` | {alpha} | {iters} | "
            f"{final} | {verdict} |"
        )
    return rows


def _load(path: Path) -> dict | None:
    try:
        return json.loads(path.read_text()) if path.exists() else None
    except ValueError:
        return None


def _final_eval(run: Path) -> str:
    """The trainer's final evaluation (``train-result.json``): policy and IDM means."""
    ev = (_load(run / "train-result.json") or {}).get("evaluation") or {}
    mean, ci, idm = ev.get("policy_mean"), ev.get("policy_ci95"), ev.get("idm_mean")
    if mean is None:
        return ""
    cell = f"{mean:.1f}" + (f" [{ci[0]:.1f}, {ci[1]:.1f}]" if ci else "")
    seeds = ev.get("seeds") or []
    return cell + (f", IDM {idm:.1f}" if idm is not None else "") + f" ({len(seeds)} seeds)"


def _verdict_cell(run: Path) -> str:
    """The verdict (``verdict.json``): the paired gain over IDM, nominal and twin."""
    v = _load(run / "verdict.json")
    if not v:
        return ""
    cells = []
    for level in ("nominal", "twin"):
        gain = (v.get(level) or {}).get("gain") or {}
        if gain.get("mean") is None or not gain.get("ci95"):
            continue
        lo, hi = gain["ci95"]
        holds = " ✓" if v[level].get("holds") else ""
        cells.append(f"{level} {gain['mean']:+.1f} [{lo:+.1f}, {hi:+.1f}]{holds}")
    return "; ".join(cells)


def _results_page(folder: Path) -> str:
    """One baselines folder: its README, then its tables, pictures and run folders."""
    rel = folder.relative_to(ROOT).as_posix()
    readme = folder / "README.md"
    if readme.exists():
        text = readme.read_text()
        if not text.lstrip().startswith("#"):
            text = f"# {folder.name}\n\n{text}"
    else:
        text = f"# {folder.name}\n\nThe result files of `{rel}/`.\n"
    parts = [text.rstrip(), ""]
    notes = [p for p in sorted(folder.rglob("README.md")) if p.parent != folder]
    if notes:
        parts += ["## Notes", ""]
        parts += [
            f"- [`{p.parent.relative_to(folder).as_posix()}/`](../../{_rel(p)})" for p in notes
        ]
        parts.append("")
    tables = [p for p in sorted(folder.rglob("*.md")) if p.name != "README.md"]
    if tables:
        parts += ["## Tables", ""]
        parts += [f"- [`{p.relative_to(folder).as_posix()}`](../../{_rel(p)})" for p in tables]
        parts.append("")
    pictures = [p for p in sorted(folder.rglob("*.png")) if p.name != "learning_curve.png"]
    shown = {m for m in re.findall(r"\(([^()\s]+\.png)\)", text)}
    pictures = [p for p in pictures if p.relative_to(folder).as_posix() not in shown]
    if pictures:
        parts += ["## Pictures", ""]
        for p in pictures:
            parts += [
                f"`{p.relative_to(folder).as_posix()}`",
                "",
                f"![{p.stem}](../../{_rel(p)})",
                "",
            ]
    runs = _run_rows(folder)
    if runs:
        parts += [
            "## Run folders",
            "",
            "Read from each run's `config.json`, `metrics.jsonl`, `eval.json` and `verdict.json`; "
            "the name links to its learning curve.",
            "",
            "| run | env | α | iterations | final evaluation [95 % CI] | verdict: gain over IDM "
            "[95 % CI] |",
            "|---|---|---|---|---|---|",
            *runs,
            "",
        ]
    return "\n".join(parts)


def _results_index(folders: list[Path]) -> str:
    """The results' front page: the folders, then ``baselines/README.md`` (what made each file)."""
    lines = [
        "# Results",
        "",
        "Every page here is generated from the committed result files: the leaderboard from "
        "`leaderboard/results/`, the rest from the folders of `baselines/`.",
        "",
        "- [Leaderboard](../leaderboard/README.md) (and the "
        "[leaderboard site](../leaderboard/index.html))",
    ]  # links from baselines/, where the README below is
    for f in folders:
        lines.append(f"- [`baselines/{f.name}`]({f.name})")
    readme = (ROOT / "baselines" / "README.md").read_text()
    body = readme.partition("\n")[2]  # its own title gives way to this page's
    return "\n".join(lines) + "\n\n## What made each file\n" + body


def _rel(path: Path) -> str:
    return path.relative_to(ROOT).as_posix()


# MkDocs events --------------------------------------------------------------------------------
def _folders() -> list[Path]:
    return sorted(p for p in (ROOT / "baselines").iterdir() if p.is_dir())


def on_config(config):
    from udssc_bench.registry import ENVS

    nav = config["nav"]
    nav.append(
        {"Environments": ["envs/index.md", *[{e: f"envs/{e}.md"} for e in ENVS]]},
    )
    results = ["results/index.md", {"Leaderboard": "results/leaderboard.md"}]
    results += [{f.name: f"results/{f.name}/index.md"} for f in _folders()]
    nav.append({"Results": results})
    nav.append({"API reference": ["reference/index.md", *[f"reference/{m}.md" for m, _ in API]]})
    return config


def _add_page(files: Files, config, uri: str, content: str, origin: str) -> None:
    files.append(File.generated(config, uri, content=content))
    _ORIGIN[uri] = origin


def _add_static(files: Files, config, path: Path, uri: str) -> None:
    files.append(File.generated(config, uri, abs_src_path=str(path)))
    _SITE_PATH[_rel(path)] = uri


def on_files(files: Files, config) -> Files:
    from udssc_bench.registry import ENVS

    _ORIGIN.clear()
    _SITE_PATH.clear()
    for f in files:
        if f.src_uri.endswith(".md"):
            _ORIGIN[f.src_uri] = posixpath.dirname("docs/" + f.src_uri)
    _add_page(files, config, "envs/index.md", _envs_index(), "docs/envs")
    for env_id in ENVS:
        _add_page(files, config, f"envs/{env_id}.md", _env_page(env_id), "docs/envs")
    _add_page(files, config, "reference/index.md", _api_index(), "docs/reference")
    for module, what in API:
        _add_page(
            files, config, f"reference/{module}.md", _api_page(module, what), "docs/reference"
        )
    # Every file the results pages may link or show, at its path under results/.
    for path in sorted((ROOT / "baselines").rglob("*")):
        if not path.is_file():
            continue
        rel = path.relative_to(ROOT / "baselines").as_posix()
        if path.suffix == ".md":
            if path.name == "README.md" and path.parent.parent == ROOT / "baselines":
                continue  # the folder's index page holds it
            if path == ROOT / "baselines" / "README.md":
                continue  # the results' index holds it
            uri = f"results/{rel}"
            _add_page(files, config, uri, path.read_text(), _rel(path.parent))
            _SITE_PATH[_rel(path)] = uri
        elif path.suffix == ".png" or (
            path.suffix in STATIC and path.stat().st_size <= MAX_STATIC_BYTES
        ):
            _add_static(files, config, path, f"results/{rel}")
    folders = _folders()
    for folder in folders:
        uri = f"results/{folder.name}/index.md"
        _add_page(files, config, uri, _results_page(folder), _rel(folder))
        _SITE_PATH[_rel(folder) + "/README.md"] = uri
        _SITE_PATH[_rel(folder)] = uri
    _add_page(files, config, "results/index.md", _results_index(folders), "baselines")
    _add_page(
        files,
        config,
        "results/leaderboard.md",
        (ROOT / "leaderboard/README.md").read_text(),
        "leaderboard",
    )
    _SITE_PATH["leaderboard/README.md"] = "results/leaderboard.md"
    for path in sorted((ROOT / "leaderboard").rglob("*")):
        rel = _rel(path)
        if path.is_file() and path.suffix in STATIC and not rel.startswith("leaderboard/results"):
            _add_static(files, config, path, rel)
    for path in sorted((ROOT / "networks").rglob("*.png")):
        _add_static(files, config, path, _rel(path))
    for module, _ in API:
        _SITE_PATH[module.replace(".", "/") + ".py"] = f"reference/{module}.md"
        _SITE_PATH[module.replace(".", "/") + "/__init__.py"] = f"reference/{module}.md"
        _SITE_PATH[module.replace(".", "/")] = f"reference/{module}.md"
    for env_id, cls in ENVS.items():
        path = cls.__module__.replace(".", "/") + ".py"
        _SITE_PATH.setdefault(path, f"envs/{env_id}.md")
    for f in files:
        if f.src_uri.endswith(".md"):
            _SITE_PATH.setdefault("docs/" + f.src_uri, f.src_uri)
    _SITE_PATH["README.md"] = "index.md"
    return files


def _rewrite(target: str, origin: str, page_uri: str) -> str | None:
    """The link ``target`` (relative to the repository folder ``origin``) as a link from the site
    page ``page_uri``; None when the site does not hold it."""
    path, _, frag = target.partition("#")
    if not path:
        return target
    repo = posixpath.normpath(posixpath.join(origin, path))
    site = _SITE_PATH.get(repo) or _SITE_PATH.get(repo.rstrip("/"))
    if site is None:
        return None
    out = posixpath.relpath(site, posixpath.dirname(page_uri) or ".")
    return out + (f"#{frag}" if frag else "")


def _rewrite_links(markdown: str, origin: str, page_uri: str) -> str:
    def one(m: re.Match) -> str:
        bang, text, target, title = m.group(1), m.group(2), m.group(3), m.group(4) or ""
        if re.match(r"^[a-z]+:", target):
            return m.group(0)
        new = _rewrite(target, origin, page_uri)
        if new is not None:
            return f"{bang}[{text}]({new}{title})"
        repo = posixpath.normpath(posixpath.join(origin, target.partition("#")[0]))
        if not (ROOT / repo).exists():
            LOG.warning(
                "%s: the link %r names %s, which is not in the repository", page_uri, target, repo
            )
        elif bang:
            LOG.warning("%s: the picture %s is not copied into the site", page_uri, repo)
        return f"{text} (`{repo}`)"

    pieces = FENCE.split(markdown)
    out, in_code, k = [], False, 0
    while k < len(pieces):
        piece = pieces[k]
        if piece in ("```", "~~~"):
            in_code = not in_code
            out.append(piece)
        else:
            out.append(piece if in_code else LINK.sub(one, piece))
        k += 1
    return "".join(out)


def on_page_markdown(markdown: str, page, config, files) -> str:
    uri = page.file.src_uri
    origin = _ORIGIN.get(uri, posixpath.dirname("docs/" + uri))
    return _rewrite_links(markdown, origin, uri)
