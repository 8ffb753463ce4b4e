"""The YAML readers on files of several shapes at 1, 4 and 8 MiB: which reader takes each file, its
CPU time and peak resident memory over the interpreter's (a fresh process per file), in bytes per
input byte; and rapidyaml (if installed) on the same files, for the README's dependency paragraph.

    python benchmarks/yaml_readers.py            # about 5 minutes
    python benchmarks/yaml_readers.py --ryml     # also rapidyaml: parse, and its tree to Python

Shapes: one long flow list of one-character items with one quoted item (the worst for the full
reader: two bytes per node), the same without the quote (the fast reader), many quoted keys, deep
block nesting (60 levels, repeated), many masses and springs (plain lines) and the same with block
lists ('- ').
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile

MiB = 2**20
SIZES = (1, 4, 8)


def flow_list(size: int, quoted: bool = True) -> str:
    head = "masses: {m1: 1}\nsprings: {k1: {between: [ground, m1], k: 1}}\nx: [" + ("'a'" if quoted else "1")
    return head + ",1" * ((size - len(head) - 3) // 2) + "]\n"


def many_keys(size: int) -> str:
    parts, n, i = ["masses:\n"], 0, 0
    while n < size:
        parts.append(f"  'm{i}': {i % 7 + 1}\n")
        n += len(parts[-1])
        i += 1
    return "".join(parts)


def deep_blocks(size: int) -> str:
    parts, n, r = [], 0, 0
    while n < size:
        for d in range(60):
            parts.append("  " * d + f"k{r}_{d}:\n")
            n += len(parts[-1])
        parts.append("  " * 60 + "v: 1\n")
        n += len(parts[-1])
        r += 1
    return "".join(parts)


def masses(size: int, block_lists: bool = False) -> str:
    parts, springs, n, i = ["masses:\n"], [], 0, 0
    while n < size:
        a = "ground" if i == 0 else f"m{i - 1}"
        parts.append(f"  m{i}: 1\n")
        springs.append(f"  k{i}:\n    between:\n    - {a}\n    - m{i}\n    k: 1\n" if block_lists
                       else f"  k{i}: {{between: [{a}, m{i}], k: 1}}\n")
        n += len(parts[-1]) + len(springs[-1])
        i += 1
    return "".join(parts) + "springs:\n" + "".join(springs)


SHAPES = {
    "flow list (full reader)": flow_list,
    "flow list (plain)": lambda size: flow_list(size, quoted=False),
    "many quoted keys": many_keys,
    "deep block nesting": deep_blocks,
    "many masses (plain)": masses,
    "many masses (block lists)": lambda size: masses(size, block_lists=True),
}

PROBE = """
import sys, time
def kb(field):
    return next(int(l.split()[1]) for l in open('/proc/self/status') if l.startswith(field))
{setup}
text = open(sys.argv[1], encoding='utf-8').read()
base = kb('VmRSS')
start = time.process_time()
what = {run}
seconds = time.process_time() - start
print(seconds, (kb('VmHWM') - base) * 1024, what)
"""
VIB = PROBE.format(setup="from vibcli.io.safe_yaml import parse_yaml\nfrom vibcli.errors import VibError",
                   run="(lambda d: 'full' if d.lines is not None else 'fast')(parse_yaml(text, 'x'))")
RYML = PROBE.format(setup="import ryml", run="(lambda t: _convert(t))(ryml.parse_in_arena(text.encode()))")
RYML = RYML.replace("text = open", '''
def _convert(tree):  # the tree to Python objects through the bindings (its Python API has no lines)
    def val(n):
        if tree.is_map(n):
            out, c = {}, tree.first_child(n)
            while c != ryml.NONE:
                out[bytes(tree.key(c)).decode()] = val(c)
                c = tree.next_sibling(c)
            return out
        if tree.is_seq(n):
            out, c = [], tree.first_child(n)
            while c != ryml.NONE:
                out.append(val(c))
                c = tree.next_sibling(c)
            return out
        return bytes(tree.val(n)).decode()
    sys.setrecursionlimit(10000)
    val(tree.root_id())
    return 'ryml'
text = open''')


def measure(probe: str, path: str) -> tuple[float, float, str]:
    done = subprocess.run([sys.executable, "-c", probe, path], capture_output=True, text=True, timeout=900)
    if done.returncode:
        return float("nan"), float("nan"), done.stderr.strip().splitlines()[-1][:60]
    seconds, peak, what = done.stdout.split()
    return float(seconds), float(peak), what


def main() -> None:
    with_ryml = "--ryml" in sys.argv
    print(f"{'shape':28} {'MiB':>4} {'reader':>6} {'CPU s':>7} {'peak MB':>8} {'B/B':>5}"
          + ("   ryml s  ryml B/B" if with_ryml else ""))
    with tempfile.TemporaryDirectory() as folder:
        for name, make in SHAPES.items():
            for mib in SIZES:
                path = os.path.join(folder, "f.yaml")
                with open(path, "w", encoding="utf-8") as fh:
                    fh.write(make(mib * MiB - 8192))  # the shapes overshoot by a few lines
                size = os.path.getsize(path)
                seconds, peak, what = measure(VIB, path)
                row = f"{name:28} {mib:4} {what:>6} {seconds:7.2f} {peak / 1e6:8.0f} {peak / size:5.0f}"
                if with_ryml:
                    r_seconds, r_peak, _ = measure(RYML, path)
                    row += f"   {r_seconds:6.2f}  {r_peak / size:8.0f}"
                print(row, flush=True)


if __name__ == "__main__":
    main()
