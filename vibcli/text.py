"""Quoting user text in one-line messages."""

from __future__ import annotations

import sys
from typing import Any

__all__ = ["one_line", "shown", "dotted", "key_text", "g6", "article", "to_ascii", "encode_for",
           "write_stderr_line"]

#: Longest user text quoted in a message (the rest is elided).
_SHOWN = 60


def one_line(text: str) -> str:
    r"""``text`` with line breaks and other control or invisible characters escaped.

    Messages quote names and values from the input: a key ``"a\nb"`` must not
    split a message over two lines (nor a ``\r`` move the cursor).
    """
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() else c.encode("unicode_escape").decode("ascii") for c in text)


def article(word: str) -> str:
    """``word`` after its indefinite article: ``a mass``, ``an acceleration``, ``an inertia``."""
    return f"{'an' if word[:1].lower() in 'aeiou' else 'a'} {word}"


def g6(x: float) -> str:
    """A number in a formula's text, to six significant figures (``%.6g``)."""
    return f"{x:.6g}"


def key_text(path) -> str:
    """A key path as the files and the messages write it: ``("springs", "k2", "k")`` →
    ``springs.k2.k`` (list indices as numbers: ``mass_matrix.0.0``)."""
    return ".".join(str(p) for p in path)


def dotted(name: str, count: int) -> str:
    """A coordinate's time derivative as the notes write it: ``count`` (1 or 2) dots over the last
    letter of its leading letters, after a body's prefix — ``x1`` → ``ẍ1``, ``rz`` → ``rz̈``,
    ``car.y`` → ``car.ÿ`` (one precomposed character where Unicode has it, else a combining mark)."""
    import unicodedata

    body, sep, coordinate = name.rpartition(".")
    if not coordinate:
        body, sep, coordinate = "", "", name
    end = 1
    while end < len(coordinate) and coordinate[end].isalpha():
        end += 1
    mark = "\u0307" if count == 1 else "\u0308"
    return body + sep + unicodedata.normalize("NFC", coordinate[:end] + mark) + coordinate[end:]


def shown(value: Any, limit: int = _SHOWN) -> str:
    """``value`` as text for a message: one line, at most ``limit`` characters."""
    text = one_line(str(value))
    if len(text) > limit:
        text = f"{text[:limit]}… ({len(text):,} characters)"
    return text


# ASCII stand-ins for the symbols vib prints, for a stream whose encoding cannot hold them
# (PYTHONIOENCODING=ascii, a C locale): "(ω/ω₀)⁴" → "(w/w0)^4", "─" → "-".
_SUPERSCRIPTS = "⁰¹²³⁴⁵⁶⁷⁸⁹⁻"
_ASCII = {
    **{ord(c): str(i) for i, c in enumerate("₀₁₂₃₄₅₆₇₈₉")},
    **{ord(c): t for c, t in {
        "ω": "w", "Ω": "W", "ζ": "zeta", "φ": "phi", "θ": "theta", "λ": "lambda", "σ": "sigma",
        "π": "pi", "μ": "u", "Δ": "D", "ψ": "psi", "∞": "inf", "√": "sqrt", "·": "*", "×": "x",
        "−": "-", "–": "-", "—": "-", "∠": "@", "≤": "<=", "≥": ">=", "≈": "~", "±": "+/-",
        "ẋ": "x'", "ẍ": "x''", "ẏ": "y'", "ÿ": "y''", "ż": "z'", "\u0307": "'", "\u0308": "''",
        "ᵀ": "^T", "ᵢ": "_i", "‖": "||", "…": "...", "°": "deg",
        "’": "'", "“": '"', "”": '"', "²": "^2", "³": "^3",
    }.items()},
}


def to_ascii(text: str) -> str:
    """``text`` with vib's symbols spelled in ASCII (superscript runs as ``^12``, box lines as ``-``)."""
    out: list[str] = []
    i = 0
    while i < len(text):
        c = text[i]
        if c in _SUPERSCRIPTS:
            j = i
            while j < len(text) and text[j] in _SUPERSCRIPTS:
                j += 1
            out.append("^" + "".join("0123456789-"[_SUPERSCRIPTS.index(d)] for d in text[i:j]))
            i = j
            continue
        if "\u2500" <= c <= "\u257f":  # box drawing
            out.append("|" if c in "│┃║" else "-")
        else:
            out.append(c.translate(_ASCII))
        i += 1
    return "".join(out)


def _json_escape(text: str) -> str:
    """Non-ASCII characters of a JSON text as \\u escapes (they occur only inside strings)."""
    out = []
    for c in text:
        code = ord(c)
        if code < 128:
            out.append(c)
        elif code < 0x10000:
            out.append(f"\\u{code:04x}")
        else:
            code -= 0x10000
            out.append(f"\\u{0xD800 + (code >> 10):04x}\\u{0xDC00 + (code & 0x3FF):04x}")
    return "".join(out)


def encode_for(text: str, encoding: str, *, json: bool = False) -> bytes:
    """``text`` encoded for a stream of ``encoding``; where it cannot hold a character, JSON is
    \\u-escaped (the same document) and other text spelled in ASCII (:func:`to_ascii`)."""
    try:
        return text.encode(encoding)
    except (UnicodeEncodeError, LookupError):
        pass
    if json:
        return _json_escape(text).encode("ascii")
    try:
        return to_ascii(text).encode(encoding, errors="replace")
    except LookupError:
        return to_ascii(text).encode("ascii", errors="replace")


def write_stderr_line(text: str) -> None:
    """One line on stderr, whatever its encoding (nothing if stderr is closed)."""
    stream = sys.stderr
    if stream is None:
        return
    data = encode_for(text + "\n", getattr(stream, "encoding", None) or "utf-8")
    try:
        stream.flush()
        buffer = getattr(stream, "buffer", None)
        if buffer is not None:
            buffer.write(data)
            buffer.flush()
        else:
            stream.write(data.decode("ascii", errors="replace"))
            stream.flush()
    except (OSError, ValueError):
        pass
