"""Voice-activity detection by frame energy against an adaptive noise floor (no model, no
extra package): trims silence off an utterance, and a streaming trigger that can replace the
push-to-talk button (start after ``start_ms`` of speech, end after ``hangover_ms`` of silence).
"""

from dataclasses import dataclass
from typing import List, Optional, Tuple

import numpy as np

from safe_teleop.errors import BadInput


@dataclass
class VadConfig:
    """frame_ms: analysis frame (ms). ratio_db: speech when a frame's energy is this many dB
    above the noise floor. min_rms: absolute floor of speech RMS (full scale 1.0).
    start_ms / hangover_ms: speech needed to start / silence needed to end an utterance (ms).
    """

    frame_ms: float = 30.0
    ratio_db: float = 12.0
    min_rms: float = 0.005
    start_ms: float = 90.0
    hangover_ms: float = 600.0
    margin_ms: float = 150.0

    def __post_init__(self) -> None:
        if not (5.0 <= self.frame_ms <= 100.0):
            raise BadInput("vad frame_ms must be in [5, 100] ms")
        if self.ratio_db <= 0 or self.min_rms <= 0 or self.hangover_ms <= 0:
            raise BadInput("vad ratio_db, min_rms and hangover_ms must be > 0")


def frame_rms(samples: np.ndarray, rate_hz: int, frame_ms: float) -> np.ndarray:
    n = max(1, int(rate_hz * frame_ms / 1000.0))
    count = samples.size // n
    if count == 0:
        return np.zeros(0)
    frames = samples[:count * n].reshape(count, n).astype(np.float64)
    return np.sqrt(np.mean(frames ** 2, axis=1))


def speech_mask(samples: np.ndarray, rate_hz: int, config: VadConfig) -> np.ndarray:
    rms = frame_rms(samples, rate_hz, config.frame_ms)
    if rms.size == 0:
        return np.zeros(0, dtype=bool)
    floor = max(float(np.percentile(rms, 10)), 1e-6)
    threshold = max(config.min_rms, floor * 10 ** (config.ratio_db / 20.0))
    return rms > threshold


def speech_bounds(samples: np.ndarray, rate_hz: int,
                  config: Optional[VadConfig] = None) -> Optional[Tuple[int, int]]:
    """(first, last) sample index of speech with a margin, or None when there is none."""
    config = config or VadConfig()
    mask = speech_mask(samples, rate_hz, config)
    if not mask.any():
        return None
    n = int(rate_hz * config.frame_ms / 1000.0)
    margin = int(rate_hz * config.margin_ms / 1000.0)
    idx = np.flatnonzero(mask)
    return max(0, idx[0] * n - margin), min(samples.size, (idx[-1] + 1) * n + margin)


def trim(samples: np.ndarray, rate_hz: int, config: Optional[VadConfig] = None) -> np.ndarray:
    """The speech part of an utterance (all of it when no speech is found)."""
    bounds = speech_bounds(samples, rate_hz, config)
    if bounds is None:
        return samples
    return samples[bounds[0]:bounds[1]]


class VadTrigger:
    """Streaming voice trigger: ``feed(chunk)`` returns "start", "end" or None per chunk.
    The noise floor adapts slowly while nobody speaks."""

    def __init__(self, rate_hz: int, config: Optional[VadConfig] = None) -> None:
        self.rate_hz = rate_hz
        self.config = config or VadConfig()
        self.frame = max(1, int(rate_hz * self.config.frame_ms / 1000.0))
        self.floor = 1e-3
        self.speaking = False
        self.voiced_ms = 0.0
        self.silent_ms = 0.0
        self._rest = np.zeros(0, dtype=np.float32)

    def feed(self, chunk: np.ndarray) -> List[str]:
        x = np.concatenate([self._rest, np.asarray(chunk, dtype=np.float32).reshape(-1)])
        count = x.size // self.frame
        self._rest = x[count * self.frame:]
        events: List[str] = []
        cfg = self.config
        for k in range(count):
            f = x[k * self.frame:(k + 1) * self.frame].astype(np.float64)
            rms = float(np.sqrt(np.mean(f ** 2)))
            loud = rms > max(cfg.min_rms, self.floor * 10 ** (cfg.ratio_db / 20.0))
            if not loud and not self.speaking:
                self.floor = 0.95 * self.floor + 0.05 * max(rms, 1e-6)
            if loud:
                self.voiced_ms += cfg.frame_ms
                self.silent_ms = 0.0
                if not self.speaking and self.voiced_ms >= cfg.start_ms:
                    self.speaking = True
                    events.append("start")
            else:
                self.voiced_ms = 0.0 if not self.speaking else self.voiced_ms
                self.silent_ms += cfg.frame_ms
                if self.speaking and self.silent_ms >= cfg.hangover_ms:
                    self.speaking = False
                    self.voiced_ms = 0.0
                    events.append("end")
        return events
