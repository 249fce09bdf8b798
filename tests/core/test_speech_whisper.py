"""PLUMBING, not quality: the transformers Whisper backend end to end on a tiny randomly
initialised model built here from a
config (no download): byte-level BPE tokenizer files, processor, model and generation config
written to a directory, then loaded by path as a user's model would be. The decoder is set to
emit " avoid" at every step, so the decoding and detokenisation are checked exactly; quality is
not the point. Real-model figures: test_speech_faster_whisper.py and `bench pipeline --stage
speech --speech-suite tests/data/speech/commands.yaml --speech-backend faster_whisper`."""

import json

import numpy as np
import pytest

torch = pytest.importorskip("torch", reason="torch not installed (requirements/speech.txt)")
transformers = pytest.importorskip("transformers", reason="transformers not installed")

from safe_teleop.cli import main as cli_main  # noqa: E402
from safe_teleop.errors import BadInput  # noqa: E402
from safe_teleop.speech import audio, espeak, make_recognizer  # noqa: E402

LANGS = ["en", "es", "fr", "it", "ar"]


def _byte_chars():
    keep = list(range(ord("!"), ord("~") + 1)) + list(range(0xA1, 0xAD)) + \
        list(range(0xAE, 0x100))
    chars = dict((b, chr(b)) for b in keep)
    extra = 0
    for b in range(256):
        if b not in chars:
            chars[b] = chr(256 + extra)
            extra += 1
    return [chars[b] for b in range(256)]


def build_tiny_whisper(out):
    """A 2-layer, d_model 16 Whisper with a 275-token vocabulary in directory ``out``."""
    vocab = {c: i for i, c in enumerate(_byte_chars())}
    merges = ["\u0120 a", "\u0120a v", "o i", "\u0120av oi", "\u0120avoi d"]
    for m in merges:
        vocab[m.replace(" ", "")] = len(vocab)
    (out / "vocab.json").write_text(json.dumps(vocab))
    (out / "merges.txt").write_text("#version: 0.2\n" + "\n".join(merges) + "\n")
    tok = transformers.WhisperTokenizer(str(out / "vocab.json"), str(out / "merges.txt"),
                                        unk_token="<|endoftext|>", bos_token="<|endoftext|>",
                                        eos_token="<|endoftext|>", pad_token="<|endoftext|>")
    specials = (["<|startoftranscript|>"] + ["<|%s|>" % lang for lang in LANGS] +
                ["<|translate|>", "<|transcribe|>", "<|startoflm|>", "<|startofprev|>",
                 "<|nospeech|>", "<|notimestamps|>"])
    tok.add_special_tokens({"additional_special_tokens": specials})
    ids = {s: tok.convert_tokens_to_ids(s) for s in specials + ["<|endoftext|>"]}
    eot, sot = ids["<|endoftext|>"], ids["<|startoftranscript|>"]
    cfg = transformers.WhisperConfig(
        vocab_size=len(tok), num_mel_bins=80, encoder_layers=1, decoder_layers=1,
        encoder_attention_heads=2, decoder_attention_heads=2, encoder_ffn_dim=32,
        decoder_ffn_dim=32, d_model=16, max_source_positions=1500, max_target_positions=64,
        pad_token_id=eot, bos_token_id=eot, eos_token_id=eot, decoder_start_token_id=sot)
    torch.manual_seed(0)
    model = transformers.WhisperForConditionalGeneration(cfg)
    avoid = vocab["\u0120avoid"]
    with torch.no_grad():            # constant decoder output -> always " avoid"
        norm = model.model.decoder.layer_norm
        norm.weight.zero_()
        norm.bias.copy_(torch.linspace(-1.0, 1.0, 16))
        model.proj_out.weight.zero_()
        model.proj_out.weight[avoid] = norm.bias * 10.0
    model.generation_config = transformers.GenerationConfig(
        decoder_start_token_id=sot, eos_token_id=eot, pad_token_id=eot, bos_token_id=eot,
        max_length=48, is_multilingual=True,
        lang_to_id={"<|%s|>" % lang: ids["<|%s|>" % lang] for lang in LANGS},
        task_to_id={"transcribe": ids["<|transcribe|>"], "translate": ids["<|translate|>"]},
        no_timestamps_token_id=ids["<|notimestamps|>"], prev_sot_token_id=ids["<|startofprev|>"])
    model.save_pretrained(out)
    transformers.WhisperProcessor(feature_extractor=transformers.WhisperFeatureExtractor(
        feature_size=80), tokenizer=tok).save_pretrained(out)
    return out


@pytest.fixture(scope="module")
def model_dir(tmp_path_factory):
    return build_tiny_whisper(tmp_path_factory.mktemp("tiny_whisper"))


@pytest.fixture(scope="module")
def recognizer(model_dir):
    rec = make_recognizer("whisper", {"model": str(model_dir), "max_new_tokens": 4,
                                      "objects": ["ketchup", "mustard"]})
    assert rec.warm_up() > 0
    return rec


def test_forced_language_and_exact_decoding(recognizer):
    clip = espeak.synthesize("evita la caja amarilla", voice="es")
    t = recognizer.transcribe(clip.samples, clip.rate_hz, language="es")
    assert t.backend == "whisper" and t.language == "es"
    assert t.text.split() == ["avoid"] * len(t.text.split()) and t.text
    assert t.seconds > 0


@pytest.mark.parametrize("voice,said", [("it", "evita la senape"), ("ar", "تجنب الكاتشب"),
                                        ("en", "avoid the ketchup")])
def test_espeak_languages_through_whisper(recognizer, voice, said):
    clip = espeak.synthesize(said, voice=voice)
    t = recognizer.transcribe(clip.samples, clip.rate_hz, language=voice)
    assert t.language == voice and set(t.text.split()) == {"avoid"}


def test_auto_language_detection_and_prompt(recognizer):
    clip = espeak.synthesize("évite la moutarde", voice="fr")
    t = recognizer.transcribe(clip.samples, clip.rate_hz, vocabulary=["yellow box"],
                              language="auto")
    assert t.language in LANGS                # detected (meaningless for a random model)
    assert set(t.text.split()) == {"avoid"}   # the prompt is not echoed into the text
    ids = recognizer._prompt(["yellow box"])
    decoded = recognizer.processor.tokenizer.decode(ids, skip_special_tokens=False)
    assert decoded.startswith("<|startofprev|>") and "ketchup, mustard, yellow box" in decoded


def test_unknown_language_is_a_clear_error(recognizer):
    with pytest.raises(BadInput, match="whisper"):
        recognizer.transcribe(np.zeros(16000, np.float32), 16000, language="tlh")


def test_other_rates_are_resampled(recognizer):
    t = recognizer.transcribe(np.random.default_rng(0).normal(0, 0.1, 8000).astype(np.float32),
                              8000, language="en")
    assert t.language == "en"


def test_missing_model_is_a_clear_error(tmp_path):
    with pytest.raises(BadInput, match="cannot load Whisper model"):
        make_recognizer("whisper", {"model": str(tmp_path / "nothing-here")})
    with pytest.raises(BadInput, match="cannot load Whisper model"):
        make_recognizer("whisper", {"model": "openai/whisper-not-in-cache"})


def test_transcribe_cli_with_whisper(model_dir, tmp_path, capsys):
    wav = audio.write_wav(tmp_path / "cmd.wav", espeak.synthesize("avoid the ketchup"))
    rc = cli_main(["transcribe", str(wav), "--backend", "whisper", "--model", str(model_dir),
                   "--language", "it", "--vocabulary", "ketchup=red sauce bottle", "--json"])
    assert rc == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out) >= {"text", "language", "backend", "seconds"}
    assert out["backend"] == "whisper" and out["language"] == "it"
