# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The one error type for bad user input (docs/contracts.md, "Bad input").

Raise ``InputError`` with a one-line message that names the file, key or value and the accepted
range. The command line turns it into that line on stderr and exit code 2, never a traceback.
"""


class InputError(ValueError):
    """Bad user input: a malformed file, an out-of-range parameter, a bad option value."""

    def __init__(self, message: str, where: str | None = None) -> None:
        """Build the error; ``where`` (a file:line or key) is prefixed to the message."""
        self.where = where
        super().__init__(f'{where}: {message}' if where else message)
