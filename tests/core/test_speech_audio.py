"""Audio utilities and the energy VAD, on real espeak-ng speech and on bad input."""

import wave

import numpy as np
import pytest

from safe_teleop.errors import BadInput
from safe_teleop.speech import audio, espeak, vad

pytestmark = pytest.mark.skipif(not espeak.available(), reason="espeak-ng not installed")


def test_wav_roundtrip_any_rate_and_stereo(tmp_path):
    t = np.arange(44100) / 44100.0
    tone = 0.5 * np.sin(2 * np.pi * 440.0 * t)
    path = tmp_path / "stereo.wav"
    with wave.open(str(path), "wb") as w:
        w.setnchannels(2)
        w.setsampwidth(2)
        w.setframerate(44100)
        w.writeframes(np.repeat(audio.to_pcm16(tone), 2).tobytes())
    clip = audio.load_wav(path)
    assert clip.rate_hz == 44100 and clip.samples.size == 44100
    np.testing.assert_allclose(clip.samples, tone, atol=1e-4)
    x16 = audio.resample(clip.samples, 44100)
    assert abs(x16.size - 16000) <= 1
    spectrum = np.abs(np.fft.rfft(x16))
    assert abs(np.argmax(spectrum) * 16000 / x16.size - 440.0) < 2.0   # same pitch at 16 kHz
    audio.write_wav(tmp_path / "mono.wav", audio.Audio(x16, 16000))
    assert audio.load_wav(tmp_path / "mono.wav").rate_hz == 16000


def test_pcm_widths():
    assert audio.pcm_to_float(bytes([128, 255, 0]), 1).tolist() == pytest.approx(
        [0.0, 127 / 128, -1.0])
    x = audio.pcm_to_float(np.array([16384, -16384], "<i2").tobytes(), 2)
    assert x.tolist() == [0.5, -0.5]
    assert audio.pcm_to_float(np.array([1 << 30], "<i4").tobytes(), 4)[0] == 0.5
    with pytest.raises(BadInput):
        audio.pcm_to_float(b"\x00\x00\x00", 3)
    with pytest.raises(BadInput):
        audio.pcm_to_float(b"\x00\x00" * 3, 2, channels=2)


def test_bad_audio_is_rejected(tmp_path):
    with pytest.raises(BadInput, match="empty"):
        audio.check(np.zeros(0), 16000)
    with pytest.raises(BadInput, match="NaN"):
        audio.check(np.array([0.0, np.nan]), 16000)
    with pytest.raises(BadInput, match="rate"):
        audio.check(np.zeros(10), 0)
    with pytest.raises(BadInput, match="longer"):
        audio.check(np.zeros(16000 * 61), 16000)
    (tmp_path / "junk.wav").write_bytes(b"not a wav at all")
    with pytest.raises(BadInput, match="WAV"):
        audio.load_wav(tmp_path / "junk.wav")
    with pytest.raises(BadInput, match="not found"):
        audio.load_wav(tmp_path / "missing.wav")


def test_condition_pads_normalises_and_dithers():
    clip = espeak.synthesize("avoid the ketchup")
    x = audio.condition(clip.samples, clip.rate_hz, pad_s=0.3)
    n16 = audio.resample(clip.samples, clip.rate_hz).size
    assert x.size == n16 + 2 * 4800
    assert np.abs(x).max() == pytest.approx(0.7, abs=0.01)
    assert np.count_nonzero(audio.to_pcm16(x[:4800]) == 0) < 4800      # no digital silence
    assert np.count_nonzero(audio.to_pcm16(x[:4800])) > 0


def test_vad_finds_the_speech_in_padded_audio():
    clip = espeak.synthesize("remove the mustard")
    x = audio.resample(clip.samples, clip.rate_hz)
    silence = np.random.default_rng(1).normal(0, 1e-3, 16000).astype(np.float32)
    padded = np.concatenate([silence, x, silence])
    loud = np.flatnonzero(np.abs(x) > 0.02)        # espeak's own output has silent edges
    first, last = vad.speech_bounds(padded, 16000)
    assert abs(first - (16000 + loud[0])) <= 4000
    assert abs(last - (16000 + loud[-1])) <= 4000
    assert vad.speech_bounds(silence, 16000) is None
    assert vad.trim(silence, 16000).size == silence.size


def test_vad_trigger_start_and_end_events():
    clip = espeak.synthesize("avoid the yellow box")
    x = audio.resample(clip.samples, clip.rate_hz)
    rng = np.random.default_rng(2)
    stream = np.concatenate([rng.normal(0, 1e-3, 16000), x, rng.normal(0, 1e-3, 24000)])
    trig = vad.VadTrigger(16000)
    events = []
    for k in range(0, stream.size, 1600):
        events += [(e, k / 16000.0) for e in trig.feed(stream[k:k + 1600])]
    names = [e for e, _ in events]
    assert names[0] == "start" and names[-1] == "end"
    assert events[0][1] == pytest.approx(1.0, abs=0.3)
    with pytest.raises(BadInput):
        vad.VadConfig(frame_ms=1.0)
