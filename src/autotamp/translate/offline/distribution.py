"""A shared follow-up: "robot 1 gets ingredient 1 and robot 2 ingredient 4, and afterwards each goes to
the cooking room" says the last part once for every robot before it.

:func:`distribute` finds, on the tokens before the clauses are cut, a *follow-up*: a clause whose
subject is every robot ("each", "each one", "both", "they each", "each robot") and that comes after
(then, afterwards, after that, after picking up) a list of clauses each about one numbered robot; it
writes the follow-up once after each robot's clause ("robot 1 gets ingredient 1 then goes to the
cooking room, robot 2 ..."), so that each robot goes on from its own visit; a follow-up that opens its
sentence goes on from the sentence before.  A list that is not about
two or more robots, one robot a clause, is left as it stands.
"""

from __future__ import annotations

from collections.abc import Sequence

from autotamp.translate.offline.lexicon import Kind
from autotamp.translate.offline.scene import Scene
from autotamp.translate.offline.text import THEN, Token

__all__ = ["distribute"]

_PIECE_ENDS = frozenset({Kind.SEP, Kind.AND})
_SENTENCE_ENDS = frozenset({".", "!", "?"})
_LEAD = frozenset({Kind.AND, Kind.FILLER})
"""May open a follow-up before its subject: 'and', 'you'."""
_PLACES = frozenset({Kind.NOUN, Kind.NAME, Kind.GENERIC, Kind.COLOUR})


def _is_every_robot(token: Token) -> bool:
    return token.is_(Kind.QUANT, "all") or token.is_(Kind.PRONOUN, "they")


def _follow_up(tokens: Sequence[Token], start: int) -> int | None:
    """Where the verb of a follow-up that starts at ``start`` is, or None if none starts there.

    Shape: [and] [then | after + a verb of the event | once + the robots' event and a comma] [you]
    every-robot [one | robot | of them] [must ...] [then] VERB ..., with a 'then' or an 'after' before
    the verb; the event may hold the every-robot word ('after you each grab yours, go ...'); a terse
    follow-up may leave its verb out ('each then (to) the cooking room').
    """
    i, after = start, False
    while i < len(tokens) and tokens[i].kind in _LEAD:
        i += 1
    every = False
    if i < len(tokens) and tokens[i].is_(Kind.MARK, "then"):
        i, after = i + 1, True
    elif i + 1 < len(tokens) and tokens[i].is_(Kind.MARK, "after") and tokens[i + 1].kind is Kind.VERB:
        i, after = i + 2, True
    elif i < len(tokens) and tokens[i].is_(Kind.MARK, "after") and (event := _event_clause(tokens, i + 1)) is not None:
        (i, every), after = event, True  # 'once they've got them, both go ...', 'after you each grab yours, go ...'
    while i < len(tokens) and tokens[i].kind is Kind.FILLER:
        i += 1
    if i < len(tokens) and _is_every_robot(tokens[i]):
        i += 1
    elif not every:
        return None
    while i < len(tokens) and (tokens[i].kind in (Kind.AGENT, Kind.FILLER, Kind.PRONOUN)
                               or tokens[i].is_(Kind.NUM, 1.0) or tokens[i].is_(Kind.MARK, "then")):
        after = after or tokens[i].is_(Kind.MARK, "then")
        i += 1
    if not after or i >= len(tokens):
        return None
    if tokens[i].kind is Kind.VERB:
        return i
    gapped = tokens[i].kind in _PLACES or (tokens[i].kind is Kind.PREP and tokens[i].text in {"to", "into"})
    return i if gapped else None  # 'each then (to) the cooking room': the verb is the one before


def _event_clause(tokens: Sequence[Token], i: int) -> tuple[int, bool] | None:
    """After 'once' / 'after': '[they | you] [each] [have] VERB [them | yours] ,', the robots' own
    event said again with no place; the index after its comma, and whether it said 'each' or 'they'."""
    every, j = False, i
    while j < len(tokens) and (tokens[j].kind is Kind.FILLER or _is_every_robot(tokens[j])):
        every = every or _is_every_robot(tokens[j])
        j += 1
    if j >= len(tokens) or tokens[j].kind is not Kind.VERB:
        return None
    j += 1
    while j < len(tokens) and (tokens[j].kind is Kind.FILLER or tokens[j].is_(Kind.PRONOUN)):
        j += 1
    return (j + 1, every) if j < len(tokens) and tokens[j].is_(Kind.SEP, ",") else None


def _robot_of(piece: Sequence[Token], scene: Scene) -> set[str]:
    names = set()
    for i, token in enumerate(piece):
        if token.kind is Kind.AGENT_NAME:
            names.add(str(token.value))
        elif token.kind is Kind.AGENT and i + 1 < len(piece) and piece[i + 1].kind is Kind.NUM:
            robot = scene.robot(int(float(piece[i + 1].value)))  # type: ignore[arg-type]
            names.add(robot.name if robot else "?")
    return names


def _sentence_start(tokens: Sequence[Token], i: int) -> int:
    """The index where the sentence holding token ``i`` starts."""
    return max((k + 1 for k in range(i) if tokens[k].kind is Kind.SEP and tokens[k].text in _SENTENCE_ENDS), default=0)


def _pieces(tokens: Sequence[Token], start: int, stop: int) -> list[tuple[int, int]]:
    """The ``(start, stop)`` of the pieces between separators in ``tokens[start:stop]``."""
    pieces, begin = [], start
    for i in range(start, stop + 1):
        if i == stop or tokens[i].kind in _PIECE_ENDS:
            if i > begin:
                pieces.append((begin, i))
            begin = i + 1
    return pieces


def distribute(tokens: Sequence[Token], scene: Scene) -> list[Token]:
    """``tokens`` with a follow-up for every robot written after each robot's clause (see the module doc)."""
    out = list(tokens)
    if not scene.multi_agent:
        return out
    for start in range(1, len(out)):
        if out[start - 1].kind not in _PIECE_ENDS or (verb := _follow_up(out, start)) is None:
            continue
        first = _sentence_start(out, start)
        if first == start:
            first = _sentence_start(out, start - 1)  # 'Robot 1 gets X, robot 2 Y. After they've got them, both ...
        stop = next((i for i in range(verb, len(out)) if out[i].kind is Kind.SEP), len(out))
        owners: list[tuple[str, int]] = []  # (robot, end of its last piece)
        for begin, end in _pieces(out, first, start):
            if all(t.kind is Kind.FILLER for t in out[begin:end]):
                continue  # 'okay, robot 1 ...'
            robots = _robot_of(out[begin:end], scene)
            if len(robots) > 1 or (not robots and not owners) or not any(t.kind in _PLACES for t in out[begin:end]):
                break  # two robots or none to own it, or a robot with no place of its own ('robot 1 and robot 2 ...')
            if robots:
                owners.append((robots.pop(), end))
            else:
                owners[-1] = (owners[-1][0], end)
        else:
            if len({robot for robot, _ in owners}) == len(owners) >= 2 and "?" not in dict(owners):
                said = out[verb:stop]
                cut = start
                while cut > first and out[cut - 1].kind in _PIECE_ENDS and out[cut - 1].text not in _SENTENCE_ENDS:
                    cut -= 1
                written: list[Token] = []
                at = first
                for _, end in owners:
                    written += out[at:end] + [THEN, *said]
                    at = end
                return out[:first] + written + out[at:cut] + out[stop:]
    return out
