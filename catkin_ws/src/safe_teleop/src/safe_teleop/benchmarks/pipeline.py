"""``safe-teleop bench pipeline --stage speech,parse,ground``: latency of pipeline stages.

Each stage is a module ``safe_teleop.benchmarks.stage_<name>`` with ``run(args) -> dict``
(and optionally ``add_arguments(parser)``); the result has one entry per requested stage.
"""

import argparse
import importlib
import pkgutil
from typing import Any, Dict, List

from safe_teleop import benchmarks
from safe_teleop.errors import BadInput

NAME = "pipeline"
HELP = "latency (p50/p99) and accuracy of the voice/grounding pipeline stages"


def available_stages() -> List[str]:
    return sorted(i.name[len("stage_"):] for i in pkgutil.iter_modules(benchmarks.__path__)
                  if i.name.startswith("stage_"))


def _stage(name: str):
    return importlib.import_module("%s.stage_%s" % (benchmarks.__name__, name))


def add_arguments(parser: argparse.ArgumentParser) -> None:
    stages = available_stages()
    parser.add_argument("--stage", default=",".join(stages),
                        help="comma-separated stages among: %s" % ", ".join(stages))
    for name in stages:
        module = _stage(name)
        if hasattr(module, "add_arguments"):
            module.add_arguments(parser)


def run(args: argparse.Namespace) -> Dict[str, Any]:
    wanted = [s.strip() for s in args.stage.split(",") if s.strip()]
    unknown = sorted(set(wanted) - set(available_stages()))
    if unknown or not wanted:
        raise BadInput("unknown stage(s) %s; available: %s"
                       % (", ".join(unknown) or "(none given)", ", ".join(available_stages())))
    return {"stages": {name: _stage(name).run(args) for name in wanted}}
