"""Round-14 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import C, H, O, R, W, Rows, check_row, parametrized

SEQ = "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"
EVERY_INGREDIENT_BY_5_THEN_COOK = " & ".join(
    f"any(F[0,5] (enter(ingredients{i}) & F[0,inf] enter(cooking_room)))" for i in range(1, 5))

CONSTRUCTS: Rows = {
    "orders and choices: 'a > b > c', 'through A or through B', 'each visit follows the one before it'": [
        (H, "rm6 > rm5 > rm3", SEQ),
        (H, "Go through the gym or through the kitchen, and then the bedroom.",
         "F[0,inf] ((enter(exercise_room) | enter(kitchen)) & F[0,inf] enter(bedroom))"),
        (H, "Call on the gym, the living room and the master bedroom, ensuring that each visit follows the one before it.",
         SEQ),
        (H, "seq: exercise rm -> living rm -> master bdrm", SEQ),
    ],
    "a deadline stays with its visit: 'get every ingredient picked up within 5 s, and then ...'": [
        (O, "get every ingredient picked up within 5 secs, and then that robot heads to the cooking room",
         EVERY_INGREDIENT_BY_5_THEN_COOK),
    ],
    "restatements: ', each one', ', meaning ...'; frames 'distribute ... provided that', 'pair the robots and goals by number'": [
        (R, "o2 and o3 must be observed by some robot, each one.", "any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3))"),
        (R, "keep every rover within 4 s of a charger, meaning each must reach c1 or c2 within any 4 s stretch, and observe o2",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] enter(o2))"),
        (R, "Share the observations among the rovers as you like, provided that o1 is covered.", "any(F[0,inf] enter(o1))"),
        (W, "Pair the robots and goals by number, with the first robot reaching the first goal, the second the second.",
         " & ".join(f"F[0,inf] enter(g{i}, a{i})" for i in range(1, 5))),
    ],
    "keys and doors by number: 'the key with the same number', 'door of same #', 'rule is,', 'treat each door as locked'": [
        (C, "Treat each door as locked until you have stepped into the key with the same number; reach goal 2.",
         " & ".join(f"not_enter(door{i}) U[0,inf] enter(key{i})" for i in range(1, 6)) + " & F[0,inf] enter(goal2)"),
        (C, "goal 1. keys 1-5, each before door of same #.",
         "F[0,inf] enter(goal1) & " + " & ".join(f"not_enter(door{i}) U[0,inf] enter(key{i})" for i in range(1, 6))),
    ],
    "'more small', 'X... I mean Y', 'follow each observation within 2 s with a visit to', 'remains in place'": [
        (H, "First the more small blue room, then the more big blue room, and lastly the green room.", SEQ),
        (O, "Some robot picks up ingredient 2, then that robot goes to the kitchen... I mean the cooking room.",
         "any(F[0,inf] (enter(ingredients2) & F[0,inf] enter(cooking_room)))"),
        (R, "Observe o1 and o2, and follow each observation within 3 seconds with a visit by the same rover to t1.",
         "any(F[0,inf] (enter(o1) & F[0,3] enter(t1))) & any(F[0,inf] (enter(o2) & F[0,3] enter(t1)))"),
        (W, "By the end, g1 must hold a robot that has settled there and remains in place.", "any(F[0,inf] G[0,inf] enter(g1))"),
    ],
    "a colour in brackets after a two-word place ('master bdrm (green)', 'living room (blue)'); 'second, and only "
    "afterwards,' keeps the order": [
        (H, "gym -> park 2 s there -> then master bdrm (green).",
         "F[0,inf] (G[0,2] enter(exercise_room) & F[0,inf] enter(master_bedroom))"),
        (H, "go to the living room (blue)", "F[0,inf] enter(living_room)"),
        (H, "First, the gym; second, and only afterwards, the bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(bedroom))"),
    ],
    "a choice said as 'choose freely between A and B' (it had been read as A then B), 'same deal but with'": [
        (H, "Choose freely between the kitchen and the dining room, enter the one you pick, and then go to the bedroom.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "Pick between room 1 and room 8, then room 4.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (O, "a1, ingredient 1 then the cooking room. a2, same deal but with ingredient 4 - pick it up then the cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & "
         "F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
    ],
    "a room said by what is not done there is not that room ('the room where you must not eat')": [
        (H, "avoid the room where you must not eat, and visit the place where food is cooked",
         "refuse:could not understand 'eat' after 'must not'"),
    ],
    "'likewise for the other doors' (places the clause does not name) is refused, not skipped": [
        (C, "Reach goal 1. Door 3 stays shut till you've grabbed key 3, likewise for the other doors.",
         "refuse:could not understand 'likewise_for'"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
