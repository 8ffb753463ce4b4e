"""The full reader's composer (events straight to data) against PyYAML's own composer, and its
memory and time on the worst shapes.

The oracle composes the same text with PyYAML (``yaml.compose``: a node for every value) and walks
the nodes as the previous reader did: the data (scalars by PyYAML's SafeConstructor), the line of
every key path (a key's line; a scalar value's own line), and what it refuses (duplicate keys,
merge keys, keys that are lists or mappings, values their tag cannot read, recursion, more than 64
levels).  Both must accept the same documents and give the same data and, through
``Document.line``, the same line for every path of the data (paths inside an alias take the
alias's line in the new composer, so documents with aliases compare data only).
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from vibcli.errors import InputError
from vibcli.io.safe_yaml import parse_yaml

ROOT = Path(__file__).resolve().parents[2]
TEXTS = [p.read_text(encoding="utf-8") for p in sorted((ROOT / "examples").glob("*.yaml"))]
BAD = [p for p in sorted((ROOT / "tests" / "bad_inputs").glob("*.yaml")) if p.is_file()]
PIECES = ["&a ", "*a", "&b [1, 2]", " *b", "- ", "\n- ", "'", '"', "[", "]", "{", "}", ", ", ": ", "\n  ",
          "? ", "!!str ", "!!int ", "!!float ", "<<: ", "~", "yes", "1e3", "0x1F", ".nan", "2024-01-01",
          "|\n ", "---\n", "#", "\t", "é", "[[1, 2], [3]]", "{a: {b: [c]}}", "\n    - x\n", "null"]
COUNT = int(os.environ.get("VIB_FUZZ_EXAMPLES", "300"))
_constructor = yaml.constructor.SafeConstructor()


class Refused(Exception):
    pass


def _scalar(node):
    try:
        value = _constructor.construct_object(node, deep=True)
    except Exception as e:  # noqa: BLE001 - any refusal
        raise Refused(str(e)) from None
    finally:
        _constructor.constructed_objects.clear()
        _constructor.recursive_objects.clear()
    if isinstance(value, float) and abs(value) == float("inf") and "inf" not in node.value.lower():
        raise Refused("not finite")
    return value


def _size(node, sizes, active) -> int:
    """The expanded node count, memoised (an alias bomb is refused, not walked)."""
    if id(node) in sizes:
        return sizes[id(node)]
    if id(node) in active or len(active) > 64:
        raise Refused("recursive or deep")
    children = node.value if isinstance(node, yaml.SequenceNode) else \
        [n for kv in node.value for n in kv] if isinstance(node, yaml.MappingNode) else []
    sizes[id(node)] = 1 + sum(_size(c, sizes, active | {id(node)}) for c in children)
    return sizes[id(node)]


class _Walk:
    """The previous reader's walk over PyYAML's nodes: data, lines, whether an alias was met."""

    def __init__(self) -> None:
        self.lines: dict = {}
        self.seen: set[int] = set()
        self.aliases = False

    def __call__(self, node, path, depth, active):
        if depth > 64 or id(node) in active:
            raise Refused("too deep or recursive")
        self.aliases |= id(node) in self.seen
        self.seen.add(id(node))
        if isinstance(node, yaml.ScalarNode):
            if node.value or node.style:
                self.lines[path] = node.start_mark.line + 1
            else:
                self.lines.setdefault(path, node.start_mark.line + 1)
            return _scalar(node)
        self.lines.setdefault(path, node.start_mark.line + 1)
        active = active | {id(node)}
        if isinstance(node, yaml.SequenceNode):
            return [self(c, (*path, i), depth + 1, active) for i, c in enumerate(node.value)]
        out = {}
        for k, v in node.value:
            if not isinstance(k, yaml.ScalarNode) or k.tag == "tag:yaml.org,2002:merge":
                raise Refused("key")
            key = _scalar(k)
            key = key if isinstance(key, str) else k.value
            if key in out:
                raise Refused("duplicate")
            self.lines[(*path, key)] = k.start_mark.line + 1
            out[key] = self(v, (*path, key), depth + 1, active)
        return out


def oracle(text: str):
    """(data, lines, has_aliases) as PyYAML's composer and the previous walk give them, or Refused."""
    try:
        root = yaml.compose(text, Loader=yaml.CSafeLoader)
    except yaml.YAMLError as e:
        raise Refused(str(e)) from None
    if root is None:
        return None, {}, False
    sizes: dict[int, int] = {}
    if _size(root, sizes, frozenset()) > len(sizes) + 100_000:
        raise Refused("alias bomb")
    walk = _Walk()
    try:
        data = walk(root, (), 0, frozenset())
    except RecursionError:
        raise Refused("recursion") from None
    return data, walk.lines, walk.aliases


def paths(data, prefix=()):
    yield prefix
    if isinstance(data, dict):
        for k, v in data.items():
            yield from paths(v, (*prefix, k))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            yield from paths(v, (*prefix, i))


def same(a, b) -> bool:
    """Equal data, NaN equal to NaN."""
    if isinstance(a, float) and isinstance(b, float) and a != a and b != b:
        return True
    if isinstance(a, dict) and isinstance(b, dict):
        return list(a) == list(b) and all(same(a[k], b[k]) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    return type(a) is type(b) and a == b


def check(text: str) -> str:
    try:
        expected, lines, aliases = oracle(text)
    except Refused:
        with pytest.raises(InputError):
            parse_yaml(text, "x.yaml", fast=False)
        return "both refuse"
    document = parse_yaml(text, "x.yaml", fast=False)
    assert same(document.data, expected), f"different data for {text!r}"
    if aliases:
        return "same data (aliases)"
    if not lines:  # no document at all
        assert document.lines == {} and expected is None
        return "empty"
    for path in paths(expected):
        want = next(lines[path[:k]] for k in range(len(path), -1, -1) if path[:k] in lines)
        assert document.line(path) == want, f"{text!r}: line of {path}: {document.line(path)} != {want}"
    return "same"


@pytest.mark.parametrize("text", TEXTS + [p.read_text(encoding="utf-8", errors="replace") for p in BAD],
                         ids=[f"ex{i}" for i in range(len(TEXTS))] + [p.name for p in BAD])
def test_the_composer_agrees_with_pyyaml_on_the_examples_and_bad_inputs(text):
    if "\x00" in text or text.count("[") > 1000:
        pytest.skip("binary, or nested past what PyYAML's C composer survives (tests/bad_inputs checks it)")
    check(text)


@st.composite
def mutants(draw):
    text = draw(st.sampled_from(TEXTS))
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, len(text)))
        text = text[:i] + draw(st.sampled_from(PIECES)) + text[i:]
    return text


@settings(max_examples=COUNT, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(mutants())
def test_the_composer_agrees_with_pyyaml_on_mutants(text):
    check(text)


@pytest.mark.parametrize("text", [
    "a: &x [1, 2]\nb: *x\nc: {d: *x}\n",
    "a: &x {k: 1}\nb: [*x, *x]\n",
    "a: &s text\n*s : 2\n",                               # an alias as a key
    "a:\n  - 1\n  -\n    2\n  - [3,\n     4]\n",           # items on lines of their own
    "a:\n  b:\n    c\nd: ''\ne:\n  ''\n",
    "a: !!binary aGVsbG8=\nb: 2024-01-01\nc: 0o17\nd: 1_000\ne: .NaN\nf: ~\ng: No\n",
    "? a\n: 1\n? b\n: 2\n",
    "[1, {a: 2}, [3, [4]]]\n",
    "plain scalar\n",
    "--- 5\n",
    "---\n",
])
def test_the_cases_chosen_by_hand(text):
    check(text)


def test_aliases_share_their_value_and_paths_inside_take_the_alias_line():
    document = parse_yaml("a: &x\n  k: 1\nb: [0,\n  *x]\n", "x.yaml", fast=False)
    assert document.data == {"a": {"k": 1}, "b": [0, {"k": 1}]}
    assert document.data["b"][1] is document.data["a"]
    assert document.line(("b", 1, "k")) == 4 and document.line(("a", "k")) == 2


@pytest.mark.parametrize("text, message", [
    ("a: &x [1, *x]\n", "x.yaml:1: recursive alias (a node inside itself)"),
    ("a: &x {b: *x}\n", "x.yaml:1: recursive alias (a node inside itself)"),
    ("a: *y\n", "x.yaml:1: YAML syntax error: found undefined alias 'y'"),
    ("a: &x 1\nb: &x 2\n", "x.yaml:2: YAML syntax error: duplicate anchor 'x' (column 4; first at line 1)"),
    ("a: 1\na: 2\n", "x.yaml:2: duplicate key 'a' (first at line 1)"),
    ("a: {b: 1, b: 2}\n", "x.yaml:1: duplicate key 'a.b' (first at line 1)"),
    ("? [1]\n: 2\n", "x.yaml:1: a key must be a plain name, not a list or mapping"),
    ("a: &m {k: 1}\nb:\n  <<: *m\n", "x.yaml:3: merge keys ('<<') are not supported"),
    ("a: !!int x\n", "x.yaml:1: a: 'x' is not a valid int"),
    ("a: 1\n---\nb: 2\n", "x.yaml:2: YAML syntax error: several YAML documents ('---')"),
    ("a: 1.0e+400\n", "x.yaml:1: a: 1.0e+400 is not a finite number"),
    ("a: !!int 1\nb: [1, 2, !!int y]\n", "x.yaml:2: b.2: 'y' is not a valid int"),
    ("a: !!int x\nb: [\n", "x.yaml:3: YAML syntax error"),   # a syntax error after a bad value comes first
    ("a: &x " + "[" * 40 + "1" + "]" * 40 + "\nb: " + "[" * 30 + "*x" + "]" * 30 + "\n",
     "x.yaml:2: nested deeper than 64 levels"),                 # 31 + 40 levels through the alias
])
def test_what_the_composer_refuses(text, message):
    with pytest.raises(InputError) as e:
        parse_yaml(text, "x.yaml", fast=False)
    assert str(e.value).startswith(message), str(e.value)


def test_a_billion_laughs_is_counted_not_built():
    text = 'a: &a ["x","x","x","x","x","x","x","x","x","x"]\n' + "".join(
        f"{c}: &{c} [{', '.join(['*' + p] * 10)}]\n" for p, c in zip("abcdefgh", "bcdefghi"))
    # a: 11 nodes, each next list 1 + 10 × the one before (111 … 1,111,111,111); with the 9 keys and the
    # root 1 + 9 + Σ = 1,234,567,909.  The file's own nodes: root, 9 keys, 9 lists, 10 scalars = 29.
    start = time.process_time()
    with pytest.raises(InputError, match=r"aliases expand to 1,234,567,909 nodes \(limit 100,029\)"):
        parse_yaml(text, "x.yaml", fast=False)
    assert time.process_time() - start < 1


# -- memory and time: linear, with the constants the README states ----------------------------------

def _flow_list(size: int) -> str:
    """The worst shape measured: one long flow list of one-character items, kept from the fast reader
    by one quoted item (PyYAML's composer took 290 bytes per byte and 53 s at 4 MiB)."""
    head = "masses: {m1: 1}\nsprings: {k1: {between: [ground, m1], k: 1}}\nx: ['a'"
    return head + ",1" * ((size - len(head) - 3) // 2) + "]\n"


def _block_lists(size: int) -> str:
    """Many springs whose 'between' is a block list (the full reader's usual large input)."""
    parts, n, i = ["masses:\n"], 0, 0
    springs = []
    while n < size:
        parts.append(f"  m{i}: 1\n")
        a = "ground" if i == 0 else f"m{i - 1}"
        springs.append(f"  k{i}:\n    between:\n    - {a}\n    - m{i}\n    k: 1\n")
        n += len(parts[-1]) + len(springs[-1])
        i += 1
    return "".join(parts) + "springs:\n" + "".join(springs)


_PROBE = textwrap.dedent("""
    import sys, time
    from vibcli.io.safe_yaml import parse_yaml, read_text
    def kb(field):
        return next(int(l.split()[1]) for l in open('/proc/self/status') if l.startswith(field))
    text, name = read_text(sys.argv[1])
    base = kb('VmRSS')
    start = time.process_time()
    document = parse_yaml(text, name)
    seconds = time.process_time() - start
    assert document.lines is not None  # the full reader
    print((kb('VmHWM') - base) * 1024, seconds)
""")


def _peak(path: Path, text: str) -> tuple[float, float]:
    """(peak resident bytes over the interpreter's, CPU seconds) of reading ``text`` in a fresh process."""
    path.write_text(text, encoding="utf-8")
    done = subprocess.run([sys.executable, "-c", _PROBE, str(path)], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    peak, seconds = map(float, done.stdout.split())
    return peak, seconds


@pytest.mark.skipif(not Path("/proc/self/status").exists(), reason="reads VmHWM from /proc")
@pytest.mark.parametrize("make, bound", [(_flow_list, 20), (_block_lists, 60)],
                         ids=["flow list", "block lists"])
def test_the_full_reader_needs_little_memory_per_byte_and_linear_time(tmp_path, make, bound):
    """Bytes of memory per byte of input at 1 MiB under the README's bound (measured 7 and 32; PyYAML's
    composer took 291 and 93), and time linear from 0.25 to 1 MiB."""
    small, large = make(2**18), make(2**20)
    t_small = _peak(tmp_path / "s.yaml", small)[1]
    m_large, t_large = _peak(tmp_path / "l.yaml", large)
    assert m_large / len(large) < bound, f"{m_large / len(large):.0f} bytes per byte"
    assert t_large < 6 * t_small + 0.5, (t_small, t_large)
    assert t_large < 5, t_large  # 0.8 s measured on a loaded machine; PyYAML's composer took 5.6 s
