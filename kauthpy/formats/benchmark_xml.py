"""Kautham benchmark files (<Benchmark>): problems with planner aliases, run parameters, our sweeps.

Kautham's format (kautham-formats.md §5.1): one or more top-level `<Benchmark Name=...>` elements,
each with `<Problem File=... PlannerAlias=.../>` entries and `<Parameter Name=... Value=.../>`
settings (maxTime, maxMem, runCount, timeBetweenUpdates, displayProgress, saveConsoleOutput,
filename). Any other parameter name is refused, as Kautham refuses it ("Incorrect name").

kauthpy's extension (docs/benchmarking.md), children of a `<Problem>` that Kautham ignores:

    <Problem File="OMPL_RRTconnect.xml" PlannerAlias="RRTC">
      <Sweep Parameter="Range" Values="0.5 1 1.5 2"/>
    </Problem>
    <Problem File="OMPL_PRM.xml" PlannerAlias="PRM">
      <Samplers Values="random halton sdk gaussian"/>
      <Sweep Parameter="DistanceThreshold" Values="20 30 40 50"/>
    </Problem>

Several sweeps of one problem combine as a cross product (samplers first, then sweeps in file
order). Each `<Benchmark>` is one experiment with its own runCount. This module checks syntax,
numbers and files; whether a swept parameter exists for the planner, and its valid range, is
checked against the planner's parameter table when the benchmark is planned (kauthpy.bench).
"""

from __future__ import annotations

import math
import posixpath
import re
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

from ..errors import FormatError, MissingFileError
from .xmlio import MIN_TIME, children, decimal, nonfinite_word, parse_xml_bytes, tag
from ..fileio import regular

SAMPLER_KEY = "Sampler 0(r) 1(h) 2(sdk) 3(g)"
SAMPLER_LABELS = ("random", "halton", "sdk", "gaussian")
_SAMPLER_NAMES = {"random": 0, "r": 0, "halton": 1, "h": 1, "sdk": 2, "gaussian": 3, "g": 3,
                  "gauss": 3, "0": 0, "1": 1, "2": 2, "3": 3}

MAX_RUNS = 1_000_000      # runs of one experiment (a run's row id must fit SQLite's integers, and a human's patience)
PARAMETER_NAMES = ("maxTime", "maxMem", "runCount", "timeBetweenUpdates", "displayProgress",
                   "saveConsoleOutput", "filename")
DEFAULTS = {"maxTime": 5.0, "maxMem": 4096.0, "runCount": 100, "timeBetweenUpdates": 0.05,
            "displayProgress": False, "saveConsoleOutput": False, "filename": None}
_MAX_BYTES = 16 * 1024 * 1024
_DECL = re.compile(rb"^(\xef\xbb\xbf)?\s*<\?xml\b.*?\?>", re.S)
_ENCODING = re.compile(rb"""encoding\s*=\s*["']([A-Za-z0-9._-]+)["']""")
_WRAP = "kauthpy-benchmark-file"


@dataclass(frozen=True)
class SweepSpec:
    """One swept planner parameter: its Kautham key, the values (text) and their labels."""

    parameter: str
    values: tuple[str, ...]
    labels: tuple[str, ...]
    line: int
    element: str = "Sweep"          # "Sweep" | "Samplers"


@dataclass(frozen=True)
class ProblemEntry:
    """A <Problem File PlannerAlias> entry: the problem file (resolved), its alias and sweeps."""

    file: Path
    written: str                    # the File attribute as written
    alias: str                      # "" when the file gives none
    line: int
    sweeps: tuple[SweepSpec, ...] = ()


@dataclass(frozen=True)
class ExperimentSpec:
    """One <Benchmark> element: an OMPL experiment over its problems' planners."""

    name: str
    index: int                      # 0-based position in the file
    line: int
    problems: tuple[ProblemEntry, ...]
    max_time: float
    max_mem: float
    run_count: int
    time_between_updates: float
    display_progress: bool
    save_console_output: bool
    filename: str | None            # the log name (relative), None: kauthpy's default


@dataclass(frozen=True)
class BenchmarkSpec:
    """A benchmark file: its experiments in file order."""

    file: Path
    experiments: tuple[ExperimentSpec, ...]


_QUOTED = re.compile(r"<!--.*?-->|<!\[CDATA\[.*?\]\]>|<\?.*?\?>", re.S)   # comments, CDATA, processing instructions


def _wrapped(data: bytes, file: str) -> bytes:
    """The file's elements inside one synthetic root, line numbers unchanged."""
    m = _DECL.match(data)
    encoding = "utf-8"
    if m:
        enc = _ENCODING.search(m.group(0))
        if enc:
            encoding = enc.group(1).decode("ascii")
        body = data[m.end():]
        lead = b"\n" * m.group(0).count(b"\n")
    else:
        body = data[3:] if data.startswith(b"\xef\xbb\xbf") else data
        lead = b""
    try:
        text = body.decode(encoding)
    except (LookupError, UnicodeDecodeError) as exc:
        raise FormatError(f"cannot decode the file as {encoding}: {exc}", file=file, line=1) from None
    markup = _QUOTED.sub(lambda m: "\n" * m.group(0).count("\n"), text)   # a comment may mention a DOCTYPE
    if re.search(r"<!DOCTYPE", markup, re.I):
        raise FormatError("a DOCTYPE is not allowed in a benchmark file", file=file,
                          line=1 + lead.count(b"\n") + markup[:markup.upper().find("<!DOCTYPE")].count("\n"))
    return f"<{_WRAP}>".encode() + lead + text.encode("utf-8") + f"</{_WRAP}>".encode()


def _number(text: str, *, file: str, line: int, element: str, what: str) -> float:
    v = float("nan") if nonfinite_word(text) else decimal(text)
    if v is None:
        raise FormatError(f"{what}: expected a number, found {text!r}", file=file, line=line,
                          element=element) from None
    if not math.isfinite(v):
        raise FormatError(f"{what}: expected a finite number, found {text!r}", file=file, line=line,
                          element=element)
    return v


def _parameter_value(name: str, text: str, *, file: str, line: int):
    what = f"<Parameter Name='{name}'>"
    el = "Parameter"
    if name == "filename":
        p = PurePosixPath(text.replace("\\", "/"))
        if (not text or p.is_absolute() or ".." in p.parts or text.endswith(("/", "\\"))
                or text.replace("\\", "/").rsplit("/", 1)[-1] in ("", ".")):
            raise FormatError(f"{what}: expected a relative file name inside the output folder, "
                              f"found {text!r}", file=file, line=line, element=el)
        return posixpath.normpath(text.replace("\\", "/"))       # './a//b.log' and 'a/b.log' are one log
    if name in ("displayProgress", "saveConsoleOutput"):
        t = text.lower()
        if t in ("true", "1", "yes"):
            return True
        if t in ("false", "0", "no"):
            return False
        raise FormatError(f"{what}: expected true or false, found {text!r}", file=file, line=line,
                          element=el)
    v = _number(text, file=file, line=line, element=el, what=what)
    if name == "runCount":
        if v != int(v) or not 1 <= v <= MAX_RUNS:
            raise FormatError(f"{what}: expected a whole number of runs from 1 to {MAX_RUNS}, found {text!r}",
                              file=file, line=line, element=el)
        return int(v)
    if name in ("maxTime", "maxMem") and not v > 0:
        unit = "seconds" if name == "maxTime" else "MB"
        raise FormatError(f"{what}: expected a positive number of {unit}, found {text!r}", file=file,
                          line=line, element=el)
    if name == "maxTime" and v < MIN_TIME:
        raise FormatError(f"{what}: expected at least {MIN_TIME:g} seconds (OMPL counts microseconds), found "
                          f"{text!r}", file=file, line=line, element=el)
    if name == "timeBetweenUpdates" and v < 0:
        raise FormatError(f"{what}: expected a number >= 0, found {text!r}", file=file, line=line,
                          element=el)
    return v


_BENCHMARK_OWNED = ("Max Planning Time",)     # problem parameters a benchmark's own settings replace


def _sweep(el, file: str) -> SweepSpec:
    line = el.sourceline
    kind = tag(el)
    for a in el.attrib:
        allowed = ("Values",) if kind == "Samplers" else ("Parameter", "Values")
        if a not in allowed:
            raise FormatError(f"unknown attribute '{a}' (expected {', '.join(allowed)})", file=file,
                              line=line, element=kind)
    words = (el.get("Values") or "").replace(",", " ").split()
    if not words:
        raise FormatError("attribute 'Values' needs at least one value", file=file, line=line,
                          element=kind)
    if len(set(words)) != len(words):
        dup = next(w for w in words if words.count(w) > 1)
        raise FormatError(f"value {dup!r} is listed twice", file=file, line=line, element=kind)
    if kind == "Samplers":
        codes = []
        for w in words:
            if w.lower() not in _SAMPLER_NAMES:
                raise FormatError(f"unknown sampler {w!r} (expected random, halton, sdk, gaussian "
                                  "or 0, 1, 2, 3)", file=file, line=line, element=kind)
            codes.append(_SAMPLER_NAMES[w.lower()])
        if len(set(codes)) != len(codes):
            raise FormatError("a sampler is listed twice", file=file, line=line, element=kind)
        return SweepSpec(SAMPLER_KEY, tuple(str(c) for c in codes),
                         tuple(SAMPLER_LABELS[c] for c in codes), line, kind)
    param = (el.get("Parameter") or "").strip()
    if not param:
        raise FormatError("missing attribute 'Parameter' (a planner parameter, e.g. Range)",
                          file=file, line=line, element=kind)
    if param.lstrip("_") in _BENCHMARK_OWNED:
        raise FormatError(f"<Sweep Parameter={param!r}>: a benchmark runs every planner for its own maxTime (a "
                          "<Parameter Name=\"maxTime\">), as Kautham's does; sweeping the problem's "
                          f"{param!r} would change nothing", file=file, line=line, element=kind)
    seen: dict[float, str] = {}
    for w in words:
        v = _number(w, file=file, line=line, element=kind, what=f"<Sweep Parameter='{param}'> value")
        if v in seen:
            raise FormatError(f"values {seen[v]!r} and {w!r} are the same number", file=file, line=line,
                              element=kind)
        seen[v] = w
    if children(el) or (el.text or "").strip():
        raise FormatError(f"<{kind}> holds {'elements' if children(el) else 'text'}; it takes only its "
                          "attributes (one <Sweep> per parameter, side by side in the <Problem>)", file=file,
                          line=line, element=kind)
    return SweepSpec(param, tuple(words), tuple(words), line, kind)


def _problem(el, base: Path, file: str) -> ProblemEntry:
    line = el.sourceline
    for a in el.attrib:
        if a not in ("File", "PlannerAlias"):
            raise FormatError(f"unknown attribute '{a}' (expected File, PlannerAlias)", file=file,
                              line=line, element="Problem")
    written = (el.get("File") or "").strip()
    if not written:
        raise FormatError("missing attribute 'File'", file=file, line=line, element="Problem")
    path = Path(written) if Path(written).is_absolute() else base / written
    if not regular(path):
        raise MissingFileError(f"problem file '{written}' not found (looked for {path})", file=file,
                               line=line, element="Problem")
    alias = (el.get("PlannerAlias") or "").strip()
    if alias and (any(c in alias for c in "\n\r[]=;,") or alias != alias.strip()):
        raise FormatError(f"PlannerAlias {alias!r} may not contain newlines or any of [ ] = ; ,",
                          file=file, line=line, element="Problem")
    if (el.text or "").strip() or any((c.tail or "").strip() for c in children(el)):
        raise FormatError("text inside <Problem> (it holds only <Sweep> and <Samplers> elements)", file=file,
                          line=line, element="Problem")
    sweeps: list[SweepSpec] = []
    for c in children(el):
        if tag(c) not in ("Sweep", "Samplers"):
            raise FormatError(f"unknown element <{tag(c)}> in <Problem> (expected <Sweep> or "
                              "<Samplers>)", file=file, line=c.sourceline, element=tag(c))
        s = _sweep(c, file)
        prev = next((p for p in sweeps if p.parameter == s.parameter), None)
        if prev is not None:
            raise FormatError(f"parameter {s.parameter!r} is already swept on line {prev.line}",
                              file=file, line=s.line, element=s.element)
        sweeps.append(s)
    sweeps.sort(key=lambda s: s.element != "Samplers")
    return ProblemEntry(path.resolve(), written, alias, line, tuple(sweeps))


def _experiment(el, index: int, base: Path, file: str) -> ExperimentSpec:
    line = el.sourceline
    for a in el.attrib:
        if a != "Name":
            raise FormatError(f"unknown attribute '{a}' (expected Name)", file=file, line=line,
                              element="Benchmark")
    name = (el.get("Name") or "").strip() or "NO_NAME"
    if "\n" in name or "\r" in name:
        raise FormatError("Name may not contain a line break", file=file, line=line, element="Benchmark")
    problems: list[ProblemEntry] = []
    values = dict(DEFAULTS)
    seen: dict[str, int] = {}
    for c in children(el):
        t = tag(c)
        if t == "Problem":
            problems.append(_problem(c, base, file))
        elif t == "Parameter":
            pname = (c.get("Name") or "").strip()
            text = c.get("Value")
            if pname not in PARAMETER_NAMES:
                close = [n for n in PARAMETER_NAMES if n.lower() == pname.lower()]
                hint = f" (did you mean '{close[0]}'?)" if close else ""
                raise FormatError(f"<Parameter Name='{pname}'>: Incorrect name{hint}; valid names: "
                                  f"{', '.join(PARAMETER_NAMES)}", file=file, line=c.sourceline,
                                  element="Parameter")
            if text is None:
                raise FormatError(f"<Parameter Name='{pname}'>: missing attribute 'Value'",
                                  file=file, line=c.sourceline, element="Parameter")
            value = _parameter_value(pname, text.strip(), file=file, line=c.sourceline)
            if pname in seen:
                raise FormatError(f"<Parameter Name='{pname}'> is already given on line {seen[pname]}",
                                  file=file, line=c.sourceline, element="Parameter")
            seen[pname] = c.sourceline
            values[pname] = value
        else:
            raise FormatError(f"unknown element <{t}> in <Benchmark> (expected <Problem> or "
                              "<Parameter>)", file=file, line=c.sourceline, element=t)
    if not problems:
        raise FormatError("a <Benchmark> needs at least one <Problem File=... PlannerAlias=...>",
                          file=file, line=line, element="Benchmark")
    aliases: dict[str, int] = {}
    for p in problems:
        if p.alias and p.alias in aliases:
            raise FormatError(f"PlannerAlias '{p.alias}' is already used on line {aliases[p.alias]}; "
                              "each planner of an experiment needs its own alias", file=file,
                              line=p.line, element="Problem")
        if p.alias:
            aliases[p.alias] = p.line
    return ExperimentSpec(name, index, line, tuple(problems), float(values["maxTime"]),
                          float(values["maxMem"]), int(values["runCount"]),
                          float(values["timeBetweenUpdates"]), bool(values["displayProgress"]),
                          bool(values["saveConsoleOutput"]), values["filename"])


def parse_benchmark(path: str | Path) -> BenchmarkSpec:
    """Parse a Kautham benchmark file (one or more top-level <Benchmark> elements)."""
    p = Path(path)
    file = str(p)
    if not regular(p):
        raise MissingFileError("benchmark file not found", file=file)
    size = p.stat().st_size
    if size > _MAX_BYTES:
        raise FormatError(f"benchmark file is {size} bytes, larger than the {_MAX_BYTES} allowed",
                          file=file)
    root = parse_xml_bytes(_wrapped(p.read_bytes(), file), file)
    if (root.text or "").strip():
        raise FormatError("text outside any <Benchmark> element", file=file, line=1)
    base = p.resolve().parent
    experiments = []
    for el in children(root):
        if tag(el) != "Benchmark":
            raise FormatError(f"expected <Benchmark> elements, found <{tag(el)}>", file=file,
                              line=el.sourceline, element=tag(el))
        if (el.tail or "").strip():
            raise FormatError("text outside any <Benchmark> element", file=file, line=el.sourceline)
        experiments.append(_experiment(el, len(experiments), base, file))
    if not experiments:
        raise FormatError("no <Benchmark> element in the file", file=file, line=1)
    names: dict[str, int] = {}
    for e in experiments:
        if e.filename is None:
            continue
        key = e.filename.replace("\\", "/")
        if key in names:
            raise FormatError(f"log file '{e.filename}' is already written by the <Benchmark> on "
                              f"line {names[key]}; give each experiment its own 'filename'",
                              file=file, line=e.line, element="Benchmark")
        names[key] = e.line
    return BenchmarkSpec(p.resolve(), tuple(experiments))


__all__ = ["BenchmarkSpec", "ExperimentSpec", "PARAMETER_NAMES", "ProblemEntry", "SAMPLER_KEY",
           "SAMPLER_LABELS", "SweepSpec", "parse_benchmark"]
