"""ASR backend: pocketsphinx, the embedded offline default.

The wheel ships the en-us acoustic model and the CMU dictionary; recognition is constrained by
a JSGF grammar built from the command verbs and the known objects (speech/grammar.py), or runs
on the wheel's general English language model (``search="lm"``).
"""

import hashlib
import logging
import threading
import time
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from safe_teleop.errors import BadInput
from safe_teleop.speech import audio, grammar
from safe_teleop.speech.types import Recognizer, Transcript, object_specs

LOG = logging.getLogger("safe_teleop.speech")
#: The vowel phones of the CMU dictionary (ARPAbet, stress digits aside).
VOWELS = {"AA", "AE", "AH", "AO", "AW", "AY", "EH", "ER", "EY", "IH", "IY", "OW", "OY", "UH",
          "UW"}
#: Words a grammar path can dangle on when the utterance ends early ("... mustard and").
_DANGLING = ("and", "then", "the")


def strip_dangling(text: str) -> str:
    words = text.split()
    while words and words[-1] in _DANGLING:
        words.pop()
    return " ".join(words)


@dataclass
class PocketsphinxConfig:
    """hmm/dict: acoustic model directory and dictionary (empty: the wheel's en-us).
    search: "grammar" (objects + verbs, default) or "lm" (general English).
    pad_s: silence added each side before decoding (s). language: the model's language.
    bestpath: rescore the lattice at the end (adds up to ~0.4 s CPU after release on a 3 s
    command; off by default for latency). wip: word insertion penalty of the grammar search
    (probability, (0, 1]); pocketsphinx's 0.65 lets the grammar append words to a short
    command on its trailing sound ("avoid the cereal and all"); 0.02 removes those insertions
    on the espeak-ng scene tests (121/133 lines over 7 voices and rates instead of 113) and
    keeps multi-object commands. vowel_variants: give each one-syllable object word whose
    vowel is AH (the "u" of "mug", "cup") the AA and AO vowels as other pronunciations: the
    en-us model often misses espeak-ng's and other accents' short "u" (see docs/voice.md)."""

    hmm: str = ""
    dict: str = ""
    search: str = "grammar"
    pad_s: float = 0.3
    language: str = "en"
    bestpath: bool = False
    wip: float = 0.02
    vowel_variants: bool = True
    objects: Sequence[Any] = ()

    def __post_init__(self) -> None:
        if self.search not in ("grammar", "lm"):
            raise BadInput("pocketsphinx search must be 'grammar' or 'lm', got %r" % self.search)
        try:
            self.wip = float(self.wip)
        except (TypeError, ValueError):
            raise BadInput("pocketsphinx wip must be a number, got %r" % (self.wip,)) from None
        if not 0.0 < self.wip <= 1.0:      # also rejects NaN
            raise BadInput("pocketsphinx wip must be in (0, 1], got %r" % self.wip)


def import_pocketsphinx() -> Any:
    try:
        import pocketsphinx
    except ImportError:
        raise BadInput("the pocketsphinx backend needs the pocketsphinx wheel "
                       "(.venv/bin/pip install -r requirements/speech.txt)") from None
    return pocketsphinx


class PocketsphinxRecognizer(Recognizer):
    name = "pocketsphinx"

    def __init__(self, config: Optional[PocketsphinxConfig] = None) -> None:
        self.config = config or PocketsphinxConfig()
        ps = import_pocketsphinx()
        kwargs: Dict[str, Any] = {"loglevel": "FATAL", "bestpath": bool(self.config.bestpath)}
        if self.config.hmm:
            kwargs["hmm"] = self.config.hmm
        if self.config.dict:
            kwargs["dict"] = self.config.dict
        if self.config.search == "grammar":
            kwargs["lm"] = None
            kwargs["wip"] = self.config.wip     # the lm search keeps the model's tuned default
        self._decoder = ps.Decoder(**kwargs)
        self._lock = threading.Lock()
        self._searches: Dict[str, str] = {}
        self._active = ""
        #: (objects, vocabulary) -> search key: the grammar is rebuilt only when they change
        self._keys: Dict[Tuple[Tuple[str, ...], Tuple[str, ...]], str] = {}
        self.objects = object_specs(list(self.config.objects))
        self.dropped: List[str] = []
        self.grammar_builds = 0

    def _known(self, word: str) -> bool:
        return self._decoder.lookup_word(word) is not None

    def _add_vowel_variants(self, objects: Sequence[str]) -> None:
        """Other pronunciations (AA, AO) for one-syllable object words with the AH vowel."""
        from safe_teleop.parsing.lexicon import vocabulary_words
        from safe_teleop.parsing.types import known_objects

        done = getattr(self, "_variants", set())
        self._variants = done
        for word in sorted(vocabulary_words(known_objects(objects))):
            if word in done or not word.isalpha():
                continue
            done.add(word)
            phones = self._decoder.lookup_word(word)
            if not phones:
                continue
            ph = phones.split()
            vowels = [p for p in ph if p[:2] in VOWELS]
            if len(vowels) != 1 or vowels[0] != "AH":
                continue
            for k, v in enumerate(("AA", "AO")):
                alt = " ".join(v if p == "AH" else p for p in ph)
                self._decoder.add_word("%s(%d)" % (word, k + 2), alt, True)

    def _activate(self, vocabulary: Sequence[str]) -> None:
        objects = list(self.objects)   # set_objects may replace it from another thread
        inputs = (tuple(objects), tuple(str(v) for v in vocabulary))
        key = self._keys.get(inputs, "")
        if key:
            if self._active != key:
                self._decoder.activate_search("g" + key)
                self._active = key
            return
        if self.config.vowel_variants:
            self._add_vowel_variants(objects)
        jsgf, dropped = grammar.build_jsgf(objects, vocabulary, self._known)
        self.grammar_builds += 1
        key = hashlib.sha1(jsgf.encode()).hexdigest()[:12]
        if len(self._keys) > 64:        # an ever-changing object list must not grow memory
            self._keys.clear()
        self._keys[inputs] = key
        if key not in self._searches:
            if dropped:
                LOG.warning("pocketsphinx: no pronunciation for %s; left out of the grammar",
                            ", ".join(sorted(set(dropped))))
            self._decoder.add_jsgf_string("g" + key, jsgf)
            self._searches[key] = jsgf
        self.dropped = dropped
        if self._active != key:        # activating rebuilds the search: only on a change
            self._decoder.activate_search("g" + key)
            self._active = key

    def transcribe(self, samples: np.ndarray, rate_hz: int,
                   vocabulary: Optional[Sequence[str]] = None,
                   language: Optional[str] = None) -> Transcript:
        t0 = time.perf_counter()
        if language not in (None, "", "auto", self.config.language):
            raise BadInput("pocketsphinx has the %r model only; language %r needs another "
                           "model (hmm/dict) or the whisper backend"
                           % (self.config.language, language))
        x = audio.condition(samples, rate_hz, pad_s=self.config.pad_s)
        pcm = audio.to_pcm16(x).tobytes()
        with self._lock:
            if self.config.search == "grammar":
                self._activate(list(vocabulary or []))
            self._decoder.start_utt()
            self._decoder.process_raw(pcm, full_utt=True)
            self._decoder.end_utt()
            hyp = self._decoder.hyp()
        text = hyp.hypstr if hyp is not None else ""
        text = strip_dangling(text)
        return Transcript(text, self.config.language if text else "", self.name,
                          time.perf_counter() - t0)
