"""Command parsing: a transcript and the known objects -> which objects to avoid / release.

``parse(text, objects, active, backend)`` and ``CommandParser`` (with dialogue state) are the
interface; backends: ``lexicon`` (embedded default, offline), ``openai`` (OpenAI-compatible chat
endpoint), ``llama_cpp`` (in-process GGUF). No rospy here.
"""

from safe_teleop.parsing.parser import BACKENDS, CommandParser, DialogueState, ParserConfig, parse
from safe_teleop.parsing.types import KnownObject, ParseResult, known_objects

__all__ = ["BACKENDS", "CommandParser", "DialogueState", "KnownObject", "ParseResult",
           "ParserConfig", "known_objects", "parse"]
