"""Phonetic and spelling similarity of words, for misheard object names.

ASR errors keep the consonant skeleton more than the spelling ("monster" for mustard,
"catch up" for ketchup), so words are compared both as letters and as a coarse phonetic key
(English-biased: voiced/unvoiced pairs merged, vowels dropped after the first letter).
"""

import difflib
import re

_RULES = [
    (r"tch", "x"), (r"sch", "sk"), (r"ch", "x"), (r"sh", "x"), (r"ph", "f"), (r"th", "0"),
    (r"ck", "k"), (r"gh", ""), (r"^kn", "n"), (r"^wr", "r"), (r"dg", "j"),
    (r"c(?=[eiy])", "s"), (r"c", "k"), (r"q", "k"), (r"x", "ks"), (r"z", "s"),
    (r"d", "t"), (r"b", "p"), (r"v", "f"), (r"g", "k"), (r"j", "x"),
]


def phonetic_key(word: str) -> str:
    """A coarse phonetic key: ``phonetic_key("ketchup") == phonetic_key("catchup") == "kxp"``."""
    w = re.sub(r"[^a-z]", "", word.lower())
    if not w:
        return ""
    for pattern, repl in _RULES:
        w = re.sub(pattern, repl, w)
    head, tail = w[0], w[1:]
    tail = re.sub(r"[aeiouyhw]", "", tail)
    key = head + tail
    if head in "aeiouy":
        key = "a" + tail
    return re.sub(r"(.)\1+", r"\1", key)


def ratio(a: str, b: str) -> float:
    """difflib similarity of two strings in [0, 1]."""
    if not a or not b:
        return 0.0
    return difflib.SequenceMatcher(None, a, b).ratio()


def similarity(heard: str, known: str) -> float:
    """How likely ``heard`` is a mishearing of ``known``, in [0, 1]: the better of the letter
    similarity and the phonetic-key similarity (the latter slightly discounted)."""
    if heard == known:
        return 1.0
    if len(heard) < 3 or len(known) < 3:
        return 0.0
    letters = ratio(heard, known)
    ka, kb = phonetic_key(heard), phonetic_key(known)
    sound = ratio(ka, kb) * 0.95 if len(ka) >= 3 and len(kb) >= 3 else 0.0
    return max(letters, sound)
