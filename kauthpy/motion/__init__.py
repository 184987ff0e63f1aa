"""Motion planning: the planning space, OMPL's planners and kauthpy's ports, path re-validation.

OMPL's bindings are imported here first, with Ctrl-C held: an interrupt inside nanobind's module
initialisation was lost, or aborted the process ("terminate called ... python_error")."""

from kauthpy.interrupts import held

with held():
    import ompl.base
    import ompl.geometric
    import ompl.util

OMPL_MODULES = (ompl.base, ompl.geometric, ompl.util)
