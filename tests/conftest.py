"""Shared test fixtures: the CLI runners, system builders and independent numerical oracles.

Every shared helper is a fixture; no test file imports this one (or another test file).  The
stateless helpers are session-scoped, so that hypothesis ``@given`` tests can use them.  A test
module that needs a path at import time (a parametrize list) computes it from its own
``Path(__file__)``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from vibcli import Spring, network_system
from vibcli.cli import main

_EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


# -- paths ------------------------------------------------------------------------------------


@pytest.fixture(scope="session")
def examples() -> Path:
    """The repository's ``examples/`` directory."""
    return _EXAMPLES


# -- the command line -------------------------------------------------------------------------


def _vib(*args: str, input: str | None = None):
    return CliRunner().invoke(main, list(args), input=input, catch_exceptions=False, prog_name="vib")


@pytest.fixture
def run():
    """Invoke ``vib`` in-process; returns the click Result (stdout/stderr separate)."""
    runner = CliRunner()

    def _run(*args: str, input: str | None = None):
        return runner.invoke(main, list(args), input=input, catch_exceptions=False, prog_name="vib")

    return _run


@pytest.fixture(scope="session")
def vib():
    """``vib(*ARGS, input=None)``: ``vib ARGS`` in-process, usable by hypothesis tests.

    Exceptions are not caught: a traceback fails the test.  Returns the click Result.
    """
    return _vib


def _assert_one_line_error(result, codes: int | tuple[int, ...], *fragments: str) -> str:
    codes = (codes,) if isinstance(codes, int) else codes
    err = result.stderr
    assert result.exit_code in codes, f"exit {result.exit_code}, stderr {err!r}"
    assert result.stdout == "", f"stdout {result.stdout[:200]!r}"
    assert err.endswith("\n") and err.count("\n") == 1 and len(err.splitlines()) == 1, repr(err)
    assert err.startswith("Error: ") and "Traceback" not in err, repr(err)
    for fragment in fragments:
        assert fragment in err, f"expected {fragment!r} in {err!r}"
    return err[:-1]


@pytest.fixture(scope="session")
def assert_one_line_error():
    """``assert_one_line_error(result, codes, *fragments)``: the exit code is in ``codes``,
    nothing is on stdout, and stderr is one ``Error: `` line holding every fragment.

    Returns the line (without its newline).
    """
    return _assert_one_line_error


# -- systems ----------------------------------------------------------------------------------


def _chain(n: int, ends: str, m: float = 1.0, k: float = 1.0):
    names = [f"m{i + 1}" for i in range(n)]
    bodies = ["ground", *names] + (["ground"] if ends == "fixed-fixed" else [])
    springs = [Spring(f"k{i + 1}", (a, b), k) for i, (a, b) in enumerate(zip(bodies, bodies[1:]))]
    return network_system(f"{n}-mass {ends} chain", dict.fromkeys(names, m), springs)


@pytest.fixture(scope="session")
def chain():
    """``chain(n, ends, m=1, k=1)``: an n-mass chain of equal masses and springs, built from
    explicit springs; ``ends`` is 'fixed-free' or 'fixed-fixed'."""
    return _chain


def _chain_matrices(masses, springs, dampers):
    n = len(masses)
    K = np.zeros((n, n))
    C = np.zeros((n, n))
    for i, (k, c) in enumerate(zip(springs, dampers)):
        for A, v in ((K, k), (C, c)):
            A[i, i] += v
            if i:
                A[i - 1, i - 1] += v
                A[i - 1, i] -= v
                A[i, i - 1] -= v
    return np.diag(masses).astype(float), C, K


@pytest.fixture(scope="session")
def chain_matrices():
    """``chain_matrices(masses, springs, dampers)``: M, C, K of a ground-fixed chain, assembled
    here without vibcli; springs[i] and dampers[i] join DOF i−1 (or ground) to DOF i."""
    return _chain_matrices


def _random_system(rng, n, proportional=False):
    a = rng.normal(size=(n, n))
    b = rng.normal(size=(n, n))
    M = a @ a.T + n * np.eye(n)
    K = b @ b.T + 0.5 * np.eye(n)
    if proportional:
        return M, 0.05 * M + 0.02 * K, K
    d = rng.normal(size=(n, max(1, n // 2)))
    return M, 0.3 * d @ d.T, K


@pytest.fixture(scope="session")
def random_system():
    """``random_system(rng, n, proportional=False)``: a random SPD M, PD K and PSD C (a few
    dampers, non-proportional; or 0.05M + 0.02K)."""
    return _random_system


# -- independent oracles ----------------------------------------------------------------------


def _point_map(d) -> np.ndarray:
    d = np.asarray(d, dtype=float)
    cross = np.array([[0.0, -d[2], d[1]], [d[2], 0.0, -d[0]], [-d[1], d[0], 0.0]])  # cross @ v = d × v
    return np.hstack([np.eye(3), -cross])


@pytest.fixture(scope="session")
def point_map():
    """``point_map(d)``: the rigid-body transformation [I, −[d]×], shape (3, 6): the displacement
    u + θ × d of a body's point at d from its reference point, over the body's (u, θ)."""
    return _point_map


def _relative_residual(K: np.ndarray, M: np.ndarray, omega: float, phi: np.ndarray) -> float:
    r = K @ phi - omega**2 * (M @ phi)
    scale = (np.linalg.norm(K, 2) + omega**2 * np.linalg.norm(M, 2)) * np.linalg.norm(phi)
    return float(np.linalg.norm(r) / scale)


@pytest.fixture(scope="session")
def relative_residual():
    """``relative_residual(K, M, ω, φ)`` = ‖Kφ − ω²Mφ‖₂ / (‖K‖₂‖φ‖₂ + ω²‖M‖₂‖φ‖₂), computed
    independently of vibcli."""
    return _relative_residual


def _ivp(M, C, K, x0, v0, t, force=None):
    from scipy.integrate import solve_ivp

    n = M.shape[0]
    Minv = np.linalg.inv(M)

    def rhs(tt, y):
        f = -C @ y[n:] - K @ y[:n] + (0 if force is None else force(tt))
        return np.concatenate([y[n:], Minv @ f])

    sol = solve_ivp(rhs, (t[0], t[-1]), np.concatenate([x0, v0]), t_eval=t, method="DOP853",
                    rtol=1e-12, atol=1e-14)
    assert sol.success
    return sol.y[:n].T, sol.y[n:].T


@pytest.fixture(scope="session")
def ivp():
    """``ivp(M, C, K, x0, v0, t, force=None)``: x(t), ẋ(t) of M ẍ + C ẋ + K x = force(t) by
    scipy's DOP853 at rtol 1e-12, atol 1e-14; arrays (N, n) each."""
    return _ivp


class _Cascade:
    """The oscillators (and the model under them) as one linear system y' = A y, y = (u, u̇, z, ż,
    a, ȧ): the record's value and slope are part of the state, so each row interval is free."""

    def __init__(self, f_hz, zeta, floor):
        self.w = w = 2 * np.pi * np.atleast_1d(np.asarray(f_hz, dtype=float))
        self.zeta, self.F = zeta, F = zeta, len(w)
        if floor is None:
            n, MC, MK, r = 0, np.zeros((0, 0)), np.zeros((0, 0)), np.zeros(0)
        else:
            M, C, K, r, i = floor
            n = len(M)
            Minv = np.linalg.inv(M)
            MC, MK = Minv @ C, Minv @ K
        self.n, self.d = n, d = n, 2 * n + 2 * F + 2
        A = np.zeros((d, d))
        A[:n, n:2 * n] = np.eye(n)
        A[n:2 * n, :n], A[n:2 * n, n:2 * n], A[n:2 * n, -2] = -MK, -MC, -r
        osc = slice(2 * n + F, 2 * n + 2 * F)
        A[2 * n:2 * n + F, osc] = np.eye(F)
        A[osc, 2 * n:2 * n + F] = -np.diag(w * w)
        A[osc, osc] = -np.diag(2 * zeta * w)
        if floor is None:
            A[osc, -2] = -1.0
        else:  # −a_in = (M⁻¹C u̇ + M⁻¹K u)_i
            A[osc, :n], A[osc, n:2 * n] = MK[i], MC[i]
        A[-2, -1] = 1.0
        self.A = A

    def outputs(self, y):
        """y (..., d) → absolute acceleration, z (..., F)."""
        n, F = self.n, self.F
        z, zd = y[..., 2 * n:2 * n + F], y[..., 2 * n + F:2 * n + 2 * F]
        return -2 * self.zeta * self.w * zd - self.w**2 * z, z

    def row(self, j, key, sign, y):
        """c with c·y = ±ÿ_j (``hi``/``lo``) or ±z_j (``z``, by the sign of z in y)."""
        n, F = self.n, self.F
        c = np.zeros(self.d)
        if key == "z":
            c[2 * n + j] = 1.0 if y[2 * n + j] >= 0 else -1.0
        else:
            c[2 * n + j] = -sign * self.w[j] ** 2
            c[2 * n + F + j] = -sign * 2 * self.zeta * self.w[j]
        return c


def _dense_peaks(t, a, f_hz, zeta, floor=None, tail=None, method="expm", rtol=1e-12):
    """The peaks of oscillators z̈ + 2ζωż + ω²z = −a_in(t) from rest, independent of vibcli: the
    record a (linear between rows, zero after the last) and everything it drives are propagated
    over each row interval from that row's state by ``method`` — ``"expm"``: the exact solution,
    scipy's matrix exponential of the system augmented by the input's value and slope; ``"dop853"``:
    scipy's DOP853 at rtol ``rtol``, restarted at every row, dense output — sampled at ≥ 64 points
    per period of the fastest oscillator (≥ 16 per interval), and every sampled extreme within 2 %
    of the largest refined (``expm``: Newton on the exact derivative, each step by the exact
    propagator; ``dop853``: bounded Brent on the dense output, x tolerance 1e-14 s).  a_in is the
    record, or with ``floor = (M, C, K, r, i)`` the absolute acceleration of DOF i of
    M ü + C u̇ + K u = −M r a(t) (all integrated together).  After the record: ``tail`` s (default
    1.5 periods of the slowest oscillator: a lone damped oscillator's free decay peaks within its
    first period), in 16 or more pieces.

    Returns a dict of arrays (F,): ``primary_positive``, ``primary_negative`` (magnitude),
    ``primary_displacement`` (max |z|) during the record, the same ``residual_*`` after it, and
    the maximax ``absolute_acceleration`` and ``relative_displacement``.
    """
    t = np.asarray(t, dtype=float) - float(t[0])
    a = np.asarray(a, dtype=float)
    system = _Cascade(f_hz, zeta, floor)
    w = system.w
    tail = 1.5 * 2 * np.pi / w.min() if tail is None else tail
    pieces = max(16, int(np.ceil(tail / (t[-1] / max(len(t) - 1, 1)) / 64)))  # after the record (no input)
    times = np.append(t, t[-1] + np.linspace(0, tail, pieces + 1)[1:])
    values = np.append(a, np.zeros(len(times) - len(t)))
    record = np.arange(len(times) - 1) < len(t) - 1
    level = np.where(record, values[:-1], 0.0)
    slope = np.where(record, np.diff(values) / np.diff(times), 0.0)
    counts = np.maximum(17, np.ceil(np.diff(times) / (2 * np.pi / w.max() / 64)).astype(int) + 1)
    atol = rtol * 1e-6 * max(1.0, float(np.abs(a).max())) / w.max() ** 2
    sampled = _sample(system, times, level, slope, counts, record, method, rtol, atol)
    result = {}
    for phase in (True, False):
        best = _refined(system, [p[1:] for p in sampled if p[0] == phase], method)
        prefix = "primary" if phase else "residual"
        result[f"{prefix}_positive"] = np.maximum(best["hi"], 0.0)
        result[f"{prefix}_negative"] = np.maximum(-best["lo"], 0.0)
        result[f"{prefix}_displacement"] = best["z"]
    result["absolute_acceleration"] = np.maximum.reduce([result[k] for k in (
        "primary_positive", "primary_negative", "residual_positive", "residual_negative")])
    result["relative_displacement"] = np.maximum(result["primary_displacement"],
                                                 result["residual_displacement"])
    return result


def _sample(system, times, level, slope, counts, record, method, rtol, atol):
    """Every piece's samples: (record?, solutions, times (K, m), states (K, m, d)) per group of
    pieces of one length (to 1e-12) and count, which share their propagators (powers of one
    expm(AΔ); or DOP853, piece by piece)."""
    from scipy.integrate import solve_ivp
    from scipy.linalg import expm

    A, d = system.A, system.d
    h = np.diff(times)
    key = [(round(float(h[k]) / float(h.max()), 12), int(counts[k])) for k in range(len(h))]
    stacks = {}
    for k in range(len(h)):
        if method == "expm" and key[k] not in stacks:
            m = key[k][1]
            step = expm(A * (float(h[k]) / (m - 1)))
            stack = np.empty((m, d, d))
            stack[0] = np.eye(d)
            for j in range(1, m):
                stack[j] = step @ stack[j - 1]
            stacks[key[k]] = (np.linspace(0.0, float(h[k]), m), stack)
    starts, sols = np.zeros((len(h), d)), [None] * len(h)
    x = np.zeros(d)
    for k in range(len(h)):
        x[-2], x[-1] = level[k], slope[k]
        starts[k] = x
        if method == "expm":
            x = stacks[key[k]][1][-1] @ x
        else:
            res = solve_ivp(lambda _, y: A @ y, (times[k], times[k + 1]), x, method="DOP853", rtol=rtol,
                            atol=atol, dense_output=True)
            assert res.success
            sols[k], x = res.sol, res.y[:, -1].copy()
    groups = {}
    for k in range(len(h)):
        groups.setdefault((*key[k], bool(record[k])), []).append(k)
    out = []
    for (length, m, phase), members in groups.items():
        if method == "expm":
            offsets, stack = stacks[(length, m)]
            Y = np.einsum("mij,kj->kmi", stack, starts[members])
        else:
            offsets = np.linspace(0.0, float(h[members[0]]), m)
            Y = np.array([sols[k](times[k] + offsets).T for k in members])
        out.append((phase, [sols[k] for k in members], times[members][:, None] + offsets[None, :], Y))
    return out


def _refined(system, parts, method):
    """The largest, smallest acceleration and largest |z| of the sampled ``parts`` (solutions,
    times, states), every sampled extreme within 2 % of the largest refined."""
    from scipy.optimize import minimize_scalar

    F = system.F
    parts = [(sols, s_, Y, *system.outputs(Y)) for sols, s_, Y in parts]
    best = {"hi": np.full(F, -np.inf), "lo": np.full(F, np.inf), "z": np.zeros(F)}
    for _, _, _, acc, z in parts:
        best["hi"] = np.maximum(best["hi"], acc.max(axis=(0, 1)))
        best["lo"] = np.minimum(best["lo"], acc.min(axis=(0, 1)))
        best["z"] = np.maximum(best["z"], np.abs(z).max(axis=(0, 1)))
    scale = np.maximum(best["hi"], -best["lo"])
    for sols, s_, Y, acc, z in parts:
        for key, values, sign, ref in (("hi", acc, 1, scale), ("lo", acc, -1, scale),
                                       ("z", np.abs(z), 1, best["z"])):
            v = sign * values  # (K, m, F)
            for row, j in zip(*np.nonzero(v.max(axis=1) >= sign * best[key] - 0.02 * ref)):
                m = int(np.argmax(v[row, :, j]))
                lo, hi = s_[row, max(m - 1, 0)], s_[row, min(m + 1, s_.shape[1] - 1)]
                if method == "expm":
                    y = Y[row, m]
                    found = _newton_peak(system.A, y, s_[row, m], lo, hi, system.row(j, key, sign, y))
                else:
                    def g(x, j=j, key=key, sign=sign, sol=sols[row]):
                        acc_x, z_x = system.outputs(sol(x).reshape(system.d))
                        return -abs(z_x[j]) if key == "z" else -sign * acc_x[j]

                    found = -minimize_scalar(g, bounds=(lo, hi), method="bounded",
                                             options={"xatol": 1e-14}).fun
                found = max(found, v[row, m, j])
                best[key][j] = min(best[key][j], -found) if key == "lo" else max(best[key][j], found)
    return best


def _propagate(A, y, delta):
    """expm(A·δ)·y by its Taylor series after balancing (scipy's matrix_balance: A = T Â T⁻¹), on
    2^s steps with ‖Âδ/2^s‖₁ ≤ 1/2, 30 terms each."""
    from scipy.linalg import matrix_balance

    B, T = matrix_balance(A, permute=False)
    scale = np.diag(T)
    norm = float(np.abs(B).sum(axis=0).max()) * abs(delta)
    steps = 1 << max(0, int(np.ceil(np.log2(max(norm, 1e-300) / 0.5))))
    B = B * (delta / steps)
    x = y / scale
    for _ in range(steps):
        term, total = x, x.copy()
        for k in range(1, 30):
            term = B @ term / k
            total = total + term
        x = total
    return x * scale


def _newton_peak(A, y, s, lo, hi, c):
    """The largest c·y(s') near s (y' = A y, y(s) = y) on [lo, hi]: Newton on (c·y)' = c·A·y with
    (c·y)'' = c·A²·y, each step by the exact propagator expm(Aδ); the sampled value if it fails."""
    best = float(c @ y)
    cA, cA2 = c @ A, c @ A @ A
    for _ in range(8):
        slope, curve = float(cA @ y), float(cA2 @ y)
        if not curve < 0:
            break
        delta = float(np.clip(-slope / curve, lo - s, hi - s))
        y, s = _propagate(A, y, delta), s + delta
        best = max(best, float(c @ y))
        if abs(delta) <= 1e-15 * max(1.0, abs(s)):
            break
    return best


@pytest.fixture(scope="session")
def dense_peaks():
    """``dense_peaks(t, a, f_hz, ζ, floor=None, tail=None, method="expm", rtol=1e-12)``: the shock
    response spectrum's peaks by a dense exact or DOP853 solution (see :func:`_dense_peaks`),
    independent of vibcli."""
    return _dense_peaks


# -- hypothesis: the same examples on every run (CI cannot fail on a draw the last run did not
# make); HYPOTHESIS_PROFILE=explore draws new ones.  No example database: no test writes outside
# its temporary directory.
from hypothesis import settings as _hypothesis_settings  # noqa: E402

_hypothesis_settings.register_profile("default", derandomize=True, deadline=None, database=None)
_hypothesis_settings.register_profile("explore", derandomize=False, deadline=None, database=None)
_hypothesis_settings.load_profile(__import__("os").environ.get("HYPOTHESIS_PROFILE", "default"))


def _hypothesis_home() -> None:
    """Hypothesis's caches (constants, unicode data) in a temporary directory, removed at exit."""
    import atexit
    import shutil
    import tempfile

    from hypothesis.configuration import set_hypothesis_home_dir

    home = tempfile.mkdtemp(prefix="vibcli-hypothesis-")
    set_hypothesis_home_dir(home)
    atexit.register(shutil.rmtree, home, ignore_errors=True)


_hypothesis_home()


def _cache_home() -> None:
    """The user's cache directory (``XDG_CACHE_HOME``, where vib keeps pint's parsed definitions) in a
    temporary directory, removed at exit: no test writes to ``~/.cache``, and every session starts
    without a cache (the subprocesses of the CLI tests inherit it)."""
    import atexit
    import os
    import shutil
    import tempfile

    home = tempfile.mkdtemp(prefix="vibcli-cache-")
    os.environ["XDG_CACHE_HOME"] = home
    atexit.register(shutil.rmtree, home, ignore_errors=True)


_cache_home()
