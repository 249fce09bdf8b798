"""Parser backend: an OpenAI-compatible chat endpoint (Ollama, llama.cpp server, vLLM).

POST ``{base_url}/chat/completions`` with ``response_format`` set to the JSON schema, so
servers that support constrained decoding return schema-valid JSON. stdlib only (urllib).
"""

import json
import socket
import urllib.error
import urllib.request
from dataclasses import dataclass
from typing import Any, Dict, List

from safe_teleop.errors import BadInput
from safe_teleop.parsing.schema import SCHEMA


class BackendError(RuntimeError):
    """The backend could not answer (unreachable, timeout, HTTP error, no content)."""


@dataclass
class OpenAIConfig:
    """Where the chat endpoint is and how to call it.

    base_url: up to and including ``/v1`` (Ollama: http://127.0.0.1:11434/v1, llama.cpp server:
    http://127.0.0.1:8080/v1). timeout_s: per request, seconds. response_format: json_schema
    (constrained), json_object (JSON mode) or none.
    """

    base_url: str = "http://127.0.0.1:11434/v1"
    model: str = "llama3:8b"
    api_key: str = ""
    timeout_s: float = 10.0
    temperature: float = 0.0
    max_tokens: int = 200
    response_format: str = "json_schema"

    def __post_init__(self) -> None:
        if not self.base_url.startswith(("http://", "https://")):
            raise BadInput("openai base_url must start with http:// or https://, got %r"
                           % self.base_url)
        if not self.timeout_s > 0:
            raise BadInput("openai timeout_s must be > 0 s, got %r" % self.timeout_s)
        if self.response_format not in ("json_schema", "json_object", "none"):
            raise BadInput("openai response_format must be json_schema, json_object or none")


def request_body(config: OpenAIConfig, messages: List[Dict[str, str]]) -> Dict[str, Any]:
    body = {"model": config.model, "messages": messages, "temperature": config.temperature,
            "max_tokens": config.max_tokens, "stream": False}  # type: Dict[str, Any]
    if config.response_format == "json_schema":
        body["response_format"] = {"type": "json_schema", "json_schema": {
            "name": "obstacle_command", "strict": True, "schema": SCHEMA}}
    elif config.response_format == "json_object":
        body["response_format"] = {"type": "json_object"}
    return body


def complete(config: OpenAIConfig, messages: List[Dict[str, str]]) -> str:
    """The assistant message's content. Raises BackendError on any transport problem."""
    data = json.dumps(request_body(config, messages)).encode("utf-8")
    headers = {"Content-Type": "application/json"}
    if config.api_key:
        headers["Authorization"] = "Bearer " + config.api_key
    req = urllib.request.Request(config.base_url.rstrip("/") + "/chat/completions", data=data,
                                 headers=headers, method="POST")
    try:
        with urllib.request.urlopen(req, timeout=config.timeout_s) as resp:
            payload = resp.read()
    except urllib.error.HTTPError as exc:
        raise BackendError("HTTP %d from %s" % (exc.code, config.base_url)) from None
    except (socket.timeout, TimeoutError):
        raise BackendError("no answer from %s within %.1f s"
                           % (config.base_url, config.timeout_s)) from None
    except (urllib.error.URLError, OSError) as exc:
        reason = getattr(exc, "reason", exc)
        if isinstance(reason, (socket.timeout, TimeoutError)):
            raise BackendError("no answer from %s within %.1f s"
                               % (config.base_url, config.timeout_s)) from None
        raise BackendError("cannot reach %s: %s" % (config.base_url, reason)) from None
    try:
        reply = json.loads(payload.decode("utf-8"))
        content = reply["choices"][0]["message"]["content"]
    except (ValueError, KeyError, IndexError, TypeError, UnicodeDecodeError):
        raise BackendError("not an OpenAI chat completion: %r" % payload[:200]) from None
    if not isinstance(content, str):
        raise BackendError("chat completion without text content")
    return content
