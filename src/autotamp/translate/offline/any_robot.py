"""Every robot named as a choice: "each visited by a1 or a2", "some agent (a1 or a2) should ..." in a
scene of exactly those robots say "some robot".

:func:`any_robot` rewrites, on the tokens before they are cut into clauses, a list of robot names
joined by "or" that names every robot of the scene: after "by" it becomes "some robot"; as an aside
after "some robot" it goes.  A choice among some of the robots only ("a1 or a2" of three) stays, and
is read (or refused) as before.
"""

from __future__ import annotations

from collections.abc import Sequence

from autotamp.translate.offline.lexicon import Kind
from autotamp.translate.offline.scene import Scene
from autotamp.translate.offline.text import Token

__all__ = ["any_robot"]

_SOME_ROBOT = (Token(Kind.QUANT, "some", "any"), Token(Kind.AGENT, "robot"))


def _choice_end(tokens: Sequence[Token], i: int) -> tuple[int, set[str]]:
    """The index after the 'a1 or a2 (or a3)' that starts at ``i``, and the names it holds."""
    names: set[str] = set()
    j = i
    while j < len(tokens) and tokens[j].kind is Kind.AGENT_NAME:
        names.add(str(tokens[j].value))
        if j + 2 < len(tokens) and tokens[j + 1].kind in {Kind.OR, Kind.SEP} and tokens[j + 1].text in {"or", ","} \
                and tokens[j + 2].kind is Kind.AGENT_NAME:
            j += 2
        else:
            j += 1
    return j, names


def any_robot(tokens: Sequence[Token], scene: Scene) -> list[Token]:
    """``tokens`` with every choice of all the scene's robots said as 'some robot' (see the module doc)."""
    everyone = {robot.name for robot in scene.robots}
    out: list[Token] = []
    i = 0
    while i < len(tokens):
        end, names = _choice_end(tokens, i)
        chosen = len(names) > 1 and names == everyone and any(t.kind is Kind.OR for t in tokens[i:end])
        if chosen and out and out[-1].is_(Kind.PREP) and out[-1].text == "by":
            out.extend(_SOME_ROBOT)  # 'each visited by a1 or a2'
            i = end
        elif chosen and len(out) > 1 and out[-1].is_(Kind.SEP, ",") and out[-2].kind is Kind.AGENT \
                and end < len(tokens) and tokens[end].is_(Kind.SEP, ","):
            i = end + 1  # 'some agent (a1 or a2) should ...': the aside goes
        else:
            out.append(tokens[i])
            i += 1
    return out
