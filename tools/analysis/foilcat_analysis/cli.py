"""The command line of the analysis tools:

    foilcat-analysis COMMAND [arguments]     (.venv/bin/foilcat-analysis)

Each command is one module's main(); `foilcat-analysis COMMAND --help`
describes its arguments."""

import importlib
import signal
import sys

# command: (module, its entry function, whether the command name is passed on, summary)
COMMANDS = {
    "turning-circle": ("maneuvers", "main", True, "a turning circle through the FMU with fmpy, its metrics"),
    "zigzag": ("maneuvers", "main", True, "a zigzag through the FMU with fmpy, its metrics"),
    "metrics": ("maneuvers", "main", True, "the maneuver metrics of a recorded CSV"),
    "table": ("maneuvers", "main", True, "the metrics table of maneuver results (JSON)"),
    "studies": ("studies", "main", False, "the paper's foil studies through the C master"),
    "physics": ("physics", "main", False, "the physics checks the docs quote, through the C master"),
    "sweep": ("sweep", "main", False, "a parameter sweep on Dask"),
    "report": ("report", "main", False, "the report page of a results folder"),
    "reference": ("reference", "main", False, "check or regenerate the reference results"),
    "examples": ("examples", "main", False, "check or regenerate the examples' expected outputs"),
    "plot-maneuvers": ("plots", "main_maneuvers", False, "one PNG per maneuver CSV"),
    "plot-polar": ("plots", "main_polar", False, "the velocity polar of foilcat polar --json"),
    "plot-timeseries": ("plots", "main_timeseries", False, "heave, roll, pitch and speed of CSVs"),
    "variables-table": ("variables_table", "main", False, "docs/variables.md from the FMU"),
}


def usage(out):
    print(__doc__.strip(), file=out)
    print("\ncommands:", file=out)
    for name, (_, _, _, summary) in COMMANDS.items():
        print(f"  {name:<16} {summary}", file=out)


def main(argv=None):
    """Runs the command; a Ctrl-C that the command does not take itself
    (while Python imports it, or in the middle of its work) ends it with one
    line and status 130, as the C master's, not a traceback."""
    argv = sys.argv[1:] if argv is None else list(argv)
    try:
        return _run(argv)
    except KeyboardInterrupt as e:
        signum = getattr(e, "signum", signal.SIGINT)  # a command's own may say which signal
        who = argv[0] if argv and argv[0] in COMMANDS else "foilcat-analysis"
        print(f"{who}: stopped by {signal.Signals(signum).name}", file=sys.stderr)
        return 128 + signum


def _run(argv):
    if not argv or argv[0] in ("-h", "--help"):
        usage(sys.stdout if argv else sys.stderr)
        return 0 if argv else 2
    name, rest = argv[0], argv[1:]
    if name not in COMMANDS:
        print(f"foilcat-analysis: unknown command '{name}'", file=sys.stderr)
        usage(sys.stderr)
        return 2
    module, func, keep_name, _ = COMMANDS[name]
    mod = importlib.import_module(f"{__package__}.{module}")
    return getattr(mod, func)(argv if keep_name else rest)
