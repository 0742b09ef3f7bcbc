"""The user's text files (config, RAO tables, motion logs): read once, errors as ConfigError.

Files are UTF-8; a byte-order mark, as some spreadsheet programs write it, is accepted
(``utf-8-sig``). A file that is not UTF-8 text (binary, Latin-1) is refused in one line naming
the field and the byte where decoding failed, rather than a UnicodeDecodeError traceback. A
file larger than :data:`MAX_FILE_BYTES` is refused after reading that much, so that a device
without end (``/dev/zero``) or a mistaken multi-gigabyte file does not fill the memory.
"""

from __future__ import annotations

from pathlib import Path

from hcctrl.errors import ConfigError

# far above any file hcctrl reads (a 24 h motion log at 20 Hz is about 0.1 GB), far below the
# memory of the machines it runs on [bytes]
MAX_FILE_BYTES = 1 << 30
_CHUNK_BYTES = 1 << 20


def read_bytes(path: str | Path, field: str, what: str) -> bytes:
    """The bytes of a file of at most :data:`MAX_FILE_BYTES`.

    Parameters
    ----------
    path : str or Path
    field : str
        Config field or option named in errors, e.g. ``"--hindcast"``.
    what : str
        What the file should be, in words, e.g. ``"metocean file"``.

    Returns
    -------
    bytes

    Raises
    ------
    ConfigError
        The file cannot be read, or is larger than :data:`MAX_FILE_BYTES`.
    """
    chunks, size = [], 0
    try:
        with open(path, "rb") as fh:
            while size <= MAX_FILE_BYTES:
                chunk = fh.read(_CHUNK_BYTES)
                if not chunk:
                    return b"".join(chunks)
                chunks.append(chunk)
                size += len(chunk)
    except OSError as exc:
        raise ConfigError(field, str(path), f"expected a readable {what} ({exc.strerror})") from None
    raise ConfigError(field, str(path), f"expected a {what} of at most {MAX_FILE_BYTES / 2**20:g} "
                      "MiB (it is larger, or a device or pipe without end)")


def read_text(path: str | Path, field: str, what: str) -> str:
    """The text of a UTF-8 file (a leading byte-order mark dropped): :func:`read_bytes`
    (the same parameters, e.g. ``field="vessel.rao"``, ``what="CSV motion log"``), decoded.

    Raises
    ------
    ConfigError
        As :func:`read_bytes`, or the file is not UTF-8 text.
    """
    data = read_bytes(path, field, what)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ConfigError(field, str(path), f"expected a {what} in UTF-8 text (byte "
                          f"0x{exc.object[exc.start]:02x} at offset {exc.start} is not UTF-8; "
                          "a binary file, or another encoding such as Latin-1?)") from None
