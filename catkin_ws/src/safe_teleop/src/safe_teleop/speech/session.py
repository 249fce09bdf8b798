"""Push-to-talk recording and background transcription, without ROS (speech_node is a thin
shell over this). Audio arrives in chunks (from a topic or the microphone) while the button is
held; on release the utterance goes to a worker thread that transcribes it and hands the
Transcript (or the error) to a callback."""

import queue
import threading
import time
from dataclasses import dataclass
from typing import Callable, List, Optional, Sequence

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.speech import vad
from safe_teleop.speech.types import Recognizer, Transcript


@dataclass
class Utterance:
    samples: np.ndarray
    rate_hz: int
    released_at: float        # time.monotonic() of the release (s)


class PushToTalk:
    """Collects chunks between ``press()`` and ``release()``; ``max_seconds`` caps the length
    (older audio is kept, later chunks dropped). With ``trigger="vad"``, speech itself starts
    and ends utterances and the button is ignored."""

    def __init__(self, rate_hz: int, max_seconds: float = 15.0, trigger: str = "ptt",
                 vad_config: Optional[vad.VadConfig] = None) -> None:
        if trigger not in ("ptt", "vad"):
            raise BadInput("trigger must be 'ptt' or 'vad', got %r" % trigger)
        if not 1000 <= rate_hz <= 192000:
            raise BadInput("audio rate must be in [1000, 192000] Hz, got %r" % rate_hz)
        self.rate_hz = int(rate_hz)
        self.max_samples = int(max_seconds * rate_hz)
        self.trigger = trigger
        self._vad = vad.VadTrigger(rate_hz, vad_config) if trigger == "vad" else None
        self._chunks: List[np.ndarray] = []
        self._count = 0
        self._lock = threading.Lock()
        self.recording = False
        self.truncated = False

    def press(self) -> None:
        with self._lock:
            if not self.recording:
                self._chunks, self._count, self.truncated = [], 0, False
                self.recording = True

    def release(self) -> Optional[Utterance]:
        """The utterance since the press, or None when nothing was recorded."""
        with self._lock:
            if not self.recording:
                return None
            self.recording = False
            chunks, self._chunks = self._chunks, []
        if not chunks:
            return None
        return Utterance(np.concatenate(chunks), self.rate_hz, time.monotonic())

    def add(self, chunk: np.ndarray) -> Optional[Utterance]:
        """Append audio (float32 [-1, 1]); NaN/inf chunks raise BadInput. In VAD mode, returns
        the utterance when the speaker stops."""
        x = np.asarray(chunk, dtype=np.float32).reshape(-1)
        if not np.all(np.isfinite(x)):
            raise BadInput("audio chunk contains NaN or infinite samples")
        done = None
        if self._vad is not None:
            events = self._vad.feed(x)
            if "start" in events:
                self.press()
                with self._lock:    # keep the onset that triggered the start
                    self._chunks.append(x)
                    self._count += x.size
                x = x[:0]
            if "end" in events:
                self._append(x)
                return self.release()
        self._append(x)
        return done

    def _append(self, x: np.ndarray) -> None:
        with self._lock:
            if not self.recording or x.size == 0:
                return
            room = self.max_samples - self._count
            if room <= 0:
                self.truncated = True
                return
            self._chunks.append(x[:room])
            self._count += min(room, x.size)


class Transcriber:
    """A worker thread: ``submit(utterance)``; ``on_result(transcript, utterance)`` or
    ``on_error(message, utterance)`` is called from the worker."""

    def __init__(self, recognizer: Recognizer, on_result: Callable[[Transcript, Utterance], None],
                 on_error: Callable[[str, Utterance], None],
                 vocabulary: Callable[[], Sequence[str]] = lambda: (),
                 language: Optional[str] = None, min_seconds: float = 0.15) -> None:
        self.recognizer = recognizer
        self.on_result = on_result
        self.on_error = on_error
        self.vocabulary = vocabulary
        self.language = language
        self.min_seconds = min_seconds
        self._queue: "queue.Queue[Optional[Utterance]]" = queue.Queue(maxsize=8)
        self._thread = threading.Thread(target=self._run, name="transcriber", daemon=True)
        self._thread.start()

    def submit(self, utterance: Utterance) -> None:
        try:
            self._queue.put_nowait(utterance)
        except queue.Full:
            self.on_error("transcriber busy: utterance dropped", utterance)

    def close(self) -> None:
        self._queue.put(None)
        self._thread.join(timeout=5.0)

    def _run(self) -> None:
        while True:
            utt = self._queue.get()
            if utt is None:
                return
            if utt.samples.size < self.min_seconds * utt.rate_hz:
                self.on_error("utterance of %.2f s is too short: ignored"
                              % (utt.samples.size / float(utt.rate_hz)), utt)
                continue
            try:
                result = self.recognizer.transcribe(utt.samples, utt.rate_hz,
                                                    vocabulary=list(self.vocabulary()),
                                                    language=self.language)
            except BadInput as exc:
                self.on_error(str(exc), utt)
                continue
            except Exception as exc:  # a backend failure must not kill the node
                self.on_error("%s: %s" % (type(exc).__name__, exc), utt)
                continue
            self.on_result(result, utt)
