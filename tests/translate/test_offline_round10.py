"""Round-10 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import C, H, Rows, check_row, parametrized

THEN = "F[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"
SEQ = "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"
KEYS = ("not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & "
        "not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & "
        "not_enter(door5) U[0,inf] enter(key5)")

CONSTRUCTS: Rows = {
    "the place before a passive verb is its subject": [
        (H, "The gym must be entered and the kitchen be visited after it.", THEN),
        (H, "The gym must be entered by time 20 and the kitchen be visited after that.",
         "F[0,20] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
    ],
    "'follows' orders the visit it is said of": [
        (H, "Enter the gym, and a visit to the kitchen follows it.", THEN),
        (H, "The gym first; the kitchen follows at any later moment.", THEN),
        (H, "A visit to the kitchen is to follow a visit to the gym.", THEN),
        (H, "The gym must be entered within 10 s, and a visit to the kitchen is to follow.",
         "F[0,10] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
        (H, "The gym, as follows: the kitchen.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
    ],
    "a verb of order the translator cannot place is never skipped": [
        (H, "The kitchen, the gym succeeding it.", "refuse:could not tell what 'succeeding' puts in order"),
    ],
    "a count that restates the places named beside it": [
        (H, "Visit three rooms in strict sequence: first the gym, next the living room, lastly the master bedroom.", SEQ),
        (H, "Go first to one of two rooms, the kitchen or the dining room, then to the bedroom.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "2 stops: the gym and the kitchen.", "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
        (C, "Each key before its door (5 of em).", KEYS),
        (C, "Keys before their doors, all 5 of them.", KEYS),
        (H, "Call upon three locations, namely the gym, the kitchen and the bedroom.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen) & F[0,inf] enter(bedroom)"),
        (H, "Visit three rooms: the gym and the kitchen.", "refuse:'three rooms' means 3 regions but 8 match"),
        (C, "Each key before its door (4 of em).", "refuse:'4' means 4 regions but 12 match"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
