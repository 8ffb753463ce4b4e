"""An HTML page printed to PDF by headless Chromium (the browser's print, with the page's A4
``@page`` rule): what ``vib report -o FILE.pdf`` writes.

Chromium is found on the PATH (``chromium``, ``chromium-browser``, ``google-chrome``); its
profile, HOME and caches live in a temporary directory removed afterwards, and a run that takes
longer than ``timeout`` seconds is stopped.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from typing import IO

from ..errors import VibError

__all__ = ["BROWSERS", "browser", "html_to_pdf", "write_page"]

#: Program names tried on the PATH, in order.
BROWSERS = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")


def browser() -> str | None:
    """The path of a Chromium on the PATH, or None."""
    return next((path for name in BROWSERS if (path := shutil.which(name))), None)


def html_to_pdf(html: str, timeout: float = 120.0) -> bytes:
    """The PDF of an HTML page (str), as the browser prints it.

    Parameters
    ----------
    html : str
        A self-contained page (no external assets are fetched: the page is a local file).
    timeout : float
        Seconds before Chromium is stopped.

    Returns
    -------
    bytes
        The PDF document.

    Raises
    ------
    VibError
        No Chromium on the PATH, or it failed or produced no PDF.
    """
    program = browser()
    if program is None:
        raise VibError("a PDF is printed by Chromium, which is not on the PATH (apt-get install chromium); "
                       "or write the report as FILE.html and print it from a browser")
    # Short names: Chromium puts a Unix socket in its profile, whose path may not exceed 107 bytes.
    with tempfile.TemporaryDirectory(prefix="vib") as tmp:
        page, pdf = os.path.join(tmp, "report.html"), os.path.join(tmp, "report.pdf")
        with open(page, "w", encoding="utf-8") as f:
            f.write(html)
        env = {**os.environ, "HOME": tmp, "XDG_CONFIG_HOME": os.path.join(tmp, "config"),
               "XDG_CACHE_HOME": os.path.join(tmp, "cache"), "TMPDIR": tmp}
        command = [program, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                   "--no-first-run", "--disable-extensions", "--disable-background-networking",
                   f"--user-data-dir={tmp}/p", f"--print-to-pdf={pdf}", "--no-pdf-header-footer",
                   "file://" + page]
        try:
            done = subprocess.run(command, capture_output=True, timeout=timeout, env=env, cwd=tmp)
        except subprocess.TimeoutExpired:
            raise VibError(f"Chromium did not print the PDF within {timeout:g} s") from None
        if done.returncode != 0 or not os.path.exists(pdf):
            hint = " (a shorter TMPDIR may help: its socket path is too long)" if len(tmp) > 60 else ""
            raise VibError(f"Chromium could not print the PDF (exit {done.returncode}){hint}")
        with open(pdf, "rb") as f:
            return f.read()


def write_page(page: str, stream: IO[bytes], fmt: str, name: str = "") -> None:
    """Write an HTML page (``vib report``'s) as itself or, for ``pdf``, as headless Chromium prints
    it: the report entry of :data:`vibcli.output.artifacts.KINDS`."""
    stream.write(html_to_pdf(page) if fmt == "pdf" else page.encode("utf-8"))
