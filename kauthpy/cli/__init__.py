"""The command line: `kauthpy` starts here, so that a Ctrl-C while its modules load is one line too."""

import sys


def run() -> None:
    """The `kauthpy` program: import the CLI (a Ctrl-C meanwhile is exit 130, no traceback), then run it."""
    try:
        from .main import run as main
    except KeyboardInterrupt:
        sys.stderr.write("interrupted\n")
        sys.exit(130)
    main()
