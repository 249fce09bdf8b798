"""Verb frames of the command grammar, per language, as parts that combine.

A command clause is one of these frames (en, es, fr, it; the lexicon's verbs cover the rest):

    [PERMIT] [NEG] VERB [COLLISION [PREP]] NP          "you can touch X", "don't hit X"
    SWITCH COLLISION [PREP] NP                          "enable collision avoidance for X"
    CEASE COLLISION [PREP] NP                           "no more collision for X"
    WITHOUT COLLISION [PREP] NP                         "sin colisión para X"
    [OBSTACLE_VERB] NP AS_OBSTACLE                      "add/treat X as an obstacle"
    NP COPULA [NEG] OBSTACLE                            "X is (not) an obstacle"

with verb classes whose polarity is fixed by meaning: ``distance`` verbs (keep away from) and
``switch_on`` verbs (enable, activate) start avoiding (enable); ``contact`` verbs (touch, hit,
bump into) and ``switch_off`` verbs (disable, deactivate) stop avoiding (disable), and a
negation flips the polarity ("don't hit X" = enable). ``COLLISION`` phrases ("collision
avoidance for", "la colisión para") carry no object and are dropped from the noun phrase;
``PERMIT`` phrases ("you may", "puedes") are dropped too. ``WITHOUT`` words ("no", "sin",
"sans", "senza") cease only right before a collision phrase, so they are rows of their own
(elsewhere "sin" still excludes: "todo sin el ketchup"). ``build()`` expands the parts into
(phrase, kind, value) rows for the lexicon's phrase table; nothing here lists whole sentences.
"""

from itertools import product
from typing import Dict, Iterator, List, Sequence, Tuple

ENABLE, DISABLE, STOP = "enable", "disable", "stop"
#: Kinds added to the lexicon's table: a dropped frame word, an obstacle suffix/copula
#: (value enable/disable), a verb that means "add" only with an obstacle suffix.
FRAME, OBST, OBST_VERB = "frame", "obst", "obst_verb"

#: The parts of the grammar, by language. Every entry is a phrase (written naturally: accents
#: and apostrophes are folded by the lexicon).
PARTS: Dict[str, Dict[str, List[str]]] = {
    "en": {
        "switch_on": ["enable", "activate", "turn on", "switch on", "start", "put on"],
        "switch_off": ["disable", "deactivate", "turn off", "switch off"],
        "collision": ["collision", "collisions", "collision avoidance", "collision checking",
                      "collision checks", "collision detection", "obstacle avoidance",
                      "collision object", "avoidance"],
        "collision_det": ["", "a", "the"],
        "prep": ["", "for", "with", "on", "around", "of", "to", "against"],
        "cease": ["no more", "no longer any"],
        "without": ["no", "without"],
        "contact": ["touch", "hit", "bump into", "bump", "crash into", "collide with",
                    "run into", "knock over", "knock", "brush against"],
        "distance": ["keep away from", "stay away from", "keep clear of", "stay clear of",
                     "keep your distance from", "keep a distance from", "keep distance from",
                     "stay off", "keep off", "keep out of", "stay out of",
                     "give a wide berth to", "steer clear of", "stay far from",
                     "keep far from"],
        "permit": ["may", "you may", "you can now", "it is okay to", "it s okay to",
                   "it s ok to", "it is ok to", "okay to", "ok to", "feel free to",
                   "you are allowed to", "allowed to", "go ahead and", "it s fine to",
                   "it is fine to"],
        "as": ["as", "like"],
        "obstacle_det": ["", "an", "a"],
        "obstacle": ["obstacle", "obstacles"],
        "copula": ["is", "are", "s"],
        "copula_neg": ["is not", "are not", "is no longer", "are no longer", "s not",
                       "s no longer"],
        "obstacle_verb": ["treat", "mark", "consider", "count", "register", "declare",
                          "make", "handle", "flag"],
    },
    "es": {
        "switch_on": ["activa", "activar", "activad", "habilita", "habilitar", "enciende",
                      "pon"],
        "switch_off": ["desactiva", "desactivar", "deshabilita", "deshabilitar", "apaga"],
        "collision": ["colisión", "colisiones", "evitación de colisiones",
                      "evitación de colisión", "detección de colisiones",
                      "evitación de obstáculos", "prevención de colisiones",
                      "comprobación de colisiones"],
        "collision_det": ["", "la", "las", "una"],
        "prep": ["", "para", "con", "de", "en", "sobre", "contra"],
        "cease": ["no más", "ya no hay", "no hay más", "nada de"],
        "without": ["sin", "ninguna"],
        "contact": ["toques", "tocar", "toca", "toque", "choques con", "chocar con",
                    "choca con", "choques contra", "te choques con", "golpees", "golpear",
                    "golpea", "tropieces con", "tropezar con", "te acerques a",
                    "acercarte a", "empujes", "empujar"],
        "distance": ["mantente alejado", "mantente alejada", "mantente lejos", "aléjate",
                     "quédate lejos", "mantén la distancia con", "mantén distancia con",
                     "mantén las distancias con", "sepárate", "mantenerse alejado",
                     "mantente a distancia"],
        "permit": ["puedes", "ya puedes", "ahora puedes", "puede", "podéis", "pueden",
                   "se puede", "ya se puede", "está bien", "tienes permiso para"],
        "as": ["como"],
        "obstacle_det": ["", "un"],
        "obstacle": ["obstáculo", "obstáculos"],
        "copula": ["es", "son"],
        "copula_neg": ["no es", "no son", "ya no es", "ya no son"],
        "obstacle_verb": ["trata", "marca", "considera", "registra", "define", "cuenta",
                          "declara"],
    },
    "fr": {
        "switch_on": ["active", "activer", "activez", "allume", "mets", "mettez"],
        "switch_off": ["désactive", "désactiver", "désactivez", "coupe", "couper", "éteins"],
        "collision": ["collision", "collisions", "évitement de collision",
                      "évitement des collisions", "évitement de collisions",
                      "évitement d obstacles", "détection de collision",
                      "détection des collisions", "anticollision"],
        "collision_det": ["", "la", "les", "une", "l", "des"],
        "prep": ["", "pour", "avec", "sur", "de", "du", "des", "autour de", "à", "contre"],
        "cease": ["plus de", "plus d", "plus aucune", "fini les", "fini la"],
        "without": ["sans", "pas de", "aucune"],
        "contact": ["touche", "toucher", "touchez", "heurte", "heurter", "heurtez",
                    "cogne", "cogner", "cognez", "percute",
                    "percuter", "bouscule", "bousculer", "rentre dans", "rentrer dans",
                    "t approche de", "approcher de", "vous approchez de", "t approche",
                    "vous approchez", "frappe",
                    "frapper"],
        "distance": ["reste loin", "restez loin", "reste à l écart", "restez à l écart",
                     "reste éloigné", "tiens toi loin", "tiens toi à l écart",
                     "éloigne toi", "éloignez vous", "garde tes distances avec",
                     "garde tes distances", "garde la distance avec", "garde tes distances de",
                     "tiens toi à distance"],
        "permit": ["tu peux", "vous pouvez", "tu peux maintenant", "on peut",
                   "tu as le droit de", "c est bon tu peux", "peux", "tu es autorisé à"],
        "as": ["comme", "en tant que"],
        "obstacle_det": ["", "un"],
        "obstacle": ["obstacle", "obstacles"],
        "copula": ["est", "sont", "c est"],
        "copula_neg": ["n est pas", "n est plus", "ne sont pas", "ne sont plus",
                       "n est pas un", "n est plus un"],
        "obstacle_verb": ["traite", "marque", "considère", "déclare", "compte", "enregistre",
                          "définis"],
    },
    "it": {
        "switch_on": ["attiva", "attivare", "attivate", "abilita", "abilitare", "accendi",
                      "metti"],
        "switch_off": ["disattiva", "disattivare", "disattivate", "disabilita",
                       "disabilitare", "spegni"],
        "collision": ["collisione", "collisioni", "evitamento delle collisioni",
                      "evitamento collisioni", "evitamento della collisione",
                      "rilevamento delle collisioni", "evitamento degli ostacoli",
                      "anticollisione"],
        "collision_det": ["", "la", "le", "una", "l", "il"],
        "prep": ["", "per", "con", "su", "del", "della", "di", "intorno a", "contro"],
        "cease": ["niente più", "basta con"],
        "without": ["senza", "nessuna", "niente"],
        "contact": ["toccare", "tocca", "toccate", "tocchi", "colpire", "colpisci",
                    "urtare", "urta", "urti", "sbattere contro", "sbattere su", "sbattere",
                    "scontrarti con", "andare addosso a", "avvicinarti a", "spingere"],
        "distance": ["stai lontano", "stai lontana", "stai alla larga", "tieniti lontano",
                     "tieniti alla larga", "resta lontano", "rimani lontano",
                     "mantieni le distanze", "mantieni la distanza", "stare lontano"],
        "permit": ["puoi", "ora puoi", "adesso puoi", "potete", "si può", "puoi anche",
                   "hai il permesso di"],
        "as": ["come"],
        "obstacle_det": ["", "un", "uno"],
        "obstacle": ["ostacolo", "ostacoli"],
        "copula": ["è", "sono"],
        "copula_neg": ["non è", "non è più", "non sono", "non sono più"],
        "obstacle_verb": ["tratta", "segna", "considera", "registra", "imposta", "dichiara",
                          "conta"],
    },
}

LANGUAGES: Tuple[str, ...] = tuple(PARTS)


def _join(*parts: str) -> str:
    return " ".join(p for p in parts if p)


def rows(lang: str) -> Iterator[Tuple[str, str, str]]:
    """(phrase, kind, value) rows of one language's grammar; kind is the lexicon's ``verb``
    (value enable/disable/stop), or FRAME, OBST (value enable/disable), OBST_VERB."""
    p = PARTS[lang]
    for verb in p["switch_on"] + p["distance"]:
        yield verb, "verb", ENABLE
    for verb in p["switch_off"] + p["contact"]:
        yield verb, "verb", DISABLE
    for verb in p["cease"]:
        yield verb, "verb", STOP
    for det, noun, prep in product(p["collision_det"], p["collision"], p["prep"]):
        yield _join(det, noun, prep), FRAME, ""
        for word in p["without"]:
            yield _join(word, det, noun, prep), "verb", STOP
    for phrase in p["permit"]:
        yield phrase, FRAME, ""
    for as_, det, noun in product(p["as"], p["obstacle_det"], p["obstacle"]):
        yield _join(as_, det, noun), OBST, ENABLE
    for cop, det, noun in product(p["copula"], p["obstacle_det"], p["obstacle"]):
        yield _join(cop, det, noun), OBST, ENABLE
    for cop, det, noun in product(p["copula_neg"], p["obstacle_det"], p["obstacle"]):
        yield _join(cop, det, noun), OBST, DISABLE
    for verb in p["obstacle_verb"]:
        yield verb, OBST_VERB, ENABLE


def build(languages: Sequence[str] = LANGUAGES) -> List[Tuple[str, str, str]]:
    """Every row of the grammar for ``languages``."""
    out: List[Tuple[str, str, str]] = []
    for lang in languages:
        out.extend(rows(lang))
    return out
