"""The ``safe-teleop`` command line.

Every subcommand is a module in ``safe_teleop.commands`` that defines::

    NAME = "mesh"                      # the subcommand
    HELP = "one line for --help"
    def add_arguments(parser): ...     # argparse arguments of the subcommand
    def run(args) -> dict: ...         # the result, printed as one JSON object with --json

so a new subcommand is a new file. ``run`` raises ``BadInput`` for input the user must fix:
the CLI then prints a one-line reason on stderr and exits 2. Success exits 0.
"""

import argparse
import importlib
import json
import math
import pkgutil
import sys
from typing import Any, Dict, List, Optional

from safe_teleop import __version__, commands
from safe_teleop.errors import BadInput

EXIT_OK = 0
EXIT_FAILURE = 1
EXIT_BAD_INPUT = 2


def _command_modules() -> List[Any]:
    modules = []
    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda i: i.name):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module("%s.%s" % (commands.__name__, info.name))
        if hasattr(module, "NAME") and hasattr(module, "run"):
            modules.append(module)
    return modules


def json_flag_parser() -> argparse.ArgumentParser:
    """A parent parser with ``--json`` for subcommands.

    Its default is SUPPRESS so that ``safe-teleop --json CMD`` and ``safe-teleop CMD --json``
    both work (a subparser default would overwrite the top-level flag).
    """
    parent = argparse.ArgumentParser(add_help=False)
    parent.add_argument("--json", action="store_true", default=argparse.SUPPRESS,
                        help="print the result as one JSON object on stdout")
    return parent


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with one subparser per command module."""
    parser = argparse.ArgumentParser(
        prog="safe-teleop", description="safe_teleop: safe bimanual teleoperation of a TIAGo++.")
    parser.add_argument("--json", action="store_true",
                        help="print the result as one JSON object on stdout")
    common = json_flag_parser()
    parser.add_argument("--version", action="version", version="safe-teleop " + __version__)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for module in _command_modules():
        cmd = sub.add_parser(module.NAME, parents=[common], help=getattr(module, "HELP", ""),
                             description=getattr(module, "HELP", ""))
        if hasattr(module, "add_arguments"):
            module.add_arguments(cmd)
        cmd.set_defaults(_run=module.run)
    return parser


def _json_safe(value: Any) -> Any:
    """Replace non-finite floats by None: JSON has no NaN or Infinity."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {str(k): _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    return value


def _print_human(result: Dict[str, Any]) -> None:
    for key, value in result.items():
        if isinstance(value, (dict, list)):
            value = json.dumps(_json_safe(value))
        print("%s: %s" % (key, value))


def main(argv: Optional[List[str]] = None) -> int:
    """Entry point; returns the process exit code."""
    parser = build_parser()
    # argparse exits 2 on usage errors itself, which matches EXIT_BAD_INPUT.
    args = parser.parse_args(argv)
    if not getattr(args, "_run", None):
        parser.print_help(sys.stderr)
        return EXIT_BAD_INPUT
    try:
        result = args._run(args)
    except BadInput as exc:
        print("safe-teleop %s: %s" % (args.command, str(exc).replace("\n", " ")), file=sys.stderr)
        return EXIT_BAD_INPUT
    if args.json:
        print(json.dumps(_json_safe(result), sort_keys=False))
    else:
        _print_human(result)
    return EXIT_OK


if __name__ == "__main__":
    sys.exit(main())
