"""The docs site's pages: every ```console session is the program's real output (each distinct
session once: one the README shows is run by tests/test_readme.py), every page is in the site's
navigation, and every relative link and figure leads to a file that exists.  ``mkdocs build
--strict`` (in .ci/run) checks the links again as the site renders them, anchors included.
The machinery is tests/doc_sessions.py."""

from __future__ import annotations

import importlib
import importlib.util
import re

import pytest
import yaml
from doc_sessions import DOCS, README, ROOT, check, differences, pages, unique

import vibcli
from vibcli.io import bodies, frames, schema, sections

PAGES = [path for path in pages() if path != README]
SESSIONS = [s for s in unique() if s.page != "README.md"]


@pytest.mark.parametrize("session", SESSIONS, ids=[s.id for s in SESSIONS])
def test_docs_session_matches_actual_output(run, session, monkeypatch, tmp_path):
    problems = check(session, run, monkeypatch, tmp_path)
    assert not problems, f"{session.id}\n" + "\n".join(problems[:5])


def test_the_pages_hold_every_session_the_long_readme_had():
    """The README's 47 sessions (45 distinct) moved to these pages; the README keeps three."""
    assert len(SESSIONS) + len(unique([README])) >= 45


def test_a_session_shown_twice_with_the_same_output_runs_once(tmp_path, monkeypatch):
    import doc_sessions

    monkeypatch.setattr(doc_sessions, "ROOT", tmp_path)
    same = "```console\n$ vib modes\nout\n```\n"
    (tmp_path / "a.md").write_text(same + "```console\n$ vib modes\nother\n```\n", encoding="utf-8")
    (tmp_path / "b.md").write_text("text\n\n" + same, encoding="utf-8")
    kept = unique([tmp_path / "a.md", tmp_path / "b.md"])
    assert [(s.page, s.line, s.expected) for s in kept] == [("a.md", 2, "out\n"), ("a.md", 6, "other\n")]


def _nav_pages(node) -> list[str]:
    if isinstance(node, str):
        return [node]
    if isinstance(node, dict):
        return [p for value in node.values() for p in _nav_pages(value)]
    return [p for item in node for p in _nav_pages(item)]


def test_every_page_is_in_the_navigation():
    config = yaml.load((ROOT / "mkdocs.yml").read_text(encoding="utf-8"), Loader=yaml.BaseLoader)
    nav = _nav_pages(config["nav"])
    on_disk = sorted(path.relative_to(DOCS).as_posix() for path in PAGES)
    assert sorted(nav) == on_disk


@pytest.mark.parametrize("page", PAGES, ids=[p.relative_to(DOCS).as_posix() for p in PAGES])
def test_every_relative_link_of_a_page_leads_to_a_file(page):
    text = re.sub(r"```.*?```", "", page.read_text(encoding="utf-8"), flags=re.S)  # not in code
    links = re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text)
    missing = [link for link in links if "://" not in link and not (page.parent / link).resolve().exists()]
    assert not missing, f"{page.name} links to missing files: {missing}"


@pytest.mark.parametrize("actual, expected, same", [
    ("41.94717746839538,27.936445443667832", "41.94717746839539,27.93644544366611", True),  # LAPACK digits
    ("x = 0.618 m", "x = 0.618 m", True),
    ("x = 0.6181 m", "x = 0.618 m", False),          # a real change in a number
    ("x = 0.618 kg", "x = 0.618 m", False),          # a change in the text
    ("1.0,2.1e-17", "1.0,0.0", True),                 # a rounding residue beside a number of size 1
    ("1.0,2.1e-9", "1.0,0.0", False),
    ("1\n2", "1", False),                             # a line more
    ("mode 1  -1.618", "mode 1  1.618", False),       # a sign is part of the number
])
def test_differences_compare_text_exactly_and_numbers_to_a_relative_tolerance(actual, expected, same):
    assert (differences(actual, expected) == []) is same


# -- the site's hooks (docs/*.py, loaded by mkdocs from mkdocs.yml) --------------------------------

def _hook(name: str):
    spec = importlib.util.spec_from_file_location(f"docs_{name}", DOCS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_a_pipe_escaped_for_github_reads_as_a_pipe_in_a_table_code_span_only():
    hooks = _hook("page_hooks")
    rest = "\n```\n| `x\\|y` |\n```\ntext `p\\|q`"  # in a fence, outside a table: as written
    page = "| `--format table\\|csv` | a \\| b |" + rest
    assert hooks.table_pipes(page) == "| `--format table|csv` | a \\| b |" + rest


def test_sphinx_roles_are_dropped_from_the_api_pages_html():
    hooks = _hook("page_hooks")
    html = "From :func:<code>vibcli.load</code>, :class:<code>~vibcli.System</code>: ok"
    assert hooks.without_roles(html) == "From <code>vibcli.load</code>, <code>vibcli.System</code>: ok"


def test_the_cli_reference_shows_each_example_as_code_and_escapes_tags():
    click_help = _hook("click_help")
    lines = ["## vib response", "", "Columns v_<dof> if asked.", "", "Example:",
             "  vib response --x1 0", "  vib response -o r.csv", "", "**Usage:**", "", "```text",
             "vib response [OPTIONS] <x>", "```"]
    assert click_help.plain_help(lines) == [
        "## vib response", "", "Columns v_&lt;dof&gt; if asked.", "", "Example:", "", "```sh",
        "vib response --x1 0", "vib response -o r.csv", "```", "", "", "**Usage:**", "", "```text",
        "vib response [OPTIONS] <x>", "```"]


def test_the_yaml_reference_names_every_key_the_reader_accepts():
    table = (DOCS / "yaml.md").read_text(encoding="utf-8").partition("## Every key")[2]
    named = set(re.findall(r"`([\w]+)`", table))
    accepted = {*schema.TOP_KEYS, *schema.CHAIN_KEYS, *schema.SPRING_KEYS, *schema.DAMPER_KEYS,
                *schema.DAMPING_KEYS, *sections.INITIAL_KEYS, *schema.LOAD_KEYS, *schema.SUPPORT_KEYS,
                *bodies.BODY_KEYS, *bodies.PIVOT_KEYS,
                *bodies.SPRING_KEYS, *bodies.DAMPER_KEYS, *bodies.POINT_FORCE_KEYS,
                *frames.TOP_KEYS, *frames.MATERIAL_KEYS, *frames.SECTION_KEYS, *frames.MEMBER_KEYS,
                *frames.FRAME_BODY_KEYS, *frames.FRAME_SPRING_KEYS, *frames.FRAME_DAMPER_KEYS}
    assert not accepted - named, f"docs/yaml.md's table of keys lacks {sorted(accepted - named)}"


def test_every_public_name_has_its_entry_on_an_api_page():
    """Each name of ``vibcli.__all__`` is rendered by mkdocstrings (``::: module.name``) from the
    object the package exports, so no API page is empty and none documents a stand-in."""
    entries = {}
    for page in sorted((DOCS / "reference" / "api").glob("*.md")):
        for target in re.findall(r"^::: ([\w.]+)$", page.read_text(encoding="utf-8"), re.M):
            module, _, name = target.rpartition(".")
            entries[name] = getattr(importlib.import_module(module), name)
    public = [name for name in vibcli.__all__ if name != "__version__"]
    missing = [name for name in public if name not in entries]
    assert not missing, f"public names without an API entry: {missing}"
    assert [name for name in public if entries[name] is not getattr(vibcli, name)] == []
