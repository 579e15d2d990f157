"""Round-7 constructs of the offline translator: one table per class of phrasing, each row an
instruction of our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import C, H, O, R, TX, W, Rows, check_row, each, parametrized

CONSTRUCTS: Rows = {
    "numbers joined by or": [
        (R, "Some rover reaches transmitter 1 or 2 within 2 seconds.", f"any(F[0,2] {TX})"),
        (H, "Visit room 1 or 2.", "F[0,inf] (enter(kitchen) | enter(restroom2))"),
        (H, "(kitchen | dining) then the pink bedroom.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
    ],
    "ranges and numbers said another way": [
        (O, "Every ingredient (1 to 4) is visited by some robot.", each("any(F[0,inf] enter(ingredients{i}))", 1, 5)),
        (C, "Reach goal 1 to goal 2.", "F[0,inf] enter(goal1) & F[0,inf] enter(goal2)"),
        (C, "Reach goals from 1 to 2.", "F[0,inf] enter(goal1) & F[0,inf] enter(goal2)"),
        (C, "Door of number 1 you not enter before key of number 1.", "not_enter(door1) U[0,inf] enter(key1)"),
        (C, "Stay out of each door till you have touched the key with that number.",
         each("not_enter(door{i}) U[0,inf] enter(key{i})", 1, 6)),
    ],
    "a count that restates the set": [
        (R, "Some rover must get to one of the two red transmitters within two seconds.", f"any(F[0,2] {TX})"),
        (R, "Each of the three rovers must reach a charger at least every 4 seconds.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (C, "Visit every goal (there are two).", "F[0,inf] enter(goal1) & F[0,inf] enter(goal2)"),
        (W, "Goals 1 to 4: every one must be reached by some robot.", each("any(F[0,inf] enter(g{i}))", 1, 5)),
    ],
    "remarks that a choice is free": [
        (H, "Go to the kitchen or the dining room, doesn't matter which, then the pink bedroom.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (W, "Cover all four goals between you; no matter who goes where.", each("any(F[0,inf] enter(g{i}))", 1, 5)),
        (O, "Some robot visits ingredient 1 (either will do).", "any(F[0,inf] enter(ingredients1))"),
    ],
    "never, not even once": [
        (H, "Visit the kitchen and never, not even briefly, the gym.",
         "F[0,inf] enter(kitchen) & G[0,inf] not_enter(exercise_room)"),
        (H, "Reach the kitchen before 10 seconds pass, never once entering the gym.",
         "F[0,10] enter(kitchen) & G[0,inf] not_enter(exercise_room)"),
    ],
    "a wait for the visit said just before": [
        (C, "get key 2, no door 2 before it. goal 2, stay 3 s.",
         "not_enter(door2) U[0,inf] enter(key2) & F[0,inf] G[0,3] enter(goal2)"),
        (H, "exercise room (avoid living room before), then living room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "Stay in the kitchen for five seconds without stepping out, then visit the gym.",
         "F[0,inf] (G[0,5] enter(kitchen) & F[0,inf] enter(exercise_room))"),
    ],
    "order words with a particle": [
        (H, "Linger in the kitchen for 5 seconds; later on, go to the gym.",
         "F[0,inf] (G[0,5] enter(kitchen) & F[0,inf] enter(exercise_room))"),
        (H, "Go to the kitchen, then on to the gym.", "F[0,inf] (enter(kitchen) & F[0,inf] enter(exercise_room))"),
    ],
    "framing of a tour": [
        (H, "Your tour should take in the kitchen and the gym, in whichever order you find most convenient.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room)"),
        (H, "Your first port of call is the kitchen; the gym follows at any later moment.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(exercise_room))"),
    ],
    "a follow-up of each visit by the same robot": [
        (R, "Observe every spot with any rover you like, but the one that observes it has to reach a transmitter "
            "inside 2 seconds.", each(f"any(F[0,inf] (enter(o{{i}}) & F[0,2] {TX}))", 1, 5)),
        (R, "Each observation spot some rover must visit, and after in 2 seconds same rover go to transmitter.",
         each(f"any(F[0,inf] (enter(o{{i}}) & F[0,2] {TX}))", 1, 5)),
        (R, "Observe every observation spot and, after each one, get to a transmitter inside 2 seconds.",
         each(f"any(F[0,inf] (enter(o{{i}}) & F[0,2] {TX}))", 1, 5)),
    ],
    "stress on a stay or a window": [
        (H, "Spend five uninterrupted seconds in the kitchen.", "F[0,inf] G[0,5] enter(kitchen)"),
        (H, "Settle into the kitchen for a spell of 3 seconds.", "F[0,inf] G[0,3] enter(kitchen)"),
        (C, "Go to goal 2 and stay inside 3 seconds.", "F[0,inf] G[0,3] enter(goal2)"),
        (C, "no door 2 until key 2; goal 2 x3s.", "not_enter(door2) U[0,inf] enter(key2) & F[0,inf] G[0,3] enter(goal2)"),
        (H, "restroom (red) x5s -> master bedroom",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (R, "Every rover must always reach a charger within the next 4 seconds.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
