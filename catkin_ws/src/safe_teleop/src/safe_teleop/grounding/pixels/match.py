"""Phrase -> one described segment, or a reason why none.

A phrase ("the red box", "the tall yellow bottle", "the can on the left", "the biggest box",
"the ball between the mug and the crate") is read into a ``Query``: colour words (colour names
and their synonyms), a shape from the head noun (box / cylinder / sphere: "bottle", "can" and
"mug" are cylinders, "crate" and "block" boxes, "ball" and "apple" spheres; "one", "object",
"thing" say nothing), and at most one relation (left, right, nearest, farthest, biggest,
smallest, tallest, shortest, between). Other words (brands, materials: "sauce", "wooden") are
kept as ``unseen``: pixels cannot check them; when such a word is the head noun ("the purple
elephant"), the phrase is not grounded at all rather than matched on its colour alone. A
phrase naming a known object (the objects table: name, description, optionally shape and
colour) is read as that object's description, with its declared shape and colour.

Each segment scores the product of a colour term (1 when the named colour is the segment's
nearest prototype, falling off with the distance beyond it; a declared RGB colour counts as the
name of its nearest prototype when the phrase names none) and a
shape term (0.15 + 0.85 x the segment's shape score). Without a relation, the best segment wins
when it scores at least ``min_score`` and the second scores at most ``max_ratio`` of it;
otherwise the phrase is not grounded and the reason says which segments tied or how weak the
best was. With a relation, the segments scoring ``min_group_score`` or more are the group (the
unsure ones too), and its extreme member wins when it scores ``min_score`` itself and leads the
next one by the relation's margin (left/right: the view frame on the table, ``describe``); a
comparison with only one member is refused (it would rest on a segment possibly missed).
Nothing is ever guessed: ties and weak scores are reasons.
"""

import math
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from safe_teleop.grounding import phrases as phrase_utils
from safe_teleop.grounding.pixels import colors
from safe_teleop.grounding.pixels.describe import MAX_OCCLUDED_FRACTION, Description

SHAPE_NOUNS: Dict[str, str] = {}
for _shape, _words in (("box", "box block cube crate carton package toolbox brick pack case "
                               "chest parcel container bin"),
                       ("cylinder", "cylinder can bottle mug cup thermos tin jar flask glass "
                                    "tube canister vase soda"),
                       ("sphere", "ball sphere orange apple globe")):
    for _w in _words.split():
        SHAPE_NOUNS[_w] = _shape
GENERIC_NOUNS = frozenset("one object thing item obstacle stuff".split())
SURFACES = frozenset("table shelf floor desk counter surface board".split())
FILLER = frozenset("on to in at the of most side and with by near next far".split())
RELATION_WORDS = {
    "left": "left", "leftmost": "left", "right": "right", "rightmost": "right",
    "nearest": "nearest", "closest": "nearest", "front": "nearest", "frontmost": "nearest",
    "nearer": "nearest", "closer": "nearest",
    "farthest": "farthest", "furthest": "farthest", "back": "farthest", "rear": "farthest",
    "rearmost": "farthest", "behind": "farthest", "farther": "farthest", "further": "farthest",
    "biggest": "biggest", "largest": "biggest", "bigger": "biggest", "larger": "biggest",
    "big": "biggest", "large": "biggest", "huge": "biggest",
    "smallest": "smallest", "smaller": "smallest", "small": "smallest", "little": "smallest",
    "tiny": "smallest", "tallest": "tallest", "taller": "tallest", "tall": "tallest",
    "high": "tallest", "highest": "tallest", "shortest": "shortest", "shorter": "shortest",
    "short": "shortest", "low": "shortest", "lowest": "shortest", "flat": "shortest",
}
SIZE_RELATIONS = ("biggest", "smallest", "tallest", "shortest")
# adjectives that describe when one segment fits, and select when several do
SOFT_RELATIONS = frozenset("big large huge small little tiny tall high short low flat".split())


@dataclass
class MatchParams:
    """Decision thresholds (scores in [0, 1]; margins in metres or ratios)."""

    min_score: float = 0.5       # the best segment must score at least this
    max_ratio: float = 0.7       # ... and the second at most this fraction of it
    min_group_score: float = 0.3  # relations compare every segment fitting at least this well
    colour_falloff: float = 8.0  # colour term exp(-(d - d_best) / this), chroma units
    margin_side_m: float = 0.07      # left / right: lead over the second, m
    margin_distance_m: float = 0.08  # nearest / farthest: lead in distance, m
    margin_volume: float = 1.7       # biggest / smallest: volume ratio, x this for each of the
    partial_volume_factor: float = 1.25  # two fitted to a partial view
    margin_height_m: float = 0.05    # tallest / shortest: height lead, m
    between_max_offset_m: float = 0.12  # "between": farthest from the line joining the two, m
    unsure_shape_cap: float = 0.5    # a segment whose shape is not seen fits a shape word at most
                                     # this much for sure (0.15 + 0.85 x 0.5 of its colour term)


@dataclass
class Query:
    """What a phrase asks for (see the module docstring)."""

    text: str
    colours: List[str] = field(default_factory=list)
    shape: str = ""
    relation: str = ""
    soft_relation: bool = False
    between: Tuple[str, str] = ("", "")
    declared_rgb: Optional[Tuple[int, int, int]] = None
    known: str = ""                       # the known object it names, if any
    unseen: List[str] = field(default_factory=list)
    surface: bool = False
    unknown_head: str = ""                # the head noun, when it is no shape pixels know

    def observable(self) -> bool:
        """Whether anything of it can be checked in the pixels."""
        return bool(self.colours or self.shape or self.relation or self.declared_rgb
                    or self.between[0])

    def summary(self) -> str:
        parts = self.colours + ([self.shape] if self.shape else [])
        if self.relation:
            parts.append("relation %s" % self.relation)
        if self.known:
            parts.append("known object %s" % self.known)
        return ", ".join(parts) or "nothing observable"


def parse_query(phrase: str, known: Sequence[Dict[str, Any]] = ()) -> Query:
    """Read ``phrase`` (with the known-objects table: dicts name, description[, shape, color])."""
    text = phrase_utils.normalize(phrase)
    q = Query(text=text)
    words = text.split()
    if "between" in words:
        k = words.index("between")
        rest = " ".join(words[k + 1:])
        if " and " in " %s " % rest:
            a, b = (" %s " % rest).split(" and ", 1)
            q.relation, q.between = "between", (a.strip(), b.strip())
            words = words[:k]
    name = _known_object(text if q.relation != "between" else " ".join(words), known)
    if name is not None:
        q.known = str(name.get("name", ""))
        base = parse_query(str(name.get("description") or ""), ()) \
            if name.get("description") else Query(text="")
        q.colours, q.shape = list(base.colours), base.shape
        if name.get("shape") in ("box", "cylinder", "sphere"):
            q.shape = str(name["shape"])
        if name.get("color") is not None:
            try:
                q.declared_rgb = colors.rgb_of_color(name["color"])
            except (TypeError, ValueError):
                q.declared_rgb = None
        names = phrase_utils.content_words(q.known) | \
            phrase_utils.content_words(str(name.get("description") or ""))
        words = [w for w in words if phrase_utils._stem(w) not in names]
    content = [w for w in words if w not in phrase_utils.STOP_WORDS]
    nouns = [w for w in content if phrase_utils._stem(w) in SHAPE_NOUNS or w in SHAPE_NOUNS
             or w in GENERIC_NOUNS]
    head = nouns[-1] if nouns else ""
    for w in content:
        stem = phrase_utils._stem(w)
        colour = colors.canonical(w)
        if w == "orange" and w == head:
            q.shape = q.shape or "sphere"
            if "orange" not in q.colours:
                q.colours.append("orange")
        elif colour:
            if colour not in q.colours:
                q.colours.append(colour)
        elif w in SHAPE_NOUNS or stem in SHAPE_NOUNS:
            if w == head or stem == phrase_utils._stem(head):
                q.shape = SHAPE_NOUNS.get(w, SHAPE_NOUNS.get(stem, ""))
        elif w in GENERIC_NOUNS:
            continue
        elif w in RELATION_WORDS and q.relation != "between":
            if not q.relation or (q.soft_relation and w not in SOFT_RELATIONS):
                q.relation = RELATION_WORDS[w]
                q.soft_relation = w in SOFT_RELATIONS
        elif w in SURFACES or stem in SURFACES:
            q.surface = True
        elif w not in FILLER:
            q.unseen.append(w)
    tail = [w for w in content if w not in FILLER and w not in RELATION_WORDS
            and not colors.canonical(w)]
    if tail and tail[-1] in q.unseen and not q.known:
        q.unknown_head = tail[-1]
    return q


def _known_object(text: str, known: Sequence[Dict[str, Any]]) -> Optional[Dict[str, Any]]:
    """The known object the phrase names (best ``phrases.match_score`` >= 0.5, unique)."""
    best, best_score, tie = None, 0.0, False
    for obj in known:
        name = str(obj.get("name") or "")
        if not name:
            continue
        score = phrase_utils.match_score(text, name, str(obj.get("description") or ""))
        if score > best_score + 1e-9:
            best, best_score, tie = obj, score, False
        elif score > 0 and abs(score - best_score) <= 1e-9:
            tie = True
    if best is None or best_score < 0.5 or tie:
        return None
    return best


def colour_term(query: Query, desc: Description, params: MatchParams) -> float:
    """How well the segment's colour fits the query's colour words / declared colour."""
    term = 1.0
    if query.colours:
        d_best = min(desc.colour_distances.values())
        term = max(math.exp(-max(0.0, desc.colour_distances[c] - d_best) / params.colour_falloff)
                   for c in query.colours)
    if query.declared_rgb is not None and not query.colours:
        # a declared RGB colour counts as the name of its nearest prototype
        d = colors.name_distances(colors.feature_of_rgb(query.declared_rgb))
        named = min(d, key=d.get)
        d_best = min(desc.colour_distances.values())
        term *= math.exp(-max(0.0, desc.colour_distances[named] - d_best)
                         / params.colour_falloff)
    return term


def score(query: Query, desc: Description, params: MatchParams, strict: bool = False) -> float:
    """The segment's fit to the query's colour and shape, in [0, 1] (the lower bound of
    ``score_bounds``)."""
    return score_bounds(query, desc, params, strict)[0]


def score_bounds(query: Query, desc: Description, params: MatchParams,
                 strict: bool = False) -> Tuple[float, float]:
    """The least and the most the segment may fit the query: colour term x shape term
    (0.15 + 0.85 x the shape score). They differ when the query names a shape and the pixels
    do not show the segment's shape (``Description.shape_sure`` False) but do not rule the
    asked one out either (``Description.possible_shapes``): then the least counts its shape
    score up to ``unsure_shape_cap`` only (none when ``strict``: a relation's group is defined
    by its shape), and the most counts it as that shape."""
    c = colour_term(query, desc, params)
    if not query.shape:
        lo, hi = c, c
    elif desc.shape_sure or query.shape not in desc.possible_shapes:
        # shape seen, or the one asked for ruled out (flat sides cannot be round)
        lo = hi = c * (0.15 + 0.85 * desc.shape_scores.get(query.shape, 0.0))
    else:
        cap = 0.0 if strict else params.unsure_shape_cap
        lo, hi = c * (0.15 + 0.85 * min(desc.shape_scores.get(query.shape, 0.0), cap)), c
    if desc.base_hidden:       # only its top is seen: it may be what is meant, never for sure
        lo = 0.0
    return lo, hi


def _value(desc: Description, relation: str) -> float:
    return {"left": desc.centre[0], "right": -desc.centre[0], "nearest": -desc.distance_m,
            "farthest": desc.distance_m, "biggest": desc.volume_m3,
            "smallest": -desc.volume_m3, "tallest": desc.height_m,
            "shortest": -desc.height_m}[relation]


def _leads(first: Description, second: Description, relation: str,
           params: MatchParams) -> Tuple[bool, str]:
    if relation in ("biggest", "smallest"):
        a, b = first.volume_m3, second.volume_m3
        ratio = max(a, b) / max(min(a, b), 1e-9)
        # a volume fitted to a partial view (``Description.size_known``) is less sure
        need = params.margin_volume * params.partial_volume_factor ** sum(
            1 for d in (first, second) if d.truncated
            and d.occluded_fraction >= MAX_OCCLUDED_FRACTION)
        return ratio >= need, "volume ratio %.2f, %.2f needed" % (ratio, need)
    gap = _value(first, relation) - _value(second, relation)
    margin = {"left": params.margin_side_m, "right": params.margin_side_m,
              "nearest": params.margin_distance_m, "farthest": params.margin_distance_m,
              "tallest": params.margin_height_m, "shortest": params.margin_height_m}[relation]
    return gap >= margin, "%.3f m apart" % gap


@dataclass
class Decision:
    """The answer for one phrase: the segment index (or None) and why.

    candidates: when the phrase is not grounded only because several segments may be what it
    means (an ambiguity: they fit alike, their places or sizes are too close to tell, or a
    comparison has one member), every one of them, best first; empty otherwise (nothing fits,
    or the phrase says nothing pixels can check). An ENABLE may ground them all (the obstacles
    only grow, ``PixelsBackend.detect``); an identification never does.
    """

    index: Optional[int]
    score: float
    reason: str
    candidates: List[int] = field(default_factory=list)


def decide(phrase: str, descriptions: Sequence[Description], params: MatchParams,
           known: Sequence[Dict[str, Any]] = (), _depth: int = 0) -> Decision:
    """Which segment ``phrase`` means, or None with the reason (see the module docstring)."""
    q = parse_query(phrase, known)
    if q.unknown_head:
        return Decision(None, 0.0, "%r: what a %r looks like is not known (no shape word, no "
                        "known object): not guessed" % (phrase, q.unknown_head))
    if not q.observable():
        if q.surface:
            return Decision(None, 0.0, "%r names the support surface, not an object on it"
                            % phrase)
        why = (" (words pixels cannot check: %s)" % ", ".join(q.unseen)) if q.unseen else ""
        generic = [w for w in q.text.split() if w in GENERIC_NOUNS]
        if generic and len(descriptions) == 1:
            return Decision(descriptions[0].index, 0.5, "the only object in view")
        if generic and descriptions:
            return Decision(None, 0.0, "ambiguous %r: %d objects in view and nothing in the "
                            "phrase tells them apart" % (phrase, len(descriptions)))
        return Decision(None, 0.0, "%r says no colour, shape or place to look for%s"
                        % (phrase, why))
    if not descriptions:
        return Decision(None, 0.0, "no object on the support plane")
    what = q.summary()
    relation = bool(q.relation) and q.relation != "between" and not (
        q.soft_relation and sum(1 for d in descriptions if score_bounds(q, d, params)[1]
                                >= params.min_score) <= 1)
    bounds = {d.index: score_bounds(q, d, params, strict=relation) for d in descriptions}
    scored = sorted(((bounds[d.index][0], d) for d in descriptions), key=lambda t: -t[0])
    if q.relation == "between" and _depth == 0:
        return _between(phrase, q, scored, params, known)
    if relation:
        # the group: every segment that may fit (its shape unknown counts as fitting); the
        # answer must fit for sure
        group = [(s, d) for s, d in scored if bounds[d.index][1] >= params.min_group_score]
        if not any(s >= params.min_score for s, _ in group):
            return Decision(None, scored[0][0], "nothing fits %r (%s): best %s scores %.2f"
                            % (phrase, what, scored[0][1].summary(), scored[0][0]))
        group.sort(key=lambda t: -_value(t[1], q.relation))
        if group[0][0] < params.min_score:
            # every member up to the first sure one may be the extreme one that is meant
            first = next(k for k, (s, _) in enumerate(group) if s >= params.min_score)
            return Decision(None, 0.0, "%r: the %s one may not be a %s at all (%s, fit %.2f%s)"
                            % (phrase, q.relation, what, group[0][1].summary(), group[0][0],
                               "" if group[0][1].shape_sure else "; its shape is not seen"),
                            [d.index for _, d in group[:first + 1]]
                            + [d.index for _, d in group[first + 1:]
                               if not _leads(group[first][1], d, q.relation, params)[0]])
        ranked = [d for _, d in group]
        if len(ranked) == 1:
            return Decision(None, 0.0, "%r compares, but only one segment fits (%s): %s; "
                            "say what it looks like instead" % (phrase, what,
                                                               ranked[0].summary()),
                            [ranked[0].index])
        if q.relation in SIZE_RELATIONS:
            # a segment partly out of view is at least as big (tall) as it looks: it may not
            # lose "biggest" ("tallest") to the winner, and may not win "smallest" ("shortest")
            bigger_wins = q.relation in ("biggest", "tallest")
            known = Description.height_known if q.relation in ("tallest", "shortest") \
                else Description.size_known
            doubtful = [d for d in (ranked[1:] if bigger_wins else ranked[:1])
                        if not known(d)]
            if doubtful:
                return Decision(None, 0.0, "%r: cannot compare sizes, %s is cut off or hidden "
                                "in part" % (phrase, doubtful[0].summary()),
                                _size_candidates(ranked, q.relation, known, params))
        ok, gap = _leads(ranked[0], ranked[1], q.relation, params)
        if not ok:
            return Decision(None, 0.0, "ambiguous %r: %s and %s are too close (%s)"
                            % (phrase, ranked[0].summary(), ranked[1].summary(), gap),
                            [ranked[0].index] + [d.index for d in ranked[1:] if not _leads(
                                ranked[0], d, q.relation, params)[0]])
        return Decision(ranked[0].index, score(q, ranked[0], params),
                        "%s of %d (%s)" % (q.relation, len(ranked), gap))
    best_s, best = scored[0]
    if best_s < params.min_score:
        return Decision(None, best_s, "nothing fits %r (%s) well enough: best %s scores %.2f "
                        "< %.2f" % (phrase, what, best.summary(), best_s, params.min_score))
    rivals = sorted(((bounds[d.index][1], d) for _, d in scored[1:]), key=lambda t: -t[0])
    if rivals and rivals[0][0] > params.max_ratio * best_s:
        unsure = "" if rivals[0][1].shape_sure else ", its shape not seen"
        return Decision(None, best_s, "ambiguous %r (%s): %s (%.2f) and %s (%.2f%s) fit alike"
                        % (phrase, what, best.summary(), best_s, rivals[0][1].summary(),
                           rivals[0][0], unsure),
                        [best.index] + [d.index for h, d in rivals
                                        if h > params.max_ratio * best_s])
    return Decision(best.index, best_s, "best fit (%.2f; next %.2f)"
                    % (best_s, rivals[0][0] if rivals else 0.0))


def _size_candidates(ranked: List[Description], relation: str, known: Any,
                     params: MatchParams) -> List[int]:
    """Every member that may be the biggest / tallest (smallest / shortest) one when some
    sizes are not known (``known``: ``Description.size_known`` or ``height_known``); ranked:
    the group by its seen sizes, the extreme first. A member of unknown size is at least as big
    as it looks: for biggest, the first and every member of unknown size or too close to it
    may win; for smallest, a first of unknown size may be bigger than it looks, so the next
    ones may win too, down to the first member of known size."""
    out: List[int] = []
    bigger_wins = relation in ("biggest", "tallest")
    for k, first in enumerate(ranked):
        for d in ranked[k:]:
            if d.index not in out and (d is first or not _leads(first, d, relation, params)[0]
                                       or (bigger_wins and not known(d))):
                out.append(d.index)
        if bigger_wins or known(first):
            break
    return out


def _between(phrase: str, q: Query, scored: List[Tuple[float, Description]],
             params: MatchParams, known: Sequence[Dict[str, Any]]) -> Decision:
    ends = []
    for ref in q.between:
        d = decide(ref, [s[1] for s in scored], params, known, _depth=1)
        if d.index is None:
            return Decision(None, 0.0, "%r: cannot tell %r (%s)" % (phrase, ref, d.reason))
        ends.append(next(s[1] for s in scored if s[1].index == d.index))
    a, b = np.asarray(ends[0].centre), np.asarray(ends[1].centre)
    ab = b - a
    length = float(np.linalg.norm(ab))
    if ends[0].index == ends[1].index or length < 1e-3:
        return Decision(None, 0.0, "%r: both ends are the same object" % phrase)
    cands = []
    for s, d in scored:
        if d.index in (ends[0].index, ends[1].index) or s < params.min_score:
            continue
        t = float((np.asarray(d.centre) - a) @ ab) / (length ** 2)
        rel = np.asarray(d.centre) - a
        off = abs(float(ab[0] * rel[1] - ab[1] * rel[0])) / length
        if 0.1 < t < 0.9 and off < params.between_max_offset_m:
            cands.append((off + abs(t - 0.5) * length * 0.5, d))
    if not cands:
        return Decision(None, 0.0, "nothing fits %r between %s and %s"
                        % (phrase, ends[0].summary(), ends[1].summary()))
    cands.sort(key=lambda t: t[0])
    if len(cands) > 1 and cands[1][0] - cands[0][0] < params.margin_side_m:
        return Decision(None, 0.0, "ambiguous %r: %s and %s are both between"
                        % (phrase, cands[0][1].summary(), cands[1][1].summary()),
                        [d.index for c, d in cands if c - cands[0][0] < params.margin_side_m])
    d = cands[0][1]
    return Decision(d.index, score(q, d, params), "between %s and %s"
                    % (ends[0].summary(), ends[1].summary()))
