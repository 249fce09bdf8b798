"""``safe-teleop parse "TEXT" --objects NAME ...``: which objects a command enables/disables."""

import argparse
from typing import Any, Dict

NAME = "parse"
HELP = "parse a voice command into the objects to avoid (enable) and release (disable)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from safe_teleop.parsing import BACKENDS

    parser.add_argument("text", metavar="TEXT", help="the transcript")
    parser.add_argument("--objects", nargs="*", default=[], metavar="NAME",
                        help="known objects: NAME or 'NAME=description' (e.g. "
                             "'ketchup=red sauce bottle')")
    parser.add_argument("--active", nargs="*", default=[], metavar="NAME",
                        help="objects avoided now, oldest first ('remove it' is the last one)")
    parser.add_argument("--backend", default="lexicon", choices=BACKENDS,
                        help="parser backend (default lexicon, embedded and offline)")
    parser.add_argument("--url", default=None,
                        help="openai: base URL of the chat endpoint, up to /v1")
    parser.add_argument("--model", default=None,
                        help="openai: model name; llama_cpp: path of the .gguf file")
    parser.add_argument("--timeout", type=float, default=None, help="openai: timeout (s)")


def run(args: argparse.Namespace) -> Dict[str, Any]:
    from safe_teleop.parsing import ParserConfig, parse

    openai: Dict[str, Any] = {}
    llama: Dict[str, Any] = {}
    if args.url:
        openai["base_url"] = args.url
    if args.timeout is not None:
        openai["timeout_s"] = args.timeout
    if args.model:
        if args.backend == "llama_cpp":
            llama["model_path"] = args.model
        else:
            openai["model"] = args.model
    config = ParserConfig(backend=args.backend, openai=openai, llama=llama)
    result = parse(args.text, args.objects, args.active, backend=args.backend, config=config)
    return result.as_dict()
