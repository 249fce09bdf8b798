"""The confidence gate: a spoken command the system is not sure of is refused ("did not
understand, please repeat") instead of becoming an ObstacleCommand. A wrong obstacle set is
worse than no command: the operator can repeat, but a wrongly removed obstacle is hit.

Two kinds of evidence, both checked by ``judge``:

* the recogniser's own (``Transcript.extra``; faster_whisper, see
  ``faster_whisper_backend.decoding_signals``): the segment mean token log-probability
  ``avg_logprob`` (nats), ``no_speech_prob``, ``compression_ratio`` (repetition loops),
  ``words_per_s`` (more words than the audio can hold), ``prompt_echo`` (the model continuing
  its initial prompt), ``check_text`` (when the transcript repeats a sentence of the prompt:
  a second decoding with another prompt, which must give the same command) and, with word
  timestamps, ``min_word_prob``; a backend that gives none
  of these (pocketsphinx: a grammar search) is judged on the parse alone;
* the parser's (``ParseResult.extra``: ``grounding`` per noun phrase, ``skipped`` clauses): a
  singular phrase that fits several objects equally ("la caja" with two boxes), a clause that
  was not understood ("grab the mug", a verb with no object among other clauses), an object
  name matched only by spelling/sound with a low similarity, and a phrase that names no known
  object (kept as spoken for grounding) heard with less than ``min_avg_logprob_unknown``.

The thresholds' defaults were set on the development spoken set only
(tests/data/speech/dev.yaml; docs/voice.md has the figures); the frozen evaluation set was run
once with them.
"""

from dataclasses import dataclass, fields
from typing import Any, Dict, List, Mapping, Optional, Sequence

from safe_teleop.errors import BadInput

#: What the operator is told when a command is refused.
MESSAGE = "did not understand, please repeat"


@dataclass
class GateConfig:
    """enabled: refuse uncertain commands (False: every parse becomes a command, as before).
    min_avg_logprob: least segment mean token log-probability (nats, <= 0).
    max_no_speech_prob: most probability of "no speech" (0..1).
    max_compression_ratio: most gzip compression ratio of the transcript (loops are > 2.4).
    max_words_per_s: most transcript words per second of audio.
    max_prompt_echo: most sentences repeated verbatim from the initial prompt (when the
    transcript has several).
    min_word_prob: least word probability (0..1; only with word timestamps on).
    min_fuzzy: least spelling/sound similarity of a misheard object word (0..1).
    refuse_ambiguous: refuse a singular phrase that fits several objects equally.
    refuse_skipped: refuse when a clause was not understood.
    min_avg_logprob_unknown: least avg_logprob for a phrase that names no known object (it goes
    to grounding as free text); typed text (no ASR evidence) always passes this check."""

    # min_avg_logprob, max_no_speech_prob, max_prompt_echo, min_fuzzy and
    # min_avg_logprob_unknown: chosen by calibrate() on the development spoken set
    # (tests/data/speech/dev.yaml, faster-whisper base, 144 clips: ungated 87 right / 57
    # wrong, gated 78 right / 64 refused / 2 wrong); max_compression_ratio is Whisper's own
    # 2.4 and max_words_per_s a physical bound (nobody says 6 words a second), not fitted.
    enabled: bool = True
    min_avg_logprob: float = -0.4
    max_no_speech_prob: float = 0.7
    max_compression_ratio: float = 2.4
    max_words_per_s: float = 6.0
    max_prompt_echo: int = 0
    min_word_prob: float = 0.0
    min_fuzzy: float = 0.0
    refuse_ambiguous: bool = True
    refuse_skipped: bool = True
    min_avg_logprob_unknown: float = -0.1

    @classmethod
    def from_dict(cls, values: Optional[Mapping[str, Any]]) -> "GateConfig":
        """From a parameter mapping; unknown keys or values of the wrong type are BadInput."""
        values = dict(values or {})
        known = {f.name: f for f in fields(cls)}
        unknown = sorted(set(values) - set(known))
        if unknown:
            raise BadInput("unknown confidence settings: %s (known: %s)"
                           % (", ".join(unknown), ", ".join(sorted(known))))
        out = cls()
        for key, value in values.items():
            default = getattr(out, key)
            try:
                if isinstance(default, bool):
                    if not isinstance(value, bool):
                        raise ValueError
                    setattr(out, key, value)
                elif isinstance(default, int):
                    setattr(out, key, int(value))
                else:
                    v = float(value)
                    if v != v:
                        raise ValueError
                    setattr(out, key, v)
            except (TypeError, ValueError):
                raise BadInput("confidence setting %s must be a %s, got %r"
                               % (key, type(default).__name__, value)) from None
        return out


@dataclass
class Verdict:
    """accepted: the command may be published. reasons: why not (empty when accepted)."""

    accepted: bool
    reasons: List[str]

    def as_dict(self) -> Dict[str, Any]:
        out = {"accepted": self.accepted, "reasons": list(self.reasons)}  # type: Dict[str, Any]
        if not self.accepted:
            out["message"] = MESSAGE
        return out


def asr_reasons(signals: Mapping[str, Any], cfg: GateConfig) -> List[str]:
    """Reasons to distrust a transcript from the recogniser's own signals (missing signals
    are not reasons)."""
    out: List[str] = []
    lp = signals.get("avg_logprob")
    if lp is not None and float(lp) < cfg.min_avg_logprob:
        out.append("avg_logprob %.2f < %.2f" % (float(lp), cfg.min_avg_logprob))
    ns = signals.get("no_speech_prob")
    if ns is not None and float(ns) > cfg.max_no_speech_prob:
        out.append("no_speech_prob %.2f > %.2f" % (float(ns), cfg.max_no_speech_prob))
    cr = signals.get("compression_ratio")
    if cr is not None and float(cr) > cfg.max_compression_ratio:
        out.append("compression_ratio %.2f > %.2f" % (float(cr), cfg.max_compression_ratio))
    wps = signals.get("words_per_s")
    if wps is not None and float(wps) > cfg.max_words_per_s:
        out.append("%.1f words/s > %.1f" % (float(wps), cfg.max_words_per_s))
    if signals.get("vote_split"):
        out.append("the prompt pairings heard different commands: %s"
                   % " | ".join(repr(str(t)) for t in signals.get("vote", [])))
    echo = signals.get("prompt_echo")
    if echo is not None and int(echo) > cfg.max_prompt_echo:
        out.append("%d sentences repeated from the prompt" % int(echo))
    wp = signals.get("min_word_prob")
    if wp is not None and float(wp) < cfg.min_word_prob:
        out.append("a word heard with probability %.2f < %.2f" % (float(wp), cfg.min_word_prob))
    return out


def parse_reasons(parse_extra: Mapping[str, Any], cfg: GateConfig,
                  signals: Optional[Mapping[str, Any]] = None) -> List[str]:
    """Reasons to distrust a parse (``ParseResult.extra``: ``grounding``, ``skipped``);
    ``signals``: the recogniser's, when the text was heard (None for typed text)."""
    out: List[str] = []
    for g in parse_extra.get("grounding", []) or []:
        how = g.get("how")
        if cfg.refuse_ambiguous and g.get("ambiguous"):
            out.append("%r fits %s equally" % (g.get("phrase"), " and ".join(g.get("names", []))))
        if how == "fuzzy" and float(g.get("score", 1.0)) < cfg.min_fuzzy:
            out.append("%r is only like %s (%.2f)" % (g.get("phrase"), g.get("names"),
                                                     float(g.get("score", 0.0))))
        if how == "none" and signals is not None:
            lp = signals.get("avg_logprob")
            if lp is not None and float(lp) < cfg.min_avg_logprob_unknown:
                out.append("%r names no known object and was heard with avg_logprob %.2f < %.2f"
                           % (g.get("phrase"), float(lp), cfg.min_avg_logprob_unknown))
    if cfg.refuse_skipped:
        for s in parse_extra.get("skipped", []) or []:
            out.append("not understood: %r" % s)
    return out


def judge(signals: Optional[Mapping[str, Any]], parse_extra: Mapping[str, Any],
          cfg: GateConfig) -> Verdict:
    """Accept or refuse one command: the recogniser's ``signals`` (None for typed text) and
    the parse's ``extra``."""
    if not cfg.enabled:
        return Verdict(True, [])
    reasons = asr_reasons(signals or {}, cfg) + parse_reasons(parse_extra, cfg, signals)
    return Verdict(not reasons, reasons)


_PARSES: Dict[Any, Any] = {}


def _parse_cached(text: str, known: Sequence[Any]) -> Any:
    """The embedded lexicon's stateless parse of ``text`` (cached: the same transcript is
    judged once per utterance in a node, thousands of times in ``calibrate``)."""
    from safe_teleop.parsing.lexicon import parse_lexicon

    key = (text, tuple(known))
    if key not in _PARSES:
        if len(_PARSES) > 4096:
            _PARSES.clear()
        _PARSES[key] = parse_lexicon(text, list(known), [], [])
    return _PARSES[key]


def command_key(text: str, known: Sequence[Any]) -> Any:
    """The command ``text`` means to the embedded lexicon, stateless: (sorted enable names,
    sorted disable names); ((), ()) when it means none."""
    answer = _parse_cached(text, known)
    return (tuple(sorted(answer.enable)), tuple(sorted(answer.disable)))


def speech_verdict(text: str, signals: Mapping[str, Any], objects: Sequence[Any],
                   cfg: GateConfig) -> Verdict:
    """speech_node's half of the gate, before a transcript is published: the recogniser's
    signals, and phrases of ``text`` that name none of ``objects`` (the embedded lexicon's
    grounding, no dialogue state, no semantic resolver) heard with a low avg_logprob."""
    if not cfg.enabled or not text.strip():
        return Verdict(True, [])
    from safe_teleop.parsing.types import known_objects

    reasons = asr_reasons(signals, cfg)
    known = known_objects(objects)
    answer = _parse_cached(text, known)
    check = signals.get("check_text")
    if check is not None:
        again = _parse_cached(str(check), known)
        if (set(again.enable), set(again.disable)) != (set(answer.enable), set(answer.disable)):
            reasons.append("the transcript repeats the prompt and a second decoding (other "
                           "prompt) heard %r" % str(check))
    lp = signals.get("avg_logprob")
    if lp is not None and float(lp) < cfg.min_avg_logprob_unknown:
        for g in answer.grounding:
            if g.how == "none":
                reasons.append("%r names no known object and was heard with avg_logprob "
                               "%.2f < %.2f" % (g.phrase, float(lp),
                                                cfg.min_avg_logprob_unknown))
    return Verdict(not reasons, reasons)


def command_verdict(parse_extra: Mapping[str, Any], cfg: GateConfig) -> Verdict:
    """command_node's half, after the parse (with the dialogue state): ambiguous phrases,
    clauses not understood, weak misheard-name matches."""
    if not cfg.enabled:
        return Verdict(True, [])
    reasons = parse_reasons(parse_extra, cfg, None)
    return Verdict(not reasons, reasons)


#: The thresholds ``calibrate`` tries (each combination).
GRID: Dict[str, Sequence[Any]] = {
    "min_avg_logprob": (-0.2, -0.3, -0.4, -0.5, -0.6, -0.7, -0.8, -1.0, -1.5, -99.0),
    "max_no_speech_prob": (0.3, 0.4, 0.5, 0.6, 0.7, 1.0),
    "min_avg_logprob_unknown": (0.0, -0.1, -0.2, -0.3, -0.4, -0.5, -99.0),
    "max_prompt_echo": (0, 1, 99),
    "min_fuzzy": (0.0, 0.85, 0.9),
}
#: What a wrong command costs in right ones, for ``calibrate`` (a wrong obstacle set is worse
#: than "please repeat": it is acted on).
WRONG_COST = 3.0


def outcome(record: Mapping[str, Any], cfg: GateConfig) -> str:
    """right | refused | wrong of one bench record (``bench ... --speech-records``: heard,
    signals, grounding, skipped, ungated, objects) under the gate ``cfg``."""
    heard = speech_verdict(str(record["heard"]), record.get("signals") or {},
                           record.get("objects") or [], cfg)
    parsed = command_verdict({"grounding": record.get("grounding", []),
                              "skipped": record.get("skipped", [])}, cfg)
    return str(record["ungated"]) if heard.accepted and parsed.accepted else "refused"


def calibrate(records: Sequence[Mapping[str, Any]], wrong_cost: float = WRONG_COST,
              grid: Optional[Mapping[str, Sequence[Any]]] = None) -> List[Dict[str, Any]]:
    """Every combination of ``grid`` on (development) records, best first by right -
    ``wrong_cost`` x wrong, then fewer refused, then the loosest thresholds. Each row:
    settings, right, refused, wrong, utility."""
    import itertools

    grid = dict(grid or GRID)
    keys = sorted(grid)
    rows: List[Dict[str, Any]] = []
    for values in itertools.product(*(grid[k] for k in keys)):
        settings = dict(zip(keys, values))
        cfg = GateConfig.from_dict(settings)
        counts = {"right": 0, "refused": 0, "wrong": 0}
        for rec in records:
            counts[outcome(rec, cfg)] += 1
        rows.append(dict(counts, settings=settings,
                         utility=counts["right"] - wrong_cost * counts["wrong"]))
    rows.sort(key=lambda r: (-r["utility"], r["refused"],
                             r["settings"]["min_avg_logprob"],
                             -r["settings"]["max_no_speech_prob"]))
    return rows


def main(argv: Optional[Sequence[str]] = None) -> int:
    """``python -m safe_teleop.speech.confidence RECORDS.json [...]``: the best gate settings
    on those (development) records, as JSON, with the ungated counts beside."""
    import argparse
    import json

    ap = argparse.ArgumentParser(description=main.__doc__)
    ap.add_argument("records", nargs="+")
    ap.add_argument("--wrong-cost", type=float, default=WRONG_COST)
    ap.add_argument("--top", type=int, default=5)
    args = ap.parse_args(argv)
    records: List[Dict[str, Any]] = []
    for path in args.records:
        with open(path, encoding="utf-8") as f:
            records.extend(json.load(f))
    ungated = {k: sum(1 for r in records if r["ungated"] == k)
               for k in ("right", "refused", "wrong")}
    rows = calibrate(records, args.wrong_cost)
    print(json.dumps({"records": len(records), "ungated": ungated,
                      "wrong_cost": args.wrong_cost, "best": rows[:args.top]}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
