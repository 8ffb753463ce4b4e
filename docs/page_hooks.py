"""mkdocs hooks: the pages' Markdown and the API pages' HTML as the site needs them.

**Pipes in tables.** A pipe written ``\\|`` inside a code span of a table row reads as ``|``.
The pages are read on GitHub too, whose tables split a row at every unescaped ``|``, even inside
backticks, so an option's values are written `` `table\\|csv\\|json` ``. Python-Markdown's tables
do not split inside code spans and keep the backslash; :func:`table_pipes` removes it there, and
only there (a ``\\|`` outside backticks stays an escaped pipe).

**Sphinx roles.** The docstrings are numpydoc, written with Sphinx's roles (``:func:`load```).
mkdocstrings renders them as Markdown, where the role stays as text before the code span;
:func:`without_roles` drops it (and a leading ``~``) from the HTML, leaving the name in code.
"""

from __future__ import annotations

import re

_CODE = re.compile(r"`[^`]*`")
_ROLE = re.compile(r":(?:func|class|meth|data|attr|mod|exc|obj):(<code>)~?")


def table_pipes(markdown: str) -> str:
    """``markdown`` with ``\\|`` unescaped inside the code spans of its table rows (outside fences)."""
    out, fence = [], False
    for line in markdown.split("\n"):
        if line.lstrip().startswith("```"):
            fence = not fence
        elif not fence and line.startswith("|"):
            line = _CODE.sub(lambda m: m.group().replace("\\|", "|"), line)
        out.append(line)
    return "\n".join(out)


def on_page_markdown(markdown: str, **kwargs) -> str:
    """mkdocs hook: every page's Markdown, before it is rendered."""
    return table_pipes(markdown)


def without_roles(html: str) -> str:
    """``html`` without the Sphinx roles before its ``<code>`` elements."""
    return _ROLE.sub(r"\1", html)


def on_page_content(html: str, **kwargs) -> str:
    """mkdocs hook: every page's HTML, after it is rendered (the API pages' docstrings included)."""
    return without_roles(html)
