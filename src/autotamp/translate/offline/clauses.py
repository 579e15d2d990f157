"""Clauses: an instruction cut into simple clauses, each read into what it asks.

A clause has at most one verb ('go to the kitchen', 'stay there for 5 s', 'never enter the
living room'), the regions it names, its times (deadline, duration, period), the robots it is
about, and the connective that links it to its neighbours (then, before, after, until, while,
without).  Clauses without a verb ('then the bedroom') take the verb of the clause before.
:func:`split` (from :mod:`~.splitting`) cuts the instruction into pieces; :func:`read_clause` reads one.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from autotamp.translate.offline.lexicon import PASSAGE_CONCEPTS, Kind, Verb
from autotamp.translate.offline.phrases import NounPhrases, Target, starts_noun_phrase
from autotamp.translate.offline.scene import Scene
from autotamp.translate.offline.splitting import (_ALSO_EXCEPT, _LATER, ClauseError, Piece, _is, _mark,
                                                  _subject_pronoun, split)
from autotamp.translate.offline.text import Token

__all__ = ["Clause", "ClauseError", "Crew", "Deadline", "read_clause", "split"]


@dataclass(frozen=True)
class Crew:
    """Which robot(s) a clause is about.

    ``named``: one robot (``name``); ``some``: some robot (``any``); ``every``: each robot
    (``all``); ``group``: each of the robots of the clauses before ('each then returns');
    ``same``: the robot of the clause before ('that robot', 'whoever').
    """

    kind: str
    name: str | None = None


@dataclass(frozen=True)
class Deadline:
    hi: float
    absolute: bool = False
    lo: float = 0.0


@dataclass
class Clause:
    """What one clause asks (see the module docstring)."""

    tokens: list[Token]
    sentence: int
    link: str | None = None
    tails: set[str] = field(default_factory=set)
    negated: bool = False
    verb: Verb | None = None
    target: Target | None = None
    source: Target | None = None
    """What 'bring X to Y' fetches (X) before it goes to ``target`` (Y)."""
    crew: Crew | None = None
    deadline: Deadline | None = None
    duration: float | None = None
    period: float | None = None
    longest: float | None = None
    """N in 'for more than N seconds' (with 'no'/'never': the longest time allowed)."""
    always: bool = False
    for_good: bool = False
    """'permanently', 'forever': always, and a place reached is kept to the end ('each goal permanently occupied')."""
    may: bool = False
    only: bool = False
    in_order: bool = False
    at_end: bool = False
    strict: bool = False
    """'before B is ever entered', 'before any B', 'before setting foot in B': B is kept out until then,
    not only visited after."""
    binder: bool = False
    optional: bool = False
    """'the bedroom does not need to be visited': it asks for nothing."""
    alternative: Target | None = None
    """For a place named only by a pronoun, the place named before the one it stands for: 'avoid X
    until you have been to Y, then go there' cannot mean Y again."""
    comma_after: bool = False
    runs_on: bool = False
    shown: str = ""
    """The clause as the instruction says it, connectives included."""

    @property
    def words(self) -> str:
        return self.shown or " ".join(t.text for t in self.tokens if t.kind is not Kind.SEP)

    @property
    def is_modifier_only(self) -> bool:
        """'Within ten seconds,' / 'By the end,': times or markers for a neighbouring clause."""
        return self.verb is None and self.target is None and self.crew is None and not self.negated and (
            self.deadline is not None or self.duration is not None or self.period is not None or self.at_end
            or self.always or self.for_good or self.longest is not None)

    @property
    def action(self) -> str | None:
        return self.verb.action if self.verb else None

    @property
    def is_subject_only(self) -> bool:
        return self.crew is not None and self.verb is None and self.target is None and not self.negated


# -- reading one clause -----------------------------------------------------------------------

_SKIP = frozenset({"skip", "skipping", "omit", "omitting", "leave out", "leaving out", "bypass", "bypassing"})
"""Exception words that are verbs: said with no list to leave a place out of, they avoid it."""
_MEANINGFUL = {Kind.NUM, Kind.ORD, Kind.UNIT, Kind.COLOUR, Kind.NOUN, Kind.GENERIC, Kind.NAME, Kind.COMPARE,
               Kind.CLOSEST, Kind.UNKNOWN, Kind.AGENT, Kind.AGENT_NAME, Kind.VERB}


def read_clause(piece: Piece, phrases: NounPhrases, scene: Scene) -> Clause:
    """Everything ``piece`` says; :class:`ClauseError` naming the words it could not use."""
    tokens = piece.tokens
    clause = Clause(tokens, piece.sentence, piece.link, set(piece.tails), comma_after=piece.comma_after,
                    runs_on=piece.runs_on,
                    shown=" ".join(piece.shown).replace(" ,", ","))
    used: set[int] = set()
    clause.optional = any(t.is_(Kind.FILLER, "optional") for t in tokens)
    _read_times(clause, tokens, used)
    _read_crew(clause, tokens, used, scene)
    _read_verb(clause, tokens, used)
    _read_targets(clause, tokens, used, phrases)
    if clause.target is not None and pronoun_only(tokens):
        clause.alternative = phrases.memory.before_last
        if clause.action == "pass" and clause.alternative is not None \
                and scene.all_of(clause.alternative.regions, PASSAGE_CONCEPTS) \
                and not scene.all_of(clause.target.regions, PASSAGE_CONCEPTS):
            clause.target, clause.alternative = clause.alternative, clause.target  # 'enter its key before going through it': the door
    _read_marks(clause, tokens, used)
    if clause.link == "before" and (clause.always or _is(tokens, 0, Kind.QUANT) and tokens[0].text == "any"
                                    or any(t.kind is Kind.VERB and "foot" in t.text.split() for t in tokens)):
        clause.strict, clause.always = True, False
    if clause.action == "visit" and clause.duration is not None and clause.target is None \
            and clause.verb.concept is None and not clause.negated:  # type: ignore[union-attr]
        clause.verb = Verb("stay")  # '(reached and) occupied for 3 seconds'
    skip = next((i for i, t in enumerate(tokens) if i not in used and t.kind is Kind.EXCEPT and t.text in _SKIP), None)
    if skip is not None and clause.verb is None and clause.target is not None:
        clause.verb = Verb("avoid")  # 'skip the dining room completely': no list it leaves a place out of
        used.add(skip)
    left = [t.text for i, t in enumerate(tokens) if i not in used and (t.kind in _MEANINGFUL or (
        t.kind is Kind.EXCEPT and not (t.text in _ALSO_EXCEPT and all(u.kind is Kind.FILLER for u in tokens[:i]))))]
    if left:
        raise ClauseError(f"could not use {' '.join(repr(w) for w in left)} in '{clause.words}'")
    return clause


def _number(token: Token) -> float:
    return float(str(token.value))


def _read_times(clause: Clause, tokens: list[Token], used: set[int]) -> None:
    """Deadlines ('within 10 s', 'by time 20'), durations ('for 5 s'), periods ('every 4 s')."""
    for i, token in enumerate(tokens):
        if token.kind is not Kind.NUM or i in used:
            continue
        has_unit = _is(tokens, i + 1, Kind.UNIT)
        if not has_unit and (_is(tokens, i + 1, Kind.AGENT, Kind.NOUN, Kind.GENERIC) or (
                _is(tokens, i + 1, Kind.VERB) and not _is(tokens, i - 1, Kind.TIME)) or (
                _is(tokens, i + 1, Kind.COLOUR, Kind.COMPARE) and _is(tokens, i + 2, Kind.NOUN, Kind.GENERIC))):
            continue  # 'by at least one robot', 'by two rovers', 'within two blue rooms', 'every one goes': not a time
        if not has_unit and token.text == "one" and _is(tokens, i - 1, Kind.DET):
            continue  # 'in the one painted yellow': a place, not a time
        seconds = _number(token) * (_number(tokens[i + 1]) if has_unit else 1.0)
        before = [j for j in range(max(0, i - 4), i) if j not in used]
        cue = _time_cue(tokens, before)
        if cue is None and not has_unit and not (_is(tokens, i - 1, Kind.TIME) and _is(tokens, i + 1, Kind.MARK)
                                                 and _mark(tokens[i + 1]) in {"within", "max"}):
            continue  # ('at time 20 at the latest' is a deadline)
        span = {i, i + 1} if has_unit else {i}
        after = i + 2 if has_unit else i + 1
        kind, start = cue if cue is not None else ("", i)
        if has_unit and _is(tokens, after, Kind.MARK) and tokens[after].text in _LATER:
            if _is(tokens, after + 1, Kind.MARK) and _mark(tokens[after + 1]) in {"max", "within"}:
                kind = "within"  # '2 s later at most'
                span.add(after + 1)
            elif kind not in {"within", "by"}:
                raise ClauseError(f"'{token.text} {tokens[i + 1].text} {tokens[after].text}': say 'within "
                                  f"{token.text} {tokens[i + 1].text}' (a delay of exactly that long cannot be said)")
        if kind == "" and _is(tokens, after, Kind.MARK) and _mark(tokens[after]) in {"max", "within", "start_ref"}:
            kind = "by" if _mark(tokens[after]) == "start_ref" or _is(tokens, i - 1, Kind.TIME) else "within"
            span.add(after)  # '10 s max', '10 s at most', 'time 20 at the latest' 
            span.add(after)
        elif kind == "" and _is(tokens, after, Kind.PREP) and tokens[after].text == "in" and not _is(
                tokens, after + 1, Kind.DET, Kind.NOUN, Kind.NAME, Kind.GENERIC, Kind.COLOUR, Kind.PRONOUN):
            kind = "by"
            span.add(after)
        elif kind == "" and any(tokens[j].is_(Kind.VERB) and tokens[j].value.action == "stay" for j in before):
            kind = "for"  # 'after spending five seconds in ...', 'wait 3 s'
        elif kind == "" and has_unit and _is(tokens, after, Kind.PREP) and tokens[after].text == "to" \
                and _is(tokens, after + 1, Kind.VERB) and tokens[after + 1].value.action == "visit":
            kind = "within"  # '5 s to grab every ingredient': the time it may take
        elif kind == "" and any(tokens[j].text in {"have", "has", "got"} for j in before):
            kind = "within"
        if kind == "":
            kind = "for"
        _set_time(clause, kind, seconds, token)
        used.update(span | set(range(start, i)))


def _time_cue(tokens: list[Token], before: list[int]) -> tuple[str, int] | None:
    """The word that says what a number of seconds is: within, by, for, every, before, after."""
    for j in reversed(before):
        token = tokens[j]
        mark = _mark(token)
        if mark in {"within", "every", "before", "after", "longer"}:
            return ("by" if mark == "before" else "after" if mark == "after" else mark), j
        if token.kind is Kind.PREP and token.text in {"by", "for", "in"}:
            return {"by": "by", "for": "for", "in": "within"}[token.text], j
        if token.kind not in {Kind.TIME, Kind.DET, Kind.FILLER} and mark not in {"at_least", "only", "max", "first"}:
            return None
    return None


def _set_time(clause: Clause, kind: str, seconds: float, token: Token) -> None:
    if kind == "for":
        clause.duration = seconds
    elif kind == "every":
        clause.period = seconds
    elif kind == "longer":
        clause.longest = seconds
    elif kind == "after":
        clause.deadline = Deadline(float("inf"), True, seconds)
    else:
        clause.deadline = Deadline(seconds, kind == "by")


def _read_crew(clause: Clause, tokens: list[Token], used: set[int], scene: Scene) -> None:
    """The robot(s) the clause is about: 'robot 2', 'the second robot', 'some robot', 'each rover'."""
    for i, token in enumerate(tokens):
        if i in used:
            continue
        crew: Crew | None = None
        span = {i}
        if token.kind is Kind.AGENT_NAME:
            crew = Crew("named", str(token.value))
        elif token.kind is Kind.AGENT and _is(tokens, i + 1, Kind.AGENT_NAME):
            crew, span = Crew("named", str(tokens[i + 1].value)), {i, i + 1}  # 'robot a1', 'agent a2': in apposition
        elif token.kind is Kind.AGENT:
            crew, span = _robot_phrase(tokens, i, scene)
        elif token.kind is Kind.REL and token.text.startswith(("whoever", "whichever")):
            crew = Crew("same")
        elif token.kind is Kind.QUANT and token.value == "all" and (
                _is(tokens, i + 1, Kind.VERB, Kind.MARK, Kind.FILLER) or (
                _is(tokens, i + 1, Kind.PRONOUN) and tokens[i + 1].text == "them")) and token.text != "every" \
                and not _floats_after_places(tokens, i):
            crew, span = Crew("group"), {i, i + 1} if _is(tokens, i + 1, Kind.PRONOUN) else {i}
        elif token.is_(Kind.PRONOUN, "they") and _subject_pronoun(tokens, i):
            crew = Crew("group")  # 'then they both go back'
        elif token.kind is Kind.PRONOUN and token.text == "them" and scene.multi_agent and clause.crew is None \
                and any(isinstance(t.value, Verb) and t.value.action in {"carry", "return"} for t in tokens):
            crew = Crew("group")
        if crew is not None:
            used.update(span)
            if scene.multi_agent:
                clause.crew = clause.crew or crew
            elif crew.kind == "named" and crew.name not in scene.scenario.agent_names:
                raise ClauseError(f"'{token.text}': this scenario has one robot, {scene.robots[0].name}")


def _floats_after_places(tokens: list[Token], i: int) -> bool:
    """'o2 and o3 should each be observed by some rover': a quantifier after the places it counts, with
    a robot named later in the clause, is about the places (each of them), not the robots."""
    return any(t.kind in {Kind.NOUN, Kind.NAME} for t in tokens[:i]) \
        and not any(t.kind in {Kind.AGENT, Kind.AGENT_NAME} for t in tokens[:i]) \
        and any(t.kind in {Kind.AGENT, Kind.AGENT_NAME} for t in tokens[i + 1:])


def _robot_phrase(tokens: list[Token], i: int, scene: Scene) -> tuple[Crew, set[int]]:
    span = {i}
    number: int | None = None
    quant: str | None = None
    j = i - 1
    team_size = float(len(scene.robots))
    while j >= 0 and (tokens[j].kind in {Kind.DET, Kind.QUANT, Kind.ORD, Kind.MARK, Kind.PREP}
                      or tokens[j].is_(Kind.NEG) and tokens[j].text == "no" or tokens[j].is_(Kind.NUM, 1.0)
                      or tokens[j].is_(Kind.NUM, team_size) and j == i - 1):  # 'all three rovers': the team
        token = tokens[j]
        if token.kind is Kind.NEG:
            quant = "all"  # 'no rover may ...': every rover must not
            j -= 1
            continue
        if token.kind is Kind.ORD:
            number = int(str(token.value))
        elif _mark(token) == "first":
            number = 1
        elif _mark(token) == "finally" and token.text == "last":
            number = scene.robots[-1].number
        elif token.kind is Kind.QUANT or _mark(token) == "every":
            quant = quant or ("all" if _mark(token) == "every" else str(token.value))  # the nearest decides
        elif token.kind is Kind.DET and token.text in {"a", "an"}:
            quant = quant or "any"
        elif token.kind is Kind.NUM and token.value == 1.0:
            quant = quant or "any"  # '(at least) one robot'
        elif _mark(token) == "at_least":
            pass
        elif token.kind is Kind.PREP and token.text not in {"by", "with", "of"}:
            break
        span.add(j)
        j -= 1
    if _is(tokens, i + 1, Kind.NUM):
        number = int(_number(tokens[i + 1]))
        span.add(i + 1)
    elif _is(tokens, i + 1, Kind.PAIR) and tokens[i + 1].text in _INDEX_WORDS:
        span.add(i + 1)
        return Crew("every"), span  # 'robot i goes to goal i': each robot, to the goal of its number
    if number is not None:
        robot = scene.robot(number)
        if robot is None:
            names = ", ".join(r.name for r in scene.robots)
            have = f"one robot, {names}" if len(scene.robots) == 1 else f"robots {names}"
            raise ClauseError(f"'{tokens[i].text} {number}': this scenario has {have}")
        return Crew("named", robot.name), span
    if quant == "all":
        return Crew("every"), span
    if quant == "any":
        return Crew("some"), span
    if tokens[i].plural:
        return Crew("team"), span  # 'the robots must recharge': as the task says (visits by some, the rest by each)
    return Crew("same"), span


_INDEX_WORDS = frozenset({"i", "j", "k", "n"})
_ALWAYS_MARKS = {"always"}


def _read_verb(clause: Clause, tokens: list[Token], used: set[int]) -> None:
    verbs = [(i, t) for i, t in enumerate(tokens) if t.kind is Kind.VERB and i not in used]
    if len(verbs) > 1 and isinstance(verbs[0][1].value, Verb) and verbs[0][1].value.action == "end" \
            and verbs[1][0] == verbs[0][0] + 1 and verbs[1][1].text.endswith("ing"):
        used.add(verbs[0][0])  # 'end up visiting the living room': eventually visit it
        verbs = verbs[1:]
    copulas = [k for k in range(len(verbs)) if _copula(verbs, k)]
    used.update(verbs[k][0] for k in copulas)
    verbs = [v for k, v in enumerate(verbs) if k not in copulas]
    if verbs:
        clause.verb = _main_verb([t.value for _, t in verbs])
        used.update(i for i, _ in verbs)
    if clause.verb is not None and clause.verb.action == "stay" and _kept_out(tokens):
        clause.verb = Verb("avoid")  # 'stay the heck out of the living room', 'keep well away from it'


_KEPT_OUT = frozenset({("out", "of"), ("away", "from"), ("clear", "of")})
"""Particles that keep a robot out of the place after them: with a verb of staying, an avoidance."""


def _kept_out(tokens: list[Token]) -> bool:
    return any(tokens[i].kind is Kind.PREP and (tokens[i].text, tokens[i + 1].text) in _KEPT_OUT
               for i in range(len(tokens) - 1))


_EMPHATIC_NEGATIONS = frozenset({"never", "at no time", "at no point", "at no moment", "at no stage", "in no case"})
"""Negations that stress another rather than cancel it ('you must not go there at no time', 'do not go never')."""


def _read_marks(clause: Clause, tokens: list[Token], used: set[int]) -> None:
    """Negation and the markers that modify the clause (after the phrases took their own words)."""
    for i, token in enumerate(tokens):
        if i in used:
            continue
        mark = _mark(token)
        if token.kind is Kind.NEG:
            said = {token.text, *(t.text for t in tokens[:i] if t.kind is Kind.NEG)}
            if clause.negated and not _EMPHATIC_NEGATIONS & said:
                raise ClauseError(f"'{clause.words}' says 'not' twice; say what must or must not happen")
            clause.negated = True
            used.add(i)
        elif mark in _ALWAYS_MARKS:
            clause.always = True
        elif mark == "for_good":
            clause.always = clause.for_good = True  # 'avoid it forever'; 'permanently occupied': stays to the end
        elif mark == "may":
            clause.may = True
            clause.only |= "only" in token.text.split()  # 'is only allowed': a permission
        elif mark == "only":
            clause.only = True
        elif mark == "in_order":
            clause.in_order = True
        elif mark == "at_end":
            clause.at_end = True
        elif token.kind is Kind.PREP and token.text == "for" and clause.verb is None and (
                _is(tokens, i + 1, Kind.QUANT, Kind.DET) or (i + 1 < len(tokens) and _mark(tokens[i + 1]) == "every")
                or (i == 0 and _is(tokens, i + 1, Kind.NOUN) and tokens[i + 1].plural and _is(tokens, i + 2, Kind.NUM))):
            clause.binder = True  # 'for each door', and opening a clause 'for doors 1 to 5'


def _copula(verbs: list[tuple[int, Token]], k: int) -> bool:
    """Whether verb ``k`` is a stay verb that only links the avoidance right after it: 'the living
    room must remain off-limits', 'stays unvisited', 'is to remain strictly avoided'."""
    here, after = verbs[k][1].value, verbs[k + 1][1].value if k + 1 < len(verbs) else None
    return isinstance(here, Verb) and here.action == "stay" and isinstance(after, Verb) and after.action == "avoid"


def _main_verb(verbs: list[object]) -> Verb:
    """The verb that decides a clause with several ('end up occupied', 'bring it back')."""
    order = ("end", "return", "stay", "avoid", "lock", "pass", "carry", "visit")
    chosen = [v for v in verbs if isinstance(v, Verb)]
    best = min(chosen, key=lambda v: order.index(v.action))
    implied = next((v for v in chosen if v.concept), None)
    if implied is not None and best.action in {"visit", "return"}:
        return implied if best.action == "visit" else Verb("return", implied.concept, implied.recurrent, True)
    return best


def _read_targets(clause: Clause, tokens: list[Token], used: set[int], phrases: NounPhrases) -> None:
    """The regions named; for 'bring it to X' the place after 'to'."""
    found: list[tuple[int, Target]] = []
    i = 0
    while i < len(tokens):
        if i in used or not starts_noun_phrase(tokens, i) or tokens[i].kind is Kind.PREP or _subject_pronoun(tokens, i):
            i += 1
            continue
        read = phrases.read_list(tokens, i, every=_is(tokens, i - 1, Kind.NEG) and tokens[i - 1].text == "no",
                                 implied=clause.verb.concept if clause.verb else None)
        if read is None:
            i += 1
            continue
        target, end = read
        used.update(range(i, end))
        found.append((i, target))
        i = end
    if clause.action in {"carry", "return"} and len(found) > 1:
        destinations = [(i, t) for i, t in found if _after_to(tokens, i)] or found[-1:]
        objects = [t for i, t in found if (i, t) not in destinations and tokens[i].kind is not Kind.PRONOUN]
        if clause.action == "carry" and objects:
            clause.source = objects[0]  # 'bring ingredient 1 to the cooking room': fetch it first
        found = destinations
    if clause.action == "carry" and len(found) == 1 and clause.verb is not None and tokens[found[0][0]].kind is not Kind.PRONOUN \
            and not _after_to(tokens, found[0][0]):
        clause.verb = Verb("visit", clause.verb.concept)  # 'take the three keys': a pick-up, not a delivery that goes on
    targets: list[Target] = []
    for _, target in found:
        if all(set(target.regions) != set(kept.regions) for kept in targets):
            targets.append(target)  # 'every goal ... each goal': one place said twice
    if len(targets) == 1:
        clause.target = targets[0]
    elif targets:
        parts = tuple(t.single or t for t in targets)
        clause.target = Target("all", parts, words=" and ".join(t.words for t in targets), listed=True)


def _after_to(tokens: list[Token], i: int) -> bool:
    """Whether the noun phrase at ``i`` follows 'to' or 'into' ('bring it to that same room'): a destination."""
    j = i - 1
    while j >= 0 and tokens[j].kind in {Kind.DET, Kind.FILLER}:
        j -= 1
    return _is(tokens, j, Kind.PREP) and tokens[j].text in {"to", "into"}


def pronoun_only(tokens: list[Token]) -> bool:
    """Whether a clause names its place only by a pronoun ('stay there')."""
    return any(t.kind is Kind.PRONOUN for t in tokens) and not any(
        t.kind in {Kind.NOUN, Kind.NAME, Kind.GENERIC, Kind.COLOUR} for t in tokens)

