"""Round-23 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import H, O, R, W, Rows, check_row, parametrized

C1, C2, C3 = "chip-env1", "chip-env2", "chip-env3"

CONSTRUCTS: Rows = {
    "an index letter said once pairs nothing: 'the bedroom (the pink one not master) k?' is 'ok?' (both bedrooms had "
    "been visited: a wrong answer), 'living room n exercise room' is 'and'; said twice it pairs numbers as before": [
        (H, "hey go hit the kitchen first then the bedroom (the pink one not master) k? and dont go in the living room"
            " at all",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)"),
        (H, "go to the bedroom k",
         "F[0,inf] enter(bedroom)"),
        (H, "go thru the kitchen, dining room, living room n exercise room, whatever order",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(dining_room) & F[0,inf] enter(living_room) & F[0,inf] "
         "enter(exercise_room)"),
        (C1, "key n before door n, reach goal 1 n goal 2",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5) & F[0,inf] "
         "enter(goal1) & F[0,inf] enter(goal2)"),
    ],
    "'the latter' after 'the former' is the other of the pair (the two had been swapped: a wrong answer)": [
        (H, "exercise room first, living room second; until the former has been visited, the latter may not be entered"
            " at all.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "visit the kitchen and then the gym; avoid the latter until the former is reached",
         "not_enter(exercise_room) U[0,inf] (enter(kitchen) & F[0,inf] enter(exercise_room))"),
        (H, "go to the kitchen, then the gym; the latter for 3 s",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(exercise_room)) & F[0,inf] G[0,3] enter(exercise_room)"),
    ],
    "'Y after that' before fillers still follows X: 'dining room after that no rush' (the order had been lost: a wrong"
    " answer); 'after of this', 'before of 20 seconds' (non-native: the order had been reversed)": [
        (H, "kitchen within 10s pls, dining room after that no rush",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "kitchen, dining room after that please",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "you have to arrive to the kitchen in maximum 10 seconds, and after of this you visit the dining room.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "before of 20 seconds you must be in the yellow restroom, after you go to the kitchen, and never enter in "
            "the dining room.",
         "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen)) & G[0,inf] not_enter(dining_room)"),
    ],
    "'no X before that!! after that Y': a doubled '!' ends the sentence, not a negation (the last visit had been "
    "avoided for good: a wrong answer)": [
        (H, "exercise room first, no living room before that!! after that go to living room",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
    ],
    "a three-letter English word the lexicon does not know abbreviates a place word: 'kit' (the kitchen had been "
    "skipped: a wrong answer)": [
        (H, "kit OR dining first; then bedrm (room4)",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "pink rm hold 3s; avoid kit always",
         "F[0,inf] G[0,3] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
    ],
    "a spaced bar between parts of two words or more separates tasks; between single words or in brackets it is a "
    "choice": [
        (H, "pink rm hold 3s | avoid kit always",
         "F[0,inf] G[0,3] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
        (H, "1) kitchen 2) pink bdrm | never: lounge",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)"),
        (H, "(kitchen | dining room) first, then bedroom",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (C1, "stay 3 s in g2 | grab k2; d2 closed till then",
         "F[0,inf] G[0,3] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
        (O, "r1 ingredients1 then cooking_room | r2 ingredients4 then cooking_room",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (O, "each ingr (1-4): some bot picks it up -> same bot to cooking rm",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
