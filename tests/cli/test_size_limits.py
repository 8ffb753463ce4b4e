"""Every size a command is asked for is checked before anything of that size is allocated.

Each refused size is run in-process under :mod:`tracemalloc` (numpy reports its arrays to it): the
refusal must come with a peak of traced memory far below what the size would take (a few MB,
against the gigabytes the size names), so the test fails if the allocation happens first.  The
command runs once untraced before, so that the imports it pays for are not counted.
"""

from __future__ import annotations

import json
import tracemalloc
from pathlib import Path

import numpy as np
import pytest

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
MB = 2**20
#: Traced memory a refused command may use (its imports excluded): the system, the record, a parse.
BOUND = 24 * MB


def traced(vib, *args: str, input: str | None = None, warm: tuple[str, ...] | None = None):
    """(the click Result, the peak of traced memory in bytes) of ``vib ARGS``, after a warm-up run
    (of ``warm`` if given: a smaller run of the same command, importing the same modules)."""
    vib(*(args if warm is None else warm), input=input)
    tracemalloc.start()
    try:
        result = vib(*args, input=input)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    return result, peak


def refused(assert_one_line_error, vib, code: int, fragments: tuple[str, ...], *args: str,
            input: str | None = None) -> None:
    result, peak = traced(vib, *args, input=input)
    assert_one_line_error(result, code, *fragments)
    assert peak < BOUND, f"{peak / MB:.0f} MB traced before the refusal"


# -- vib srs ----------------------------------------------------------------------------------

def test_srs_points_refused_before_the_frequencies_are_formed(assert_one_line_error, vib):
    # 1.5e8 frequencies took 3.5 GB (np.geomspace and the work estimate) before the refusal
    refused(assert_one_line_error, vib, 2, ("'--points'", "from 1 to 1e+06", "150000000"),
            "srs", str(EXAMPLES / "half_sine.csv"), "--points", "150000000")


def test_srs_points_times_rows_refused_before_the_frequencies_are_formed(assert_one_line_error, vib):
    # 10^6 oscillators each stepping through the 5001 rows: 5e9 oscillator-samples, over the 2e9 limit
    refused(assert_one_line_error, vib, 2, ("'--points'", "5,001 rows", "at most 2e+09"),
            "srs", str(EXAMPLES / "half_sine.csv"), "--points", "1000000")


def test_floor_srs_too_long_to_sample_is_refused_before_the_grid(assert_one_line_error, vib, tmp_path):
    # a model with modes at 1e-3 and 1e3 rad/s: 10 periods of the lowest (6e4 s) at 64 samples per
    # period of the highest is 6e8 samples (4.8 GB of grid), over the 2e7 limit of floor_acceleration;
    # vib srs --system follows the floor by its exact cascade (no sampled grid): its work, 6e5 s after
    # the record, is refused naming the option that sets it, before anything of that size is formed
    from vibcli import load
    from vibcli.analysis.srs import floor_acceleration
    from vibcli.errors import VibError

    model = tmp_path / "wide.yaml"
    model.write_text("masses: {a: 1, b: 1e-6}\nsprings: {s: {between: [ground, a], k: 1e-6}, "
                     "t: {between: [ground, b], k: 1}}\ndamping: {ratio: 0.05}\n")
    record = tmp_path / "record.csv"
    record.write_text("t,a\n0,0\n0.01,1\n0.02,0\n")
    refused(assert_one_line_error, vib, 2, ("'--f-max'", "oscillator-samples are needed", "s after it"),
            "srs", str(record), "--system", str(model), "--dof", "a", "--points", "3")
    tracemalloc.start()
    try:
        with pytest.raises(VibError, match="the floor response would need .* at most 2e\\+07"):
            floor_acceleration(load(str(model)), "a", np.array([0, 0.01, 0.02]), np.array([0, 1.0, 0]))
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < BOUND, f"{peak / MB:.0f} MB traced before the refusal"


def test_floor_srs_of_a_record_with_one_short_step_is_computed(vib, tmp_path):
    """One step of 1e-12 s in a record set the floor grid's step: 3.5e12 samples (out of memory).
    Every row is a sample of the grid all the same, so the grid now follows the record's mean step
    and the model's modes; the record's near-jump from 0 to 1 at t = 0 drives the model as the
    jump itself (a record starting at 1): the spectra agree to far below the SRS's 1.2e-6."""
    record = tmp_path / "short.csv"
    record.write_text("t,a\n0,0\n1e-12,1\n1,0\n")
    jump = tmp_path / "jump.csv"
    jump.write_text("t,a\n1e-12,1\n1,0\n")
    model = tmp_path / "floor.yaml"
    model.write_text("masses: {m: 1}\nsprings: {k: {between: [ground, m], k: 100}}\ndamping: {ratio: 0.1}\n")
    args = ("--system", str(model), "--dof", "m", "--f-min", "0.5", "--f-max", "5", "--points", "4",
            "--format", "json")
    result, peak = traced(vib, "srs", str(record), *args)
    assert result.exit_code == 0, result.stderr
    assert peak < 200 * MB
    near = json.loads(result.stdout)
    exact = json.loads(vib("srs", str(jump), *args).stdout)
    for key in ("absolute_acceleration", "relative_displacement"):
        np.testing.assert_allclose(near[key], exact[key], rtol=1e-8)


# -- vib sweep --------------------------------------------------------------------------------

def test_sweep_points_refused_before_the_values_are_formed(assert_one_line_error, vib):
    # 1e8 points took 2.4 GB (the values, the grid, the matrices' stacks) before the refusal
    refused(assert_one_line_error, vib, 2, ("'--points'", "100,000,000 points", "20,000,000 matrix entries"),
            "sweep", str(EXAMPLES / "two_dof.yaml"), "--vary", "springs.k2.k=0.1k..10k", "--points",
            "100000000")


def test_two_dimensional_sweep_refused_before_the_grid_is_formed(assert_one_line_error, vib):
    # 10^5 values on each of two axes: a grid of 10^10 points of 2 DOFs (each axis alone is allowed)
    refused(assert_one_line_error, vib, 2, ("'--points'", "10,000,000,000 points of 2 DOFs"),
            "sweep", str(EXAMPLES / "two_dof.yaml"), "--vary", "springs.k2.k=0.1k..10k", "--vary",
            "masses.m1=1..2", "--points", "100000")


# -- vib spectrum -----------------------------------------------------------------------------

def test_spectrum_padding_refused_before_the_samples_are_computed(assert_one_line_error, vib):
    # 5e7 samples padded 64 times: an FFT of 3.2e9 points; it took 2.7 GB, then "out of memory"
    refused(assert_one_line_error, vib, 2, ("'--pad'", "6.4e+09 values", "at most 1e+08"),
            "spectrum", "--samples", "50000000", "--pad", "64")


def test_spectrum_samples_limit_names_the_option_given(assert_one_line_error, vib):
    refused(assert_one_line_error, vib, 2, ("'--samples'", "at most 5e+07"),
            "spectrum", "--samples", "1000000000")


# -- sizes read from the system file ----------------------------------------------------------

def test_chain_of_a_billion_masses_refused_before_its_arrays(assert_one_line_error, vib):
    # n: 1e9 took 15 GB and was still building after two minutes
    refused(assert_one_line_error, vib, 1, ("<stdin>:1: chain.n: at most 1,000,000 masses",),
            "modes", "-", input="chain: {n: 1000000000, m: 1, k: 1}\n")


def test_response_of_a_large_system_refused_before_its_modes(assert_one_line_error, vib):
    # the lowest 20 modes of 10^5 masses were computed (seconds, 0.3 GB) before "needs every mode"
    refused(assert_one_line_error, vib, 1, ("every mode: 100,000 DOFs", "3,000"),
            "response", "-", "--samples", "3", input="chain: {n: 100000, m: 1, k: 1}\n")


def test_many_modes_of_a_large_system_refused_before_the_solver(assert_one_line_error, vib):
    # half the modes of 10^5 masses go to the dense solver: 10^10 values (80 GB: out of memory)
    refused(assert_one_line_error, vib, 2, ("'--count'", "100,000² = 1e+10 values", "at most 1e+08"),
            "modes", "-", "--count", "50000", input="chain: {n: 100000, m: 1, k: 1}\n")


@pytest.mark.parametrize("command, what", [("frf", "the frequency response"),
                                           ("estimate", "the hand methods")])
def test_dense_commands_refuse_a_large_system_before_its_matrices(assert_one_line_error, vib, command, what):
    # vib frf --response 1 computed the modes (12 s), then tried 10^5 × 10^5 dense matrices
    args = ("--response", "1", "--points", "10") if command == "frf" else ()
    refused(assert_one_line_error, vib, 1, (what, "100,000", "3,000"),
            command, "-", *args, input="chain: {n: 100000, m: 1, k: 1}\n")


# -- vib response --plot ----------------------------------------------------------------------

def test_response_plot_of_many_samples_is_drawn_in_constant_memory(vib, tmp_path):
    """The figure's envelope is built block by block: 10^6 samples took 0.1 GB at once before."""
    pytest.importorskip("matplotlib")
    png, csv = tmp_path / "x.png", tmp_path / "x.csv"
    result, peak = traced(vib, "response", "--samples", "1000000", "--plot", str(png), "-o", str(csv),
                          warm=("response", "--samples", "10", "--plot", str(png), "-o", str(csv)))
    assert result.exit_code == 0, result.stderr
    assert png.stat().st_size > 1000
    assert peak < 40 * MB, f"{peak / MB:.0f} MB"


def test_streamed_envelope_is_the_envelope_of_the_whole_series():
    from vibcli.output.figures import envelope, streamed_envelope

    rng = np.random.default_rng(7)
    for n, block, limit in [(10, 3, 20), (1000, 7, 100), (100_003, 4096, 2000), (54_321, 54_321, 999),
                            (2001, 1, 100)]:
        x = np.cumsum(rng.random(n))
        y = rng.normal(size=(n, 3))
        whole = envelope(x, y, limit)
        parts = streamed_envelope(((x[i:i + block], y[i:i + block]) for i in range(0, n, block)), n, limit)
        np.testing.assert_array_equal(parts[0], whole[0])
        np.testing.assert_array_equal(parts[1], whole[1])
