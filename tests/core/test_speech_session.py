"""Push-to-talk recording, the transcription worker, the CLIs and the benchmark stages."""

import argparse
import json
import threading

import numpy as np
import pytest

from safe_teleop.cli import main as cli_main
from safe_teleop.errors import BadInput
from safe_teleop.speech import audio, espeak, make_recognizer
from safe_teleop.speech.session import PushToTalk, Transcriber

pytestmark = pytest.mark.skipif(not espeak.available(), reason="espeak-ng not installed")


def test_push_to_talk_collects_between_press_and_release():
    ptt = PushToTalk(16000, max_seconds=1.0)
    ptt.add(np.ones(100, np.float32))          # before the press: dropped
    assert ptt.release() is None
    ptt.press()
    for _ in range(30):
        ptt.add(np.full(1600, 0.1, np.float32))
    utt = ptt.release()
    assert utt.samples.size == 16000 and ptt.truncated      # capped at max_seconds
    assert ptt.release() is None
    ptt.press()
    with pytest.raises(BadInput, match="NaN"):
        ptt.add(np.array([np.nan], np.float32))
    with pytest.raises(BadInput):
        PushToTalk(16000, trigger="clap")


def test_vad_trigger_mode_makes_utterances_without_the_button():
    clip = espeak.synthesize("avoid the mustard")
    x = audio.resample(clip.samples, clip.rate_hz)
    rng = np.random.default_rng(0)
    stream = np.concatenate([rng.normal(0, 1e-3, 8000), x, rng.normal(0, 1e-3, 16000)])
    ptt = PushToTalk(16000, trigger="vad")
    utts = [u for k in range(0, stream.size, 800) for u in [ptt.add(stream[k:k + 800])] if u]
    assert len(utts) == 1
    assert 0.5 * x.size < utts[0].samples.size < 1.5 * x.size + 16000


def test_transcriber_worker_results_and_errors():
    rec = make_recognizer("pocketsphinx", {"objects": ["mustard", "ketchup"]})
    results, errors = [], []
    done = threading.Event()

    def ok(t, u):
        results.append(t.text)
        done.set()

    def bad(msg, u):
        errors.append(msg)
        done.set()

    worker = Transcriber(rec, ok, bad)
    ptt = PushToTalk(16000)
    ptt.press()
    ptt.add(np.zeros(800, np.float32))          # 50 ms: too short
    worker.submit(ptt.release())
    assert done.wait(10.0) and "too short" in errors[-1]
    done.clear()
    clip = espeak.synthesize("remove the mustard")
    ptt.press()
    ptt.add(audio.resample(clip.samples, clip.rate_hz))
    worker.submit(ptt.release())
    assert done.wait(20.0)
    assert results == ["remove the mustard"]
    worker.close()


def test_parse_cli(capsys):
    rc = cli_main(["parse", "évite la sauce rouge et enlève la boîte jaune", "--objects",
                   "ketchup=red sauce bottle", "yellow box", "--active", "yellow box",
                   "--json"])
    out = json.loads(capsys.readouterr().out)
    assert rc == 0
    assert out["enable"] == ["ketchup"] and out["disable"] == ["yellow box"]
    assert out["backend"] == "lexicon" and out["seconds"] >= 0
    assert cli_main(["parse", "avoid it", "--objects", "=x", "--json"]) == 2
    assert "empty name" in capsys.readouterr().err


def test_transcribe_cli_pocketsphinx(tmp_path, capsys):
    wav = audio.write_wav(tmp_path / "cmd.wav", espeak.synthesize("avoid the blue mug"))
    rc = cli_main(["transcribe", str(wav), "--vocabulary", "blue mug", "ketchup", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert rc == 0
    assert out["text"] == "avoid the blue mug"
    assert out["language"] == "en" and out["backend"] == "pocketsphinx" and out["seconds"] > 0
    (tmp_path / "bad.wav").write_bytes(b"RIFF????WAVEjunk")
    assert cli_main(["transcribe", str(tmp_path / "bad.wav"), "--json"]) == 2
    assert "WAV" in capsys.readouterr().err
    assert cli_main(["transcribe", str(wav), "--settings", "[1]", "--json"]) == 2


def test_benchmark_stages_run():
    from safe_teleop.benchmarks import stage_parse, stage_speech

    args = argparse.Namespace(speech_repeats=1, speech_bestpath=False, parse_backend="lexicon",
                              parse_suite=None, parse_url=None, parse_model=None)
    speech = stage_speech.run(args)
    assert speech["samples"] == len(stage_speech.COMMANDS)
    assert speech["latency"]["p50_ms"] > 0 and speech["commands_correct"] >= 0.8
    parse = stage_parse.run(args)
    assert parse["cases"] >= 100 and parse["meets_goal"]


def test_microphone_without_portaudio_is_a_clear_error():
    from safe_teleop.speech import microphone

    try:
        import sounddevice  # noqa: F401
        pytest.skip("PortAudio is installed here; the error path cannot be reached")
    except OSError:
        pass
    with pytest.raises(BadInput, match="libportaudio2"):
        microphone.open_input(16000, lambda x: None)


def test_speech_node_config_validation():
    from pathlib import Path

    import yaml

    from safe_teleop.speech.config import SpeechNodeConfig

    shipped = Path(__file__).resolve().parents[2] / "catkin_ws/src/safe_teleop/config/speech.yaml"
    cfg = SpeechNodeConfig.from_dict(yaml.safe_load(shipped.read_text()))
    assert cfg.backend == "pocketsphinx" and cfg.audio_rate_hz == 16000
    for bad in ({"backend": "vosk"}, {"source": "radio"}, {"trigger": "clap"},
                {"audio_rate_hz": "fast"}, {"audio_rate_hz": 100}, {"max_seconds": 0},
                {"settings": [1]}, {"vocabulary": "ketchup"}, {"sample_rate": 16000}):
        with pytest.raises(BadInput):
            SpeechNodeConfig.from_dict(bad)
