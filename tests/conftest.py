"""Shared test helpers: system builders and the CLI runner."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from vibcli import Spring, network_system
from vibcli.cli import main

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def chain(n: int, ends: str, m: float = 1.0, k: float = 1.0):
    """An n-mass chain of equal masses and springs, 'fixed-free' or 'fixed-fixed'."""
    names = [f"m{i + 1}" for i in range(n)]
    bodies = ["ground", *names] + (["ground"] if ends == "fixed-fixed" else [])
    springs = [Spring(f"k{i + 1}", (a, b), k) for i, (a, b) in enumerate(zip(bodies, bodies[1:]))]
    return network_system(f"{n}-mass {ends} chain", dict.fromkeys(names, m), springs)


@pytest.fixture
def run():
    """Invoke ``vib`` in-process; returns the click Result (stdout/stderr separate)."""
    runner = CliRunner()

    def _run(*args: str, input: str | None = None):
        return runner.invoke(main, list(args), input=input, catch_exceptions=False, prog_name="vib")

    return _run


def relative_residual(K: np.ndarray, M: np.ndarray, omega: float, phi: np.ndarray) -> float:
    """‖Kφ − ω²Mφ‖₂ / (‖K‖₂‖φ‖₂ + ω²‖M‖₂‖φ‖₂), computed independently of vibcli."""
    r = K @ phi - omega**2 * (M @ phi)
    scale = (np.linalg.norm(K, 2) + omega**2 * np.linalg.norm(M, 2)) * np.linalg.norm(phi)
    return float(np.linalg.norm(r) / scale)


def vib(*args: str, input: str | None = None):
    """``vib ARGS`` in-process, outside any fixture (for hypothesis and parametrized tables).

    Exceptions are not caught: a traceback fails the test.  Returns the click Result.
    """
    return CliRunner().invoke(main, list(args), input=input, catch_exceptions=False, prog_name="vib")


def assert_one_line_error(result, codes: int | tuple[int, ...], *fragments: str) -> str:
    """Exit code in ``codes``, nothing on stdout, one ``Error: `` line on stderr holding ``fragments``.

    Returns the line (without its newline).
    """
    codes = (codes,) if isinstance(codes, int) else codes
    err = result.stderr
    assert result.exit_code in codes, f"exit {result.exit_code}, stderr {err!r}"
    assert result.stdout == "", f"stdout {result.stdout[:200]!r}"
    assert err.endswith("\n") and err.count("\n") == 1 and len(err.splitlines()) == 1, repr(err)
    assert err.startswith("Error: ") and "Traceback" not in err, repr(err)
    for fragment in fragments:
        assert fragment in err, f"expected {fragment!r} in {err!r}"
    return err[:-1]
