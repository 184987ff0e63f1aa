"""Built-in action plugins, shipped with the package (MOVE.py, ...).

Each file here is a plugin like any user one: `kauthpy.tamp.actions.load_actions` imports it by path and
searches this folder last, after the --actions folders and the tampconfig's own actions/ folder, so a
user file with the same action name overrides it. See docs/actions.md.
"""
