"""The benchmark database: Planner Arena's SQLite schema, the source of truth for resume and reports.

The tables are exactly those `python -m ompl.ompl_benchmark_statistics` builds from a log
(OMPL's own reader creates them, so the schema text is OMPL's): experiments, plannerConfigs,
enums, runs, progress and the two best-planner views. kauthpy's bookkeeping lives in
experiment properties (extra `experiments` columns, written to the log too): the benchmark
digest that tells this benchmark's database from another one, the benchmark file, the
experiment's index and its planner list. Each finished run is one committed row, so a crash
or Ctrl-C loses only the runs still in progress. Nothing here ever deletes or rewrites a run.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import sqlite3
from dataclasses import dataclass
from pathlib import Path

import sqlite_utils

from ..errors import KauthpyError
from ..fileio import MISSING, path_kind, remove_orphans
from .layout import log_name, log_name_problem, nested
from .log import RUN_COLUMNS, RUN_PROPERTIES, STATUS_ENUM, LogExperiment, LogPlanner, column

DIGEST_COLUMN = "benchmark_digest"


REQUIRED_TABLES = ("experiments", "plannerConfigs", "runs")    # of OMPL's schema, what kauthpy reads


class StoreError(KauthpyError):
    """The output folder or its database cannot be used for this benchmark."""


@dataclass(frozen=True)
class ExperimentInit:
    """What the database records about one experiment before any run."""

    index: int
    name: str
    time_limit: float
    memory_limit: float
    run_count: int
    seed: str
    version: str
    hostname: str
    date: str
    setup: str
    cpuinfo: str | None
    properties: tuple[tuple[str, str, object], ...]   # (name, TYPE, value), kauthpy's own included
    planners: tuple[tuple[str, tuple[str, ...]], ...]  # (name, settings lines) in run order


def block_text(text: str | None) -> str | None:
    """A <<<| ... |>>> block's content as OMPL's reader stores it: every line with its newline."""
    return None if text is None else "".join(ln + "\n" for ln in text.splitlines())


def settings_text(lines: tuple[str, ...]) -> str:
    """plannerConfigs.settings as OMPL's reader builds it: every line with its newline, then ';'."""
    return "".join(ln + "\n;" for ln in lines)


def settings_lines(text: str) -> tuple[str, ...]:
    """The "key = value" lines of a plannerConfigs.settings text."""
    return tuple(p[:-1] if p.endswith("\n") else p for p in (text or "").split(";") if p)


def _readonly(path: Path) -> sqlite3.Connection:
    return sqlite3.connect(f"file:{path}?mode=ro", uri=True)


def describe(path: Path) -> dict | None:
    """Digest, file, seed and run count of a kauthpy benchmark database; None if it is not one."""
    try:
        conn = _readonly(path)
    except sqlite3.Error:
        return None
    try:
        cols = [r[1] for r in conn.execute("PRAGMA table_info(experiments)")]
        if DIGEST_COLUMN not in cols or "benchmark_file" not in cols:
            return None
        rows = conn.execute(f"SELECT {DIGEST_COLUMN}, benchmark_file, seed FROM experiments").fetchall()
        runs = conn.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
    except sqlite3.OperationalError as exc:
        if "locked" in str(exc):            # a database, held by another process: not "no database"
            raise StoreError(f"{path} is locked by another process (a benchmark still writing it?); try again "
                             "when it is done") from None
        return None
    except sqlite3.Error:
        return None
    finally:
        conn.close()
    if not rows:
        return None
    return {"digest": {r[0] for r in rows}, "file": rows[0][1], "seed": rows[0][2], "runs": runs}


def stored_settings(path: Path) -> list[dict]:
    """Each experiment's name, limits, resolution and planner names as a kauthpy database holds them."""
    conn = _readonly(path)
    try:
        rows = conn.execute("SELECT id, name, timelimit, memorylimit, resolution FROM experiments "
                            "ORDER BY experiment_index").fetchall()
        out = []
        for eid, name, time_limit, memory, resolution in rows:
            planners = [r[0] for r in conn.execute("SELECT DISTINCT p.name FROM runs r JOIN plannerConfigs p "
                                                    "ON r.plannerid = p.id WHERE r.experimentid=?", (eid,))]
            out.append({"name": name, "max_time": time_limit, "max_mem": memory, "resolution": resolution,
                        "planners": sorted(planners)})
        return out
    except sqlite3.Error:
        return []
    finally:
        conn.close()


def _difference(path: Path, wanted: list[dict] | None) -> str:
    """What differs between a database's stored settings and the wanted ones, as a clause, or ''."""
    if not wanted:
        return ""
    have = stored_settings(path)
    if len(have) != len(wanted):
        return f"; it holds {len(have)} experiment(s), this benchmark has {len(wanted)}"
    words = {"name": "name", "max_time": "maxTime", "max_mem": "maxMem", "resolution": "edge resolution"}
    for k, (h, w) in enumerate(zip(have, wanted)):
        for key, word in words.items():
            if h[key] != w[key]:
                return f"; experiment {k + 1}'s {word} was {h[key]!r}, is now {w[key]!r}"
        extra = sorted(set(h["planners"]) - set(w["planners"]))
        if extra:
            return f"; experiment {k + 1} has runs of {', '.join(extra)}, which this benchmark does not plan"
    return "; the problem files, models or planner settings changed"


def find_database(folder: Path, digest: str, wanted: list[dict] | None = None) -> Path | None:
    """This benchmark's database in `folder`, None if there is none; StoreError for another one
    (saying how it differs from `wanted`, this benchmark's settings as stored_settings gives them)."""
    mine = None
    for db in sorted(folder.glob("*.db")):
        info = describe(db)
        if info is None:
            raise StoreError(f"{folder} holds {db.name}, which is not a kauthpy benchmark database; "
                             "use another -o folder (nothing was changed)")
        if info["digest"] != {digest}:
            raise StoreError(f"{folder} holds the database of another benchmark ({db.name}: "
                             f"{info['runs']} runs of {info['file']}{_difference(db, wanted)}); use another -o "
                             "folder (nothing was changed)")
        if mine is not None:
            raise StoreError(f"{folder} holds two databases of this benchmark ({mine.name}, {db.name}); "
                             "keep one (nothing was changed)")
        mine = db
    return mine


def only_database(folder: Path) -> Path:
    """The one benchmark database of a results folder (for reports)."""
    if not folder.is_dir():
        kind = path_kind(folder)
        raise StoreError(f"results folder {folder} not found" if kind == MISSING else
                         f"{folder}: a results folder expected, found " + ("a file" if kind is None else kind))
    dbs = [db for db in sorted(folder.glob("*.db")) if describe(db) is not None]
    if not dbs:
        raise StoreError(f"{folder} holds no kauthpy benchmark database (*.db)")
    if len(dbs) > 1:
        raise StoreError(f"{folder} holds several benchmark databases: {', '.join(d.name for d in dbs)}")
    return dbs[0]


def _create(path: Path, experiments: list[ExperimentInit]) -> None:
    """Build a new database at `path` (a temporary name): OMPL's schema, experiments, planners."""
    from ompl.tools import computeViews, readBenchmarkLog

    readBenchmarkLog(str(path), [], False)       # OMPL's own CREATE TABLE statements
    db = sqlite_utils.Database(path)
    db.execute("PRAGMA synchronous=OFF")         # a temporary file: one fsync at the end is enough
    try:
        props: dict[str, str] = {}
        for e in experiments:
            for name, typ, _ in e.properties:
                props.setdefault(name, typ)
        for name in sorted(props):                # OMPL's reader adds them sorted, in this form
            db.execute(f"ALTER TABLE experiments ADD {name} {props[name]}")
        for prop, typ in RUN_PROPERTIES:
            db.execute(f"ALTER TABLE runs ADD {column(prop)} {typ}")
        for j, desc in enumerate(STATUS_ENUM):
            db["enums"].insert({"name": "status", "value": j, "description": desc})
        for e in experiments:
            row = {"name": e.name, "totaltime": 0.0, "timelimit": float(e.time_limit),
                   "memorylimit": float(e.memory_limit), "runcount": int(e.run_count),
                   "version": e.version, "hostname": e.hostname, "cpuinfo": block_text(e.cpuinfo),
                   "date": e.date, "seed": str(e.seed), "setup": block_text(e.setup)}
            row.update({name: value for name, _, value in e.properties})
            exp_id = db["experiments"].insert(row).last_pk
            ids = [[name, _planner_id(db, name, settings_text(lines))] for name, lines in e.planners]
            db.execute("UPDATE experiments SET planners=? WHERE id=?", (json.dumps(ids), exp_id))
        db.conn.commit()
    finally:
        db.close()
    computeViews(str(path), False)
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def _planner_id(db: sqlite_utils.Database, name: str, settings: str) -> int:
    row = db.execute("SELECT id FROM plannerConfigs WHERE (name=? AND settings=?)",
                     (name, settings)).fetchone()
    if row is not None:
        return int(row[0])
    return int(db["plannerConfigs"].insert({"id": None, "name": name, "settings": settings}).last_pk)


@contextlib.contextmanager
def _writing(path: Path):
    """sqlite's 'disk is full', 'readonly database' and I/O errors as one StoreError naming the file."""
    try:
        yield
    except sqlite3.OperationalError as exc:
        text = str(exc)
        if "full" in text:
            why = "no space is left on its disk"
        elif "readonly" in text or "read-only" in text:
            why = "it or its folder cannot be written (read-only)"
        elif "I/O" in text or "disk" in text:
            why = f"the disk failed ({text})"
        else:
            raise
        raise StoreError(f"cannot write the benchmark database {path}: {why}; the runs stored so far are "
                         "kept") from None


class BenchmarkStore:
    """An open benchmark database: finished runs, appending runs, and the logs' content."""

    def __init__(self, path: Path):
        self.path = Path(path)
        self.db = sqlite_utils.Database(self.path)
        # WAL + NORMAL: a commit per run costs microseconds and survives any crash of kauthpy;
        # close() turns the file back into a plain single-file database for Planner Arena.
        self.db.execute("PRAGMA journal_mode=WAL")
        self.db.execute("PRAGMA synchronous=NORMAL")
        cols = self.db["experiments"].columns_dict
        if DIGEST_COLUMN not in cols:
            self.db.close()
            raise StoreError(f"{self.path} is not a kauthpy benchmark database")
        missing = [t for t in REQUIRED_TABLES if not self.db[t].exists()]
        if missing:
            self.db.close()
            raise StoreError(f"{self.path} is a damaged kauthpy benchmark database: no table "
                             f"{', '.join(missing)}")
        try:
            self._exp_ids = {int(r["experiment_index"]): int(r["id"])
                             for r in self.db.query("SELECT id, experiment_index FROM experiments")}
            self._planner_ids: dict[tuple[int, str], int] = {}
            for r in self.db.query("SELECT id, experiment_index, planners FROM experiments"):
                for name, pid in json.loads(r["planners"] or "[]"):
                    self._planner_ids[(int(r["experiment_index"]), name)] = int(pid)
        except BaseException:           # damaged content: leave the file as found (no -wal beside it)
            self.close()
            raise

    @classmethod
    def create_or_resume(cls, folder: Path, name: str, digest: str,
                         experiments: list[ExperimentInit]) -> tuple["BenchmarkStore", bool]:
        """Open this benchmark's database in `folder` (creating it if absent); (store, resumed)."""
        folder.mkdir(parents=True, exist_ok=True)
        existing = find_database(folder, digest)
        if existing is not None:
            store = cls(existing)
            store._update_run_counts(experiments)
            return store, True
        final = folder / name
        for suffix in ("-wal", "-shm", "-journal"):   # sqlite would replay or drop them into the new file
            stray = folder / f"{name}{suffix}"
            if os.path.lexists(stray) and not os.path.lexists(final):
                raise StoreError(f"{stray} is left from a database that is gone; remove it (or use another -o "
                                 "folder) before a new benchmark database is made there (nothing was changed)")
        remove_orphans(folder, f".{name}.", r"\.partial(-journal|-wal|-shm)?")   # a killed run's half-made database
        tmp = folder / f".{name}.{os.getpid()}.partial"
        try:
            with _writing(final):
                _create(tmp, experiments)
            os.link(tmp, final)              # never replaces a file that appeared meanwhile
        except FileExistsError:
            raise StoreError(f"{final} appeared while the benchmark was being prepared; rerun "
                             "the command") from None
        finally:
            if tmp.exists():
                tmp.unlink()
        return cls(final), False

    def _update_run_counts(self, experiments: list[ExperimentInit]) -> None:
        """A resumed benchmark may ask for more (or fewer) runs, or name its logs anew."""
        with _writing(self.path):
            for e in experiments:
                log = next((v for n, _, v in e.properties if n == "log_file"), None)
                stored = self.db.execute(     # the runs a planner has already: a smaller --runs deletes none of them
                    "SELECT MAX(n) FROM (SELECT COUNT(*) AS n FROM runs r JOIN experiments x ON r.experimentid = x.id "
                    "WHERE x.experiment_index=? GROUP BY r.plannerid)", (e.index,)).fetchone()[0] or 0
                count = max(int(e.run_count), int(stored))
                self.db.execute("UPDATE experiments SET runcount=?, log_file=? WHERE experiment_index=? AND "
                                "(runcount!=? OR log_file IS NOT ?)", (count, log, e.index, count, log))
            self.db.conn.commit()

    def seed(self) -> str:
        """The benchmark's base seed as stored."""
        return str(self.db.execute("SELECT seed FROM experiments ORDER BY id LIMIT 1").fetchone()[0])

    def finished(self) -> set[tuple[int, str, int]]:
        """(experiment index, planner name, run index) of every stored run."""
        rows = self.db.execute(
            "SELECT e.experiment_index, p.name, r.run_index FROM runs r JOIN experiments e ON "
            "r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id").fetchall()
        return {(int(a), b, int(c)) for a, b, c in rows}

    def add_run(self, experiment: int, planner: str, values: dict, seconds: float = 0.0) -> None:
        """Append one finished run (column -> value) and its wall time in one committed transaction."""
        row = {"experimentid": self._exp_ids[experiment],
               "plannerid": self._planner_ids[(experiment, planner)]}
        for c in RUN_COLUMNS:
            v = values.get(c)
            row[c] = None if isinstance(v, float) and not math.isfinite(v) else v
        with _writing(self.path):
            self.db.execute("UPDATE experiments SET totaltime = totaltime + ? WHERE experiment_index=?",
                            (float(seconds), experiment))
            self.db["runs"].insert(row)              # commits both
            self.db.conn.commit()

    def log_experiments(self) -> list[tuple[str, LogExperiment]]:
        """(log file name, content) of every experiment, rebuilt from the database alone."""
        out = []
        exps = list(self.db.query("SELECT * FROM experiments ORDER BY id"))
        std = {"id", "name", "totaltime", "timelimit", "memorylimit", "runcount", "version",
               "hostname", "cpuinfo", "date", "seed", "setup"}
        types = {c.name: c.type for c in self.db["experiments"].columns}
        for e in exps:
            planners = []
            for name, pid in json.loads(e["planners"] or "[]"):
                cfg = self.db["plannerConfigs"].get(pid)
                runs = tuple(self.db.query(
                    "SELECT * FROM runs WHERE experimentid=? AND plannerid=? ORDER BY run_index, id",
                    (e["id"], pid)))
                planners.append(LogPlanner(name, settings_lines(cfg["settings"]), runs))
            props = tuple((k, types[k], e[k]) for k in e if k not in std)
            out.append((e["log_file"], LogExperiment(
                name=e["name"], version=e["version"], hostname=e["hostname"], date=e["date"],
                setup=e["setup"], cpuinfo=e["cpuinfo"], seed=e["seed"], time_limit=e["timelimit"],
                memory_limit=e["memorylimit"], run_count=e["runcount"], total_time=e["totaltime"],
                properties=props, planners=tuple(planners))))
        return out

    def write_logs(self, folder: Path) -> list[Path]:
        """Write every experiment's OMPL log into `folder`, from the database alone."""
        from .log import write_log

        experiments = self.log_experiments()
        for name, _ in experiments:             # the names come from a file: check them all first
            problem = log_name_problem(name) if isinstance(name, str) else "is not a name"
            if problem:
                raise StoreError(f"{self.path}: an experiment's log_file {name!r} {problem}; the database is "
                                 "damaged or not kauthpy's")
        clash = nested(name for name, _ in experiments)
        if clash:
            raise StoreError(f"{self.path}: the experiments' log files {clash[0]!r} and {clash[1]!r} cannot both "
                             "be written; the database is damaged or not kauthpy's")
        paths = []
        for name, exp in experiments:
            p = Path(folder) / log_name(name)
            try:
                p.parent.mkdir(parents=True, exist_ok=True)
                paths.append(write_log(p, exp))
            except OSError as exc:
                raise StoreError(f"cannot write the log {p}: {exc.strerror or exc}") from None
        return paths

    def close(self) -> None:
        """Checkpoint, return to a single-file database (no -wal beside it) and close."""
        with contextlib.suppress(sqlite3.Error):
            self.db.execute("PRAGMA wal_checkpoint(TRUNCATE)")
            self.db.execute("PRAGMA journal_mode=DELETE")
        self.db.close()

    def __enter__(self) -> "BenchmarkStore":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


__all__ = ["BenchmarkStore", "ExperimentInit", "StoreError", "describe", "find_database",
           "only_database", "settings_lines", "settings_text"]
