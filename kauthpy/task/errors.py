"""Errors of the task-planning layer; each names the planner and what happened."""

from __future__ import annotations

from ..errors import KauthpyError, NoSolutionError, PlannerError


class TaskPlannerError(KauthpyError):
    """A task planner could not be run to an answer."""

    def __init__(self, message: str, *, planner: str | None = None, log: str = "", **kw):
        super().__init__(message, **kw)
        self.planner = planner
        self.log = log


class UnknownTaskPlannerError(PlannerError):
    """No task planner has that name."""


class PlannerNotFoundError(TaskPlannerError):
    """The planner's executable or package is not installed."""


class PlannerCrashError(TaskPlannerError):
    """The planner process died or exited with a code that means an internal error."""

    def __init__(self, message: str, *, returncode: int | None = None, **kw):
        super().__init__(message, **kw)
        self.returncode = returncode


class PlannerTimeoutError(TaskPlannerError):
    """The planner did not answer within the time limit (it and its children were killed)."""

    exit_code = 1

    def __init__(self, message: str, *, pgid: int | None = None, **kw):
        super().__init__(message, **kw)
        self.pgid = pgid


class PlannerMemoryError(TaskPlannerError):
    """The planner ran out of memory."""

    exit_code = 1


class UnsupportedFeaturesError(TaskPlannerError):
    """The task uses PDDL features the planner does not support; the message holds a table."""


class UnsolvableTaskError(NoSolutionError):
    """The planner proved (or, incompletely, found) that the goal cannot be reached."""


class InvalidPlanError(KauthpyError):
    """A plan fails validation against its domain and problem."""

    def __init__(self, message: str, *, issues: tuple = (), **kw):
        super().__init__(message, **kw)
        self.issues = tuple(issues)
