"""The text a stranger controls: a submission's ``submission.toml`` and a results file's entries.

Both arrive from outside (a submission folder, a results file in a pull request). Nothing of
their text may choose a path, take another entry's place or reach a page unchecked, so every
field is checked here before anything else happens:

- ``name`` is a slug (:data:`SLUG`): lowercase letters, digits, ``.``, ``_``, ``-``, starting with
  a letter or digit, at most 64 characters; the names of the baseline rows
  (:func:`reserved_names`) are refused unless the operator scores a baseline on purpose;
- the other text fields are plain text of bounded length: no control characters (a newline or
  tab only in ``description``), no invisible formatting characters (right-to-left marks,
  zero-width joiners: Unicode category Cf), no HTML markup;
- no unknown keys, and every value of its type.

Every refusal is a :class:`FieldError` whose one-line message names the field and the rule.
"""

from __future__ import annotations

import math
import re
import unicodedata
from collections.abc import Iterable, Mapping
from typing import Any

SLUG = re.compile(r"[a-z0-9][a-z0-9._-]{0,63}")
"""an entry name: its results file and its page are named after it"""
TOP_KEYS = ("name", "authors", "contact", "description", "licence", "tracks")
TRACK_KEYS = ("alpha", "policy", "observation", "shield")
TEXT_LIMITS = {"contact": 200, "description": 2000, "licence": 64}
"""most characters of each text field"""
AUTHOR_LIMIT, MAX_AUTHORS = 100, 20
POLICY_PATH_LIMIT = 255
MAX_FOLDER_ENTRIES = 64
"""a submission folder holds submission.toml and a few policy files, not thousands"""
_MARKUP = re.compile(r"<[/!?a-zA-Z]")
_MULTILINE = {"description"}


class FieldError(ValueError):
    """A field of a submission or a results file breaks a rule; the message names both."""


def reserved_names() -> frozenset[str]:
    """Names of the rows the project itself publishes: the built-in drivers (IDM, the degenerate
    policies, the privileged references, the shield's driver) and the site's own page names."""
    from udssc_bench.evaluation.builtin import BUILTINS

    return frozenset(
        {
            *BUILTINS,
            "degenerate",
            "references",
            "index",
            "protocol",
            "readme",
            "results",
            "entries",
        }
    )


def check_name(value: Any, field: str = "name", allow_reserved: bool = False) -> str:
    """``value`` as an entry name (:data:`SLUG`), or :class:`FieldError`."""
    if not isinstance(value, str):
        raise FieldError(f"{field} must be a string, not {type(value).__name__}")
    if not SLUG.fullmatch(value):
        shown = value if len(value) <= 40 else value[:40] + "…"
        raise FieldError(
            f"{field} {shown!r} is not a slug: use 1–64 lowercase letters, digits, '.', '_' or "
            "'-', starting with a letter or digit (e.g. 'my-controller')"
        )
    if not allow_reserved and value in reserved_names():
        raise FieldError(
            f"{field} {value!r} is reserved for the project's own baseline rows: choose "
            "another name"
        )
    return value


def check_text(value: Any, field: str, limit: int, multiline: bool = False) -> str:
    """``value`` as a non-empty plain-text string of at most ``limit`` characters."""
    if not isinstance(value, str):
        raise FieldError(f"{field} must be a string, not {type(value).__name__}")
    if not value.strip():
        raise FieldError(f"{field} is empty")
    if len(value) > limit:
        raise FieldError(f"{field} has {len(value)} characters: at most {limit}")
    for ch in value:
        cat = unicodedata.category(ch)
        if cat == "Cc" and not (multiline and ch in "\n\t"):
            raise FieldError(
                f"{field} holds the control character U+{ord(ch):04X}: plain text "
                "only" + (" (newlines and tabs are fine)" if multiline else "")
            )
        if cat in ("Cf", "Cs", "Co", "Cn"):
            raise FieldError(
                f"{field} holds the invisible or unassigned character U+{ord(ch):04X} (e.g. a "
                "right-to-left mark): plain text only"
            )
    if _MARKUP.search(value):
        raise FieldError(f"{field} holds HTML markup ('<' before a tag): plain text only")
    return value


def check_keys(table: Mapping[str, Any], allowed: Iterable[str], where: str) -> None:
    """No key of ``table`` outside ``allowed``."""
    allowed = tuple(allowed)
    for key in table:
        if key not in allowed:
            raise FieldError(f"{where}: unknown key {key!r}; allowed: {', '.join(allowed)}")


def check_metadata(data: Mapping[str, Any], allow_reserved: bool = False) -> dict[str, Any]:
    """The entry's own fields (name, authors, contact, description, licence), checked."""
    missing = [k for k in TOP_KEYS[:-1] if k not in data]
    if missing:
        raise FieldError(f"lacks {', '.join(missing)}")
    authors = data["authors"]
    if not isinstance(authors, list) or not authors:
        raise FieldError("authors must be a non-empty list of names")
    if len(authors) > MAX_AUTHORS:
        raise FieldError(f"authors lists {len(authors)} names: at most {MAX_AUTHORS}")
    return {
        "name": check_name(data["name"], allow_reserved=allow_reserved),
        "authors": [check_text(a, f"authors[{i}]", AUTHOR_LIMIT) for i, a in enumerate(authors)],
        **{k: check_text(data[k], k, n, k in _MULTILINE) for k, n in TEXT_LIMITS.items()},
    }


def check_number(value: Any, field: str, lo: float = -math.inf, hi: float = math.inf) -> float:
    """A finite real number in [lo, hi] (a TOML/JSON boolean is not a number)."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise FieldError(f"{field} must be a number, not {type(value).__name__}")
    if not (math.isfinite(value) and lo <= value <= hi):
        raise FieldError(f"{field}={value!r} must be a finite number in [{lo:g}, {hi:g}]")
    return float(value)
