"""``bench pipeline --stage parse``: exact-match accuracy of the command parser on the suite
(tests/data/commands/suite.yaml; enable and disable compared as sets) and its latency."""

import argparse
from pathlib import Path
from typing import Any, Dict

from safe_teleop.benchmarks.stats import percentiles

NAME = "parse"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--parse-backend", default="lexicon",
                        help="parse: parser backend (default lexicon)")
    parser.add_argument("--parse-suite", type=Path, default=None,
                        help="parse: suite YAML (default tests/data/commands/suite.yaml)")
    parser.add_argument("--parse-url", default=None,
                        help="parse: openai backend base URL (up to /v1)")
    parser.add_argument("--parse-model", default=None,
                        help="parse: openai model name, or llama_cpp .gguf path")


def run(args: argparse.Namespace) -> Dict[str, Any]:
    from safe_teleop.parsing import ParserConfig, suite

    backend = getattr(args, "parse_backend", "lexicon")
    openai: Dict[str, Any] = {}
    llama: Dict[str, Any] = {}
    if getattr(args, "parse_url", None):
        openai["base_url"] = args.parse_url
    if getattr(args, "parse_model", None):
        (llama if backend == "llama_cpp" else openai)[
            "model_path" if backend == "llama_cpp" else "model"] = args.parse_model
    config = ParserConfig(backend=backend, openai=openai, llama=llama)
    data = suite.load(getattr(args, "parse_suite", None))
    result = suite.evaluate(data, backend, config)
    seconds = result.pop("seconds")
    result["latency"] = percentiles([s * 1000.0 for s in seconds], "ms")
    result["backend"] = backend
    result["goal_accuracy"] = 0.95
    result["meets_goal"] = result["accuracy"] >= 0.95
    return result
