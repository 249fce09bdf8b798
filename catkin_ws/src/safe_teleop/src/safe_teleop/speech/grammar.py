"""JSGF grammar for the embedded recogniser: the command verbs and the known objects.

Only words of the recogniser's pronunciation dictionary can be used; phrases with unknown words
are left out (and reported). Extra vocabulary entries may be plain phrases ("blue mug") or objects
in the ``name=description`` form ("tea=brown tea box"): an object's name and its description are
separate phrases of the grammar (with the object's synonyms and plural categories), never one
run-together phrase. Up to two clauses of up to three objects each:
"avoid the ketchup and the yellow box then remove the mustard".
"""

import re
from typing import Any, Callable, Iterable, List, Sequence, Tuple

from safe_teleop.parsing import lexicon_data as L
from safe_teleop.parsing.lexicon import FUZZY_MIN, profile
from safe_teleop.parsing.phonetic import similarity
from safe_teleop.parsing.types import KnownObject, known_objects

ENABLE_VERBS = ["avoid", "add", "watch out for", "be careful with", "keep away from", "mind"]
DISABLE_VERBS = ["remove", "forget", "ignore", "delete", "stop avoiding", "no longer avoid",
                 "don't avoid", "do not avoid", "drop"]
TARGET_WORDS = ["all", "everything", "all objects", "it", "them", "both"]
DETERMINERS = ["the", "both", "both the", "all the", "all", "the two"]
#: Kinds whose plural is worth recognising ("the sauces", "both boxes").
SPOKEN_CATEGORIES = ("sauce", "bottle", "box", "tool", "fruit")
#: Phrases when no objects are known yet: common colours and things.
DEFAULT_NOUNS = ["box", "bottle", "cup", "mug", "can", "tool", "ball", "ketchup", "mustard"]


def _clean(phrase: str) -> str:
    phrase = phrase.lower().replace("_", " ").replace("-", " ")
    return re.sub(r"[^a-z' ]+", " ", phrase).strip()


def split_vocabulary(extra: Sequence[Any]) -> Tuple[List[KnownObject], List[str]]:
    """(objects, plain phrases) of extra vocabulary entries: ``"name=description"`` strings and
    ``{name, description}`` mappings are objects; other strings are phrases. An entry with an
    empty name ("=red cup") keeps its description as a phrase; non-text entries are ignored."""
    objs: List[KnownObject] = []
    phrases: List[str] = []
    for item in extra or ():
        if isinstance(item, KnownObject):
            objs.append(item)
        elif isinstance(item, dict):
            name = str(item.get("name", "") or "").strip()
            desc = str(item.get("description", "") or "").strip()
            if name:
                objs.append(KnownObject(name, desc))
            elif desc:
                phrases.append(desc)
        elif isinstance(item, str) and "=" in item:
            name, _, desc = item.partition("=")
            if name.strip():
                objs.append(KnownObject(name.strip(), desc.strip()))
            elif desc.strip():
                phrases.append(desc.strip())
        elif isinstance(item, str):
            phrases.append(item)
    return objs, phrases


def object_phrases(objects: Iterable[KnownObject], extra: Sequence[Any] = ()) -> List[str]:
    """Spoken forms of the objects (and of the ``name=description`` entries of ``extra``):
    names, descriptions, synonyms, plural categories; then extra's plain phrases."""
    extra_objs, extra_phrases = split_vocabulary(extra)
    phrases: List[str] = []
    for obj in list(objects) + extra_objs:
        prof = profile(obj)
        phrases.append(obj.name)
        if obj.description:
            phrases.append(obj.description)
        phrases.extend(obj.synonyms)
        for phrase, concept in L.SYNONYMS.items():
            # a synonym that sounds like the name ("catsup", ketchup) only competes with it
            if concept in prof.strong and similarity(phrase, obj.name) < FUZZY_MIN:
                phrases.append(phrase)
        for cat in sorted(prof.categories & set(SPOKEN_CATEGORIES)):
            phrases.append(cat + ("es" if cat.endswith(("x", "s", "ch")) else "s"))
        for word in prof.name_words:
            if word in L.COLORS:
                phrases.append(word + " one")
    phrases.extend(extra_phrases)
    out = []
    for p in phrases:
        c = _clean(p)
        if c and c not in out:
            out.append(c)
    return out


def build_jsgf(objects: Iterable[object], extra: Sequence[Any] = (),
               known_word: Callable[[str], bool] = lambda w: True) -> Tuple[str, List[str]]:
    """(JSGF text, phrases left out because a word is not in the dictionary)."""
    objs = known_objects(objects)
    phrases = object_phrases(objs, extra) or list(DEFAULT_NOUNS)
    dropped: List[str] = []

    def keep(items: Sequence[str]) -> List[str]:
        out = []
        for item in items:
            item = _clean(item)
            if item and all(known_word(w) for w in item.split()):
                out.append(item)
            elif item:
                dropped.append(item)
        return out

    nouns = keep(phrases) or keep(DEFAULT_NOUNS)
    enable, disable, targets = keep(ENABLE_VERBS), keep(DISABLE_VERBS), keep(TARGET_WORDS)
    determiners = keep(DETERMINERS)

    def alt(items: List[str]) -> str:
        return " | ".join(items)

    jsgf = "\n".join([
        "#JSGF V1.0;",
        "grammar safe_teleop;",
        "public <command> = <clause> [ [and] [then] <clause> ];",
        "<clause> = <verb> <targets> | stop;",
        "<verb> = %s;" % alt(enable + disable),
        "<targets> = <target> [ and <target> [ and <target> ] ];",
        "<target> = [%s] <object> | %s;" % (alt(determiners), alt(targets)),
        "<object> = %s;" % alt(nouns),
        "",
    ])
    return jsgf, dropped
