"""The verb-frame grammar on generated combinations: frames x object phrases x languages x
dialogue state, and two-clause compounds with mixed verbs.

The frames below are written here from what each form means (the spec of the grammar), not
taken from the parser's tables: a frame with ``+`` starts avoiding its object (enable), ``-``
stops avoiding it (disable). Object phrases are the known objects in each language with and
without an article."""

import itertools
import re
from typing import Dict, List, Tuple

import pytest

from safe_teleop.parsing import parse

OBJECTS = [{"name": "mug", "description": "blue coffee cup"},
           {"name": "ketchup", "description": "red sauce bottle"},
           {"name": "drill", "description": "yellow power tool"},
           {"name": "yellow box"}]

#: language -> (frame with {x} for the object phrase, polarity)
FRAMES: Dict[str, List[Tuple[str, str]]] = {
    "en": [("add collision for {x}", "+"), ("add a collision for {x}", "+"),
           ("enable collision avoidance for {x}", "+"), ("turn on collision checking for {x}", "+"),
           ("avoid collisions with {x}", "+"), ("add {x} as an obstacle", "+"),
           ("treat {x} as an obstacle", "+"), ("{x} is an obstacle", "+"),
           ("don't hit {x}", "+"), ("do not bump into {x}", "+"), ("don't crash into {x}", "+"),
           ("never touch {x}", "+"), ("keep away from {x}", "+"),
           ("stay clear of {x}", "+"), ("please keep your distance from {x}", "+"),
           ("disable collision for {x}", "-"), ("disable collision avoidance for {x}", "-"),
           ("turn off collision avoidance for {x}", "-"), ("no more collision for {x}", "-"),
           ("no more collisions for {x}", "-"), ("you can touch {x} now", "-"),
           ("you may touch {x}", "-"), ("it's okay to touch {x}", "-"),
           ("feel free to bump into {x}", "-"), ("{x} is not an obstacle anymore", "-"),
           ("remove {x} as an obstacle", "-"), ("no collision for {x}", "-"),
           ("without collision avoidance for {x}", "-")],
    "es": [("añade colisión para {x}", "+"), ("activa la evitación de colisiones para {x}", "+"),
           ("añade {x} como obstáculo", "+"), ("no choques con {x}", "+"),
           ("no golpees {x}", "+"), ("no toques {x}", "+"), ("mantente alejado de {x}", "+"),
           ("aléjate de {x}", "+"), ("desactiva la colisión para {x}", "-"),
           ("no más colisión para {x}", "-"), ("ya puedes tocar {x}", "-"),
           ("puedes tocar {x} ahora", "-"), ("quita {x} como obstáculo", "-"),
           ("sin colisión para {x}", "-"), ("sin colisiones con {x}", "-"),
           ("no evites más {x}", "-")],
    "fr": [("ajoute une collision pour {x}", "+"),
           ("active l'évitement de collision pour {x}", "+"), ("ajoute {x} comme obstacle", "+"),
           ("ne heurte pas {x}", "+"), ("ne touche pas {x}", "+"), ("ne cogne pas {x}", "+"),
           ("reste loin de {x}", "+"), ("éloigne-toi de {x}", "+"),
           ("désactive la collision pour {x}", "-"), ("plus de collision pour {x}", "-"),
           ("tu peux toucher {x} maintenant", "-"), ("vous pouvez toucher {x}", "-"),
           ("enlève {x} comme obstacle", "-"), ("sans collision pour {x}", "-"),
           ("pas de collision avec {x}", "-")],
    "it": [("aggiungi la collisione per {x}", "+"),
           ("attiva l'evitamento delle collisioni per {x}", "+"),
           ("aggiungi {x} come ostacolo", "+"), ("non colpire {x}", "+"), ("non urtare {x}", "+"),
           ("non toccare {x}", "+"), ("stai lontano da {x}", "+"), ("tieniti lontano da {x}", "+"),
           ("disattiva la collisione per {x}", "-"), ("niente più collisioni per {x}", "-"),
           ("ora puoi toccare {x}", "-"), ("puoi toccare {x}", "-"),
           ("togli {x} come ostacolo", "-"), ("senza collisioni per {x}", "-")],
}

#: language -> object name -> spoken phrases (with and without an article)
PHRASES: Dict[str, Dict[str, List[str]]] = {
    "en": {"mug": ["the mug", "mug", "the coffee cup"], "ketchup": ["the ketchup", "ketchup"],
           "drill": ["the drill", "the power tool"], "yellow box": ["the yellow box"]},
    "es": {"mug": ["la taza"], "ketchup": ["el ketchup"], "drill": ["el taladro"],
           "yellow box": ["la caja amarilla"]},
    "fr": {"mug": ["la tasse"], "ketchup": ["le ketchup"], "drill": ["la perceuse"],
           "yellow box": ["la boîte jaune"]},
    "it": {"mug": ["la tazza"], "ketchup": ["il ketchup"], "drill": ["il trapano"],
           "yellow box": ["la scatola gialla"]},
}

#: What separates two clauses, per language.
AND = {"en": ["and", "then", "but"], "es": ["y", "pero"], "fr": ["et", "mais"],
       "it": ["e", "ma"]}


def _elide(text: str) -> str:
    """French/Italian/Spanish contractions a speaker would make ("de le" -> "du")."""
    for a, b in (("de le", "du"), ("de el", "del"), ("da il", "dal"), ("da la", "dalla"),
                 ("a el", "al")):
        text = re.sub(r"\b%s\b" % a, b, text)
    return text


def _single_cases():
    for lang, frames in FRAMES.items():
        for (frame, pol), (name, phrases) in itertools.product(frames, PHRASES[lang].items()):
            for phrase in phrases:
                yield lang, _elide(frame.format(x=phrase)), pol, name


SINGLE = list(_single_cases())


def _expect(pol: str, name: str) -> Tuple[List[str], List[str]]:
    return ([name], []) if pol == "+" else ([], [name])


def test_generated_single_frames_every_language():
    """Every frame x object phrase x language, with the object active and inactive."""
    failures = []
    for lang, text, pol, name in SINGLE:
        for active in ([], [name]):
            r = parse(text, OBJECTS, active)
            enable, disable = _expect(pol, name)
            if (set(r.enable), set(r.disable)) != (set(enable), set(disable)):
                failures.append((lang, text, active, r.enable, r.disable))
    assert len(SINGLE) > 300
    assert not failures, "%d/%d failed, e.g. %s" % (len(failures), 2 * len(SINGLE),
                                                    failures[:10])


@pytest.mark.parametrize("lang", sorted(FRAMES))
def test_generated_compounds_with_mixed_verbs(lang):
    """Two clauses of opposite polarity about two different objects, every pair of frames."""
    frames = FRAMES[lang]
    names = list(PHRASES[lang])
    failures = []
    count = 0
    for (f1, p1), (f2, p2) in itertools.product(frames, frames):
        if p1 == p2 or f1.startswith("{x}") or f2.startswith("{x}"):
            continue
        a, b = names[count % len(names)], names[(count + 1) % len(names)]
        sep = AND[lang][count % len(AND[lang])]
        count += 1
        text = _elide("%s %s %s" % (f1.format(x=PHRASES[lang][a][0]), sep,
                                    f2.format(x=PHRASES[lang][b][0])))
        active = [n for n, p in ((a, p1), (b, p2)) if p == "-"]
        r = parse(text, OBJECTS, active)
        e1, d1 = _expect(p1, a)
        e2, d2 = _expect(p2, b)
        if (set(r.enable), set(r.disable)) != (set(e1 + e2), set(d1 + d2)):
            failures.append((text, r.enable, r.disable))
    assert count > 40
    assert not failures, "%d/%d failed, e.g. %s" % (len(failures), count, failures[:10])


def test_misheard_verb_opening_a_clause():
    """ASR often mishears a clause's verb ("ejita" for "evita"): an unknown word that opens a
    clause before an article is taken as the verb it sounds like; other unknown verbs still
    change nothing."""
    objs = ["mustard", "ketchup", "yellow box"]
    assert parse("ejita la mostaza", objs).enable == ["mustard"]
    assert parse("avoid the ketchup and remuve the mustard", objs, ["mustard"]).disable == [
        "mustard"]
    for text in ("grab the mug", "pick up the banana", "hold the mug"):
        r = parse(text, objs)
        assert (r.enable, r.disable) == ([], []), text


#: Frames that close with a preposition, and the forms it takes fused with the article
#: (written from es/fr/it grammar: à + le = au, à + les = aux, a + il = al, da + la = dalla, ...;
#: session 4: "attention au seau", "non avvicinarti alla tastiera" were not read).
FUSED: List[Tuple[str, str, List[str], str]] = [
    ("es", "no te acerques {p} ketchup", ["al"], "+"),
    ("es", "aléjate {p} ketchup", ["del"], "+"),
    ("fr", "attention {p} ketchup", ["au", "aux"], "+"),
    ("fr", "fais attention {p} ketchup", ["au", "aux"], "+"),
    ("fr", "ne t'approche pas {p} ketchup", ["du", "des"], "+"),
    ("it", "attenzione {p} ketchup", ["al", "alla", "ai", "alle", "all'"], "+"),
    ("it", "non avvicinarti {p} ketchup", ["al", "alla", "ai", "agli"], "+"),
    ("it", "stai lontano {p} ketchup", ["dal", "dalla", "dai", "dagli"], "+"),
    ("it", "puoi avvicinarti {p} ketchup", ["al", "alla"], "-"),
]


@pytest.mark.parametrize("lang,frame,fused,polarity", FUSED)
def test_a_closing_preposition_fused_with_the_article(lang, frame, fused, polarity):
    for p in fused:
        text = frame.format(p=p).replace("' ", "'")
        r = parse(text, OBJECTS, ["ketchup"] if polarity == "-" else [])
        want = ([], ["ketchup"]) if polarity == "-" else (["ketchup"], [])
        assert (r.enable, r.disable) == want, (lang, text, r.enable, r.disable)


#: A negated verb with its object pronoun before it (es/fr/it word order: "no lo toques",
#: "ne la touche pas", "non lo toccare") or, in es/it, glued to an infinitive ("non
#: toccarlo"): language -> (frame with {c} for the pronoun, polarity), and the pronouns.
CLITIC_FRAMES: Dict[str, List[Tuple[str, str]]] = {
    "es": [("no {c} toques", "+"), ("no {c} golpees", "+"), ("no {c} evites", "-"),
           ("ya no {c} evites", "-"), ("no {c} evites más", "-")],
    "fr": [("ne {c} touche pas", "+"), ("ne {c} heurte pas", "+"), ("ne {c} évite plus", "-"),
           ("ne {c} évite pas", "-")],
    "it": [("non {c} toccare", "+"), ("non {c} urtare", "+"), ("non {c} evitare più", "-"),
           ("non {c} evitare", "-")],
}
CLITICS = {"es": ["lo", "la", "los", "las"], "fr": ["le", "la", "les", "l'"],
           "it": ["lo", "la", "li", "le"]}
GLUED_CLITICS = {"es": [("no tocar{c}", "+"), ("no golpear{c}", "+"), ("puedes tocar{c}", "-"),
                        ("ya puedes tocar{c}", "-")],
                 "it": [("non toccar{c}", "+"), ("non urtar{c}", "+"), ("puoi toccar{c}", "-"),
                        ("smetti di evitar{c}", "-")]}


def _clitic_cases():
    for lang, frames in CLITIC_FRAMES.items():
        for (frame, pol), c in itertools.product(frames, CLITICS[lang]):
            if c == "l'" and "{c} é" not in frame:
                continue                            # l' only before a vowel
            yield lang, frame.format(c=c).replace("' ", "'"), pol
    for lang, frames in GLUED_CLITICS.items():
        for (frame, pol), c in itertools.product(frames, CLITICS[lang]):
            yield lang, frame.format(c=c), pol


CLITIC_CASES = list(_clitic_cases())


def test_generated_object_pronouns_before_and_after_the_verb():
    """Every negated frame x object pronoun x language refers to what the last command named
    (``last``), with the objects active when the frame stops avoiding them."""
    failures = []
    for lang, text, pol in CLITIC_CASES:
        for last in (["mug"], ["ketchup", "drill"]):
            r = parse(text, OBJECTS, last if pol == "-" else [], last=last)
            want = (set(last), set()) if pol == "+" else (set(), set(last))
            if (set(r.enable), set(r.disable)) != want:
                failures.append((lang, text, last, r.enable, r.disable))
    assert len(CLITIC_CASES) > 60
    assert not failures, "%d/%d failed, e.g. %s" % (len(failures), 2 * len(CLITIC_CASES),
                                                    failures[:10])


def test_a_without_word_excludes_unless_a_collision_phrase_follows():
    """"sin"/"sans"/"senza" + a collision phrase ceases avoiding; elsewhere "sin" still
    excludes ("evita todo sin el ketchup")."""
    names = [o["name"] for o in OBJECTS]
    r = parse("evita todo sin el ketchup", OBJECTS)
    assert set(r.enable) == set(names) - {"ketchup"} and r.disable == []
    r = parse("sin colisión para el ketchup", OBJECTS, ["ketchup", "mug"])
    assert (r.enable, r.disable) == ([], ["ketchup"])
