"""The embedded command parser: no model, works offline.

A transcript is cut into tokens, the tokens into verb phrases (avoid/add/remove/stop in en, es,
fr, it, ar, with negation), and each verb's object list into noun phrases. A noun phrase is
resolved against the known objects by name, description, synonyms, categories and
phonetic/spelling similarity (for misheard names), by the dialogue state ("it", "all"), or else
kept as the new noun phrase as spoken. See docs/voice.md for the rules.
"""

import re
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, FrozenSet, List, Optional, Sequence, Set, Tuple

from safe_teleop.parsing import frames as F
from safe_teleop.parsing import lexicon_data as L
from safe_teleop.parsing.phonetic import ratio as letter_ratio
from safe_teleop.parsing.phonetic import similarity
from safe_teleop.parsing.text import Token, arabic_stems, fold, is_arabic, singular, tokenize
from safe_teleop.parsing.types import KnownObject, dedup

VERB, NEG, NEG_AFTER, EXCL, SEP, QUANT, PRON, FUNC, GENERIC, WORD = (
    "verb", "neg", "neg_after", "excl", "sep", "quant", "pron", "func", "generic", "word")
OBST, OBST_VERB = F.OBST, F.OBST_VERB

#: Least phonetic/spelling similarity for a misheard word to count as a known one.
FUZZY_MIN = 0.75
#: The same for a whole phrase glued into one word against a glued name ("catch up").
GLUED_MIN = 0.85
PLURAL_PRONOUNS = {fold(w) for w in ["them", "those", "these", "los", "las", "les", "li", "هم",
                                     "quelli"]}


#: The token a sentence end (". ! ? ;" then a space or the end) becomes in ``lex``: a
#: separator, so "Evita la caja amarilla. El plátano." (how Whisper writes a spoken list) is two
#: noun phrases of one verb, not one phrase "caja amarilla el plátano", and no phrase or negation
#: reaches across it.
SENTENCE_END = "."
_SENTENCE_SPLIT = re.compile(r"[.!?;]+(?=\s|$)")


def _phrases(words: Sequence[str]) -> List[Tuple[str, ...]]:
    return [tuple(fold(w).replace("'", " ").split()) for w in words]


def contracted(phrase: Tuple[str, ...], lang: str) -> List[Tuple[str, ...]]:
    """``phrase`` and its forms with the closing preposition fused with an article
    (L.CONTRACTIONS: "attention à" -> "attention au", "attention aux"; "avvicinarti a" ->
    "avvicinarti alla", ...), the grammar's rule rather than one entry per form."""
    table = {fold(k): v for k, v in L.CONTRACTIONS.get(lang, {}).items()}
    fused = table.get(phrase[-1]) if len(phrase) > 1 else None
    return [phrase] + [phrase[:-1] + (fold(f),) for f in fused or []]


def _build_table() -> Dict[Tuple[str, ...], Dict[str, str]]:
    """Phrase (folded tokens) -> {kind: value}; a phrase may have several kinds."""
    table: Dict[Tuple[str, ...], Dict[str, str]] = {}

    def put(words: Sequence[str], kind: str, value: str = "", lang: str = "") -> None:
        for phrase in _phrases(words):
            for form in (contracted(phrase, lang) if phrase and lang else [phrase]):
                if form:
                    table.setdefault(form, {})[kind] = value

    for intent, by_lang in L.VERBS.items():
        for lang, words in by_lang.items():
            put(words, VERB, intent, lang)
    put(L.NEGATION_BEFORE, NEG)
    put(L.NEGATION_AFTER, NEG_AFTER)
    put(L.EXCLUSION, EXCL)
    put(L.SEPARATORS, SEP)
    put([SENTENCE_END], SEP)
    put(L.QUANTIFIERS, QUANT)
    put(L.PRONOUNS, PRON)
    put(L.FUNCTION_WORDS, FUNC)
    put(L.GENERIC, GENERIC)
    # the verb frames of the grammar (frames.py): dropped frame words are function words
    for lang in F.LANGUAGES:
        for phrase, kind, value in F.rows(lang):
            put([phrase], FUNC if kind == F.FRAME else kind, value, lang)
    return table


TABLE = _build_table()
MAX_PHRASE = max(len(p) for p in TABLE)
VOCAB = {w for p in TABLE for w in p} | {fold(w) for w in L.GLOSSARY}
GLOSSARY = {fold(k): v for k, v in L.GLOSSARY.items()}
DETERMINERS = {fold(w) for w in L.DETERMINERS}
NEG_AFTER_ALONE = {fold(w) for w in L.NEGATION_AFTER_ALONE}
MODIFIERS = set(L.MODIFIERS)
COLORS = set(L.COLORS)
CONTAINERS = set(L.CONTAINERS)


@dataclass
class Item:
    """A lexical unit: one phrase of the tables, or one content word."""

    kinds: Dict[str, str]
    tokens: List[Token]

    @property
    def norm(self) -> str:
        return " ".join(t.norm for t in self.tokens)

    @property
    def spoken(self) -> str:
        return " ".join(t.spoken for t in self.tokens)


def _arabic_normal(token: Token) -> Token:
    """Arabic words lose a glued conjunction/article when the bare form is a known word."""
    if not is_arabic(token.norm):
        return token
    stems = arabic_stems(token.norm)
    for stem in stems:
        if stem in VOCAB:
            return Token(stem, token.spoken)
    return Token(stems[-1] if len(stems) > 1 else token.norm, token.spoken)


CLITICS = ("los", "las", "lo", "la", "li", "le", "les")


def _split_clitic(token: Token) -> List[Token]:
    """Spanish/Italian imperative or infinitive + object pronoun: "quítalo" -> "quita" "lo",
    "tocarlo" -> "tocar" "lo"; an Italian infinitive drops its final -e before the pronoun
    ("toccarlo" -> "toccare" "lo")."""
    if token.norm in VOCAB:
        return [token]
    for clitic in CLITICS:
        stem = token.norm[:-len(clitic)]
        if not token.norm.endswith(clitic) or len(stem) < 3:
            continue
        for verb in (stem, stem + "e" if stem.endswith("r") else ""):
            if verb and VERB in TABLE.get((verb,), {}):
                return [Token(verb, token.spoken[:-len(clitic)]), Token(clitic, clitic)]
    return [token]


#: Object pronouns that stand before the verb after a negation ("no lo toques", "ne la touche
#: pas", "non lo toccare"): the verb's object, not an article.
PREVERBAL_CLITICS = {fold(w) for w in CLITICS + ("l",)}


def _preverbal_clitic(items: List["Item"], k: int) -> bool:
    """True when item k is an object pronoun between a negation and a verb."""
    return (0 < k < len(items) - 1 and items[k].norm in PREVERBAL_CLITICS
            and NEG in items[k - 1].kinds and VERB in items[k + 1].kinds)


def _key(tokens: List[Token], i: int, n: int) -> Tuple[str, ...]:
    return tuple(t.norm for t in tokens[i:i + n])


def _longest(tokens: List[Token], i: int) -> int:
    """Length of the longest table phrase at token i (0: none)."""
    for n in range(min(MAX_PHRASE, len(tokens) - i), 0, -1):
        if _key(tokens, i, n) in TABLE:
            return n
    return 0


def _starts_clause(tokens: List[Token], i: int) -> bool:
    """True when a verb (or a negation and then a verb) starts at token i."""
    n = _longest(tokens, i)
    if not n:
        return False
    kinds = TABLE[_key(tokens, i, n)]
    if VERB in kinds:
        return True
    if NEG in kinds or NEG_AFTER in kinds:
        m = _longest(tokens, i + n)
        return bool(m) and VERB in TABLE[_key(tokens, i + n, m)]
    return False


def lex(text: str) -> List[Item]:
    """Longest-match the phrase tables over the tokens; unknown words become WORD items."""
    tokens: List[Token] = []
    for j, sentence in enumerate(_SENTENCE_SPLIT.split(text)):
        if j and tokens and tokens[-1].norm != SENTENCE_END:
            tokens.append(Token(SENTENCE_END, SENTENCE_END))
        for tok in tokenize(sentence):
            tokens.extend(_split_clitic(_arabic_normal(tok)))
    while tokens and tokens[-1].norm == SENTENCE_END:
        tokens.pop()
    items: List[Item] = []
    i = 0
    while i < len(tokens):
        n = _longest(tokens, i)
        if n >= 2 and EXCL in TABLE[_key(tokens, i, n)] and _starts_clause(tokens, i + 1):
            n = 1   # "pero no choques con X": the negation opens the next clause
        if n:
            items.append(Item(dict(TABLE[_key(tokens, i, n)]), tokens[i:i + n]))
            i += n
        else:
            items.append(Item({WORD: ""}, [tokens[i]]))
            i += 1
    items = _split_verbs(items)
    items = _obstacle_verbs(items)
    items = _misheard_verbs(items)
    # "the clear bottle": a one-word verb right after an article is an adjective.
    # Not after a negation: "no lo toques" is a pronoun and a verb.
    for k in range(1, len(items)):
        it = items[k]
        if VERB in it.kinds and len(it.tokens) == 1 and items[k - 1].norm in DETERMINERS \
                and FUNC in items[k - 1].kinds and not (
                    k >= 2 and NEG in items[k - 2].kinds
                    and items[k - 1].norm in PREVERBAL_CLITICS):
            items[k] = Item({WORD: ""}, it.tokens)
    return items


def _obstacle_verbs(items: List[Item]) -> List[Item]:
    """"treat/mark X as an obstacle": such a verb means enable only when the sentence has an
    obstacle suffix; otherwise it is an ordinary (unknown) word."""
    has_suffix = any(OBST in it.kinds for it in items)
    out = []
    for it in items:
        if OBST_VERB in it.kinds:
            kinds = {k: v for k, v in it.kinds.items() if k != OBST_VERB}
            if has_suffix:
                kinds[VERB] = L.ENABLE
            out.append(Item(kinds or {WORD: ""}, it.tokens))
        else:
            out.append(it)
    return out


#: One-word verbs of the table (for misheard verbs): word -> intent.
ONE_WORD_VERBS = {p[0]: k[VERB] for p, k in TABLE.items() if len(p) == 1 and VERB in k
                  and len(p[0]) >= 4 and not (set(k) - {VERB})}


def _misheard_verbs(items: List[Item]) -> List[Item]:
    """"ejita la mostaza" (ASR for "evita"): an unknown word that opens a clause (first, or
    after a separator) and is followed by an article is taken as the one-word verb it sounds
    most like, when their spelling similarity is at least FUZZY_MIN."""
    out = list(items)
    for k, it in enumerate(items):
        if set(it.kinds) != {WORD} or len(it.tokens) != 1 or len(it.norm) < 4:
            continue
        if k and SEP not in items[k - 1].kinds:
            continue
        if k + 1 >= len(items) or items[k + 1].norm not in DETERMINERS:
            continue
        best, intent = 0.0, ""
        for verb, value in ONE_WORD_VERBS.items():
            sim = letter_ratio(it.norm, verb)   # spelling only: the sound key is too coarse
            #                                     for short verbs ("hold" ~ "halt")
            if sim > best:
                best, intent = sim, value
        if best >= FUZZY_MIN:
            out[k] = Item({VERB: intent}, it.tokens)
    return out


SPLIT_VERBS = {fold(k): {fold(p) for p in v} for k, v in L.SPLIT_VERBS.items()}
LIST_WORDS = {tuple(fold(w).split()) for w in L.LIST_WORDS}


def _split_verbs(items: List[Item]) -> List[Item]:
    """"take X off (the list)" -> a disable verb before X; the particle and the list go."""
    out = list(items)
    for k, it in enumerate(items):
        particles = SPLIT_VERBS.get(it.norm)
        if not particles or WORD not in it.kinds:
            continue
        for j in range(k + 2, min(len(items), k + 7)):
            if items[j].norm in particles:
                out[k] = Item({VERB: L.DISABLE}, it.tokens)
                out[j] = Item({FUNC: ""}, items[j].tokens)
                for m in range(j + 1, min(len(items), j + 4)):
                    if tuple(t.norm for t in items[m].tokens) in LIST_WORDS:
                        out[m] = Item({FUNC: ""}, items[m].tokens)
                break
    return out


@dataclass
class Segment:
    """One verb and its object list: ``targets`` and ``exclusions`` are noun phrases."""

    intent: Optional[str]
    negated: bool = False
    targets: List[List[Item]] = field(default_factory=list)
    exclusions: List[List[Item]] = field(default_factory=list)


def _next_verb_within(items: List[Item], k: int, reach: int = 2) -> bool:
    """True when a verb follows item k within ``reach`` items (function words skipped)."""
    seen = 0
    for j in range(k + 1, len(items)):
        if VERB in items[j].kinds:
            return True
        if FUNC in items[j].kinds and WORD not in items[j].kinds:
            continue
        if NEG in items[j].kinds:
            continue
        if items[j].norm == SENTENCE_END:
            return False            # "No. Avoid the mug.": the negation ends with its sentence
        seen += 1
        if seen >= reach:
            return False
        if WORD in items[j].kinds:
            return False
    return False


def segment(items: List[Item]) -> List[Segment]:
    """Group items into verb segments with their target and excluded noun phrases."""
    segments = [Segment(None)]
    np: List[Item] = []
    excluding = False
    pending_neg = False

    def close() -> None:
        if np:
            (segments[-1].exclusions if excluding else segments[-1].targets).append(list(np))
            del np[:]

    k = 0
    while k < len(items):
        it = items[k]
        kinds = it.kinds
        if VERB in kinds:
            # "no lo toques": a pronoun between the negation and the verb is its object
            carried = list(np) if (len(np) == 1 and k >= 2 and np[0] is items[k - 1]
                                   and _preverbal_clitic(items, k - 1)) else []
            if carried:
                del np[:]
            close()
            np.extend(Item(dict(c.kinds, **{PRON: ""}), c.tokens) for c in carried)
            intent = kinds[VERB]
            cur = segments[-1]
            if intent == L.ENABLE and cur.intent == L.STOP and not cur.targets \
                    and not cur.exclusions:
                cur.intent = L.DISABLE          # "stop avoiding", "deja de evitar"
                if pending_neg:
                    cur.negated = not cur.negated
            else:
                segments.append(Segment(intent, negated=pending_neg))
            pending_neg = False
            excluding = False
            # "n'évite pas", "non evitare più": a particle right after the verb
            if k + 1 < len(items) and NEG_AFTER in items[k + 1].kinds:
                after = items[k + 1].norm
                if after in NEG_AFTER_ALONE and not segments[-1].negated:
                    segments[-1].negated = True
                k += 1
        elif OBST in kinds:
            # "X as an obstacle" / "X is (not) an obstacle": the frame gives the intent of a
            # clause that has no verb of its own
            close()
            if segments[-1].intent is None:
                segments[-1].intent = kinds[OBST]
                if pending_neg:
                    segments[-1].negated = True
                    pending_neg = False
            excluding = False
        elif NEG in kinds and _next_verb_within(items, k):
            close()
            pending_neg = True
        elif EXCL in kinds and (segments[-1].targets or np or segments[-1].intent):
            close()
            excluding = True
        elif SEP in kinds and not (QUANT in kinds or PRON in kinds):
            close()
        elif NEG in kinds or NEG_AFTER in kinds:
            pass                                # a negation with nothing to negate
        else:
            np.append(it)
        k += 1
    close()
    return [s for s in segments if s.intent is not None or s.targets or s.exclusions]


@dataclass
class Profile:
    """What an object can be called: its words, by how strongly they name it."""

    obj: KnownObject
    name_words: List[str]
    strong: Set[str]          # name words and their concepts
    medium: Set[str]          # description words, synonyms
    categories: Set[str]


#: English object nouns (what the glossary translates to): kept in an object's own name even
#: when the same word is a function word in commands ("soup can": "can" as in "you can").
OBJECT_NOUNS = {singular(v) for v in L.GLOSSARY.values() if " " not in v}


def _gloss_words(text: str) -> List[str]:
    words = []
    for tok in tokenize(text):
        tok = _arabic_normal(tok)
        if tuple([tok.norm]) in TABLE and (FUNC in TABLE[(tok.norm,)]) \
                and tok.norm not in OBJECT_NOUNS:
            continue
        glossed = GLOSSARY.get(tok.norm, tok.norm)
        for w in glossed.split():
            words.append(singular(w))
    return words


def profile(obj: KnownObject) -> Profile:
    name_words = _gloss_words(obj.name.replace("_", " "))
    desc_words = _gloss_words(obj.description)
    strong = set(name_words)
    medium = set(desc_words)
    for syn in obj.synonyms:            # the object's own other names ("table")
        words = _gloss_words(syn)
        (strong if len(words) == 1 else medium).update(words)
    if obj.color:
        medium.update(_gloss_words(obj.color))
    joined_name = " ".join(name_words)
    for phrase, concept in L.SYNONYMS.items():
        words = [singular(w) for w in phrase.split()]
        if concept in strong:
            medium.update(words)
        elif phrase == joined_name or (concept in medium and set(words) <= medium | strong):
            strong.add(concept)
        elif concept in medium:
            medium.update(words)
    categories = set()
    for cat, members in L.CATEGORIES.items():
        if (strong | medium) & set(members):
            categories.add(cat)
    return Profile(obj, name_words, strong, medium, categories)


def _support(word: str, prof: Profile, heard: str = "") -> Tuple[float, bool]:
    """(weight, fuzzy) with which one heard word (singular ``word``, as heard ``heard``) names
    the object; weight 0 when it does not."""
    if word in prof.strong:
        return 3.0, False
    if word in prof.medium:
        return 2.0, False
    if word in prof.categories:
        return 1.5, False
    if word in COLORS or word in MODIFIERS:
        return 0.0, False
    best = 0.0
    forms = {word, heard or word}
    for known in prof.strong:
        sim = max(similarity(f, known) for f in forms)
        if sim >= FUZZY_MIN:
            best = max(best, sim * 2.5)
    for known in prof.medium:
        if known in COLORS:         # a misheard noun is not a colour of the description
            continue                # ("cuaderno" ~ "green" of "green apple")
        sim = max(similarity(f, known) for f in forms)
        if sim >= FUZZY_MIN:
            best = max(best, sim * 1.5)
    return best, best > 0.0


def score(words: List[str], prof: Profile, heard: Sequence[str] = ()) -> Optional[float]:
    """Score of a phrase's content words (singular; ``heard``: as heard) for one object; None
    unless every word (neutral modifiers aside) names it."""
    total = 0.0
    matched = 0
    for k, w in enumerate(words):
        weight, _ = _support(w, prof, heard[k] if k < len(heard) else w)
        if weight <= 0.0:
            if w in MODIFIERS:
                continue
            return None
        total += weight
        matched += 1
    if not matched:
        return None
    if words == prof.name_words:
        total += 5.0
    return total


@dataclass
class Grounding:
    """How one noun phrase found its objects: ``how`` is ``exact`` (names, descriptions,
    synonyms, categories, glossary words), ``fuzzy`` (a misheard word matched by spelling or
    sound; ``score`` is the best word similarity in [0, 1]), ``semantic`` (the embedding
    resolver), ``context`` ("it", "all"), or ``none`` (no known object: kept as spoken).
    ``ambiguous``: a singular phrase that fits several objects equally well and the dialogue
    state did not decide (all of them were taken)."""

    phrase: str
    names: List[str]
    how: str
    score: float = 1.0
    ambiguous: bool = False


@dataclass
class Context:
    """What the resolution needs from outside: the objects and the dialogue."""

    objects: List[KnownObject]
    active: List[str]
    last: List[str]
    profiles: List[Profile] = field(default_factory=list)
    #: Optional semantic resolver: (phrase, objects, unknown=bool) -> a Match (semantic.py)
    #: whose ``name`` is None when nothing is similar enough; asked only for phrases the
    #: lexicon cannot resolve (``unknown``: no word of the phrase is one the lexicon knows).
    #: Its matches are logged in ``semantic_log``.
    semantic: Optional[Callable[..., Any]] = None
    semantic_log: List[Any] = field(default_factory=list)
    #: How each noun phrase was grounded (see Grounding), in the order resolved.
    grounding: List["Grounding"] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.profiles = [profile(o) for o in self.objects]

    @property
    def names(self) -> List[str]:
        return [o.name for o in self.objects]


def _content(np: List[Item]) -> Tuple[List[Item], bool, bool, bool]:
    """(content items, has quantifier, has pronoun, is plural pronoun)."""
    content = [i for i in np if WORD in i.kinds or (GENERIC not in i.kinds and not (
        set(i.kinds) & {FUNC, QUANT, PRON, SEP, NEG, NEG_AFTER, EXCL, VERB, OBST}))]
    quant = any(QUANT in i.kinds for i in np)
    pron = [i for i in np if PRON in i.kinds]
    plural_pron = any(i.norm in PLURAL_PRONOUNS for i in pron)
    return content, quant, bool(pron), plural_pron


def resolve(np: List[Item], intent: str, ctx: Context) -> List[str]:
    """Names a noun phrase refers to (canonical, or the phrase as spoken when unknown)."""
    content, quant, pron, plural_pron = _content(np)
    if not content:
        names = _resolve_empty(intent, ctx, quant, pron, plural_pron)
        if quant or pron:      # also "it" with nothing to refer to (names empty)
            ctx.grounding.append(Grounding(" ".join(i.spoken for i in np), names, "context"))
        return names
    names = _resolve_content(np, content, quant, intent, ctx)
    return names


def _resolve_empty(intent: str, ctx: Context, quant: bool, pron: bool,
                   plural_pron: bool) -> List[str]:
    if quant:
        if intent == L.ENABLE:
            return ctx.names
        return list(ctx.active) if ctx.active else ctx.names
    if pron:
        if ctx.last:
            return list(ctx.last)
        if plural_pron:
            return list(ctx.active)
        return list(ctx.active[-1:])
    return []


def _fuzziness(words: List[str], heard: Sequence[str], name: str, ctx: Context) -> float:
    """1.0 when every word names object ``name`` exactly, else the least similarity of a
    word matched only by spelling/sound (0 when the object is not among the profiles)."""
    for prof in ctx.profiles:
        if prof.obj.name != name:
            continue
        least = 1.0
        for k, w in enumerate(words):
            said = heard[k] if k < len(heard) else w
            _, fuzzy = _support(w, prof, said)
            if fuzzy:
                least = min(least, max(similarity(f, known) for f in {w, said}
                                       for known in prof.strong | prof.medium))
        return least
    return 0.0


def _resolve_content(np: List[Item], content: List[Item], quant: bool, intent: str,
                     ctx: Context) -> List[str]:
    spoken = " ".join(i.spoken for i in np[np.index(content[0]):np.index(content[-1]) + 1])
    words: List[str] = []
    heard: List[str] = []
    plural = quant
    for item in content:
        glossed = GLOSSARY.get(item.norm, item.norm)
        for w in glossed.split():
            s = singular(w)
            plural = plural or (s != w)
            words.append(s)
            heard.append(w)
    candidates = _match(words, ctx, heard)
    how = "exact"
    # "catch up" -> "catchup" ~ ketchup: the phrase's words glued, against glued names
    glued = "".join(t.norm for i in np if not (set(i.kinds) & {QUANT, PRON}) and
                    i.norm not in DETERMINERS for t in i.tokens)
    if len(glued) >= 4 and glued.isalpha():
        by_glue = _match_glued(glued, ctx)
        if by_glue and (not candidates or max(by_glue)[0] > max(candidates)[0]):
            candidates = by_glue
            how = "glued"
    if not candidates and len(words) >= 2:
        split = _split_match(words, intent, ctx)
        if split:
            ctx.grounding.append(Grounding(spoken, split, "exact"))
            return split
        candidates = _match_with_container(words, ctx)
    if not candidates:
        phrase = spoken
        if ctx.semantic is not None and ctx.objects:
            unknown = not any(_vocabulary_word(w, ctx) for w in words)
            match = ctx.semantic(phrase, ctx.objects, unknown=unknown)
            ctx.semantic_log.append(match)
            glued_words = "".join(words)
            if match.name is None and unknown and len(words) >= 2 and glued_words.isalpha():
                # an ASR may split one word it does not know in two ("tourne vis")
                match = ctx.semantic(glued_words, ctx.objects, unknown=True)
                ctx.semantic_log.append(match)
            if match.name is not None:
                ctx.grounding.append(Grounding(phrase, [match.name], "semantic",
                                               float(match.score)))
                return [match.name]
        partial = _partial_match(words, heard, ctx)
        if partial:
            chosen = _choose(partial, plural, intent, ctx)
            known = sum(1 for w in words if _known_word(w, ctx))
            ctx.grounding.append(Grounding(phrase, chosen, "fuzzy",
                                           round(known / float(len(words)), 3),
                                           ambiguous=not plural and len(chosen) > 1))
            return chosen
        ctx.grounding.append(Grounding(phrase, [phrase], "none", 0.0))
        return [phrase]
    chosen = _choose(candidates, plural, intent, ctx)
    if how == "glued":
        best = max(candidates)
        least = best[0] / (3.0 * max(1, len(ctx.profiles[best[1]].name_words)))
    else:
        least = min([_fuzziness(words, heard, n, ctx) for n in chosen] or [1.0])
    if least < 1.0 and ctx.semantic is not None:
        # A match by spelling or sound only is a guess at a mishearing; a phrase whose meaning
        # the semantic resolver finds (above its threshold and margin) is not misheard
        # ("portátil" is the laptop, not "board" by its consonants).
        match = ctx.semantic(spoken, ctx.objects, unknown=False)
        ctx.semantic_log.append(match)
        if match.name is not None and match.name not in chosen:
            ctx.grounding.append(Grounding(spoken, [match.name], "semantic",
                                           float(match.score)))
            return [match.name]
    ctx.grounding.append(Grounding(spoken, chosen, "exact" if least >= 1.0 else "fuzzy",
                                   round(least, 3), ambiguous=not plural and len(chosen) > 1))
    return chosen


def _known_word(word: str, ctx: Context) -> bool:
    """True when some known object's profile has ``word`` (name, description, synonym or
    category word) or it is a colour."""
    return word in COLORS or any(word in p.strong or word in p.medium or word in p.categories
                                 for p in ctx.profiles)


#: English words the lexicon knows beyond the objects' own: glossary targets, containers,
#: modifiers, categories and synonym words.
LEXICON_WORDS = (OBJECT_NOUNS | {singular(w) for w in CONTAINERS | MODIFIERS}
                 | set(L.CATEGORIES) | {singular(w) for p in L.SYNONYMS for w in p.split()}
                 | set(L.SYNONYMS.values()))


def _vocabulary_word(word: str, ctx: Context) -> bool:
    """True when the lexicon knows ``word`` (singular, glossed): an object's word, a colour,
    or one of LEXICON_WORDS. A phrase of none of these ("teiera") is for the semantic
    resolver alone, so it gets the resolver's out-of-vocabulary margin."""
    return _known_word(word, ctx) or word in LEXICON_WORDS


def _partial_match(words: List[str], heard: Sequence[str],
                   ctx: Context) -> List[Tuple[float, int]]:
    """"la lattina di zuppa" for the soup can when "zuppa" is a word we do not know: the
    objects that every KNOWN word of the phrase names, when at least one of those is a word of
    the object's name and the unknown words are at most as many as the known ones. Colours
    count as known (a wrong colour rules an object out). Asked only after everything else."""
    known = [(w, heard[k] if k < len(heard) else w) for k, w in enumerate(words)
             if _known_word(w, ctx)]
    if not known or len(words) - len(known) > len(known):
        return []
    out = []
    for idx, prof in enumerate(ctx.profiles):
        s = score([w for w, _ in known], prof, [h for _, h in known])
        if s is not None and any(w in prof.name_words and w not in COLORS for w, _ in known):
            out.append((s, idx))
    return out


def _match_with_container(words: List[str], ctx: Context) -> List[Tuple[float, int]]:
    """"the mustard jar": a full object name plus container words that name no other object."""
    others = set()
    for prof in ctx.profiles:
        others |= prof.strong
    out = []
    for idx, prof in enumerate(ctx.profiles):
        n = len(prof.name_words)
        for start in range(len(words) - n + 1):
            if words[start:start + n] != prof.name_words:
                continue
            rest = words[:start] + words[start + n:]
            if rest and all(w in CONTAINERS and (w not in others or w in prof.strong)
                            and w not in COLORS for w in rest):
                out.append((3.0 * n, idx))
    return out


def _match_glued(glued: str, ctx: Context) -> List[Tuple[float, int]]:
    out = []
    for idx, prof in enumerate(ctx.profiles):
        sim = similarity(glued, "".join(prof.name_words))
        if sim >= GLUED_MIN:
            out.append((3.0 * sim * max(1, len(prof.name_words)), idx))
    return out


def _match(words: List[str], ctx: Context,
           heard: Sequence[str] = ()) -> List[Tuple[float, int]]:
    out = []
    for idx, prof in enumerate(ctx.profiles):
        s = score(words, prof, heard)
        if s is not None:
            out.append((s, idx))
    return out


def _choose(candidates: List[Tuple[float, int]], plural: bool, intent: str,
            ctx: Context) -> List[str]:
    names = ctx.names
    if plural:
        picked = [names[i] for _, i in sorted(candidates, key=lambda c: c[1])]
        if intent != L.ENABLE and set(picked) & set(ctx.active):
            picked = [n for n in picked if n in ctx.active]
        return picked
    best = max(s for s, _ in candidates)
    tied = [names[i] for s, i in sorted(candidates, key=lambda c: c[1]) if s >= best - 1e-6]
    if len(tied) > 1:
        active = set(ctx.active)
        prefer = [n for n in tied if (n in active) == (intent != L.ENABLE)]
        if prefer:
            tied = prefer
    return tied


def _split_match(words: List[str], intent: str, ctx: Context) -> List[str]:
    """"avoid ketchup mustard": the words are several full object names in a row. Returns []
    unless every word is covered by exact (or glued-fuzzy) names."""
    out: List[str] = []
    i = 0
    while i < len(words):
        for j in range(min(len(words), i + 4), i, -1):
            span = words[i:j]
            hits = [idx for idx, p in enumerate(ctx.profiles) if p.name_words == span]
            if not hits:
                hits = [idx for _, idx in _match_glued("".join(span), ctx)]
            if hits:
                out.extend(_choose([(1.0, h) for h in hits], False, intent, ctx))
                i = j
                break
        else:
            return []
    return out


def _unknown_verb(np: List[Item]) -> bool:
    """A phrase that opens with an unknown word and then an article ("grab the mug", "pick up
    the banana") carries a verb we do not know: its intent is unknown."""
    if len(np) < 2 or WORD not in np[0].kinds:
        return False
    for item in np[1:4]:
        if item.norm in DETERMINERS:
            return True
        if FUNC not in item.kinds:
            return False
    return False


@dataclass
class LexiconAnswer:
    enable: List[str]
    disable: List[str]
    referents: List[str]
    semantic: List[Any] = field(default_factory=list)
    #: How each noun phrase was grounded (Grounding), in order.
    grounding: List[Grounding] = field(default_factory=list)
    #: Clauses that were not understood: an unknown verb before an article ("grab the mug"),
    #: or a verb with no object in a transcript of several clauses ("stop avoiding, add ...").
    skipped: List[str] = field(default_factory=list)


def parse_lexicon(text: str, objects: Sequence[KnownObject], active: Sequence[str],
                  last: Sequence[str] = (),
                  semantic: Optional[Callable[[str, List[KnownObject]], Any]] = None
                  ) -> LexiconAnswer:
    """Parse one transcript. ``active``: names currently avoided, oldest first; ``last``: the
    names the previous command referred to ("it"); ``semantic``: see Context. Returns
    enable/disable, the names this command referred to (the next command's "it") and the
    semantic resolver's matches."""
    known = list(objects)
    names = {o.name for o in known}
    for name in active:
        if name not in names:
            known.append(KnownObject(name))
            names.add(name)
    ctx = Context(known, list(active), list(last), semantic=semantic)
    state: Dict[str, str] = {}  # name -> "enable" | "disable", the last word wins
    order: List[str] = []
    referents: List[str] = []
    segments = segment(lex(text))
    skipped: List[str] = []
    for seg in segments:
        if seg.intent is None and seg.targets and _unknown_verb(seg.targets[0]):
            skipped.append(" ".join(i.spoken for i in seg.targets[0]))
            continue                            # "grab the mug": not a command we know
        if (len(segments) > 1 and seg.intent not in (None, L.STOP) and not seg.targets
                and not seg.exclusions):
            skipped.append("<verb without object>")
        intent = seg.intent or L.ENABLE
        if intent == L.STOP:
            intent = L.DISABLE
            if not seg.targets and not seg.exclusions:
                seg.targets = [[Item({QUANT: ""}, [Token("all", "all")])]]
        if seg.negated:
            intent = L.DISABLE if intent == L.ENABLE else L.ENABLE
        if not seg.targets and seg.exclusions:
            seg.targets = [[Item({QUANT: ""}, [Token("all", "all")])]]
        chosen: List[str] = []
        first = len(ctx.grounding)
        for np in seg.targets:
            chosen.extend(resolve(np, intent, ctx))
        kinds = [g.how for g in ctx.grounding[first:]]
        if len(kinds) >= 2 and "context" in kinds:
            # "delete it and mustard", "avoid them and all cup": a back-reference or "all"
            # listed with other objects is not how anyone speaks; a recogniser forcing speech
            # onto its grammar is
            skipped.append("<'it'/'all' listed with other objects>")
        excluded: List[str] = []
        for np in seg.exclusions:
            excluded.extend(resolve(np, L.DISABLE if intent == L.ENABLE else L.ENABLE, ctx))
        chosen = [n for n in dedup(chosen) if n not in set(excluded)]
        for name in chosen:
            state[name] = intent
            order.append(name)
        if intent == L.ENABLE:
            for name in excluded:
                if name in ctx.active:
                    state[name] = L.DISABLE
                    order.append(name)
        if chosen:
            referents = chosen
            ctx.last = chosen
    order = dedup(order)
    enable = [n for n in order if state[n] == L.ENABLE]
    disable = [n for n in order if state[n] == L.DISABLE]
    return LexiconAnswer(enable, disable, referents, list(ctx.semantic_log),
                         list(ctx.grounding), skipped)


def vocabulary_words(objects: Sequence[KnownObject]) -> FrozenSet[str]:
    """English words a recogniser should know for these objects (names, descriptions,
    synonyms), used to build ASR grammars."""
    words = set()
    for obj in objects:
        prof = profile(obj)
        words.update(prof.name_words)
        words.update(w for w in prof.medium if w.isascii())
    return frozenset(words)
