"""Phrase normalisation and phrase <-> object-name matching (no ROS, no torch)."""

import re
from typing import Iterable, List, Sequence, Set

from safe_teleop.errors import BadInput

STOP_WORDS = frozenset(["the", "a", "an", "this", "that", "these", "those", "of", "my", "your",
                        "some", "please"])


def normalize(phrase: str) -> str:
    """Lower case, underscores and punctuation to spaces, single spaces (``"The red_box."`` ->
    ``"the red box"``). Grounding DINO separates phrases with ``.``, so none may remain."""
    text = re.sub(r"[_\W]+", " ", str(phrase).lower(), flags=re.UNICODE)
    return " ".join(text.split())


def _stem(word: str) -> str:
    """Crude plural folding: ``boxes`` -> ``box``, ``cups`` -> ``cup`` (words > 3 letters)."""
    if len(word) > 4 and word.endswith("es") and word[-3] in "sxz":
        return word[:-2]
    if len(word) > 3 and word.endswith("s") and not word.endswith("ss"):
        return word[:-1]
    return word


def content_words(text: str) -> Set[str]:
    """The stemmed words of ``text`` without articles and other stop words."""
    return {_stem(w) for w in normalize(text).split() if w not in STOP_WORDS}


def check_phrases(phrases: Iterable[str]) -> List[str]:
    """Validate the phrases of one command: a list of non-empty strings, duplicates removed
    (first kept, compared after normalisation). Raises BadInput."""
    if isinstance(phrases, (str, bytes)):
        raise BadInput("phrases must be a list of strings, got one string %r" % (phrases,))
    out = []  # type: List[str]
    seen = set()  # type: Set[str]
    for p in phrases:
        if not isinstance(p, str):
            raise BadInput("phrase %r is not a string" % (p,))
        key = normalize(p)
        if not content_words(p):
            raise BadInput("phrase %r has no words to look for" % (p,))
        if key not in seen:
            seen.add(key)
            out.append(p)
    if not out:
        raise BadInput("no phrase to ground")
    return out


def match_score(phrase: str, name: str, description: str = "") -> float:
    """How well ``phrase`` names an object called ``name`` described as ``description``, in [0, 1].

    1.0 when the phrase is the name or the description (after normalisation, articles aside);
    otherwise, when every content word of the phrase is in the name or the description, or every
    word of the name is in the phrase ("the ketchup bottle" -> ketchup), the share of the
    phrase's and the object's words they have in common (Jaccard), at most 0.99; else 0.
    """
    p = content_words(phrase)
    n = content_words(name)
    d = content_words(description)
    if not p:
        return 0.0
    if p == n or (d and p == d):
        return 1.0
    obj = n | d
    if p <= obj or (n and n <= p):
        return min(0.99, len(p & obj) / float(len(p | obj)))
    return 0.0


def grounding_dino_prompt(phrases: Sequence[str]) -> str:
    """One Grounding DINO text prompt for all phrases: ``"red box. blue cylinder."``."""
    return " ".join(normalize(p) + "." for p in phrases)
