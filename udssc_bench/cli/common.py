"""What every command shares: user errors, config flags generated from the env dataclasses (so
``--help`` documents every knob with its unit and the default each scene uses), policy specs, and
the check for optional extras. Light imports only: heavy ones live inside the commands."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from dataclasses import MISSING, fields
from typing import Any

from udssc_bench.config import EnvConfig
from udssc_bench.registry import ENVS, config_class, resolve


class HelpFormatter(argparse.HelpFormatter):
    """argparse's formatter, but a help line never breaks inside a hyphenated word: env ids
    ("udssc-roundabout-v0") stay whole, to be read and copied."""

    def _split_lines(self, text: str, width: int) -> list[str]:
        import textwrap

        return textwrap.wrap(" ".join(text.split()), width, break_on_hyphens=False)


class Parser(argparse.ArgumentParser):
    """The CLI's parser: :class:`HelpFormatter` unless told otherwise (subcommands inherit it:
    argparse makes a parser's subparsers of its own class)."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        kwargs.setdefault("formatter_class", HelpFormatter)
        super().__init__(*args, **kwargs)


ENV_HELP = f"env id or short name: {', '.join(ENVS)}"
SHOWN_ENV_FLAGS = ("alpha", "n_agents", "observation", "shield")
"""the env fields every command's ``--help`` lists; the rest are behind ``--help-env``"""


class CliError(Exception):
    """A user error on the command line: printed without a traceback, exit status 2."""


def require(module: str, extra: str, what: str) -> None:
    """Raise a :class:`CliError` naming the extra to install when ``module`` is missing."""
    import importlib.util

    if importlib.util.find_spec(module) is None:
        raise CliError(
            f"{what} needs the '{extra}' extra ({module} is not installed): "
            f"pip install 'udssc-bench[{extra}]'"
        )


# Config flags -----------------------------------------------------------------------------------
def _config_fields() -> dict[str, Any]:
    """Every config field of every registered env, by name (first definition wins for help)."""
    out: dict[str, Any] = {}
    for env_cls in ENVS.values():
        for f in fields(env_cls.config_class):
            out.setdefault(f.name, f)
    return out


def add_flags(
    group, flag_fields: dict[str, Any], defaults: dict[str, str] | None = None, prefix: str = ""
) -> None:
    """One ``--<prefix><field>`` flag per dataclass field (``help`` from its metadata; dest
    ``<prefix_>field``); unset flags are None. ``defaults`` holds the text shown as each flag's
    default (else the field's default)."""
    for name, f in flag_fields.items():
        flag = "--" + (prefix + name).replace("_", "-")
        default = f.default if f.default is not MISSING else None
        shown = (defaults or {}).get(name, str(default))
        help_text = f.metadata.get("help", "") + f" (default: {shown})"
        if isinstance(default, bool):
            group.add_argument(
                flag,
                dest=prefix + name,
                action=argparse.BooleanOptionalAction,
                default=None,
                help=help_text,
            )
        else:
            kind = type(default) if default is not None else float
            group.add_argument(
                flag,
                dest=prefix + name,
                type=kind,
                default=None,
                help=help_text,
                metavar=kind.__name__.upper(),
            )


def scene_defaults(name: str, overrides: dict[str, Any] | None = None) -> str:
    """What a config flag defaults to on each registered scene, as ``--help`` shows it: one
    value, or ``env ids: value`` per group of scenes ("derived" for a field that follows from
    others; "–" where the scene has no such field)."""
    if overrides and name in overrides:
        return str(overrides[name])
    per: dict[str, list[str]] = {}
    for env_id, cls in ENVS.items():
        f = {x.name: x for x in fields(cls.config_class)}.get(name)
        value = "–" if f is None else "derived" if f.metadata.get("derived") else str(f.default)
        per.setdefault(value, []).append(env_id)
    if len(per) == 1:
        return next(iter(per))
    return "; ".join(f"{', '.join(ids)}: {v}" for v, ids in per.items())


class HiddenGroup:
    """Flags that parse as usual but stay out of ``--help``: ``--help-<name>`` prints them,
    with their help texts and defaults (so that a command's ``--help`` fits on one screen), in
    sections (:meth:`section`)."""

    def __init__(self, parser: argparse.ArgumentParser, name: str, title: str, note: str):
        self.parser = parser
        self.sections: list[tuple[str, str, list[tuple[tuple, dict]]]] = []
        self.section(title, note)
        parser.add_argument(
            f"--help-{name}",
            action=_PrintHidden,
            group=self,
            help=f"show the {title} flags and exit",
        )

    def section(self, title: str, note: str) -> None:
        """Start a new section: the flags added from now on are listed under ``title``."""
        self.sections.append((title, note, []))

    def add_argument(self, *args: Any, **kwargs: Any) -> argparse.Action:
        self.sections[-1][2].append((args, dict(kwargs)))
        return self.parser.add_argument(*args, **{**kwargs, "help": argparse.SUPPRESS})

    def format_help(self) -> str:
        p = Parser(prog=self.parser.prog, usage=argparse.SUPPRESS, add_help=False)
        for title, note, specs in self.sections:
            if specs:
                group = p.add_argument_group(title, note)
                for args, kwargs in specs:
                    group.add_argument(*args, **kwargs)
        return p.format_help()


class _PrintHidden(argparse.Action):
    def __init__(self, option_strings, dest, group: HiddenGroup, help: str | None = None):
        super().__init__(option_strings, dest, nargs=0, default=argparse.SUPPRESS, help=help)
        self.group = group

    def __call__(self, parser, namespace, values, option_string=None):
        print(self.group.format_help(), end="")
        parser.exit()


class _Deprecated(argparse.Action):
    """An old spelling of a flag: it still works, with a warning that names the new one."""

    def __init__(self, option_strings, dest, new: str, **kwargs):
        self.new = new
        super().__init__(option_strings, dest, help=argparse.SUPPRESS, **kwargs)

    def __call__(self, parser, namespace, values, option_string=None):
        new = "--no-" + self.new[2:] if option_string.startswith("--no-") else self.new
        print(
            f"warning: {option_string} is deprecated and goes in the next release: use {new}",
            file=sys.stderr,
        )
        if option_string.startswith("--no-"):
            values = False
        elif self.nargs == 0:
            values = True
        setattr(namespace, self.dest, values)


def add_fs_u_flag(parser: argparse.ArgumentParser) -> None:
    """``--fs-u-mps``: FollowerStopper's command speed, read by :func:`resolve_policy`."""
    parser.add_argument(
        "--fs-u-mps",
        type=float,
        default=None,
        metavar="U",
        help="FollowerStopper's command speed U [m/s] (default: 4.5, the value that "
        "worked best in the field test on a ring)",
    )


def add_deprecated(parser: argparse.ArgumentParser, old: str, new: str, dest: str, kind) -> None:
    """Keep ``old`` (``--x``, or ``--x``/``--no-x`` for a bool) working as ``new``."""
    if kind is bool:
        parser.add_argument(
            old, "--no-" + old[2:], dest=dest, action=_Deprecated, nargs=0, new=new, default=None
        )
    else:
        parser.add_argument(old, dest=dest, action=_Deprecated, new=new, type=kind, default=None)


def add_config_flags(
    parser: argparse.ArgumentParser, skip: Sequence[str] = (), overrides: dict | None = None
) -> None:
    """The env config flags; unset flags keep the scene's default (``overrides``: the command's
    own defaults, e.g. α = 0.7 for training). ``--help`` lists :data:`SHOWN_ENV_FLAGS`;
    ``--help-env`` lists every field, grouped by the scenes that have it."""
    chosen = {k: f for k, f in _config_fields().items() if k not in skip}
    shown = {k: f for k, f in chosen.items() if k in SHOWN_ENV_FLAGS}
    group = parser.add_argument_group(
        "env config", "the most used scene settings; --help-env lists all of them"
    )
    add_flags(group, shown, {k: scene_defaults(k, overrides) for k in shown})
    hidden = HiddenGroup(parser, "env", "env config", "")
    for scenes, names in _fields_by_scenes(chosen).items():
        rest = {k: chosen[k] for k in names if k not in shown}
        which = "every scene" if len(scenes) == len(ENVS) else ", ".join(scenes) + " only"
        hidden.section(
            f"env config: {which}", "unset flags keep each scene's default (shown per scene)"
        )
        add_flags(hidden, rest, {k: scene_defaults(k, overrides) for k in rest})


def _fields_by_scenes(chosen: dict[str, Any]) -> dict[tuple[str, ...], list[str]]:
    """The fields grouped by the env ids whose config has them (every scene first)."""
    per: dict[tuple[str, ...], list[str]] = {}
    for name in chosen:
        scenes = tuple(
            e for e, cls in ENVS.items() if name in {f.name for f in fields(cls.config_class)}
        )
        per.setdefault(scenes, []).append(name)
    return dict(sorted(per.items(), key=lambda kv: -len(kv[0])))


def config_from_args(env_id: str, args: argparse.Namespace) -> EnvConfig:
    """The env config that the parsed flags describe (validated; unknown keys for the scene
    raise)."""
    cls = config_class(env_id)
    own = {f.name for f in fields(cls)}
    given = {k: v for k, v in vars(args).items() if k in _config_fields() and v is not None}
    perturb = getattr(args, "perturb", None)
    if perturb:  # a preset's levels; flags given one by one win over it
        from udssc_bench.perturbations.presets import parse

        given = {**parse(perturb, resolve(env_id), cls), **given}
    foreign = sorted(set(given) - own)
    if foreign:
        flags = ", ".join("--" + k.replace("_", "-") for k in foreign)
        raise CliError(f"{flags} do(es) not apply to {resolve(env_id)}")
    return cls.from_kwargs(**given)


def _from_file(args: argparse.Namespace, origin: dict, spec: str) -> None:
    """α and the observation type from a policy file's record where no flag gives them; a flag
    that contradicts the file wins, with a warning."""
    if args.alpha is None:
        if "alpha" not in origin:
            raise CliError(f"{spec}: give --alpha (the file records no training α)")
        args.alpha = float(origin["alpha"])
    elif "alpha" in origin and float(origin["alpha"]) != args.alpha:
        print(
            f"udssc-bench: warning: {spec} was trained at α = {origin['alpha']}; --alpha "
            f"{args.alpha} runs it at another blend",
            file=sys.stderr,
        )
    if getattr(args, "observation", None) is None and "observation" in origin:
        args.observation = origin["observation"]


def resolve_policy(spec: str, env_id: str, args: argparse.Namespace):
    """``idm``, a degenerate policy (``park``, ``crawl``, ``floor``, ``random``, ``zero``),
    ``followerstopper``, ``pi`` or a policy file (.safetensors of the built-in CNN, or .onnx) →
    (factory env → policy, label).

    Sets ``args.alpha`` (and for the references ``args.action_interval_s``) when not given and
    checks a file's raster shape against the env's.
    """
    from udssc_bench.evaluation.builtin import BUILTINS, builtin_policy

    if spec in BUILTINS:
        b = BUILTINS[spec]
        if spec == "idm" and args.alpha not in (None, 0.0):
            raise CliError("--policy idm is plain IDM (α = 0); drop --alpha or give a policy file")
        if args.alpha not in (None, b.alpha):
            raise CliError(
                f"--policy {spec} commands the acceleration itself: use α = 1"
                if b.alpha == 1.0
                else f"--policy {spec} is defined at α = {b.alpha}: drop --alpha"
            )
        if b.action_interval_s is not None:
            if args.action_interval_s not in (None, b.action_interval_s):
                raise CliError(
                    f"--policy {spec} decides every {b.action_interval_s:g} s: "
                    "drop --action-interval-s"
                )
            args.action_interval_s = b.action_interval_s
        args.alpha = b.alpha
        u = getattr(args, "fs_u_mps", None) or 4.5
        if spec == "idm":
            label = "idm"
        elif b.action_interval_s is not None:
            label = f"{spec} (privileged state" + (
                f", U = {u:g} m/s)" if spec == "followerstopper" else ")"
            )
        else:
            label = f"{spec} ({b.what})"
        return (lambda env: builtin_policy(spec, env, u)), label
    from pathlib import Path

    from udssc_bench.evaluation.policy_files import PolicyFileError, check_origin

    if Path(spec).suffix.lower() == ".onnx":  # any architecture: shapes checked when run
        require("onnxruntime", "leaderboard", "an .onnx policy")
    else:
        require("torch", "train", "a .safetensors policy (the built-in network)")
    try:
        from udssc_bench.evaluation.policies import open_policy_file

        act, origin, _ = open_policy_file(spec)  # your own file: in this process
        _from_file(args, origin, spec)
        cfg = config_from_args(env_id, args)
        from udssc_bench.observations import make_observation

        shape = make_observation(cfg).shape
        warning = check_origin(origin, resolve(env_id), shape, cfg.observation)
    except PolicyFileError as exc:
        raise CliError(f"{spec}: {exc}") from exc
    if warning:
        print(f"udssc-bench: warning: {warning}", file=sys.stderr)
    return (lambda env: act), str(spec)
