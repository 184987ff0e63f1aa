"""Benchmark reports from the database alone: the console table, PNG plots and an HTML page.

Per planner configuration: runs, solved % (exact, re-validated solutions), the median and
quartiles of the solve time over every run (unsolved runs count with the time they used) and of
the simplified path length over the solved runs. Plots per experiment: box plots of time and of
length per planner and parameter value, and the success-rate bars.
"""

from __future__ import annotations

import base64
import io
import json
import math
import re
import sqlite3
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from sqlite_utils.db import NotFoundError

from ..fileio import atomic_write_bytes, atomic_write_text
from .layout import PLOT_DIR, REPORT_NAME
from .store import BenchmarkStore, StoreError, only_database, settings_lines


@dataclass(frozen=True)
class Quartiles:
    """Median and quartiles of a sample (NaN when empty)."""

    q1: float
    median: float
    q3: float
    n: int

    @classmethod
    def of(cls, values) -> "Quartiles":
        """Quartiles of the finite values."""
        v = np.array([x for x in values if x is not None and math.isfinite(x)], dtype=float)
        if v.size == 0:
            return cls(math.nan, math.nan, math.nan, 0)
        q1, med, q3 = np.percentile(v, [25, 50, 75])
        return cls(float(q1), float(med), float(q3), int(v.size))

    def text(self, digits: int = 4) -> str:
        """'median [q1, q3]' or '-'."""
        if self.n == 0:
            return "-"

        def show(v: float) -> str:
            return f"{v:.{digits}f}" if abs(v) < 1e6 else f"{v:.{digits}g}"
        return f"{show(self.median)} [{show(self.q1)}, {show(self.q3)}]"


@dataclass(frozen=True)
class PlannerSummary:
    """The statistics of one planner configuration in one experiment."""

    name: str                       # as in the database (geometric_...)
    label: str                      # without the geometric_ prefix
    alias: str                      # the label without the sweep part
    point: str                      # the sweep part ('Range=0.5'), '' without a sweep
    settings: tuple[str, ...]
    runs: int
    solved: int
    crashed: int
    times: tuple[float, ...]
    lengths: tuple[float, ...]
    time: Quartiles
    length: Quartiles

    @property
    def solved_pct(self) -> float:
        """Solved runs in percent (NaN without runs)."""
        return 100.0 * self.solved / self.runs if self.runs else math.nan


@dataclass(frozen=True)
class ExperimentSummary:
    """One experiment's configurations and its bookkeeping."""

    index: int
    name: str
    log_file: str
    run_count: int
    time_limit: float
    memory_limit: float
    seed: str
    hostname: str
    cpu: str
    date: str
    total_time: float
    benchmark_file: str
    planners: tuple[PlannerSummary, ...] = field(default_factory=tuple)

    @property
    def slug(self) -> str:
        """A file-name-safe identifier of the experiment."""
        return f"e{self.index + 1}_" + (re.sub(r"[^A-Za-z0-9_-]+", "_", self.name).strip("_") or "experiment")


def _label_parts(name: str) -> tuple[str, str, str]:
    label = name[len("geometric_"):] if name.startswith("geometric_") else name
    m = re.fullmatch(r"(.*?)\[(.*)\]", label)
    return (label, m.group(1), m.group(2)) if m else (label, label, "")


def _cpu_model(cpuinfo: str | None) -> str:
    lines = (cpuinfo or "").splitlines()
    model = next((ln.split(":", 1)[1].strip() for ln in lines if ln.startswith("Model name")),
                 lines[0] if lines else "unknown CPU")
    cpus = next((ln.split(":", 1)[1].strip() for ln in lines if ln.startswith("CPU(s):")), "")
    return model + (f", {cpus} CPUs" if cpus else "")


def summarize(store: BenchmarkStore) -> list[ExperimentSummary]:
    """Statistics of every experiment and planner configuration in a database."""
    out = []
    db = store.db
    for e in db.query("SELECT * FROM experiments ORDER BY id"):
        planners = []
        for name, pid in json.loads(e["planners"] or "[]"):
            cfg = db["plannerConfigs"].get(pid)
            rows = list(db.query("SELECT solved, status, time, simplified_solution_length FROM runs "
                                 "WHERE experimentid=? AND plannerid=? ORDER BY run_index, id",
                                 (e["id"], pid)))
            times = tuple(float(r["time"]) for r in rows if r["time"] is not None)
            lengths = tuple(float(r["simplified_solution_length"]) for r in rows
                            if r["solved"] and r["simplified_solution_length"] is not None)
            label, alias, point = _label_parts(name)
            planners.append(PlannerSummary(
                name, label, alias, point, settings_lines(cfg["settings"]), len(rows),
                sum(1 for r in rows if r["solved"]), sum(1 for r in rows if r["status"] == 7),
                times, lengths, Quartiles.of(times), Quartiles.of(lengths)))
        cpu = _cpu_model(e["cpuinfo"])
        out.append(ExperimentSummary(int(e["experiment_index"]), e["name"], e["log_file"],
                                     int(e["runcount"]), float(e["timelimit"]), float(e["memorylimit"]),
                                     str(e["seed"]), e["hostname"], cpu, e["date"], float(e["totaltime"]),
                                     e["benchmark_file"], tuple(planners)))
    return out


def summary_table(summaries: list[ExperimentSummary]) -> str:
    """The console table: per planner, runs, solved %, time and length median [quartiles]."""
    lines = []
    for s in summaries:
        lines.append(f"experiment '{s.name}' ({s.log_file}): maxTime {s.time_limit:g} s, "
                     f"{s.run_count} runs per planner")
        w = max([len("planner")] + [len(p.label) for p in s.planners])
        head = (f"  {'planner':<{w}}  {'runs':>4}  {'solved':>7}  {'time [s]: median [q1, q3]':<28}  "
                "length: median [q1, q3]")
        lines.append(head)
        for p in s.planners:
            pct = "-" if not p.runs else f"{p.solved_pct:.1f}%"
            extra = f"  ({p.crashed} crashed)" if p.crashed else ""
            lines.append(f"  {p.label:<{w}}  {p.runs:>4}  {pct:>7}  {p.time.text():<28}  "
                         f"{p.length.text()}{extra}")
        lines.append("")
    return "\n".join(lines).rstrip() + "\n"


# --------------------------------------------------------------------------- plots

def _group(p: PlannerSummary) -> str:
    """Planners of one colour: same alias and same values of every sweep but the last."""
    return p.alias + "[" + ",".join(p.point.split(",")[:-1]) + "]"


def _colors(planners) -> list:
    from matplotlib import colormaps

    groups = list(dict.fromkeys(_group(p) for p in planners))
    cmap = colormaps["tab10"]
    return [cmap(groups.index(_group(p)) % 10) for p in planners]


def _ticks(planners) -> list[str]:
    multi = len({p.alias for p in planners}) > 1
    out = []
    for p in planners:
        parts = p.point.split(",") if p.point else []
        out.append("\n".join(([p.alias] if multi or not parts else []) + parts))
    return out


def _set_ticks(ax, planners) -> None:
    pos = list(range(1, len(planners) + 1))
    if len(planners) > 10:
        ax.set_xticks(pos, _ticks(planners), fontsize=7, rotation=40, ha="right", rotation_mode="anchor")
    else:
        ax.set_xticks(pos, _ticks(planners), fontsize=7)


def _figure(n: int):
    from matplotlib.figure import Figure

    width = 1.15 * n + 1.5 if n <= 10 else 0.55 * n + 2.0    # many planners: rotated labels
    fig = Figure(figsize=(max(5.0, width), 4.4 if n <= 10 else 5.2), dpi=100, layout="constrained")
    return fig, fig.subplots()


def _boxes(ax, data, planners) -> None:
    colors = _colors(planners)
    pos = list(range(1, len(planners) + 1))
    kept = [(x, d, c) for x, d, c in zip(pos, data, colors) if len(d)]
    if kept:
        bp = ax.boxplot([d for _, d, _ in kept], positions=[x for x, _, _ in kept], widths=0.6,
                        patch_artist=True, medianprops={"color": "black"})
        for patch, (_, _, c) in zip(bp["boxes"], kept):
            patch.set_facecolor(c)
            patch.set_alpha(0.6)
    for x, d in zip(pos, data):
        if not len(d):
            ax.text(x, 0.5, "no data", transform=ax.get_xaxis_transform(), ha="center", va="center",
                    rotation=90, color="gray", fontsize=8)
    _set_ticks(ax, planners)
    ax.set_xlim(0.4, len(planners) + 0.6)
    ax.grid(axis="y", alpha=0.3)


def _save(fig, path: Path) -> None:
    """A figure as a PNG, written whole or not at all (an interrupted report leaves the old plot)."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    atomic_write_bytes(path, buf.getvalue(), force=True)


def plot_experiment(s: ExperimentSummary, folder: Path) -> list[Path]:
    """The three PNGs of one experiment: time and length box plots, success-rate bars."""
    folder.mkdir(parents=True, exist_ok=True)
    ps = list(s.planners)
    paths = []
    fig, ax = _figure(len(ps))
    _boxes(ax, [p.times for p in ps], ps)
    if any(t >= 0.5 * s.time_limit for p in ps for t in p.times):
        ax.axhline(s.time_limit, color="red", lw=0.8, ls="--", alpha=0.6, label="maxTime")
        ax.legend(fontsize=8, loc="upper right")
    ax.set_ylabel("solve time [s]")
    ax.set_title(f"{s.name}: planning time (all runs)", fontsize=10)
    paths.append(folder / f"{s.slug}_time.png")
    _save(fig, paths[-1])
    fig, ax = _figure(len(ps))
    _boxes(ax, [p.lengths for p in ps], ps)
    ax.set_ylabel("simplified path length")
    ax.set_title(f"{s.name}: simplified path length (solved runs)", fontsize=10)
    paths.append(folder / f"{s.slug}_length.png")
    _save(fig, paths[-1])
    fig, ax = _figure(len(ps))
    pct = [p.solved_pct if p.runs else 0.0 for p in ps]
    x = list(range(1, len(ps) + 1))
    ax.bar(x, pct, color=_colors(ps), alpha=0.75, width=0.6)
    for xi, p in zip(x, ps):
        ax.text(xi, min(100.0, (p.solved_pct if p.runs else 0.0)) + 1.5, f"{p.solved}/{p.runs}",
                ha="center", fontsize=7)
    ax.set_ylim(0, 110)
    ax.set_ylabel("solved [%]")
    _set_ticks(ax, ps)
    ax.set_title(f"{s.name}: success rate", fontsize=10)
    ax.grid(axis="y", alpha=0.3)
    paths.append(folder / f"{s.slug}_solved.png")
    _save(fig, paths[-1])
    return paths


# --------------------------------------------------------------------------- HTML

_TEMPLATE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>Benchmark report: {{ title }}</title>
<style>
body { font-family: sans-serif; margin: 2em; max-width: 75em; }
table { border-collapse: collapse; margin: 0.5em 0 1em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: right; }
th:first-child, td:first-child { text-align: left; }
img { max-width: 100%; border: 1px solid #eee; margin: 0.3em 0; }
.meta { color: #555; font-size: 0.9em; }
pre { background: #f6f6f6; padding: 0.5em; font-size: 0.85em; }
</style></head><body>
<h1>Benchmark report: {{ title }}</h1>
<p class="meta">Benchmark file {{ file }} &middot; database {{ database }} &middot; base seed {{ seed }}
&middot; host {{ host }} ({{ cpu }}) &middot; started {{ date }} &middot; kauthpy {{ version }}</p>
{% for e in experiments %}
<h2>Experiment {{ e.index + 1 }}: {{ e.name }}</h2>
<p class="meta">log {{ e.log_file }} &middot; maxTime {{ e.time_limit }} s &middot; maxMem {{ e.memory_limit }} MB
&middot; {{ e.run_count }} runs per planner &middot; {{ "%.1f"|format(e.total_time) }} s spent</p>
<table>
<tr><th>planner</th><th>runs</th><th>solved</th><th>time median [s]</th><th>time q1 &ndash; q3</th>
<th>length median</th><th>length q1 &ndash; q3</th></tr>
{% for p in e.planners %}
<tr><td>{{ p.label }}</td><td>{{ p.runs }}</td>
<td>{{ "-" if not p.runs else "%.1f %%"|format(p.solved_pct) }}{% if p.crashed %} ({{ p.crashed }} crashed){% endif %}</td>
<td>{{ fmt(p.time.median) }}</td><td>{{ fmt(p.time.q1) }} &ndash; {{ fmt(p.time.q3) }}</td>
<td>{{ fmt(p.length.median) }}</td><td>{{ fmt(p.length.q1) }} &ndash; {{ fmt(p.length.q3) }}</td></tr>
{% endfor %}
</table>
{% for img in images[e.index] %}<img src="data:image/png;base64,{{ img.data }}" alt="{{ img.name }}">
{% endfor %}
<details><summary>planner settings</summary>
{% for p in e.planners %}<h4>{{ p.label }}</h4><pre>{{ p.settings|join("\\n") }}</pre>{% endfor %}
</details>
{% endfor %}
<p class="meta">Solved: exact solutions that passed kauthpy's independent re-validation. Time: the
planner's solve call, over every run. Length: simplified path length, over the solved runs.
The database ({{ database }}) can be uploaded to plannerarena.org unchanged.</p>
</body></html>
"""


def _fmt(v: float) -> str:
    return "-" if v is None or not math.isfinite(v) else f"{v:.4f}"


def write_html(summaries: list[ExperimentSummary], images: dict[int, list[Path]], path: Path,
               database: Path) -> Path:
    """The HTML report, with the PNGs embedded (the page stands alone)."""
    from jinja2 import Environment, select_autoescape

    from .. import __version__

    env = Environment(autoescape=select_autoescape(default=True, default_for_string=True))
    tpl = env.from_string(_TEMPLATE)
    first = summaries[0] if summaries else None
    embedded = {i: [{"name": p.name, "data": base64.b64encode(p.read_bytes()).decode("ascii")}
                    for p in imgs] for i, imgs in images.items()}
    html = tpl.render(title=Path(first.benchmark_file).name if first else database.stem,
                      file=first.benchmark_file if first else "", database=database.name,
                      seed=first.seed if first else "", host=first.hostname if first else "",
                      cpu=first.cpu if first else "", date=first.date if first else "",
                      version=__version__, experiments=summaries, images=embedded, fmt=_fmt)
    return atomic_write_text(path, html, force=True)


@dataclass
class Report:
    """What a report rebuild wrote."""

    database: Path
    summaries: list[ExperimentSummary]
    html: Path
    plots: list[Path]
    logs: list[Path]


def _check_outputs(folder: Path) -> None:
    """Refuse before writing anything when the report or the plots folder cannot be written."""
    if (folder / PLOT_DIR).exists() and not (folder / PLOT_DIR).is_dir():
        raise StoreError(f"{folder / PLOT_DIR} is a file; the plots go into a folder of that name (move it away)")
    if (folder / REPORT_NAME).is_dir():
        raise StoreError(f"{folder / REPORT_NAME} is a folder; the HTML report is written under that name "
                         "(move it away)")


def build_report(folder: str | Path, database: Path | None = None) -> Report:
    """Rebuild the logs, plots and HTML report of a results folder from its database alone."""
    folder = Path(folder)
    db_path = database or only_database(folder)
    _check_outputs(folder)
    try:
        with BenchmarkStore(db_path) as store, np.errstate(all="ignore"):
            summaries = summarize(store)
            logs = store.write_logs(folder)
    except sqlite3.OperationalError as exc:
        if "readonly" not in str(exc):
            raise StoreError(f"{db_path}: the database cannot be read (OperationalError: {exc}); is it damaged?") \
                from None
        raise StoreError(f"{db_path}: the report is rebuilt in its folder and the database opened for writing, but "
                         f"{folder} is read-only; copy the folder somewhere writable") from None
    except (ValueError, TypeError, KeyError, IndexError, sqlite3.Error, NotFoundError) as exc:
        what = f"{exc.__class__.__name__}: {exc}" if str(exc) else (
            "a row it refers to is missing" if isinstance(exc, NotFoundError) else exc.__class__.__name__)
        raise StoreError(f"{db_path}: the database cannot be read ({what}); is it damaged?") from None
    with np.errstate(all="ignore"):         # a damaged row's 1e308 must not print numpy's warnings
        images = {s.index: plot_experiment(s, folder / PLOT_DIR) for s in summaries}
    html = write_html(summaries, images, folder / REPORT_NAME, db_path)
    return Report(db_path, summaries, html, [p for ps in images.values() for p in ps], logs)


__all__ = ["ExperimentSummary", "PlannerSummary", "Quartiles", "Report", "build_report",
           "plot_experiment", "summarize", "summary_table", "write_html"]
