"""Text normalisation for the lexicon parser: tokens with accents folded (Latin scripts),
Arabic diacritics/letter variants unified, English contractions expanded."""

import re
import unicodedata
from dataclasses import dataclass
from typing import List

_ARABIC_DIACRITICS = re.compile("[\u064b-\u0652\u0670\u0640]")
_ARABIC_LETTERS = str.maketrans({"\u0623": "\u0627", "\u0625": "\u0627", "\u0622": "\u0627",
                                 "\u0649": "\u064a", "\u0629": "\u0647"})
_SPLIT = re.compile(r"[^\w]+|_+", re.UNICODE)
#: Arabic clitics glued to the front of a word: "wa-" (and), "bi-"/"li-"/"ka-"/"fa-" + "al-".
_AR_PREFIXES = ("\u0648\u0627\u0644", "\u0628\u0627\u0644", "\u0641\u0627\u0644",
                "\u0643\u0627\u0644", "\u0644\u0644", "\u0627\u0644")


def fold(text: str) -> str:
    """Lower-case, Latin accents removed, Arabic diacritics and letter variants unified."""
    text = text.lower().replace("\u2019", "'").replace("`", "'")
    text = _ARABIC_DIACRITICS.sub("", text).translate(_ARABIC_LETTERS)
    decomposed = unicodedata.normalize("NFKD", text)
    return "".join(c for c in decomposed if not unicodedata.combining(c))


def is_arabic(word: str) -> bool:
    return any("\u0600" <= c <= "\u06ff" for c in word)


def arabic_stems(word: str) -> List[str]:
    """The word and its forms without a leading conjunction/article ("والخردل" -> "خردل")."""
    out = [word]
    for prefix in _AR_PREFIXES:
        if word.startswith(prefix) and len(word) - len(prefix) >= 2:
            out.append(word[len(prefix):])
    if word.startswith("\u0648") and len(word) >= 4:   # wa- (and) alone
        out.append(word[1:])
    return out


@dataclass
class Token:
    """One word: ``norm`` (folded, for matching) and ``spoken`` (lower-case as written)."""

    norm: str
    spoken: str


def tokenize(text: str) -> List[Token]:
    """Split a transcript into tokens. "don't" -> "do not"; "l'objet" -> "l", "objet"."""
    text = re.sub(r"n't\b", " not", text, flags=re.IGNORECASE)
    text = re.sub(r"(?i)\bcan not\b", "can not", text)
    tokens = []
    for raw in _SPLIT.split(text.replace("'", " ")):
        if not raw or raw == "_":
            continue
        spoken = raw.lower()
        tokens.append(Token(fold(raw), spoken))
    return tokens


def singular(word: str) -> str:
    """English singular of a glossed word: boxes -> box, sauces -> sauce, berries -> berry."""
    if len(word) <= 3 or is_arabic(word):
        return word
    if word.endswith(("xes", "ches", "shes", "sses", "zes")):
        return word[:-2]
    if word.endswith("ies"):
        return word[:-3] + "y"
    if word.endswith("s") and not word.endswith(("ss", "us", "is")):
        return word[:-1]
    return word
