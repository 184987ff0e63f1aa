"""The error family of kauthpy: every error names the file, line and element when known."""

from __future__ import annotations


class KauthpyError(Exception):
    """Base class: a problem the user can fix, reported as one line, never a traceback."""

    exit_code = 2

    def __init__(self, message: str, *, file: str | None = None, line: int | None = None,
                 element: str | None = None):
        super().__init__(message)
        self.message = message
        self.file = str(file) if file is not None else None
        self.line = line
        self.element = element

    def location(self) -> str:
        """Return 'file:line: <element>' with whatever parts are known."""
        parts = []
        if self.file:
            parts.append(self.file + (f":{self.line}" if self.line else ""))
        if self.element:
            parts.append(f"<{self.element}>")
        return " ".join(parts)

    def __str__(self) -> str:
        loc = self.location()
        return f"{loc}: {self.message}" if loc else self.message


class FormatError(KauthpyError):
    """A file is malformed or holds a value of the wrong kind."""


class MissingFileError(KauthpyError):
    """A referenced file cannot be found on the search path."""


class ModelError(KauthpyError):
    """A robot or obstacle model (URDF, mesh) is unusable."""


class MeshError(ModelError):
    """A mesh file does not parse."""


class ControlError(KauthpyError):
    """A control vector or control set does not fit the problem."""


class PlannerError(KauthpyError):
    """An unknown planner, parameter or parameter value."""


class QueryError(KauthpyError):
    """A query cannot be planned (e.g. init or goal in collision)."""


class NoSolutionError(KauthpyError):
    """The planner found no (valid) solution in time."""

    exit_code = 1


class WriteError(KauthpyError):
    """An output file cannot be written."""


class OverwriteError(WriteError):
    """The output file exists and overwriting was not allowed."""
