"""``bench pipeline --stage parse``: exact-match accuracy of the command parser (enable and
disable compared as sets) and its latency, on the development set (tests/data/commands/
suite.yaml) and, reported apart, the frozen evaluation set of never-seen commands
(tests/data/commands/eval.yaml).

Every answer is labelled with the backend that produced it. With an LLM backend, an answer the
lexicon gave instead (the LLM failed, timed out or was unreachable) is a fallback: it is counted
in ``fallbacks`` and scores nothing for the LLM (``accuracy`` is the LLM's own right answers over
all cases; ``accuracy_with_fallback`` is the pipeline's). A run where every answer fell back says
``llm_reachable: false``."""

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
    parser.add_argument("--parse-resolver", default="auto",
                        help="parse: object resolver auto | semantic | lexicon (default auto)")
    parser.add_argument("--parse-no-eval", action="store_true",
                        help="parse: skip the evaluation set (tests/data/commands/eval.yaml)")


def score(data: Dict[str, Any], backend: str, config: Any) -> Dict[str, Any]:
    """One suite: accuracy of the requested backend's own answers, fallbacks, latency."""
    from safe_teleop_eval.parsing import suite

    result = suite.evaluate(data, backend, config)
    seconds = result.pop("seconds")
    n = result["cases"]
    own = result["correct_by"].get(backend, 0)
    result["fallbacks"] = n - result["answered_by"].get(backend, 0)
    result["accuracy_with_fallback"] = result["accuracy"]
    result["accuracy"] = own / float(n) if n else 0.0
    if backend != "lexicon":
        result["llm_reachable"] = result["answered_by"].get(backend, 0) > 0
    result["latency"] = percentiles([s * 1000.0 for s in seconds], "ms")
    return result


def run(args: argparse.Namespace) -> Dict[str, Any]:
    from safe_teleop.parsing import ParserConfig
    from safe_teleop_eval.parsing import suite

    backend = getattr(args, "parse_backend", "lexicon")
    openai: Dict[str, Any] = {}
    llama: Dict[str, Any] = {}
    if getattr(args, "parse_url", None):
        openai["base_url"] = args.parse_url
    if getattr(args, "parse_model", None):
        (llama if backend == "llama_cpp" else openai)[
            "model_path" if backend == "llama_cpp" else "model"] = args.parse_model
    config = ParserConfig(backend=backend, openai=openai, llama=llama,
                          resolver=getattr(args, "parse_resolver", None) or "auto")
    from safe_teleop.parsing.parser import semantic_resolver
    resolver = "semantic" if semantic_resolver(config) is not None else "lexicon"
    path = getattr(args, "parse_suite", None)
    result = score(suite.load(path), backend, config)
    result["set"] = str(path) if path else "development (tests/data/commands/suite.yaml)"
    result["backend"] = backend
    result["resolver"] = resolver
    result["goal_accuracy"] = 0.95
    result["meets_goal"] = result["accuracy"] >= 0.95
    if not path and not getattr(args, "parse_no_eval", False):
        ev = score(suite.load(suite.eval_path()), backend, config)
        ev["set"] = "evaluation, frozen (tests/data/commands/eval.yaml)"
        ev["goal_accuracy"] = 0.90
        ev["by_language"] = {lang: ev["by_tag"].get(lang) for lang in ("en", "es", "fr", "it")}
        esfrit = [ev["by_tag"][t] for t in ("es", "fr", "it") if t in ev["by_tag"]]
        ev["es_fr_it"] = {"correct": sum(t["correct"] for t in esfrit),
                          "cases": sum(t["cases"] for t in esfrit)}
        en = ev["by_tag"].get("en", {"correct": 0, "cases": 1})
        ev["meets_goal_en"] = en["correct"] >= 0.9 * en["cases"]
        ev["meets_goal_es_fr_it"] = ev["es_fr_it"]["correct"] >= 0.9 * ev["es_fr_it"]["cases"]
        result["eval"] = ev
    return result
