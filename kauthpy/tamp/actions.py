"""Action-plugin discovery: import `actions/*.py` by path, validate at load time, look plugins up by name.

Search order: the `--actions` folders, then `actions/` beside the tampconfig, then the built-ins shipped
as the package `kauthpy.builtin_actions` (the repository's top-level `actions/`); an earlier folder overrides a later one for the same action. Names compare
case-insensitively with `_` and `-` ignored (`APPROACHSECTION.py` serves `approach_section`). Each file is
imported as `kauthpy_actions.<folder-hash>.<stem>` without touching sys.path; a file that fails to import
or to validate becomes an `ActionPluginError` in `registry.errors` while the other files still load.
"""

from __future__ import annotations

import contextlib
import hashlib
import importlib.util
import inspect
import os
import re
import signal
import sys
import threading
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable, Iterator, Mapping

from ..errors import KauthpyError, MissingFileError
from ..fileio import not_regular
from ..formats.tampconfig_xml import ActionEntry, Issue, TampConfigSpec, action_key
from .protocol import ActionContext, ActionResult, ActionStatus

BUILTIN = "built-in"
GIVEN = "--actions"
BESIDE = "beside the tampconfig"
CHECK_SECONDS = 60.0     # a plugin's check(entry, config) that runs longer is interrupted
IMPORT_SECONDS = 60.0    # a plugin file whose import runs longer is interrupted


class ActionPluginError(KauthpyError):
    """An action plugin file cannot be imported, is invalid, or no plugin serves an action."""

    def __init__(self, message: str, *, file=None, line=None, element=None, key: str | None = None,
                 rank: int | None = None):
        super().__init__(message, file=file, line=line, element=element)
        self.key = key
        self.rank = rank


@dataclass(frozen=True)
class ActionDir:
    """A folder on the plugin search path and why it is there."""

    path: Path
    origin: str = GIVEN


@dataclass(frozen=True)
class ActionPlugin:
    """A validated plugin: the action it serves, its callables and where it came from."""

    name: str
    key: str
    refine: Callable[[ActionContext], Iterator[ActionResult]]
    check: Callable[[ActionEntry, TampConfigSpec], list[Issue]] | None
    arity: int | None
    file: Path
    origin: str
    module: str

    def where(self) -> str:
        """'FILE (origin)' for messages."""
        return f"{self.file} ({self.origin})"


@dataclass(frozen=True)
class ActionRegistry:
    """The plugins found, in search order; overridden ones; the files that failed; the folders searched."""

    plugins: tuple[ActionPlugin, ...]
    shadowed: tuple[ActionPlugin, ...]
    errors: tuple[ActionPluginError, ...]
    dirs: tuple[ActionDir, ...]

    def find(self, action: str) -> ActionPlugin | None:
        """The plugin serving `action`, or None (see get for the strict version)."""
        key = action_key(action)
        for p in self.plugins:
            if p.key == key:
                return p
        return None

    def get(self, action: str) -> ActionPlugin:
        """The plugin serving `action`; ActionPluginError when none does or an overriding file is broken."""
        key = action_key(action)
        found = self.find(action)
        rank = len(self.dirs) if found is None else _rank(self.dirs, found.file.parent)
        for err in self.errors:
            if err.key == key and err.rank is not None and err.rank <= rank:
                raise err
        if found is not None:
            return found
        names = ", ".join(f"{p.name} ({p.file.name})" for p in self.plugins) or "none"
        looked = "; ".join(f"{d.path} ({d.origin})" for d in self.dirs)
        broken = ""
        if self.errors:
            broken = "; files that failed to load: " + "; ".join(str(e) for e in self.errors)
        raise ActionPluginError(
            f"no action plugin for '{action}': add {action.upper()}.py defining ACTION to an actions/ "
            f"folder beside the tampconfig or to an --actions folder (looked in: {looked}; plugins "
            f"found: {names}{broken})", key=key)

    def __contains__(self, action: str) -> bool:
        return self.find(action) is not None

    def names(self) -> list[str]:
        """The action names served, in search order."""
        return [p.name for p in self.plugins]


def _rank(dirs: tuple[ActionDir, ...], folder: Path) -> int:
    for i, d in enumerate(dirs):
        if d.path == folder:
            return i
    return len(dirs)


def builtin_dir() -> Path:
    """The folder of the built-in plugins: the package kauthpy.builtin_actions (the repository's actions/)."""
    import importlib

    builtin = importlib.import_module("kauthpy.builtin_actions")
    return Path(os.path.abspath(next(iter(builtin.__path__))))


def action_search_path(tampconfig: str | Path | None = None,
                       actions_dirs: Iterable[str | Path] = ()) -> list[ActionDir]:
    """The --actions folders, then `actions/` beside the tampconfig when it exists (built-ins excluded)."""
    out = [ActionDir(Path(d), GIVEN) for d in actions_dirs]
    if tampconfig is not None:
        beside = Path(os.path.abspath(tampconfig)).parent / "actions"
        if beside.is_dir():
            out.append(ActionDir(beside, BESIDE))
    return out


def _module_name(folder: Path, stem: str) -> str:
    digest = hashlib.sha1(str(folder).encode("utf-8")).hexdigest()[:12]
    return f"kauthpy_actions.d{digest}.{re.sub(r'[^0-9A-Za-z_]', '_', stem)}"


def _error_line(exc: BaseException, path: Path) -> int | None:
    if isinstance(exc, SyntaxError) and exc.filename and Path(exc.filename) == path:
        return exc.lineno
    line = None
    for frame in traceback.extract_tb(exc.__traceback__):
        if frame.filename and Path(frame.filename) == path:
            line = frame.lineno
    return line


def _import(path: Path, modname: str):
    spec = importlib.util.spec_from_file_location(modname, path)
    if spec is None or spec.loader is None:
        raise ImportError(f"cannot create an import spec for {path}")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[modname] = mod
    try:
        spec.loader.exec_module(mod)
    except BaseException:
        sys.modules.pop(modname, None)
        raise
    return mod


def _takes(fn, n: int) -> bool:
    try:
        inspect.signature(fn).bind(*([None] * n))
    except TypeError:
        return False
    except ValueError:              # no signature (a builtin): give it the benefit of the doubt
        return True
    return True


def _validate(obj, path: Path, what: str, default_name: str | None) -> tuple:
    """Return (name, refine, check, arity) or raise ValueError with the reason."""
    if inspect.isclass(obj):
        raise ValueError(f"{what} is a class; make it an instance ({what} = {obj.__name__}())")
    refine = getattr(obj, "refine", None)
    if refine is None:
        raise ValueError(f"{what} has no refine(ctx)")
    if not callable(refine):
        raise ValueError(f"{what}.refine is a {type(refine).__name__}, not a function")
    if not _takes(refine, 1):
        raise ValueError(f"{what}.refine must take one argument (ctx), its signature is "
                         f"refine{inspect.signature(refine)}")
    name = getattr(obj, "name", None)
    if name is None:
        if default_name is None:
            raise ValueError(f"{what} has no name (each item of ACTIONS needs one)")
        name = default_name
    if not isinstance(name, str) or not action_key(name):
        raise ValueError(f"{what}.name must be the PDDL action name, found {name!r}")
    arity = getattr(obj, "arity", None)
    if arity is not None and (isinstance(arity, bool) or not isinstance(arity, int) or arity < 0):
        raise ValueError(f"{what}.arity must be an integer >= 0 or None, found {arity!r}")
    check = getattr(obj, "check", None)
    if check is not None:
        if not callable(check):
            raise ValueError(f"{what}.check is a {type(check).__name__}, not a function")
        if not _takes(check, 2):
            raise ValueError(f"{what}.check must take two arguments (entry, config), its signature is "
                             f"check{inspect.signature(check)}")
    return name.strip(), refine, check, arity


@contextlib.contextmanager
def cwd_kept():
    """Put the working directory back after the body if a plugin moved it (kauthpy's relative paths
    stay its own); a directory that was gone already (deleted under us) is left as it is."""
    try:
        cwd = os.getcwd()
    except OSError:
        cwd = None
    try:
        yield
    finally:
        if cwd is not None:
            try:
                if os.getcwd() != cwd:
                    os.chdir(cwd)
            except OSError:                     # the plugin removed it: nothing to go back to
                with contextlib.suppress(OSError):
                    os.chdir(cwd)


def _load_file(path: Path, folder: ActionDir,
               rank: int) -> tuple[list[ActionPlugin], list[ActionPluginError]]:
    modname = _module_name(folder.path, path.stem)
    try:
        with cwd_kept(), watchdog(IMPORT_SECONDS):
            mod = _import(path, modname)
    except PluginStuck:
        return [], [ActionPluginError(f"action plugin did not finish importing within {IMPORT_SECONDS:g} s; it "
                                      "was interrupted", file=path, key=action_key(path.stem), rank=rank)]
    except (Exception, SystemExit) as exc:
        return [], [ActionPluginError(f"action plugin cannot be imported: {type(exc).__name__}: {exc}",
                                      file=path, line=_error_line(exc, path), key=action_key(path.stem),
                                      rank=rank)]
    has_one, has_many = hasattr(mod, "ACTION"), hasattr(mod, "ACTIONS")
    if has_one == has_many:
        why = "defines both ACTION and ACTIONS" if has_one else "defines neither ACTION nor ACTIONS"
        return [], [ActionPluginError(f"action plugin {why} (see docs/actions.md)", file=path,
                                      key=action_key(path.stem), rank=rank)]
    if has_one:
        items = [("ACTION", mod.ACTION, path.stem)]
    else:
        many = mod.ACTIONS
        if not isinstance(many, (tuple, list)) or not many:
            return [], [ActionPluginError(f"ACTIONS must be a non-empty tuple, found {type(many).__name__}",
                                          file=path, key=action_key(path.stem), rank=rank)]
        items = [(f"ACTIONS[{i}]", a, path.stem if len(many) == 1 else None) for i, a in enumerate(many)]
    plugins, errors = [], []
    for what, obj, default in items:
        try:
            name, refine, check, arity = _validate(obj, path, what, default)
        except ValueError as exc:
            errors.append(ActionPluginError(str(exc), file=path, key=action_key(path.stem), rank=rank))
            continue
        except (Exception, SystemExit) as exc:      # e.g. a property of ACTION that raises
            errors.append(ActionPluginError(f"{what} cannot be read: {type(exc).__name__}: {exc}", file=path,
                                            line=_error_line(exc, path), key=action_key(path.stem), rank=rank))
            continue
        plugins.append(ActionPlugin(name, action_key(name), refine, check, arity, path, folder.origin,
                                    modname))
    return plugins, errors


def _load_dir(folder: ActionDir, rank: int) -> tuple[list[ActionPlugin], list[ActionPluginError]]:
    named = sorted(p for p in folder.path.glob("*.py") if not p.name.startswith(("_", ".")))
    files = [p for p in named if p.is_file()]
    plugins: list[ActionPlugin] = []
    errors: list[ActionPluginError] = [                 # never a quiet fall-back to a built-in
        ActionPluginError(f"action plugin is {not_regular(p) or 'a dangling symbolic link'}, not a file",
                          file=p, key=action_key(p.stem), rank=rank) for p in named if not p.is_file()]
    for path in files:
        ps, es = _load_file(path, folder, rank)
        plugins.extend(ps)
        errors.extend(es)
    by_key: dict[str, list[ActionPlugin]] = {}
    for p in plugins:
        by_key.setdefault(p.key, []).append(p)
    kept = []
    for key, group in by_key.items():
        if len(group) == 1:
            kept.append(group[0])
            continue
        names = " and ".join(f"{p.name} in {p.file.name}" for p in group)
        errors.append(ActionPluginError(f"two plugins in one folder serve the same action ({names}); "
                                        "keep one", file=group[1].file, key=key, rank=rank))
    kept.sort(key=lambda p: plugins.index(p))
    return kept, errors


def load_actions(dirs: Iterable[str | Path | ActionDir] = (), *, arities: Mapping[str, int] | None = None,
                 builtins: bool = True) -> ActionRegistry:
    """Load the plugins of `dirs` (search order), then the built-ins; check arities when given."""
    folders: list[ActionDir] = []
    for d in dirs:
        ad = d if isinstance(d, ActionDir) else ActionDir(Path(d))
        if not ad.path.is_dir():
            raise MissingFileError(f"actions folder not found ({ad.origin})", file=str(ad.path))
        ad = ActionDir(Path(os.path.abspath(ad.path)), ad.origin)
        if all(f.path != ad.path for f in folders):
            folders.append(ad)
    if builtins:
        b = ActionDir(builtin_dir(), BUILTIN)
        if all(f.path != b.path for f in folders):
            folders.append(b)
    want = {action_key(k): v for k, v in (arities or {}).items()}
    plugins: list[ActionPlugin] = []
    shadowed: list[ActionPlugin] = []
    errors: list[ActionPluginError] = []
    for rank, folder in enumerate(folders):
        ps, es = _load_dir(folder, rank)
        errors.extend(es)
        for p in ps:
            if p.arity is not None and p.key in want and want[p.key] != p.arity:
                errors.append(ActionPluginError(
                    f"plugin {p.name} declares arity {p.arity} but the PDDL action takes {want[p.key]} "
                    "parameters", file=p.file, key=p.key, rank=rank))
                continue
            if any(q.key == p.key for q in plugins):
                shadowed.append(p)
            else:
                plugins.append(p)
    return ActionRegistry(tuple(plugins), tuple(shadowed), tuple(errors), tuple(folders))


# --------------------------------------------------------------------------- running and checking

def _crash_message(plugin: ActionPlugin, what: str, exc: BaseException) -> str:
    line = _error_line(exc, plugin.file)
    at = f"{plugin.file}:{line}" if line else str(plugin.file)
    return f"action plugin {plugin.file.name} ({at}) raised {type(exc).__name__} in {what}: {exc}"


class PluginStuck(BaseException):
    """A plugin did not return in its time (raised into it by `watchdog`; a BaseException, so that a
    plugin's own `except Exception` does not swallow it)."""


@contextlib.contextmanager
def watchdog(seconds: float | None):
    """Raise PluginStuck into the code inside after `seconds` (main thread on Unix; else no limit)."""
    if (seconds is None or not hasattr(signal, "setitimer")
            or threading.current_thread() is not threading.main_thread()):
        yield
        return

    def fire(signum, frame):
        raise PluginStuck

    old = signal.signal(signal.SIGALRM, fire)
    signal.setitimer(signal.ITIMER_REAL, max(float(seconds), 1e-3))
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0.0)
        signal.signal(signal.SIGALRM, old)


def run_plugin(plugin: ActionPlugin, ctx: ActionContext) -> Iterator[ActionResult]:
    """Iterate plugin.refine(ctx), turning an exception or a wrong yield into one ActionResult(ERROR)
    (sys.exit in a plugin too: it must not end kauthpy)."""
    try:
        it = iter(plugin.refine(ctx))
    except (Exception, SystemExit) as exc:
        yield ActionResult.error(_crash_message(plugin, f"refine {ctx.action}", exc))
        return
    while True:
        try:
            result = next(it)
        except StopIteration:
            return
        except (Exception, SystemExit, GeneratorExit) as exc:      # the plugin's own, not our close()
            yield ActionResult.error(_crash_message(plugin, f"refine {ctx.action}", exc))
            return
        if not isinstance(result, ActionResult):
            yield ActionResult.error(f"action plugin {plugin.file.name} ({plugin.file}): refine yielded a "
                                     f"{type(result).__name__}, not an ActionResult")
            return
        yield result
        if result.status is ActionStatus.ERROR:
            return


def check_plugin(plugin: ActionPlugin, entry: ActionEntry, config: TampConfigSpec) -> list[Issue]:
    """Run plugin.check(entry, config), turning an exception or a wrong return value into an Issue."""
    if plugin.check is None:
        return []
    try:
        with watchdog(CHECK_SECONDS):
            issues = list(plugin.check(entry, config) or [])
    except KauthpyError as exc:
        return [Issue.from_error(exc)]
    except (Exception, SystemExit) as exc:
        return [Issue.error(_crash_message(plugin, f"check of {entry.label()}", exc), file=entry.file,
                            line=entry.line, element=entry.tag)]
    except PluginStuck:
        return [Issue.error(f"action plugin {plugin.file.name} ({plugin.file}): check of {entry.label()} did "
                            f"not return within {CHECK_SECONDS:g} s; it was interrupted", file=entry.file,
                            line=entry.line, element=entry.tag)]
    bad = [i for i in issues if not isinstance(i, Issue)]
    if bad:
        return [Issue.error(f"action plugin {plugin.file.name}: check returned a "
                            f"{type(bad[0]).__name__}, not an Issue", file=plugin.file)]
    return issues


def check_actions(registry: ActionRegistry, config: TampConfigSpec | None = None,
                  domain: Mapping[str, int] | None = None,
                  where: Mapping[str, tuple[str | None, int | None]] | None = None) -> list[Issue]:
    """Plugin findings for `kauthpy check`: load errors, PDDL actions without a plugin, entry checks.

    `domain` maps each PDDL action to its arity, `where` to its (domain file, line)."""
    issues = [Issue.from_error(e) for e in registry.errors]
    domain_keys = {action_key(k): (k, v) for k, v in (domain or {}).items()}
    for key, (name, arity) in domain_keys.items():
        try:
            plugin = registry.get(name)
        except ActionPluginError as exc:
            if exc.key != key or exc.rank is None:      # not already listed as a load error
                file, line = (where or {}).get(name, (None, None))
                issues.append(Issue.error(f"(:action {name}): {exc.message}", file=file, line=line)
                              if file else Issue.from_error(exc))
            continue
        stem = action_key(plugin.file.stem)
        if stem != key and stem in domain_keys and plugin.origin != BUILTIN:
            issues.append(Issue.warning(f"{plugin.file.name} serves the action '{name}' (its ACTION's name), "
                                        f"not '{domain_keys[stem][0]}' as its file name says", file=plugin.file))
        if plugin.arity is not None and arity is not None and plugin.arity != arity:
            issues.append(Issue.error(f"plugin {plugin.name} declares arity {plugin.arity} but the PDDL "
                                      f"action {name} takes {arity} parameters", file=plugin.file))
    if config is None:
        return issues
    for e in config.entries:
        key = action_key(e.tag)
        if key in domain_keys:
            arity = domain_keys[key][1]
            if arity is not None and len(e.attributes) != arity:
                n = len(e.attributes)
                issues.append(Issue.error(f"{e.label()} has {n} attribute{'' if n == 1 else 's'} but the PDDL "
                                          f"action {domain_keys[key][0]} takes {arity} parameters",
                                          file=e.file, line=e.line, element=e.tag))
        elif domain is not None:
            issues.append(Issue.warning(f"{e.label()} names no action of the PDDL domain", file=e.file,
                                        line=e.line, element=e.tag))
        plugin = registry.find(e.tag)
        if plugin is None:
            if key not in domain_keys:
                issues.append(Issue.warning(f"no action plugin serves {e.label()}", file=e.file,
                                            line=e.line, element=e.tag))
            continue
        issues.extend(check_plugin(plugin, e, config))
    return issues
