"""A benchmark's plan: experiments x planner configurations (sweeps expanded) x runs, with derived seeds.

Planning turns a parsed benchmark file into planner configurations (each `<Problem>` with its
own planner parameters, expanded by its sweeps) and jobs whose seeds derive from the base
seed alone, so a run's result does not depend on where or when it runs.
"""

from __future__ import annotations

import dataclasses
import hashlib
import itertools
import json
import warnings
from dataclasses import dataclass
from pathlib import Path

from ..errors import KauthpyError, PlannerError
from ..formats.benchmark_xml import SAMPLER_KEY, BenchmarkSpec, ExperimentSpec, ProblemEntry, parse_benchmark
from ..formats.problem_xml import ProblemSpec, parse_problem
from .layout import log_name_problem, nested


SEED_RULE = "run seed = 1 + sha256('seed/experiment/planner/run') mod (2^31 - 1)"


# --------------------------------------------------------------------------- the plan

@dataclass(frozen=True)
class PlannerConfig:
    """One planner configuration of an experiment: a problem entry with one point of its sweeps."""

    label: str                          # alias plus swept values, e.g. RRTC[Range=0.5]
    name: str                           # the planner's name in the log and database
    planner: str                        # Kautham planner name (omplRRTConnect)
    problem_file: Path                  # the file whose <Planner> section it uses
    overrides: tuple[tuple[str, str], ...]   # swept parameters (Kautham key, value text)
    settings: tuple[str, ...]           # "key = value" lines: the effective parameters
    line: int


@dataclass(frozen=True)
class Experiment:
    """One <Benchmark> element, planned."""

    spec: ExperimentSpec
    scene_file: Path                    # the first problem: robots, obstacles, controls, query
    configs: tuple[PlannerConfig, ...]
    log_name: str
    notes: tuple[str, ...] = ()


@dataclass(frozen=True)
class BenchmarkPlan:
    """Everything needed to run a benchmark file, before any run."""

    file: Path
    experiments: tuple[Experiment, ...]
    models: tuple[str, ...]
    resolution: str
    digest: str
    restarts: bool = True               # omplRRT's restarts (motion/restarts.py); False: one tree, as Kautham

    @property
    def db_name(self) -> str:
        """The database file name: the benchmark file's stem."""
        return self.file.stem + ".db"

    def total_runs(self) -> int:
        """Runs the plan asks for."""
        return sum(len(e.configs) * e.spec.run_count for e in self.experiments)


@dataclass(frozen=True)
class Job:
    """One run: which experiment and configuration, the run index and its seed."""

    experiment: int
    config: int
    run: int
    seed: int
    time_limit: float
    max_mem: float
    console: bool = False      # keep the run's console output (its experiment's saveConsoleOutput)

    @property
    def key(self) -> tuple[int, int, int]:
        return (self.experiment, self.config, self.run)


def derive_seed(base: int, experiment: int, planner: str, run: int) -> int:
    """The seed of one run, from the base seed only (independent of the order of execution)."""
    h = hashlib.sha256(f"{base}/{experiment}/{planner}/{run}".encode()).digest()
    return 1 + int.from_bytes(h[:8], "big") % (2**31 - 1)


def value_text(v) -> str:
    """A parameter value as the log and settings print it: 3, 0.5, or auto for None."""
    if v is None:
        return "auto"
    f = float(v)
    return str(int(f)) if f.is_integer() and abs(f) < 1e15 else repr(f)


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _scene_key(spec: ProblemSpec) -> tuple:
    ents = tuple((e.kind, e.file, e.scale, e.home, tuple(sorted(e.limits.items())), e.weight_se3,
                  e.kautham_name, e.collision) for e in spec.robots + spec.obstacles)
    q = spec.query
    query = (tuple((k, v) for k, v, _ in q.samples), q.init_obs,
             tuple((n, a, b) for n, a, b, _ in q.robot_controls),
             tuple((n, a) for n, a, _ in q.obstacle_controls))
    return ents, spec.robot_controls, spec.obstacle_controls, query, tuple(
        (a.robot, a.link, a.obstacle) for a in spec.attached)


def _sweep_points(entry: ProblemEntry) -> list[tuple[tuple[str, str, str], ...]]:
    """Every combination of the entry's sweeps: tuples of (key, value, label-part)."""
    axes = []
    for s in entry.sweeps:
        short = "Sampler" if s.parameter == SAMPLER_KEY else s.parameter
        axes.append([(s.parameter, v, f"{short}={lab}") for v, lab in zip(s.values, s.labels)])
    return list(itertools.product(*axes)) if axes else [()]


def _configs(exp: ExperimentSpec, file: str, notes: list[str], restarts: bool) -> list[PlannerConfig]:
    from ..motion.params import MIN_RANGE, KauthpyWarning, param_specs, resolve_params
    from ..motion.registry import get_planner
    from ..motion.restarts import applies

    out: list[PlannerConfig] = []
    labels: dict[str, int] = {}
    for entry in exp.problems:
        spec = parse_problem(entry.file)
        pname = spec.planner.name
        try:
            get_planner(pname)
        except PlannerError as e:
            raise PlannerError(f"{entry.written}: {e.message}", file=file, line=entry.line,
                               element="Problem") from None
        specs = param_specs(pname)
        for s in entry.sweeps:
            if s.parameter == SAMPLER_KEY and SAMPLER_KEY not in specs:
                raise PlannerError(f"<Samplers>: {pname} ({entry.written}) has no sampler parameter; "
                                   "only the PRM planners choose a sampler", file=file, line=s.line,
                                   element=s.element)
            for v in s.values:
                try:
                    resolved = resolve_params(pname, {s.parameter: v}, strict=True)
                    if 0 < (resolved.get("Range") or 1.0) < MIN_RANGE:     # too small in any space
                        raise PlannerError(f"{pname}: Range {v} is too small: no Kautham control space is "
                                           f"small enough for a Range below {MIN_RANGE:g}")
                except PlannerError as e:
                    raise PlannerError(e.message, file=file, line=s.line, element=s.element) from None
        file_params = {k: v for k, v, _ in spec.planner.params}
        alias = entry.alias or (pname[4:] if pname.startswith("ompl") else pname)
        for point in _sweep_points(entry):
            overrides = tuple((k, v) for k, v, _ in point)
            label = alias + ("[" + ",".join(lab for _, _, lab in point) + "]" if point else "")
            if label in labels:
                raise PlannerError(f"planner name '{label}' is already used on line {labels[label]}; "
                                   "give the problems distinct PlannerAlias values", file=file,
                                   line=entry.line, element="Problem")
            labels[label] = entry.line
            merged = dict(file_params)
            merged.update(overrides)
            merged["_Max Planning Time"] = exp.max_time
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always", KauthpyWarning)
                try:
                    eff = resolve_params(pname, merged, strict=False)
                except PlannerError as e:
                    raise PlannerError(f"{entry.written}: {e.message}", file=file, line=entry.line,
                                       element="Problem") from None
            for w in caught:
                msg = f"{entry.written}: {w.message}"
                if msg not in notes:
                    notes.append(msg)
            settings = (f"planner = {pname}", f"planner file = {entry.written}") + tuple(
                f"{k} = {value_text(v)}" for k, v in eff.items())
            if applies(pname, True):                            # omplRRT: say whether it restarts
                settings += (f"restarts = {int(restarts)}",)
            out.append(PlannerConfig(label, "geometric_" + label, pname, entry.file, overrides,
                                     settings, entry.line))
    return out


def plan_benchmark(spec: BenchmarkSpec | str | Path, *, models: tuple[str, ...] = (),
                   resolution: str = "default", max_time: float | None = None,
                   run_count: int | None = None, restarts: bool = True) -> BenchmarkPlan:
    """Plan a benchmark file (or parsed spec): configurations, log names and the digest."""
    if resolution not in ("default", "kautham"):
        raise KauthpyError(f"resolution must be 'default' or 'kautham', found {resolution!r}")
    if not isinstance(spec, BenchmarkSpec):
        spec = parse_benchmark(spec)
    file = str(spec.file)
    exps = []
    used_logs: set[str] = set()
    for e in spec.experiments:
        if max_time is not None or run_count is not None:
            e = dataclasses.replace(e, max_time=float(max_time) if max_time is not None else e.max_time,
                                    run_count=int(run_count) if run_count is not None else e.run_count)
        notes: list[str] = []
        configs = _configs(e, file, notes, bool(restarts))
        scene = parse_problem(e.problems[0].file)
        for entry in e.problems[1:]:
            if _scene_key(parse_problem(entry.file)) != _scene_key(scene):
                notes.append(f"{entry.written}: its robots, obstacles, controls or query differ from "
                             f"those of {e.problems[0].written}; like Kautham, kauthpy benchmarks every "
                             "planner of an experiment on the first problem's scene and query")
        if e.filename:
            log = e.filename
        else:
            log = spec.file.stem + (f"_{e.index + 1}" if len(spec.experiments) > 1 else "") + ".log"
        problem = log_name_problem(log)
        if problem:
            raise KauthpyError(f"the log name {log!r} {problem}; give 'filename' another name", file=file,
                               line=e.line, element="Benchmark")
        clash = nested([*used_logs, log])
        if clash:
            raise KauthpyError(f"the log names {clash[0]!r} and {clash[1]!r} cannot both be written (the first "
                               "would be a file and a folder)", file=file, line=e.line, element="Benchmark")
        if log in used_logs:
            raise KauthpyError(f"two experiments would write the log {log}; give them 'filename' "
                               "parameters", file=file, line=e.line, element="Benchmark")
        used_logs.add(log)
        exps.append(Experiment(e, e.problems[0].file, tuple(configs), log, tuple(notes)))
    ident = {"scheme": "kauthpy-benchmark-1", "resolution": resolution, "experiments": [
        {"name": x.spec.name, "index": x.spec.index, "max_time": x.spec.max_time,
         "max_mem": x.spec.max_mem, "scene": _sha256(x.scene_file),
         "configs": [[c.name, c.planner, list(c.settings), _sha256(c.problem_file)] for c in x.configs]}
        for x in exps]}
    digest = "sha256:" + hashlib.sha256(json.dumps(ident, sort_keys=True).encode()).hexdigest()
    return BenchmarkPlan(spec.file, tuple(exps), tuple(str(m) for m in models), resolution, digest,
                         bool(restarts))


def jobs_of(plan: BenchmarkPlan, seed: int) -> list[Job]:
    """Every run of the plan, planner by planner as OMPL runs them, with its derived seed."""
    out = []
    for ei, e in enumerate(plan.experiments):
        for ci, c in enumerate(e.configs):
            for r in range(e.spec.run_count):
                out.append(Job(ei, ci, r, derive_seed(seed, ei, c.name, r), e.spec.max_time,
                               e.spec.max_mem, bool(e.spec.save_console_output)))
    return out


