"""IPC plan files: sequential `(pick tiago redcan counterb)` lines and temporal `0.000: (a x) [2.000]`.

Both forms accept `;` comments, any letter case (names come back in lower case), blank lines,
POPF-style `0.00000: (...)  [1.00000]` and `1: (...)` step numbers. This is what Fast Downward's
`sas_plan`, Kairos and Kautham's `.ff` files hold.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from ..errors import FormatError


@dataclass(frozen=True)
class GroundAction:
    """One grounded step: the action schema's name and its object arguments, in lower case."""

    name: str
    args: tuple[str, ...] = ()

    def __post_init__(self):
        object.__setattr__(self, "name", str(self.name).lower())
        object.__setattr__(self, "args", tuple(str(a).lower() for a in self.args))

    def __str__(self) -> str:
        return f"({' '.join((self.name,) + self.args)})"

    @classmethod
    def parse(cls, text: str) -> "GroundAction":
        """`(pick tiago can1 countera)` (parentheses optional) -> GroundAction."""
        words = text.strip().strip("()").split()
        if not words:
            raise FormatError(f"expected an action such as (move r a b), found {text!r}")
        return cls(words[0], tuple(words[1:]))


@dataclass(frozen=True)
class TimedAction:
    """A step of a temporal plan: start time, action, duration (None when the file gives none)."""

    start: float
    action: GroundAction
    duration: float | None = None

    @property
    def end(self) -> float:
        return self.start + (self.duration or 0.0)


@dataclass(frozen=True)
class Plan:
    """A plan: `actions` in execution order; `timed` holds the schedule of a temporal plan."""

    actions: tuple[GroundAction, ...] = ()
    timed: tuple[TimedAction, ...] = ()
    cost: float | None = None

    @property
    def temporal(self) -> bool:
        return bool(self.timed)

    @property
    def makespan(self) -> float | None:
        return max((t.end for t in self.timed), default=0.0) if self.timed else None

    def __len__(self) -> int:
        return len(self.actions)

    @classmethod
    def sequential(cls, actions, cost: float | None = None) -> "Plan":
        """A plan of one action after the other."""
        return cls(tuple(actions), (), cost)

    @classmethod
    def schedule(cls, timed, cost: float | None = None) -> "Plan":
        """A temporal plan from TimedActions (ordered by start time)."""
        timed = tuple(sorted(timed, key=lambda t: t.start))
        return cls(tuple(t.action for t in timed), timed, cost)


_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_TIMED = re.compile(rf"^\s*({_NUM})\s*:\s*\(([^()]*)\)\s*(?:\[\s*({_NUM})\s*\])?\s*\)?\s*$")
_STEP = re.compile(rf"^\s*(?:(\d+)\s*:\s*)?\(([^()]*)\)\s*(?:\[\s*({_NUM})\s*\])?\s*$")
_COST = re.compile(rf"cost\s*=\s*({_NUM})", re.IGNORECASE)


def parse_plan(text: str, file: str | None = None) -> Plan:
    """Parse a sequential or temporal IPC plan (the two forms may not be mixed)."""
    seq: list[GroundAction] = []
    timed: list[TimedAction] = []
    cost = None
    for number, raw in enumerate(text.splitlines(), 1):
        line, _, comment = raw.partition(";")
        m = _COST.search(comment)
        if m and cost is None:
            cost = float(m.group(1))
        if not line.strip():
            continue
        m = _TIMED.match(line)
        if m and not seq:
            duration = float(m.group(3)) if m.group(3) else None
            timed.append(TimedAction(float(m.group(1)), GroundAction.parse(m.group(2)), duration))
            continue
        m = _STEP.match(line)
        if m and not timed and m.group(2).strip():
            seq.append(GroundAction.parse(m.group(2)))
            continue
        what = ("a step like (move r a b)" if not timed else "a step like 0.000: (move r a b) [1.000]")
        if (seq and _TIMED.match(line)) or (timed and _STEP.match(line)):
            what = "the same plan form on every line (sequential or temporal, not both)"
        raise FormatError(f"plan syntax: expected {what}, found {line.strip()!r}",
                          file=file, line=number)
    return Plan.schedule(timed, cost) if timed else Plan.sequential(seq, cost)


def load_plan(path: str | Path) -> Plan:
    """Read a plan file (sas_plan, *.ff, a Kairos output...)."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8-sig")
    except FileNotFoundError:
        from ..errors import MissingFileError
        raise MissingFileError(f"no such plan file: {p}", file=str(p)) from None
    return parse_plan(text, str(p))


def _num(v: float) -> str:
    return f"{v:.3f}"


def write_plan(plan: Plan) -> str:
    """IPC text of a plan: temporal lines when it has a schedule, else one action per line."""
    if plan.temporal:
        lines = [f"{_num(t.start)}: {t.action}" + (f" [{_num(t.duration)}]" if t.duration is not None
                                                    else "") for t in plan.timed]
    else:
        lines = [str(a) for a in plan.actions]
    if plan.cost is not None:
        lines.append(f"; cost = {plan.cost:g}")
    return "\n".join(lines) + ("\n" if lines else "")
