"""The one exception type for invalid input, raised by the Python API and caught by the CLI."""

from __future__ import annotations


class ConfigError(ValueError):
    """Invalid configuration or command-line input.

    Parameters
    ----------
    field : str
        Dotted name of the offending field, e.g. ``"load.mass_kg"``.
    value : object
        The value that was given.
    allowed : str
        What would have been accepted, in words.
    """

    def __init__(self, field: str, value: object, allowed: str) -> None:
        self.field = field
        self.value = value
        self.allowed = allowed
        super().__init__(f"{field} = {value!r}: {allowed}")

    def __reduce__(self) -> tuple:
        # pickled by its fields (the message alone cannot rebuild it): an error raised in a
        # worker process reaches the CLI as the ConfigError it is
        return type(self), (self.field, self.value, self.allowed), self.__dict__
