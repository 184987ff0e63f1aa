"""Built-in action plugins, shipped with kauthpy as the package `kauthpy.builtin_actions`.

This folder is the repository's top-level `actions/`; pyproject.toml installs it as
`kauthpy.builtin_actions`, so the built-ins work wherever kauthpy is installed. Each `NAME.py` here is a
plugin like any user one: `kauthpy.tamp.actions.load_actions` imports it by path and searches this
folder last, after the --actions folders and the tampconfig's own actions/ folder, so a user file for
the same action overrides it. `_common.py` (skipped by discovery) holds what the built-ins share.
See docs/actions.md.
"""
