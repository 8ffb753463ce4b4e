"""Output files: all or nothing, atomic replacement, special files, and the fast CSV writer.

Every command writes through one :class:`Outputs` transaction: each ``-o``/``--plot`` file and
standard output are first written to temporary places (a temporary file beside the target; for
stdout a spooled buffer that rolls over to an unlinked temporary file), and only when the whole
command has succeeded are the temporary files renamed into place and stdout written.  An error, a
full disk, Ctrl-C or a termination signal therefore never leaves a partial file or a partial
stdout (an existing file is left as it was).  What the command has to say goes through the
transaction too: its notes on stdout ("wrote FILE: ...", :meth:`Outputs.note`) and its warnings
on stderr (:meth:`Outputs.warn`) are printed once every file is in place, never when it fails.

Targets (:func:`resolve_target`):

* a regular file (or a new name) is replaced atomically (rename of the temporary file);
* a symbolic link is followed: its target is replaced, the link is kept;
* a character device, FIFO or socket (``/dev/null``, a named pipe) is opened and written
  directly, never replaced;
* a path that is this process's standard output or error (``/dev/stdout``, ``/proc/self/fd/1``,
  or the file the shell redirected stdout to) is written through that descriptor.

Numbers are formatted by orjson (Rust, the Ryu algorithm): the shortest text that reads back as
the same float64, about 8× faster than ``numpy.savetxt``; a small block (``vib modes``'s) to the
same text in Python (:func:`float_text`), which spares the start-up orjson's import and json's.
"""

from __future__ import annotations

import io
import os
import stat
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from typing import IO, Literal, cast

from ..text import encode_for, one_line, write_stderr_line

__all__ = ["Target", "resolve_target", "check_output_path", "Outputs", "orjson_module", "SPOOL_MEMORY"]

#: Bytes of stdout kept in memory before the spool rolls over to an unlinked temporary file.
SPOOL_MEMORY = 16 * 2**20
_NAME_MAX = 255



@dataclass(frozen=True)
class Target:
    """Where an output path really goes.

    ``kind``: ``"file"`` (atomic replacement of ``path``, symlinks resolved), ``"special"``
    (a device, FIFO or socket: written directly) or ``"fd"`` (this process's descriptor ``fd``).
    """

    kind: str
    path: str
    fd: int | None = None


def _same_file(a: os.stat_result, b: os.stat_result) -> bool:
    return (a.st_dev, a.st_ino) == (b.st_dev, b.st_ino)


def _fd_stat(fd: int) -> os.stat_result | None:
    try:
        return os.fstat(fd)
    except OSError:
        return None


def resolve_target(path: str) -> Target:
    """What writing ``path`` means (see the module docstring)."""
    try:
        st = os.stat(path)  # follows symlinks
    except OSError:
        st = None
    if st is not None:
        for fd in (1, 2):
            own = _fd_stat(fd)
            if own is not None and _same_file(st, own) and (
                    not stat.S_ISREG(st.st_mode) or _is_fd_alias(path, fd)):
                return Target("fd", path, fd)
        if not stat.S_ISREG(st.st_mode):
            return Target("special", path)
    real = os.path.realpath(path) if os.path.islink(path) else path
    return Target("file", real)


def _is_fd_alias(path: str, fd: int) -> bool:
    """Whether ``path`` names descriptor ``fd`` itself (/dev/stdout, /proc/self/fd/1, /dev/fd/1),
    rather than the regular file it happens to be redirected to."""
    aliases = {1: ("/dev/stdout",), 2: ("/dev/stderr",)}[fd]
    norm = os.path.normpath(path)
    return norm in aliases or norm in (f"/dev/fd/{fd}", f"/proc/self/fd/{fd}", f"/proc/{os.getpid()}/fd/{fd}")


def _identity(path: str) -> os.stat_result | None:
    try:
        return os.stat(path)
    except OSError:
        return None


def check_output_path(path: str | None, inputs: Sequence[str | None] = ()) -> str | None:
    """Why ``path`` cannot be written (a one-line message), or None when it is fine.

    ``inputs`` are the command's input files (``"-"``: standard input, compared by inode with
    the file it was redirected from).  Refused: a directory, a name ending in ``/``, a missing or
    unwritable folder, a name longer than the file system allows, an input file.
    """
    if path is None or path == "-":
        return None
    shown = one_line(path)
    if path == "":
        return "the file name is empty"
    if path.endswith(os.sep) or os.path.isdir(path):
        return f"'{shown}' is a directory" if os.path.isdir(path) else f"'{shown}' names a directory"
    target = resolve_target(path)
    if target.kind == "file":
        folder, name = os.path.split(target.path)
        if len(os.fsencode(name)) > _NAME_MAX:
            return f"'{shown}': file name too long ({len(os.fsencode(name))} bytes; at most {_NAME_MAX})"
        folder = folder or "."
        if not os.path.isdir(folder):
            return f"directory '{one_line(folder)}' does not exist"
        if not os.access(folder, os.W_OK):
            return f"directory '{one_line(folder)}' is not writable"
    mine = _identity(path)
    if mine is not None:
        for source in inputs:
            if source is None:
                continue
            theirs = _fd_stat(0) if source == "-" else _identity(source)
            if theirs is not None and stat.S_ISREG(theirs.st_mode) and _same_file(mine, theirs):
                what = "standard input's file" if source == "-" else "the input file"
                return f"'{shown}' is {what}; refusing to overwrite it"
    return None


def _mode_for(target: str) -> int:
    try:
        return os.stat(target).st_mode & 0o7777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def _named(error: OSError, name: str) -> OSError:
    """``error`` naming ``name`` (the path as the user gave it) when it names no file, or only
    the temporary one."""
    if error.filename is None or str(error.filename).endswith(".tmp"):
        error.filename = name
        error.filename2 = None
    return error


class _NamedFileIO(io.FileIO):
    """A file whose write errors (a full disk) name the output as the user gave it, not the
    temporary file it is written to."""

    def __init__(self, fd: int, name: str) -> None:
        super().__init__(fd, "r+", closefd=True)
        self.shown = name

    def write(self, data) -> int:
        try:
            return super().write(data)
        except OSError as error:
            raise _named(error, self.shown) from None


class _Pending:
    """One output being prepared: a temporary file (regular targets) or a spool (the others).

    ``name``: the path as the user gave it (``-o NAME``), which every error names.
    """

    def __init__(self, target: Target, name: str) -> None:
        self.target = target
        self.name = name
        self.tmp: str | None = None
        if target.kind == "file":
            folder = os.path.dirname(target.path) or "."
            # ".<name>.XXXXXXXX.tmp", the name cut so the whole stays within NAME_MAX
            base = os.path.basename(target.path)
            while len(os.fsencode(base)) > 200:
                base = base[:-1]
            import tempfile

            fd, self.tmp = tempfile.mkstemp(dir=folder, prefix=f".{base}.", suffix=".tmp")
            self.stream: IO[bytes] = io.BufferedRandom(_NamedFileIO(fd, name))
        else:
            self.stream = cast("IO[bytes]", _Spool())  # a binary stream by its methods

    def close(self) -> None:
        """Flush a temporary file to its disk (where a full disk shows): the first step of a commit."""
        if self.target.kind == "file" and not self.stream.closed:
            try:
                self.stream.close()
                assert self.tmp is not None  # a file's output is in its temporary file until committed
                os.chmod(self.tmp, _mode_for(self.target.path))
            except OSError as error:
                raise _named(error, self.name) from None

    def commit(self) -> None:
        """Put the output in place: rename the temporary file, or write the spool to its target."""
        try:
            if self.target.kind == "file":
                self.close()
                assert self.tmp is not None
                os.replace(self.tmp, self.target.path)
                self.tmp = None
                return
            self.stream.seek(0)
            if self.target.kind == "fd":
                assert self.target.fd is not None  # an "fd" target names its descriptor
                _copy_to_std(self.stream, self.target.fd)
            else:
                with open(self.target.path, "wb", buffering=0) as out:
                    _copy_to_fd(self.stream, out.fileno())
            self.stream.close()
        except OSError as error:
            raise _named(error, self.name) from None

    def discard(self) -> None:
        try:
            self.stream.close()
        except OSError:
            pass
        if self.tmp is not None:
            try:
                os.unlink(self.tmp)
            except OSError:
                pass
            self.tmp = None


class _Spool:
    """A binary buffer in memory that moves to an unlinked temporary file past ``SPOOL_MEMORY``
    (tempfile's SpooledTemporaryFile, without importing tempfile for the common small output)."""

    def __init__(self) -> None:
        self._file: IO[bytes] = io.BytesIO()
        self._on_disk = False

    def write(self, data: bytes) -> int:
        written = self._file.write(data)
        if not self._on_disk and self._file.tell() > SPOOL_MEMORY:
            import tempfile

            assert isinstance(self._file, io.BytesIO)  # in memory until now
            disk = tempfile.TemporaryFile()
            disk.write(self._file.getvalue())
            self._file, self._on_disk = disk, True
        return written

    def flush(self) -> None:
        self._file.flush()

    def seek(self, offset: int, whence: int = 0) -> int:
        return self._file.seek(offset, whence)

    def tell(self) -> int:
        return self._file.tell()

    def read(self, size: int = -1) -> bytes:
        return self._file.read(size)

    def close(self) -> None:
        self._file.close()

    def writable(self) -> bool:
        return True

    def seekable(self) -> bool:
        return True


def _copy_to_std(source: IO[bytes], fd: int) -> None:
    """Copy to this process's stdout (fd 1) or stderr (fd 2), through Python's stream."""
    stream = sys.stdout if fd == 1 else sys.stderr
    if stream is None:
        import errno

        raise OSError(errno.EBADF, f"standard {'output' if fd == 1 else 'error'} is closed")
    stream.flush()
    buffer = getattr(stream, "buffer", None)
    while True:
        chunk = source.read(1 << 20)
        if not chunk:
            break
        if buffer is not None:
            buffer.write(chunk)
        else:
            stream.write(chunk.decode(getattr(stream, "encoding", None) or "utf-8", errors="replace"))
    (buffer or stream).flush()


def _copy_to_fd(source: IO[bytes], fd: int) -> None:
    while True:
        chunk = source.read(1 << 20)
        if not chunk:
            return
        view = memoryview(chunk)
        while view:
            written = os.write(fd, view)
            view = view[written:]


class deferred_signals:  # noqa: N801 - a context manager: ``with deferred_signals():``
    """Within the block, SIGINT/SIGTERM/SIGHUP/SIGQUIT are held and delivered when it ends.

    For what must not be interrupted halfway: the commit of the outputs (all renamed, or none),
    and the first import of orjson (an exception raised by a signal handler while its native
    module initializes crashes the interpreter, a segmentation fault in orjson 3.8).
    """

    _NAMES = ("SIGINT", "SIGTERM", "SIGHUP", "SIGQUIT")

    def __enter__(self) -> None:
        import signal

        self._held: list[int] = []
        self._previous = {}
        try:
            for name in self._NAMES:
                if hasattr(signal, name):
                    signum = getattr(signal, name)
                    self._previous[signum] = signal.signal(signum, lambda n, frame: self._held.append(n))
        except ValueError:  # not the main thread: nothing to hold
            self._previous = {}

    def __exit__(self, *exc: object) -> Literal[False]:
        import signal

        for signum, handler in self._previous.items():
            signal.signal(signum, handler)
        for signum in self._held[:1]:
            signal.raise_signal(signum)  # now, to the handler that was in place
        return False


def orjson_module():
    """orjson, imported with the signals held (see :class:`deferred_signals`)."""
    import sys as _sys

    if "orjson" not in _sys.modules:
        with deferred_signals():
            import orjson  # noqa: F401
    return _sys.modules["orjson"]


# Temporary files of the transactions under way, removed by the signal handlers (_signals).
_LIVE: list[_Pending] = []


def discard_all() -> None:
    """Remove every temporary output file of this process (on a signal; idempotent)."""
    while _LIVE:
        _LIVE.pop().discard()


class Outputs:
    """A transaction over a command's outputs: ``-o`` files, plots, standard output, and what the
    command has to say on stdout and stderr.

    >>> with Outputs() as out:            # doctest: +SKIP
    ...     out.stdout().write(b"t,x\\n")
    ...     out.file("response.csv").write(b"...")
    ...     out.note("wrote response.csv")
    ...                                   # renamed into place, then stdout written, on success

    On an exception inside the block (or while committing) nothing is written: no file, no
    message on stdout, no warning; every temporary file is removed.  The one error line is the
    caller's.
    """

    def __init__(self) -> None:
        self._pending: list[_Pending] = []
        self._stdout: _Pending | None = None
        self._warnings: list[str] = []

    def __enter__(self) -> Outputs:
        return self

    def __exit__(self, kind, error, tb) -> Literal[False]:
        if kind is None:
            self.commit()
        else:
            self.discard()
        return False

    def _open(self, target: Target, name: str) -> _Pending:
        pending = _Pending(target, name)
        self._pending.append(pending)
        _LIVE.append(pending)
        return pending

    def stdout(self) -> IO[bytes]:
        """A binary stream whose content goes to standard output on commit."""
        if sys.stdout is None:
            import errno

            raise OSError(errno.EBADF, "standard output is closed")
        if self._stdout is None:
            self._stdout = self._open(Target("fd", "<stdout>", 1), "standard output")
        return self._stdout.stream

    def file(self, path: str | None) -> IO[bytes]:
        """A binary stream for ``path`` (None or ``"-"``: standard output)."""
        if path is None or path == "-":
            return self.stdout()
        return self._open(resolve_target(path), one_line(path)).stream

    def note(self, line: str) -> None:
        """A line for standard output about what the command wrote ("wrote FILE: ..."), printed
        with stdout on commit (never if the command, or the writing of its files, fails)."""
        encoding = getattr(sys.stdout, "encoding", None) or "utf-8"
        self.stdout().write(encode_for(line + "\n", encoding))

    def warn(self, message: str) -> None:
        """A ``Warning:`` line for stderr, printed on commit (not if the command fails)."""
        if message not in self._warnings:
            self._warnings.append(message)

    def commit(self) -> None:
        """Put every output in place, then write stdout and the warnings (signals held meanwhile).

        In the order of what can fail: the temporary files are flushed to disk (a full disk), the
        special targets written (a device, a pipe: /dev/full fails here), the files renamed into
        place, standard output written (with -o /dev/stdout's, and the notes); only then the
        warnings on stderr.  A failure leaves no file (before the renames) and prints nothing:
        no note, no warning; the one error line is the caller's.
        """
        with deferred_signals():
            self._commit()

    def _commit(self) -> None:
        files = [p for p in self._pending if p.target.kind == "file"]
        special = [p for p in self._pending if p.target.kind == "special"]
        streams = [p for p in self._pending if p.target.kind == "fd" and p is not self._stdout]
        if self._stdout is not None:
            streams.append(self._stdout)
        try:
            for pending in files:
                pending.close()
            for pending in (*special, *files):
                pending.commit()
                _LIVE.remove(pending)
            for pending in streams:
                pending.commit()
                _LIVE.remove(pending)
            for message in self._warnings:
                write_stderr_line(f"Warning: {message}")
            self._warnings.clear()
        except BaseException:
            self.discard()
            raise
        self._pending.clear()
        self._stdout = None

    def discard(self) -> None:
        """Remove every temporary file and forget the messages (nothing of the command is printed)."""
        for pending in self._pending:
            pending.discard()
            if pending in _LIVE:
                _LIVE.remove(pending)
        self._pending.clear()
        self._stdout = None
        self._warnings.clear()
