"""Audio helpers for ASR: WAV loading, raw PCM decoding, resampling to 16 kHz, conditioning.

Samples are float32 in [-1, 1], mono; rates in Hz.
"""

import io
import wave
from dataclasses import dataclass
from pathlib import Path
from typing import Union

import numpy as np
from scipy.signal import resample_poly

from safe_teleop.errors import BadInput

#: The rate every ASR backend here works at (Hz).
ASR_RATE_HZ = 16000
#: Longest utterance accepted (s); push-to-talk commands are a few seconds.
MAX_SECONDS = 60.0


@dataclass
class Audio:
    """Mono samples (float32, [-1, 1]) at ``rate_hz``."""

    samples: np.ndarray
    rate_hz: int

    @property
    def seconds(self) -> float:
        return float(self.samples.size) / float(self.rate_hz)


def check(samples: np.ndarray, rate_hz: int, max_seconds: float = MAX_SECONDS) -> np.ndarray:
    """Samples as a finite float32 vector; BadInput for empty, NaN/inf, bad rate, too long."""
    if not isinstance(rate_hz, (int, np.integer)) or not 1000 <= int(rate_hz) <= 384000:
        raise BadInput("audio rate must be an integer in [1000, 384000] Hz, got %r" % (rate_hz,))
    x = np.asarray(samples, dtype=np.float32).reshape(-1)
    if x.size == 0:
        raise BadInput("empty audio")
    if not np.all(np.isfinite(x)):
        raise BadInput("audio contains NaN or infinite samples")
    if x.size / float(rate_hz) > max_seconds:
        raise BadInput("audio of %.1f s is longer than %.0f s" % (x.size / float(rate_hz),
                                                               max_seconds))
    return x


def pcm_to_float(data: bytes, sample_width: int, channels: int = 1) -> np.ndarray:
    """Interleaved little-endian integer PCM (1, 2 or 4 bytes a sample) -> mono float32."""
    if channels < 1:
        raise BadInput("audio must have at least one channel, got %d" % channels)
    if sample_width == 1:
        x = (np.frombuffer(data, dtype=np.uint8).astype(np.float32) - 128.0) / 128.0
    elif sample_width == 2:
        x = np.frombuffer(data, dtype="<i2").astype(np.float32) / 32768.0
    elif sample_width == 4:
        x = np.frombuffer(data, dtype="<i4").astype(np.float32) / 2147483648.0
    else:
        raise BadInput("unsupported PCM sample width %d bytes" % sample_width)
    if x.size % channels:
        raise BadInput("PCM data of %d samples is not a whole number of %d-channel frames"
                       % (x.size, channels))
    if channels > 1:
        x = x.reshape(-1, channels).mean(axis=1)
    return x


def load_wav(source: Union[str, Path, bytes]) -> Audio:
    """Read a PCM WAV file (path or bytes), mixed down to mono. BadInput when it is not one."""
    try:
        if isinstance(source, (bytes, bytearray)):
            handle = wave.open(io.BytesIO(bytes(source)), "rb")
        else:
            path = Path(source)
            if not path.is_file():
                raise BadInput("audio file not found: %s" % path)
            handle = wave.open(str(path), "rb")
        with handle as w:
            rate, width, channels = w.getframerate(), w.getsampwidth(), w.getnchannels()
            data = w.readframes(w.getnframes())
    except (wave.Error, EOFError) as exc:
        raise BadInput("not a PCM WAV file: %s" % exc) from None
    samples = pcm_to_float(data, width, channels)
    return Audio(check(samples, rate), int(rate))


def write_wav(path: Union[str, Path], audio: Audio) -> Path:
    """Write 16-bit mono PCM."""
    path = Path(path)
    with wave.open(str(path), "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(audio.rate_hz)
        w.writeframes(to_pcm16(audio.samples).tobytes())
    return path


def resample(samples: np.ndarray, rate_hz: int, target_hz: int = ASR_RATE_HZ) -> np.ndarray:
    """Polyphase resampling (anti-aliased) from ``rate_hz`` to ``target_hz``."""
    if rate_hz == target_hz:
        return np.asarray(samples, dtype=np.float32)
    g = np.gcd(int(rate_hz), int(target_hz))
    return resample_poly(np.asarray(samples, dtype=np.float64), target_hz // g,
                         rate_hz // g).astype(np.float32)


def to_pcm16(samples: np.ndarray) -> np.ndarray:
    """float [-1, 1] -> int16 (clipped)."""
    return np.clip(np.round(np.asarray(samples) * 32767.0), -32768, 32767).astype(np.int16)


def condition(samples: np.ndarray, rate_hz: int, pad_s: float = 0.3, peak: float = 0.7,
              dither: float = 1e-4, seed: int = 0) -> np.ndarray:
    """Ready for a recogniser at 16 kHz: resampled, DC removed, peak-normalised to ``peak``,
    padded with ``pad_s`` seconds of silence each side, and dithered (digital silence — exact
    zeros — derails pocketsphinx's features)."""
    x = resample(check(samples, rate_hz), rate_hz).astype(np.float64)
    x = x - x.mean()
    top = float(np.abs(x).max())
    if top > 1e-4:
        x = x * (peak / top)
    pad = np.zeros(int(round(pad_s * ASR_RATE_HZ)))
    x = np.concatenate([pad, x, pad])
    x = x + np.random.default_rng(seed).normal(0.0, dither, x.size)
    return x.astype(np.float32)
