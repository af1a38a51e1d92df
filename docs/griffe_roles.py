"""A griffe extension for the API reference: the docstrings' reST roles (``:mod:`x```,
``:func:`x``` …) become Markdown code spans, ``::`` before a literal block a colon, and a list
item's lines indented by two spaces (reST) by four (Markdown keeps a paragraph or a literal block
inside the item only then)."""

from __future__ import annotations

import re

import griffe

ROLE = re.compile(r":(?:mod|func|class|data|meth|attr|obj|exc):`~?([^`]+)`")


class ReSTRoles(griffe.Extension):
    def on_instance(self, *, obj: griffe.Object, **kwargs) -> None:
        if obj.docstring is not None:
            text = ROLE.sub(r"`\1`", obj.docstring.value)
            text = re.sub(r"(\S)::$", r"\1:", text, flags=re.M)
            obj.docstring.value = _indent_items(text)


def _indent_items(text: str) -> str:
    """Every line of a ``- `` item indented by two spaces or more gets two more."""
    out, in_item = [], False
    for line in text.split("\n"):
        if line.startswith("- "):
            in_item = True
        elif line.strip() and not line.startswith("  "):
            in_item = False
        out.append("  " + line if in_item and line.startswith("  ") else line)
    return "\n".join(out)
