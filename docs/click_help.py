"""A mkdocs hook: the help texts that mkdocs-click puts on the CLI reference page read as click
prints them, not as Markdown.

mkdocs-click copies each command's help text into the page as Markdown (dropping click's ``\\b``
markers), so the examples (a title line, then one indented command a line) ran together into one
paragraph, and ``v_<dof>`` lost its ``<dof>`` as an HTML tag. After mkdocs-click has run
(preprocessor priority 141), this one (140) turns each paragraph of a description that has
indented lines into a code block (its unindented title line, "Example:", stays text) and escapes
``<``, ``>`` and ``&`` outside backticks. It touches only pages that contain :data:`MARKER` (the
CLI reference), from the marker on.
"""

from __future__ import annotations

import html
import re

MARKER = "<!-- click help: plain text -->"


def _escaped(line: str) -> str:
    """``line`` with ``<``, ``>`` and ``&`` escaped outside its `code spans`."""
    parts = re.split(r"(`[^`]*`)", line)
    return "".join(part if part.startswith("`") else html.escape(part, quote=False) for part in parts)


def plain_help(lines: list[str]) -> list[str]:
    """The lines of mkdocs-click's Markdown with every command description made safe: a
    description runs from a command's heading to its ``**Usage:**``."""
    out: list[str] = []
    in_description = in_fence = False
    paragraph: list[str] = []
    for line in lines:
        if in_description and not in_fence and line.strip() and not line.startswith("**Usage:**") \
                and not line.startswith("#"):
            paragraph.append(line)
            continue
        out.extend(_paragraph(paragraph))
        paragraph = []
        if line.startswith("```"):
            in_fence = not in_fence
        elif not in_fence and line.startswith("#"):
            in_description = True
        elif not in_fence and line.startswith("**Usage:**"):
            in_description = False
        out.append(line)
    out.extend(_paragraph(paragraph))
    return out


def _paragraph(block: list[str]) -> list[str]:
    """One paragraph of a description: prose escaped, or, when it has indented lines (click's
    ``\\b`` paragraphs: the examples), its title line as text and the indented lines as code."""
    if not any(line.startswith(" ") for line in block):
        return [_escaped(line) for line in block]
    head = [] if block[0].startswith(" ") else [_escaped(block[0]), ""]
    body = block[1:] if head else block
    indent = min(len(line) - len(line.lstrip()) for line in body)
    return [*head, "```sh", *(line[indent:] for line in body), "```", ""]


def _from_marker(lines: list[str]) -> list[str]:
    if MARKER not in lines:
        return lines
    at = lines.index(MARKER)
    return lines[:at] + plain_help(lines[at + 1:])


def on_config(config):
    """mkdocs hook: add the preprocessor to the site's Markdown (Markdown, which mkdocs brings, is
    imported here, so that the tests read :func:`plain_help` without the docs tools)."""
    from markdown import Extension
    from markdown.preprocessors import Preprocessor

    class PlainHelp(Preprocessor):
        def run(self, lines: list[str]) -> list[str]:
            return _from_marker(lines)

    class PlainHelpExtension(Extension):
        def extendMarkdown(self, md) -> None:  # noqa: N802 (Markdown's name)
            md.preprocessors.register(PlainHelp(md), "vib_click_help", 140)

    config.markdown_extensions.append(PlainHelpExtension())
    return config
