"""Kautham/ktmpb tampconfig files (<Config>): problem files, initial state and one entry per grounded action.

Both dialects of kautham-formats.md §6.1 read the same way: Kautham's ktmpb files (`Regioncontrols`,
`Pose`, `Poseregion`, several `Grasptransf`) and the bartender seed's (`InitControls`/`GoalControls` on
every arm action, `Graspcontrols` without ids, extra children such as `ArmCont`). Known child tags are
matched case-insensitively; unknown children are kept as raw text with their line.

`<directory>`: a leading slash means "relative to the tree that holds `demos/`" (ktmpb prepends its ROS
share directory); we find that tree by walking up from the tampconfig's folder until `ancestor/directory`
is a folder. A relative directory is relative to the tampconfig; an empty one is the tampconfig's folder.
If it cannot be found, files are resolved beside the tampconfig and the spec carries a warning.
`Cont` and `controlfile` are resolved like Kautham: the Kautham problem's folder first, then `directory`.

Poses: `<Initial><Object>` holds x y z ax ay az θ (axis-angle, what ktmpb passes to setObstaclePos);
`<Pose>` holds 7 numbers whose orientation convention ktmpb reads as a quaternion (kept raw here; see
§6.1 [unsure]). `<Poseregion>` with 9 numbers is xmin xmax ymin ymax z + 4 orientation numbers (ktmpb
samples x, y uniformly); the 14-number variant of the counterABC file has no known meaning and is kept raw.

Matching a plan step to an entry (`TampConfigSpec.find_entry`). Tags compare case-insensitively with
`_`, `-` and blanks ignored; only entries with as many attributes as the step has arguments take part.
Each entry's *key order* is the order its attribute values are read in: when the caller gives the PDDL
parameter names, attribute keys are assigned to parameters by name (`robot`→`?rob`, `region_from`→
`?from`, `object`→`?obs`; the best one-to-one assignment, used only when it is the unique best), else
the document order (ktmpb's rule). Then, in this order:

1. an entry whose values in key order equal the arguments (case-insensitive);
2. the reverse move: an entry with both InitControls and GoalControls whose values equal the arguments
   with the from/to pair swapped (parameters named like from/to when known, else the last two) is
   returned with InitControls and GoalControls swapped and `reversed=True`;
3. entries whose key order was not fixed by names and whose values equal the arguments as a multiset
   (an alphabetical file without parameter names): one such entry is returned; two different ones, or a
   Move-like one that could serve the step forwards or in reverse, are an ambiguity error that asks for
   the parameter names;
4. otherwise an `EntryMatchError` naming the step and the 3 nearest entries (same tag first, then most
   shared arguments).
"""

from __future__ import annotations

import itertools
import math
import os
import re
from collections import Counter
from dataclasses import dataclass, field, replace
from pathlib import Path
from types import MappingProxyType
from typing import Iterable, Mapping

from ..errors import FormatError, KauthpyError
from ..fileio import not_regular, regular
from .resolve import SearchPath
from .xmlio import MAX_NUMBER, NUMBER, children, parse_xml, tag

_INT = re.compile(r"\+?\d+", re.ASCII)
_FROM_WORDS = frozenset({"from", "source", "src", "start", "init", "origin", "orig"})
_TO_WORDS = frozenset({"to", "target", "dest", "destination", "goal", "end"})
_MAX_NAMED_ARITY = 7


class EntryMatchError(KauthpyError):
    """A plan step has no tampconfig entry, or more than one entry could serve it."""


# --------------------------------------------------------------------------- issues

@dataclass(frozen=True)
class Issue:
    """One finding of a check: level 'error' or 'warning', a message and where it is."""

    level: str
    message: str
    file: str | None = None
    line: int | None = None
    element: str | None = None

    @classmethod
    def error(cls, message: str, *, file=None, line=None, element=None) -> "Issue":
        """An error finding."""
        return cls("error", message, None if file is None else str(file), line, element)

    @classmethod
    def warning(cls, message: str, *, file=None, line=None, element=None) -> "Issue":
        """A warning finding."""
        return cls("warning", message, None if file is None else str(file), line, element)

    @classmethod
    def from_error(cls, exc: KauthpyError, level: str = "error") -> "Issue":
        """Turn a KauthpyError into an Issue with its file, line and element."""
        return cls(level, exc.message, exc.file, exc.line, exc.element)

    def to_error(self) -> KauthpyError:
        """The same finding as a KauthpyError (for CheckReport.errors)."""
        return KauthpyError(self.message, file=self.file, line=self.line, element=self.element)

    def __str__(self) -> str:
        return str(self.to_error())


# --------------------------------------------------------------------------- model

@dataclass(frozen=True)
class FileRef:
    """A file named in <Problemfiles>: the text as written and the resolved path."""

    element: str
    text: str
    path: Path | None
    line: int | None = field(default=None, compare=False)


@dataclass(frozen=True)
class ProblemFiles:
    """<Problemfiles>: the PDDL domain and problem, the initial Kautham problem, directory, graspit."""

    pddl_domain: FileRef
    pddl_problem: FileRef
    kautham: FileRef
    directory: Path
    directory_text: str
    graspit: FileRef | None = None
    directory_line: int | None = field(default=None, compare=False)


@dataclass(frozen=True)
class InitialObject:
    """<Initial><Object name kthname>: PDDL name, Kautham obstacle name, pose x y z ax ay az θ."""

    name: str
    kthname: str
    pose: tuple[float, ...]
    line: int | None = field(default=None, compare=False)


@dataclass(frozen=True)
class InitialRobot:
    """<Initial><Robot name controlfile>: the control file to load and the robot's controls in it."""

    name: str
    control_file: str
    controls: tuple[float, ...]
    line: int | None = field(default=None, compare=False)


@dataclass(frozen=True)
class PoseRegion:
    """<Poseregion>: 9 numbers = xmin xmax ymin ymax z + 4 orientation numbers; other counts kept raw."""

    values: tuple[float, ...]
    line: int | None = field(default=None, compare=False)

    @property
    def is_box(self) -> bool:
        """True for the 9-number layout ktmpb samples from."""
        return len(self.values) == 9

    def _box(self) -> tuple[float, ...]:
        if not self.is_box:
            raise FormatError(f"this <Poseregion> has {len(self.values)} numbers; only the 9-number "
                              "layout (xmin xmax ymin ymax z + 4 orientation) has a known meaning",
                              line=self.line, element="Poseregion")
        return self.values

    @property
    def x_range(self) -> tuple[float, float]:
        """(xmin, xmax) of a 9-number region."""
        v = self._box()
        return v[0], v[1]

    @property
    def y_range(self) -> tuple[float, float]:
        """(ymin, ymax) of a 9-number region."""
        v = self._box()
        return v[2], v[3]

    @property
    def z(self) -> float:
        """The height of a 9-number region."""
        return self._box()[4]

    @property
    def orientation(self) -> tuple[float, ...]:
        """The 4 orientation numbers of a 9-number region, as written."""
        return self._box()[5:9]


@dataclass(frozen=True)
class RawChild:
    """A child of an entry that the reader does not know, kept as text (e.g. <ArmCont>, <Waypoints>)."""

    tag: str
    text: str
    attributes: tuple[tuple[str, str], ...] = ()
    line: int | None = field(default=None, compare=False)
    file: str | None = field(default=None, compare=False)

    def floats(self) -> tuple[float, ...]:
        """The text as whitespace-separated numbers (FormatError naming the bad token)."""
        return _numbers(self.text, file=self.file, line=self.line, element=self.tag)

    def rows(self) -> tuple[tuple[float, ...], ...]:
        """One tuple of numbers per non-empty line of the text (e.g. waypoints)."""
        out = []
        for k, row in enumerate(r for r in self.text.splitlines() if r.strip()):
            out.append(_numbers(row, file=self.file, line=self.line, element=self.tag,
                                what=f"row {k + 1} of <{self.tag}>"))
        return tuple(out)


def _frozen_map(d: Mapping | None = None) -> Mapping:
    return MappingProxyType(dict(d or {}))


@dataclass(frozen=True)
class ActionEntry:
    """One child of <Actions>: the PDDL action as written (tag), its grounding and its typed children."""

    tag: str
    attributes: tuple[tuple[str, str], ...]
    line: int | None = field(default=None, compare=False)
    file: str | None = field(default=None, compare=False)
    rob: int | None = None
    obj: str | None = None
    link: int | None = None
    cont: str | None = None
    init_controls: tuple[float, ...] | None = None
    goal_controls: tuple[float, ...] | None = None
    region_controls: tuple[float, ...] | None = None
    grasp_controls: Mapping[str, tuple[float, ...]] = field(default_factory=_frozen_map, hash=False)
    pose: tuple[float, ...] | None = None
    pose_region: PoseRegion | None = None
    grasp_transf: Mapping[str, tuple[float, ...]] = field(default_factory=_frozen_map, hash=False)
    extra: tuple[RawChild, ...] = ()
    child_lines: Mapping[str, int] = field(default_factory=_frozen_map, hash=False, compare=False)
    reversed: bool = False

    @property
    def args(self) -> tuple[str, ...]:
        """The attribute values in document order."""
        return tuple(v for _, v in self.attributes)

    @property
    def is_move_like(self) -> bool:
        """True when the entry has both InitControls and GoalControls (it may serve the reverse move)."""
        return self.init_controls is not None and self.goal_controls is not None

    def attr(self, key: str) -> str | None:
        """The value of attribute `key` (case-insensitive), or None."""
        for k, v in self.attributes:
            if k.casefold() == key.casefold():
                return v
        return None

    def child(self, name: str) -> RawChild | None:
        """The first unknown child called `name` (case-insensitive), or None."""
        for c in self.extra:
            if c.tag.casefold() == name.casefold():
                return c
        return None

    def line_of(self, child_tag: str) -> int | None:
        """The line of a known child (e.g. 'GoalControls' or 'Graspcontrols:topgrasp'), else the entry's."""
        return self.child_lines.get(child_tag.casefold(), self.line)

    def label(self) -> str:
        """The entry's start tag as written, e.g. <Move robot="TIAGO" region_from="A" region_to="B">."""
        attrs = "".join(f' {k}="{v}"' for k, v in self.attributes)
        return f"<{self.tag}{attrs}>" + (" (reversed)" if self.reversed else "")

    def error(self, message: str, child: str | None = None) -> FormatError:
        """A FormatError located at this entry (or at one of its known children)."""
        line = self.line_of(child) if child else self.line
        return FormatError(f"{self.label()}: {message}", file=self.file, line=line,
                           element=child or self.tag)


@dataclass(frozen=True)
class TampConfigSpec:
    """A parsed tampconfig file."""

    file: Path
    files: ProblemFiles
    objects: tuple[InitialObject, ...]
    robots: tuple[InitialRobot, ...]
    entries: tuple[ActionEntry, ...]
    warnings: tuple[str, ...] = ()

    @property
    def control_search(self) -> SearchPath:
        """Where Cont and controlfile are looked up: the Kautham problem's folder, then `directory`."""
        dirs = []
        if self.files.kautham.path is not None:
            dirs.append(self.files.kautham.path.parent)
        dirs.append(self.files.directory)
        uniq: list[Path] = []
        for d in dirs:
            d = Path(os.path.abspath(d))
            if d not in uniq:
                uniq.append(d)
        return SearchPath(tuple(uniq))

    def resolve_control(self, name: str) -> Path | None:
        """The control file `name` resolved like Kautham does, or None when it is not found."""
        return self.control_search.find(name)

    def require_control(self, name: str, *, line: int | None = None,
                        element: str = "Cont") -> Path:
        """Like resolve_control, but raise a MissingFileError naming the folders searched."""
        return self.control_search.require(name, file=str(self.file), line=line, element=element,
                                           what="control file")

    def entries_for(self, action: str) -> tuple[ActionEntry, ...]:
        """All entries whose tag names `action` (case-insensitive, `_`/`-` ignored)."""
        key = action_key(action)
        return tuple(e for e in self.entries if action_key(e.tag) == key)

    def find_entry(self, step, param_names: Iterable[str] | None = None) -> ActionEntry:
        """The entry for a plan step (name, *args): see the module docstring for the rule."""
        name, args = _split_step(step)
        params = None
        if param_names is not None:
            params = tuple(str(p).strip().lstrip("?") for p in param_names)
            if len(params) != len(args):
                raise EntryMatchError(f"plan step {_show_step(name, args)} has {len(args)} arguments "
                                      f"but {len(params)} parameter names were given", file=str(self.file))
        cands = [e for e in self.entries
                 if action_key(e.tag) == action_key(name) and len(e.attributes) == len(args)]
        ordered = [(e, _key_order(e, params)) for e in cands]
        want = _folded(args)
        for e, (values, _) in ordered:
            if values == want:
                return e
        rev = _reverse_args(args, params)
        if rev is not None:
            rwant = _folded(rev)
            for e, (values, _) in ordered:
                if e.is_move_like and values == rwant:
                    return _reversed(e)
        loose = [e for e, (_, named) in ordered if not named and sorted(_folded(e.args)) == sorted(want)]
        if loose:
            distinct: dict[tuple[str, ...], ActionEntry] = {}
            for e in loose:
                distinct.setdefault(_folded(e.args), e)
            first = loose[0]
            if len(distinct) == 1 and not (first.is_move_like and rev is not None
                                           and _folded(rev) != want):
                return first
            shown = " and ".join(f"{e.label()} (line {e.line})" for e in list(distinct.values())[:3])
            raise EntryMatchError(
                f"plan step {_show_step(name, args)} matches {shown} only with the attributes reordered"
                + (" (forwards or as the reverse move)" if first.is_move_like else "")
                + ", and the attribute order alone does not say which is meant; pass the PDDL domain's "
                "parameter names (find_entry(step, param_names=...)) or list the attributes in "
                "parameter order", file=str(self.file), element="Actions")
        tried_reverse = rev is not None and any(e.is_move_like for e, _ in ordered)
        raise EntryMatchError(self._nearest_message(name, args, tried_reverse),
                              file=str(self.file), element="Actions")

    def _nearest_message(self, name: str, args: tuple[str, ...], tried_reverse: bool) -> str:
        step = _show_step(name, args)
        if not self.entries:
            return f"no entry for plan step {step}: <Actions> is empty"
        want = Counter(_folded(args))

        def score(e: ActionEntry):
            shared = sum((Counter(_folded(e.args)) & want).values())
            return (action_key(e.tag) == action_key(name), shared)

        best = sorted(self.entries, key=lambda e: score(e), reverse=True)[:3]
        near = "; ".join(f"{e.label()} (line {e.line})" for e in best)
        extra = " (the reverse move was tried too)" if tried_reverse else ""
        return f"no entry for plan step {step}{extra}; nearest entries: {near}"


# --------------------------------------------------------------------------- matching helpers

def action_key(name: str) -> str:
    """Normalize an action name for comparison: case-folded, `_`, `-` and blanks removed."""
    return re.sub(r"[_\-\s]", "", str(name)).casefold()


def _folded(values) -> tuple[str, ...]:
    return tuple(str(v).strip().casefold() for v in values)


def _show_step(name: str, args) -> str:
    return "(" + " ".join([name, *args]) + ")"


def _split_step(step) -> tuple[str, tuple[str, ...]]:
    if hasattr(step, "name") and hasattr(step, "args"):
        return str(step.name), tuple(str(a) for a in step.args)
    if isinstance(step, str):
        parts = step.strip().strip("()").split()
    else:
        parts = [str(s) for s in step]
    if not parts:
        raise EntryMatchError("empty plan step")
    return parts[0], tuple(parts[1:])


def _tokens(s: str) -> list[str]:
    return [t for t in re.split(r"[^0-9a-z]+", s.casefold()) if t]


def _name_score(key: str, param: str) -> int:
    k, p = key.casefold(), param.casefold()
    if k == p:
        return 4
    kt, pt = _tokens(k), _tokens(p)
    if set(kt) & set(pt):
        return 3
    if any(a.startswith(b) or b.startswith(a) for a in kt for b in pt):
        return 2
    if any(len(os.path.commonprefix([a, b])) >= 2 for a in kt for b in pt):
        return 1
    return 0


def assign_keys(keys: tuple[str, ...], params: tuple[str, ...]) -> tuple[int, ...] | None:
    """Map attribute keys to parameter positions by name; None unless one assignment is the unique best."""
    n = len(keys)
    if n != len(params) or n == 0 or n > _MAX_NAMED_ARITY:
        return None
    table = [[_name_score(k, p) for p in params] for k in keys]
    best, best_perm, ties = -1, None, 0
    for perm in itertools.permutations(range(n)):
        s = sum(table[i][perm[i]] for i in range(n))
        if s > best:
            best, best_perm, ties = s, perm, 1
        elif s == best:
            ties += 1
    if best <= 0 or ties != 1:
        return None
    return best_perm


def _key_order(entry: ActionEntry, params: tuple[str, ...] | None) -> tuple[tuple[str, ...], bool]:
    """The entry's values in parameter order, and whether that order came from the names."""
    values = _folded(entry.args)
    if params is not None:
        perm = assign_keys(tuple(k for k, _ in entry.attributes), params)
        if perm is not None:
            out = [""] * len(values)
            for i, pos in enumerate(perm):
                out[pos] = values[i]
            return tuple(out), True
    return values, False


def _reverse_args(args: tuple[str, ...], params: tuple[str, ...] | None) -> tuple[str, ...] | None:
    if len(args) < 2:
        return None
    i, j = len(args) - 2, len(args) - 1
    if params is not None:
        fr = [k for k, p in enumerate(params) if set(_tokens(p)) & _FROM_WORDS]
        to = [k for k, p in enumerate(params) if set(_tokens(p)) & _TO_WORDS]
        if len(fr) == 1 and len(to) == 1 and fr != to:
            i, j = fr[0], to[0]
    out = list(args)
    out[i], out[j] = out[j], out[i]
    return tuple(out)


def _reversed(e: ActionEntry) -> ActionEntry:
    lines = dict(e.child_lines)
    a, b = lines.get("initcontrols"), lines.get("goalcontrols")
    if a is not None and b is not None:
        lines["initcontrols"], lines["goalcontrols"] = b, a
    return replace(e, init_controls=e.goal_controls, goal_controls=e.init_controls,
                   child_lines=_frozen_map(lines), reversed=True)


# --------------------------------------------------------------------------- reading

def _numbers(text: str | None, *, file, line, element: str, what: str | None = None) -> tuple[float, ...]:
    what = what or f"<{element}>"
    out = []
    for k, tok in enumerate((text or "").split()):
        if not NUMBER.fullmatch(tok):
            raise FormatError(f"{what}: value {k + 1} is {tok!r}, not a number", file=file, line=line,
                              element=element)
        v = float(tok)
        if not abs(v) <= MAX_NUMBER:
            raise FormatError(f"{what}: value {k + 1} ({tok!r}) is out of range (at most {MAX_NUMBER:g} in size)",
                              file=file, line=line, element=element)
        out.append(v)
    return tuple(out)


def _el_numbers(el, file: str, count: int | None = None, what: str | None = None) -> tuple[float, ...]:
    sub = children(el)
    if sub:
        raise FormatError(f"unexpected element <{tag(sub[0])}> inside <{tag(el)}>", file=file,
                          line=sub[0].sourceline, element=tag(sub[0]))
    vals = _numbers(el.text, file=file, line=el.sourceline, element=tag(el), what=what)
    if count is not None and len(vals) != count:
        raise FormatError(f"{what or '<' + tag(el) + '>'}: expected {count} numbers, found {len(vals)}",
                          file=file, line=el.sourceline, element=tag(el))
    return vals


def _el_text(el, file: str, label: str = "") -> str:
    sub = children(el)
    if sub:
        raise FormatError(f"unexpected element <{tag(sub[0])}> inside <{tag(el)}>", file=file,
                          line=sub[0].sourceline, element=tag(sub[0]))
    text = (el.text or "").strip()
    if not text:
        raise FormatError(f"{label}<{tag(el)}> is empty", file=file, line=el.sourceline,
                          element=tag(el))
    return text


def _el_int(el, file: str, label: str = "") -> int:
    text = _el_text(el, file, label)
    if not _INT.fullmatch(text):
        raise FormatError(f"{label}<{tag(el)}>: expected an integer >= 0, found {text!r}", file=file,
                          line=el.sourceline, element=tag(el))
    return int(text)


def _req_attr(el, name: str, file: str) -> str:
    v = el.get(name)
    if v is None or not v.strip():
        raise FormatError(f"<{tag(el)}>: missing attribute '{name}'", file=file, line=el.sourceline,
                          element=tag(el))
    return v.strip()


def resolve_directory(text: str, tampconfig: str | Path) -> Path | None:
    """Resolve <directory> as ktmpb means it (see the module docstring); None when not found."""
    base = Path(os.path.abspath(tampconfig)).parent
    text = text.strip()
    if not text:
        return base
    if text[0] in "/\\":
        rel = text.lstrip("/\\")
        for anc in (base, *base.parents):
            cand = anc / rel
            if cand.is_dir():
                return Path(os.path.abspath(cand))
        lit = Path(text)
        return Path(os.path.abspath(lit)) if lit.is_dir() else None
    cand = base / text
    return Path(os.path.abspath(cand)) if cand.is_dir() else None


def _problem_files(pf, file: str, cfg: Path, warnings: list[str]) -> ProblemFiles:
    found: dict[str, object] = {}
    for c in children(pf):
        key = tag(c).casefold()
        if key in ("pddldomain", "pddlproblem", "kautham", "directory", "graspit"):
            if key in found:
                raise FormatError(f"<{tag(c)}> appears twice in <Problemfiles>", file=file,
                                  line=c.sourceline, element=tag(c))
            found[key] = c
        else:
            warnings.append(f"{file}:{c.sourceline}: <{tag(c)}> in <Problemfiles> is not used")
    for key, shown in (("pddldomain", "pddldomain"), ("pddlproblem", "pddlproblem"),
                       ("kautham", "kautham"), ("directory", "directory")):
        if key not in found:
            raise FormatError(f"<Problemfiles> has no <{shown}> (expected pddldomain, pddlproblem, "
                              "kautham and directory, each with a name attribute)", file=file,
                              line=pf.sourceline, element="Problemfiles")
    d_el = found["directory"]
    d_text = d_el.get("name")
    if d_text is None:
        raise FormatError("<directory>: missing attribute 'name'", file=file, line=d_el.sourceline,
                          element="directory")
    directory = resolve_directory(d_text, cfg)
    if directory is None:
        warnings.append(f"{file}:{d_el.sourceline}: <directory name={d_text.strip()!r}> is not a folder "
                        "(a leading '/' is looked up walking up from the tampconfig); files are "
                        "resolved beside the tampconfig instead")
        directory = Path(os.path.abspath(cfg)).parent

    def ref(key: str, optional: bool = False) -> FileRef | None:
        el = found.get(key)
        if el is None:
            return None
        text = (el.get("name") or "").strip()
        if not text:
            if optional:
                return None
            raise FormatError(f"<{tag(el)}>: missing or empty attribute 'name'", file=file,
                              line=el.sourceline, element=tag(el))
        p = Path(text) if os.path.isabs(text) and Path(text).exists() else directory / text.lstrip("/\\")
        return FileRef(tag(el), text, Path(os.path.abspath(p)), el.sourceline)

    return ProblemFiles(ref("pddldomain"), ref("pddlproblem"), ref("kautham"), directory,
                        d_text.strip(), ref("graspit", optional=True), d_el.sourceline)


def _initial(states, file: str, warnings: list[str]):
    objects, robots = [], []
    for st in children(states):
        if tag(st).casefold() != "initial":
            warnings.append(f"{file}:{st.sourceline}: <{tag(st)}> in <States> is not used")
            continue
        for c in children(st):
            key = tag(c).casefold()
            if key == "object":
                name = _req_attr(c, "name", file)
                kth = _req_attr(c, "kthname", file)
                twin = next((o for o in objects if o.name.casefold() == name.casefold()), None)
                if twin is not None:
                    raise FormatError(f"<Object name={name!r}> appears twice in <Initial> (lines {twin.line} "
                                      f"and {c.sourceline})", file=file, line=c.sourceline, element="Object")
                pose = _el_numbers(c, file, 7, f"<Object name={name!r}> pose (x y z ax ay az angle)")
                objects.append(InitialObject(name, kth, pose, c.sourceline))
            elif key == "robot":
                name = _req_attr(c, "name", file)
                cf = _req_attr(c, "controlfile", file)
                robots.append(InitialRobot(name, cf, _el_numbers(c, file, what=f"<Robot name={name!r}> "
                                                                 "controls"), c.sourceline))
            else:
                warnings.append(f"{file}:{c.sourceline}: <{tag(c)}> in <Initial> is not used")
    return tuple(objects), tuple(robots)


_SINGLE = {"rob", "obj", "link", "cont", "initcontrols", "goalcontrols", "regioncontrols", "pose",
           "poseregion"}


def _grasp_transform(values: tuple[float, ...], what: str, el, file: str,
                     warnings: list[str]) -> tuple[float, ...]:
    """x y z and the unit quaternion of a <Grasptransf> (a zero quaternion is an error)."""
    norm = math.sqrt(sum(v * v for v in values[3:]))
    if norm < 1e-9:
        raise FormatError(f"{what}: the quaternion qx qy qz qw is zero (no rotation has it)", file=file,
                          line=el.sourceline, element=tag(el))
    if abs(norm - 1.0) > 1e-3:
        warnings.append(f"{file}:{el.sourceline}: {what}: the quaternion's norm is {norm:g}, not 1; "
                        "it is normalized")
    return (*values[:3], *(v / norm for v in values[3:]))


def _entry(el, file: str, warnings: list[str]) -> ActionEntry:
    label = "<" + tag(el) + "".join(f' {k}="{v}"' for k, v in el.attrib.items()) + ">"
    kw: dict[str, object] = {}
    lines: dict[str, int] = {}
    grasps: dict[str, tuple[float, ...]] = {}
    transf: dict[str, tuple[float, ...]] = {}
    extra: list[RawChild] = []
    counts = Counter()
    for c in children(el):
        t = tag(c)
        key = t.casefold()
        if key in _SINGLE:
            if key in lines:
                raise FormatError(f"{label}: <{t}> appears twice (lines {lines[key]} and {c.sourceline})",
                                  file=file, line=c.sourceline, element=t)
            lines[key] = c.sourceline
        what = f"{label} <{t}>"
        if key == "rob":
            kw["rob"] = _el_int(c, file, label + " ")
        elif key == "link":
            kw["link"] = _el_int(c, file, label + " ")
        elif key == "obj":
            kw["obj"] = _el_text(c, file, label + " ")
        elif key == "cont":
            kw["cont"] = _el_text(c, file, label + " ")
        elif key in ("initcontrols", "goalcontrols", "regioncontrols"):
            kw[{"initcontrols": "init_controls", "goalcontrols": "goal_controls",
                "regioncontrols": "region_controls"}[key]] = _el_numbers(c, file, what=what)
        elif key == "pose":
            kw["pose"] = _el_numbers(c, file, 7, what)
        elif key == "poseregion":
            vals = _el_numbers(c, file, what=what)
            if len(vals) not in (9, 14):
                raise FormatError(f"{what}: expected 9 numbers (xmin xmax ymin ymax z + 4 orientation) "
                                  f"or the 14 of Kautham's counterABC file, found {len(vals)}",
                                  file=file, line=c.sourceline, element=t)
            kw["pose_region"] = PoseRegion(vals, c.sourceline)
        elif key in ("graspcontrols", "grasptransf"):
            counts[key] += 1
            gid = (c.get("grasp") or "").strip() or str(counts[key])
            store = grasps if key == "graspcontrols" else transf
            if gid in store:
                raise FormatError(f"{label}: two <{t}> with grasp {gid!r}", file=file, line=c.sourceline,
                                  element=t)
            shown = f"{what} grasp {gid!r}"
            if key == "grasptransf":
                store[gid] = _grasp_transform(_el_numbers(c, file, 7, f"{shown} (x y z qx qy qz qw)"),
                                              shown, c, file, warnings)
            else:
                store[gid] = _el_numbers(c, file, None, shown)
            lines[f"{key}:{gid.casefold()}"] = c.sourceline
        else:
            extra.append(RawChild(t, (c.text or "") if not children(c) else
                                  "".join(c.itertext()), tuple(c.attrib.items()), c.sourceline, file))
    return ActionEntry(tag(el), tuple((k, v.strip()) for k, v in el.attrib.items()), el.sourceline, file,
                       grasp_controls=_frozen_map(grasps), grasp_transf=_frozen_map(transf),
                       extra=tuple(extra), child_lines=_frozen_map(lines), **kw)


def _one(root, name: str, file: str, required: bool):
    found = [c for c in children(root) if tag(c).casefold() == name.casefold()]
    if len(found) > 1:
        raise FormatError(f"<{name}> appears twice in <Config>", file=file, line=found[1].sourceline,
                          element=name)
    if not found and required:
        raise FormatError(f"<Config> has no <{name}>", file=file, line=root.sourceline, element="Config")
    return found[0] if found else None


def parse_tampconfig(path: str | Path) -> TampConfigSpec:
    """Read a tampconfig file (either dialect) into a TampConfigSpec; FormatError names file and line."""
    file = str(path)
    root = parse_xml(path, "tampconfig file")
    if tag(root) != "Config":
        raise FormatError(f"expected root element <Config>, found <{tag(root)}>", file=file,
                          line=root.sourceline)
    warnings: list[str] = []
    pf = _one(root, "Problemfiles", file, True)
    files = _problem_files(pf, file, Path(path), warnings)
    states = _one(root, "States", file, False)
    objects, robots = _initial(states, file, warnings) if states is not None else ((), ())
    actions = _one(root, "Actions", file, True)
    entries = tuple(_entry(c, file, warnings) for c in children(actions))
    if not entries:
        warnings.append(f"{file}:{actions.sourceline}: <Actions> has no entries")
    for c in children(root):
        if tag(c).casefold() not in ("problemfiles", "states", "actions"):
            warnings.append(f"{file}:{c.sourceline}: <{tag(c)}> in <Config> is not used")
    return TampConfigSpec(Path(path), files, objects, robots, entries, tuple(warnings))


# --------------------------------------------------------------------------- checking

def _vectors(e: ActionEntry):
    for name, attr in (("InitControls", "init_controls"), ("GoalControls", "goal_controls"),
                       ("Regioncontrols", "region_controls")):
        v = getattr(e, attr)
        if v is not None:
            yield name, name.casefold(), v
    for gid, v in e.grasp_controls.items():
        yield f"Graspcontrols grasp={gid!r}", f"graspcontrols:{gid.casefold()}", v


def _vector_issues(what: str, values, n: int, cntr: Path, *, file: str, line, element: str) -> list[Issue]:
    out = []
    if len(values) != n:
        out.append(Issue.error(f"{what} has {len(values)} values but its control file {cntr.name} has "
                               f"{n} controls", file=file, line=line, element=element))
    bad = [(k, v) for k, v in enumerate(values) if not 0.0 <= v <= 1.0]
    if bad:
        k, v = bad[0]
        out.append(Issue.error(f"{what}: control {k + 1} is {v:g}, outside [0, 1]", file=file, line=line,
                               element=element))
    return out


def check_tampconfig(spec: TampConfigSpec) -> list[Issue]:
    """Structural checks: named files exist, control files parse and every control vector fits its file."""
    from .controls_xml import parse_controls

    file = str(spec.file)
    issues = [Issue.warning(w) for w in spec.warnings]
    f = spec.files
    for ref in (f.pddl_domain, f.pddl_problem, f.kautham):
        if ref.path is None or not regular(ref.path):
            kind = not_regular(ref.path) if ref.path is not None else None
            found = f"{ref.path} is {kind}, not a file" if kind else f"file not found ({ref.path})"
            issues.append(Issue.error(f"<{ref.element} name={ref.text!r}>: {found}",
                                      file=file, line=ref.line, element=ref.element))
    if f.graspit is not None and (f.graspit.path is None or not regular(f.graspit.path)):
        issues.append(Issue.warning(f"<graspit name={f.graspit.text!r}>: no such file (GraspIt! is not "
                                    "used by kauthpy)", file=file, line=f.graspit.line, element="graspit"))
    sizes: dict[str, int | KauthpyError] = {}

    def size_of(name: str, line, element: str) -> tuple[Path | None, int | None]:
        path = spec.resolve_control(name)
        if path is None:
            dirs = ", ".join(str(d) for d in spec.control_search.dirs)
            issues.append(Issue.error(f"control file {name!r} not found (searched: {dirs})", file=file,
                                      line=line, element=element))
            return None, None
        key = str(path)
        if key not in sizes:
            try:
                parsed = parse_controls(path)
                sizes[key] = len(parsed.names)
                issues.extend(Issue.warning(w) for w in parsed.warnings)
            except KauthpyError as exc:
                sizes[key] = exc
                issues.append(Issue.from_error(exc))
        n = sizes[key]
        return (path, n) if isinstance(n, int) else (path, None)

    for r in spec.robots:
        path, n = size_of(r.control_file, r.line, "Robot")
        if n is not None:
            issues.extend(_vector_issues(f"<Robot name={r.name!r}> controls", r.controls, n, path,
                                         file=file, line=r.line, element="Robot"))
    owner: dict[str, InitialObject] = {}
    for o in spec.objects:
        first = owner.setdefault(o.kthname, o)
        if first is not o:
            issues.append(Issue.error(f"<Object name={o.name!r}> and <Object name={first.name!r}> (line "
                                      f"{first.line}) both name the Kautham obstacle {o.kthname!r}; each "
                                      "PDDL object needs an obstacle of its own", file=file, line=o.line,
                                      element="Object"))
    seen: dict[tuple, ActionEntry] = {}
    for e in spec.entries:
        region = e.pose_region
        if region is not None and region.is_box:
            for axis, (lo, hi) in (("x", region.x_range), ("y", region.y_range)):
                if lo > hi:
                    issues.append(Issue.warning(f"{e.label()} <Poseregion>: {axis}min {lo:g} is above "
                                                f"{axis}max {hi:g}; the region is read as [{hi:g}, {lo:g}]",
                                                file=file, line=e.line_of("poseregion"), element="Poseregion"))
        key = (action_key(e.tag), _folded(e.args))
        if key in seen:
            issues.append(Issue.warning(f"{e.label()} repeats the entry at line {seen[key].line}; the first "
                                        "one is used", file=file, line=e.line, element=e.tag))
        else:
            seen[key] = e
        vectors = list(_vectors(e))
        if e.cont is None:
            if vectors:
                issues.append(Issue.warning(f"{e.label()} has control vectors but no <Cont>; their length "
                                            "is not checked", file=file, line=e.line, element=e.tag))
            continue
        path, n = size_of(e.cont, e.line_of("cont"), "Cont")
        if n is None:
            continue
        for what, lkey, values in vectors:
            issues.extend(_vector_issues(f"{e.label()} <{what}>", values, n, path, file=file,
                                         line=e.line_of(lkey), element=what.split()[0]))
    return issues

