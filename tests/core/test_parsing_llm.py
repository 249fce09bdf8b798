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


def build_tiny_gguf(path):
    """A 1-layer llama GGUF (d 32) whose vocabulary is SentencePiece byte fallback only.

    Every token has the same embedding and the blocks are zero, so the hidden state is
    constant and the output layer fixes one preference order over tokens: "]" > "}" > '"' >
    "{" > "," > ":" > "[" > the rest. Under the JSON-schema grammar, greedy decoding must then
    write {"enable":[],"disable":[]}: the grammar, not the random weights, makes it valid.
    """
    gguf = pytest.importorskip("gguf", reason="the gguf package is not installed")
    import numpy as np

    d, ff, heads = 32, 64, 2
    tokens = [b"<unk>", b"<s>", b"</s>"] + [("<0x%02X>" % b).encode() for b in range(256)]
    types = [2, 3, 3] + [6] * 256                   # unknown, control, control, byte
    vocab = len(tokens)
    w = gguf.GGUFWriter(str(path), "llama")
    w.add_context_length(8192)
    w.add_embedding_length(d)
    w.add_block_count(1)
    w.add_feed_forward_length(ff)
    w.add_head_count(heads)
    w.add_head_count_kv(heads)
    w.add_rope_dimension_count(d // heads)
    w.add_layer_norm_rms_eps(1e-5)
    w.add_tokenizer_model("llama")
    w.add_token_list(tokens)
    w.add_token_scores([0.0] * vocab)
    w.add_token_types(types)
    w.add_unk_token_id(0)
    w.add_bos_token_id(1)
    w.add_eos_token_id(2)
    f32 = np.float32
    w.add_tensor("token_embd.weight", np.full((vocab, d), 0.5, f32))
    w.add_tensor("output_norm.weight", np.ones(d, f32))
    out = np.zeros((vocab, d), f32)
    for rank, char in enumerate("]}\"{,:["):
        out[3 + ord(char)] = (7.0 - rank) / d
    w.add_tensor("output.weight", out)
    for name, shape in [("attn_norm.weight", (d,)), ("ffn_norm.weight", (d,)),
                        ("attn_q.weight", (d, d)), ("attn_k.weight", (d, d)),
                        ("attn_v.weight", (d, d)), ("attn_output.weight", (d, d)),
                        ("ffn_gate.weight", (ff, d)), ("ffn_up.weight", (ff, d)),
                        ("ffn_down.weight", (d, ff))]:
        value = np.ones(shape, f32) if name.endswith("norm.weight") else np.zeros(shape, f32)
        w.add_tensor("blk.0." + name, value)
    w.write_header_to_file()
    w.write_kv_data_to_file()
    w.write_tensors_to_file()
    w.close()
    return path


def test_llama_cpp_backend_end_to_end_on_a_tiny_model(tmp_path):
    """PLUMBING, not quality: a 1-layer GGUF whose output is fixed by construction."""
    pytest.importorskip(
        "llama_cpp", reason="llama-cpp-python is not installed (optional; builds from source)")
    gguf_path = build_tiny_gguf(tmp_path / "tiny.gguf")
    cfg = ParserConfig(backend="llama_cpp", llama={"model_path": str(gguf_path),
                                                   "n_ctx": 8192, "max_tokens": 64})
    r = parse("avoid the ketchup", OBJECTS, backend="llama_cpp", config=cfg)
    assert r.error is None, r.error
    assert r.backend == "llama_cpp"
    assert json.loads(r.raw) == {"enable": [], "disable": []}
    assert r.enable == [] and r.disable == []
    missing = ParserConfig(backend="llama_cpp", llama={"model_path": str(tmp_path / "no.gguf")})
    r = parse("avoid the ketchup", OBJECTS, backend="llama_cpp", config=missing)
    assert r.backend == "lexicon" and "not found" in r.error and r.enable == ["ketchup"]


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


def test_benchmark_labels_answers_and_scores_nothing_for_a_fallback(server):
    """bench --stage parse: every answer carries the backend that produced it; lexicon
    fallbacks are counted and score nothing for the LLM; an unreachable LLM says so."""
    from safe_teleop.benchmarks import stage_parse

    data = {"objects": OBJECTS, "cases": [
        {"text": "avoid the ketchup", "enable": ["ketchup"], "disable": []},
        {"text": "avoid the mustard", "enable": ["mustard"], "disable": []}]}
    # a server that always answers ketchup: one LLM answer right, one wrong, no fallback
    server.content = json.dumps({"enable": ["ketchup"], "disable": []})
    r = stage_parse.score(data, "openai", config(server))
    assert r["answered_by"] == {"openai": 2} and r["fallbacks"] == 0
    assert r["accuracy"] == 0.5 and r["llm_reachable"]
    # garbage: the lexicon answers both right, but that is not the LLM's score
    server.content = "not json"
    r = stage_parse.score(data, "openai", config(server))
    assert r["answered_by"] == {"lexicon": 2} and r["fallbacks"] == 2
    assert r["accuracy"] == 0.0 and r["accuracy_with_fallback"] == 1.0
    unreachable = ParserConfig(backend="openai", openai={"base_url": "http://127.0.0.1:9/v1",
                                                         "timeout_s": 0.3})
    r = stage_parse.score(data, "openai", unreachable)
    assert not r["llm_reachable"] and r["accuracy"] == 0.0
    assert all(f["backend"] == "lexicon" for f in r["failures"])
