"""The exit statuses: each value of ExitStatus is what vib exits with in its case."""

from __future__ import annotations

import signal

from vibcli.cli.status import ExitStatus, signalled


def test_the_statuses_are_the_documented_numbers():
    assert [int(s) for s in ExitStatus] == [0, 1, 2, 70, 128, 130, 141]
    assert signalled(signal.SIGTERM) == 143 and signalled(signal.SIGINT) == ExitStatus.INTERRUPTED


def test_bad_data_is_an_error_and_a_bad_option_a_usage_error(run, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("masses: {m1: -1}\nsprings: {k1: {between: [ground, m1], k: 1}}\n", encoding="utf-8")
    assert run("modes", str(bad)).exit_code == ExitStatus.ERROR
    assert run("modes", "--format", "nope").exit_code == ExitStatus.USAGE
    assert run("modes", "--format", "csv").exit_code == ExitStatus.SUCCESS
