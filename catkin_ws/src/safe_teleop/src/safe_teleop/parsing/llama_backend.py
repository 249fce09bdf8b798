"""Parser backend: an in-process GGUF model through llama-cpp-python, decoding constrained by
a grammar made from the JSON schema. llama-cpp-python is optional (it builds from source):
it is imported only when this backend is used."""

import atexit
import json
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

from safe_teleop.errors import BadInput
from safe_teleop.parsing.openai_backend import BackendError
from safe_teleop.parsing.schema import SCHEMA


@dataclass
class LlamaConfig:
    """model_path: a .gguf file. n_ctx: context in tokens. n_threads: CPU threads (0: auto)."""

    model_path: str = ""
    n_ctx: int = 2048
    n_threads: int = 0
    max_tokens: int = 200
    temperature: float = 0.0


def import_llama_cpp() -> Any:
    """The llama_cpp module, or BackendError saying how to get it."""
    try:
        import llama_cpp
    except ImportError:
        raise BackendError(
            "the llama_cpp backend needs llama-cpp-python, which is not installed "
            "(.venv/bin/pip install llama-cpp-python==0.3.36; it builds from source in ~5 min)") \
            from None
    return llama_cpp


_CACHE: Dict[Tuple[str, int, int], Tuple[Any, Any]] = {}
_LOCK = threading.Lock()


@atexit.register
def close_all() -> None:
    """Free the loaded models before interpreter teardown (llama_cpp's own finaliser fails
    when it runs after its module globals are gone)."""
    with _LOCK:
        for model, _ in _CACHE.values():
            try:
                model.close()
            except Exception:  # already freed
                pass
        _CACHE.clear()


def _load(config: LlamaConfig) -> Tuple[Any, Any]:
    if not config.model_path:
        raise BadInput("the llama_cpp backend needs a model path (.gguf)")
    if not Path(config.model_path).is_file():
        raise BadInput("GGUF model not found: %s" % config.model_path)
    llama_cpp = import_llama_cpp()
    key = (config.model_path, config.n_ctx, config.n_threads)
    with _LOCK:
        if key not in _CACHE:
            kwargs = {"model_path": config.model_path, "n_ctx": config.n_ctx,
                      "verbose": False}  # type: Dict[str, Any]
            if config.n_threads > 0:
                kwargs["n_threads"] = config.n_threads
            model = llama_cpp.Llama(**kwargs)
            grammar = llama_cpp.LlamaGrammar.from_json_schema(json.dumps(SCHEMA), verbose=False)
            _CACHE[key] = (model, grammar)
        return _CACHE[key]


def complete(config: LlamaConfig, messages: List[Dict[str, str]],
             loaded: Optional[Tuple[Any, Any]] = None) -> str:
    """The model's grammar-constrained answer text."""
    model, grammar = loaded or _load(config)
    try:
        out = model.create_chat_completion(messages=messages, grammar=grammar,
                                           temperature=config.temperature,
                                           max_tokens=config.max_tokens)
        return out["choices"][0]["message"]["content"] or ""
    except (KeyError, IndexError, TypeError, ValueError, RuntimeError) as exc:
        raise BackendError("llama_cpp completion failed: %s" % exc) from None
