"""What a tampconfig names in its Kautham problem (robots, links and obstacles that must exist there),
and what its PDDL domain must be for a plan to be refined step by step."""

from __future__ import annotations

from ..errors import KauthpyError
from ..formats.tampconfig_xml import TampConfigSpec


def reference_errors(cfg: TampConfigSpec, problem) -> list[KauthpyError]:
    """Every <Rob>, <Link> and <Obj> of an entry, and every <Initial><Object kthname>, that names a
    robot, link or obstacle the loaded Kautham problem does not have."""
    names = {b.name for b in problem.obstacles}
    shown = ", ".join(sorted(names))
    out: list[KauthpyError] = []
    for e in cfg.entries:
        def bad(tag: str, message: str) -> None:
            out.append(KauthpyError(f"{e.label()}: {message}", file=str(e.file),
                                    line=e.line_of(tag.casefold()) or e.line, element=tag))
        rob = e.rob if e.rob is not None else 0
        if not 0 <= rob < len(problem.robots):
            bad("Rob", f"<Rob>{rob}</Rob>: {problem.file.name} has {len(problem.robots)} robot(s), numbered from 0")
            continue
        links = problem.robots[rob].model.links
        if e.link is not None and not 0 <= e.link < len(links):
            bad("Link", f"<Link>{e.link}</Link>: robot {problem.robots[rob].name} has links 0 to {len(links) - 1}")
        if e.obj is not None and e.obj not in names:
            bad("Obj", f"<Obj>{e.obj}</Obj>: {problem.file.name} has no obstacle called {e.obj!r} "
                       f"(obstacles: {shown})")
    for o in cfg.objects:
        if o.kthname not in names:
            out.append(KauthpyError(f"<Object name={o.name!r} kthname={o.kthname!r}>: {problem.file.name} has no "
                                    f"obstacle called {o.kthname!r} (obstacles: {shown})", file=str(cfg.file),
                                    line=o.line, element="Object"))
    return out


def domain_errors(domain, file) -> list[KauthpyError]:
    """Every durative action of the domain: the pipeline refines a plan one step after another, so a
    temporal plan (overlapping actions, durations) has no sequence of motions to become."""
    from ..task.pddl_ast import DurativeAction

    return [KauthpyError(f"durative action '{a.name}': the TAMP pipeline refines plans step by step and "
                         "cannot run durative actions; write it as an (:action ...) with its conditions "
                         "and effects", file=str(file), line=a.line)
            for a in domain.actions if isinstance(a, DurativeAction)]
