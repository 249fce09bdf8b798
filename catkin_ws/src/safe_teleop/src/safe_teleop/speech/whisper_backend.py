"""ASR backend: Whisper through transformers (WhisperForConditionalGeneration +
WhisperProcessor). Model: a hub id already in the local cache, or a local directory; nothing
is downloaded unless ``local_files_only`` is turned off. Multilingual: language "auto" (Whisper
detects it) or forced; the known object names go in as the initial prompt.
"""

import re
import threading
import time
from dataclasses import dataclass
from typing import Any, Dict, Optional, Sequence

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.speech import audio
from safe_teleop.speech.types import Recognizer, Transcript, object_specs

_LANG_TOKEN = re.compile(r"<\|([a-z]{2,3}(?:_[a-z]+)?)\|>")


@dataclass
class WhisperConfig:
    """model: hub id (from the local cache) or directory. language: "auto" or ISO 639-1.
    device: "cpu" or "cuda". max_new_tokens: longest transcript (tokens). prompt_objects: give
    the vocabulary (object names) as the initial prompt. num_threads: torch CPU threads
    (0: torch's default). local_files_only: never touch the network."""

    model: str = "openai/whisper-small"
    language: str = "auto"
    device: str = "cpu"
    max_new_tokens: int = 64
    prompt_objects: bool = True
    num_threads: int = 0
    local_files_only: bool = True
    objects: Sequence[Any] = ()


def import_transformers() -> Any:
    try:
        import torch  # noqa: F401
        import transformers
    except ImportError:
        raise BadInput("the whisper backend needs torch and transformers "
                       "(.venv/bin/pip install -r requirements/speech.txt)") from None
    return transformers


class WhisperRecognizer(Recognizer):
    name = "whisper"

    def __init__(self, config: Optional[WhisperConfig] = None) -> None:
        self.config = config or WhisperConfig()
        transformers = import_transformers()
        import torch

        if self.config.num_threads > 0:
            torch.set_num_threads(self.config.num_threads)
        self._torch = torch
        try:
            self.processor = transformers.WhisperProcessor.from_pretrained(
                self.config.model, local_files_only=self.config.local_files_only)
            self.model = transformers.WhisperForConditionalGeneration.from_pretrained(
                self.config.model, local_files_only=self.config.local_files_only)
        except (OSError, ValueError) as exc:
            raise BadInput("cannot load Whisper model %r (a local directory, or a hub id in "
                           "the local cache): %s" % (self.config.model,
                                                     str(exc).splitlines()[0])) from None
        self.model.to(self.config.device).eval()
        self._lock = threading.Lock()
        self.objects = object_specs(list(self.config.objects))

    def _detect(self, feats: Any) -> str:
        """The language Whisper hears (ISO code), from its language-token probabilities."""
        token_ids = self.model.detect_language(feats)
        token = self.processor.tokenizer.convert_ids_to_tokens(int(token_ids.reshape(-1)[0]))
        found = _LANG_TOKEN.findall(token)
        return found[0] if found else "en"

    def _prompt(self, vocabulary: Sequence[str]) -> Optional[Any]:
        words = [str(v).split("=")[0].strip() for v in list(self.objects) + list(vocabulary)]
        words = [w for w in dict.fromkeys(words) if w]
        if not (self.config.prompt_objects and words):
            return None
        ids = self.processor.get_prompt_ids(", ".join(words) + ".", return_tensors="pt")
        limit = int(self.model.config.max_target_positions) // 2 - 1
        if ids.shape[-1] > limit:      # keep <|startofprev|> and the last words
            ids = self._torch.cat([ids[:1], ids[-(limit - 1):]])
        return ids.to(self.config.device)

    def transcribe(self, samples: np.ndarray, rate_hz: int,
                   vocabulary: Optional[Sequence[str]] = None,
                   language: Optional[str] = None) -> Transcript:
        t0 = time.perf_counter()
        x = audio.resample(audio.check(samples, rate_hz), rate_hz)
        language = language or self.config.language
        feats = self.processor.feature_extractor(x, sampling_rate=audio.ASR_RATE_HZ,
                                                 return_tensors="pt").input_features
        prompt = self._prompt(list(vocabulary or []))
        n_prompt = int(prompt.shape[-1]) if prompt is not None else 0
        room = int(self.model.config.max_target_positions) - n_prompt - 4
        kwargs: Dict[str, Any] = {"max_new_tokens": max(1, min(self.config.max_new_tokens, room)),
                                  "task": "transcribe"}
        feats = feats.to(self.config.device)
        with self._lock, self._torch.inference_mode():
            if not language or language == "auto":
                language = self._detect(feats)
            kwargs["language"] = language
            if prompt is not None:
                kwargs["prompt_ids"] = prompt
            try:
                ids = self.model.generate(feats, **kwargs)
            except ValueError as exc:      # e.g. a language the model does not have
                raise BadInput("whisper: %s" % str(exc).splitlines()[0]) from None
        seq = ids[0] if hasattr(ids, "__getitem__") else ids.sequences[0]
        text = self.processor.tokenizer.decode(seq, skip_special_tokens=True).strip()
        if prompt is not None:
            text = _strip_prompt(text, self.processor.tokenizer.decode(
                prompt[1:], skip_special_tokens=True))
        lang = language
        return Transcript(text, lang, self.name, time.perf_counter() - t0)


def _strip_prompt(text: str, prompt: str) -> str:
    """Some transformers versions return the prompt in front of the transcript."""
    prompt = prompt.strip()
    if prompt and text.startswith(prompt):
        return text[len(prompt):].strip()
    return text
