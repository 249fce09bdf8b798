"""LLM parser backends: the OpenAI chat client against a local stdlib server speaking the
protocol (valid, garbage, off-schema, HTTP errors, timeouts -> lexicon fallback), and the
llama_cpp backend (skipped without llama-cpp-python)."""

import http.server
import json
import threading
import time

import pytest

from safe_teleop.parsing import CommandParser, ParserConfig, parse
from safe_teleop.parsing.schema import OffSchema, validate
from safe_teleop.parsing.types import known_objects

OBJECTS = ["ketchup=red sauce bottle", "mustard=yellow sauce bottle", "yellow box"]


class ChatServer(http.server.ThreadingHTTPServer):
    """Answers POST /v1/chat/completions with ``content`` (or misbehaves per ``mode``)."""

    daemon_threads = True
    content = ""
    mode = "ok"
    requests: list = []


class Handler(http.server.BaseHTTPRequestHandler):
    def log_message(self, *args):  # keep pytest output clean
        pass

    def do_POST(self):
        server = self.server
        body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
        server.requests.append({"path": self.path, "body": body,
                                "auth": self.headers.get("Authorization")})
        if server.mode == "slow":
            time.sleep(1.5)
        if server.mode == "http500":
            self.send_response(500)
            self.end_headers()
            self.wfile.write(b"boom")
            return
        if server.mode == "not_openai":
            payload = b"<html>hello</html>"
        else:
            payload = json.dumps({"id": "x", "object": "chat.completion", "choices": [
                {"index": 0, "message": {"role": "assistant", "content": server.content},
                 "finish_reason": "stop"}]}).encode()
        try:
            self.send_response(200)
            self.send_header("Content-Type", "application/json")
            self.send_header("Content-Length", str(len(payload)))
            self.end_headers()
            self.wfile.write(payload)
        except (BrokenPipeError, ConnectionResetError):
            pass


@pytest.fixture()
def server():
    srv = ChatServer(("127.0.0.1", 0), Handler)
    srv.requests = []
    thread = threading.Thread(target=srv.serve_forever, kwargs={"poll_interval": 0.05},
                              daemon=True)
    thread.start()
    yield srv
    srv.shutdown()
    srv.server_close()


def config(srv, **kw):
    settings = {"base_url": "http://127.0.0.1:%d/v1" % srv.server_address[1],
                "model": "test-model", "timeout_s": 0.5}
    settings.update(kw)
    return ParserConfig(backend="openai", openai=settings)


def test_valid_answer_is_used_and_request_is_schema_constrained(server):
    server.content = json.dumps({"enable": ["Ketchup", "blue mug"], "disable": ["mustard"]})
    r = parse("avoid the red sauce and the blue mug, forget the mustard", OBJECTS,
              ["mustard"], backend="openai", config=config(server, api_key="sekrit"))
    assert r.backend == "openai" and r.error is None
    assert r.enable == ["ketchup", "blue mug"]      # canonical spelling restored
    assert r.disable == ["mustard"]
    assert r.raw == server.content
    req = server.requests[0]
    assert req["path"] == "/v1/chat/completions"
    assert req["auth"] == "Bearer sekrit"
    assert req["body"]["model"] == "test-model"
    fmt = req["body"]["response_format"]
    assert fmt["type"] == "json_schema"
    assert fmt["json_schema"]["schema"]["required"] == ["enable", "disable"]
    user = json.loads(req["body"]["messages"][-1]["content"])
    assert user["command"].startswith("avoid the red sauce")
    assert user["active"] == ["mustard"]
    assert {"name": "ketchup", "description": "red sauce bottle"} in user["known_objects"]


def test_fenced_json_is_accepted(server):
    server.content = "Sure!\n```json\n{\"enable\": [\"mustard\"], \"disable\": []}\n```"
    r = parse("avoid the monster", OBJECTS, backend="openai", config=config(server))
    assert r.backend == "openai" and r.enable == ["mustard"]


@pytest.mark.parametrize("content,why", [
    ("I think you want to avoid the ketchup.", "not JSON"),
    ("{\"enable\": \"ketchup\", \"disable\": []}", "off schema"),
    ("{\"enable\": [\"ketchup\"]}", "off schema"),
    ("{\"enable\": [], \"disable\": [], \"explanation\": \"x\"}", "off schema"),
    ("{\"enable\": [\"\"], \"disable\": []}", "off schema"),
    ("{\"enable\": [], \"disable\": [\"the moon\"]}", "cannot disable"),
    ("[1, 2, 3]", "off schema"),
])
def test_garbage_and_off_schema_fall_back_to_the_lexicon(server, content, why):
    server.content = content
    r = parse("avoid the red sauce", OBJECTS, backend="openai", config=config(server))
    assert r.backend == "lexicon" and r.requested == "openai"
    assert why in r.error
    assert r.enable == ["ketchup"] and r.disable == []


@pytest.mark.parametrize("mode,why", [("slow", "within 0.5 s"), ("http500", "HTTP 500"),
                                      ("not_openai", "not an OpenAI chat completion")])
def test_transport_failures_fall_back_to_the_lexicon(server, mode, why):
    server.mode = mode
    t0 = time.perf_counter()
    r = parse("remove the mustard", OBJECTS, ["mustard"], backend="openai",
              config=config(server))
    assert time.perf_counter() - t0 < 1.4       # the timeout, not the server, bounds the wait
    assert r.backend == "lexicon" and why in r.error
    assert r.disable == ["mustard"]


def test_unreachable_server_falls_back():
    cfg = ParserConfig(backend="openai", openai={"base_url": "http://127.0.0.1:9/v1",
                                                 "timeout_s": 0.5})
    r = parse("avoid the ketchup", OBJECTS, backend="openai", config=cfg)
    assert r.backend == "lexicon" and "cannot reach" in r.error


def test_llm_answers_update_the_dialogue_state(server):
    p = CommandParser(OBJECTS, config(server))
    server.content = json.dumps({"enable": ["ketchup"], "disable": []})
    p.parse("avoid the red sauce")
    server.content = "garbage"
    r = p.parse("remove it")
    assert r.backend == "lexicon" and r.disable == ["ketchup"]
    assert p.state.active == []
    second = json.loads(server.requests[1]["body"]["messages"][-1]["content"])
    assert second["active"] == ["ketchup"] and second["previous"] == ["ketchup"]


def test_validate_directly():
    objs = known_objects(OBJECTS)
    assert validate("{\"enable\": [\"yellow_box\"], \"disable\": []}", objs, []) == (
        ["yellow box"], [])
    with pytest.raises(OffSchema):
        validate("{\"enable\": [1], \"disable\": []}", objs, [])


def test_llama_cpp_backend_end_to_end(tmp_path):
    llama_cpp = pytest.importorskip(
        "llama_cpp", reason="llama-cpp-python is not installed (optional; builds from source)")
    gguf = tmp_path / "missing.gguf"
    r = parse("avoid the ketchup", OBJECTS, backend="llama_cpp",
              config=ParserConfig(backend="llama_cpp", llama={"model_path": str(gguf)}))
    assert r.backend == "lexicon" and "not found" in r.error
    assert llama_cpp.LlamaGrammar is not None


def test_llama_cpp_missing_package_is_a_clear_error(tmp_path):
    gguf = tmp_path / "model.gguf"
    gguf.write_bytes(b"GGUF")
    try:
        import llama_cpp  # noqa: F401
        pytest.skip("llama-cpp-python is installed")
    except ImportError:
        pass
    r = parse("avoid the ketchup", OBJECTS, backend="llama_cpp",
              config=ParserConfig(backend="llama_cpp", llama={"model_path": str(gguf)}))
    assert r.backend == "lexicon"
    assert "needs llama-cpp-python" in r.error and "pip install" in r.error
    assert r.enable == ["ketchup"]
