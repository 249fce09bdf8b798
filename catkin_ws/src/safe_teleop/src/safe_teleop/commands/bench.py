"""``safe-teleop bench TARGET``: benchmarks, each printing its figures as one JSON object.

Targets are the modules of ``safe_teleop.benchmarks`` (controller, mesh, pipeline, pilot, ...).
"""

import argparse
import importlib
import pkgutil
from typing import Any, Dict

from safe_teleop import benchmarks

NAME = "bench"
HELP = "run a benchmark (controller, mesh, pipeline, pilot) and print p50/p99 figures"


def _targets():
    for info in sorted(pkgutil.iter_modules(benchmarks.__path__), key=lambda i: i.name):
        if info.name.startswith(("_", "stage_")) or info.name == "stats":
            continue
        module = importlib.import_module("%s.%s" % (benchmarks.__name__, info.name))
        if hasattr(module, "NAME") and hasattr(module, "run"):
            yield module


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from safe_teleop.cli import json_flag_parser

    json_flag = json_flag_parser()
    sub = parser.add_subparsers(dest="target", metavar="TARGET")
    sub.required = True
    for module in _targets():
        target = sub.add_parser(module.NAME, parents=[json_flag], help=getattr(module, "HELP", ""))
        if hasattr(module, "add_arguments"):
            module.add_arguments(target)
        target.set_defaults(_bench=module.run)


def run(args: argparse.Namespace) -> Dict[str, Any]:
    result = {"benchmark": args.target}
    result.update(args._bench(args))
    return result
