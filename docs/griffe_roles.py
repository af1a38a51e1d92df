"""A griffe extension for the API reference: the docstrings' reST roles (``:mod:`x```,
``:func:`x``` …) become Markdown code spans, and ``::`` before a literal block a colon."""

from __future__ import annotations

import re

import griffe

ROLE = re.compile(r":(?:mod|func|class|data|meth|attr|obj|exc):`~?([^`]+)`")


class ReSTRoles(griffe.Extension):
    def on_instance(self, *, obj: griffe.Object, **kwargs) -> None:
        if obj.docstring is not None:
            text = ROLE.sub(r"`\1`", obj.docstring.value)
            obj.docstring.value = re.sub(r"(\S)::$", r"\1:", text, flags=re.M)
