"""Round-12 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import C, H, O, W, Rows, check_row, parametrized

SEQ = "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"
TWO_DELIVERIES = ("F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & "
                  "F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))")

CONSTRUCTS: Rows = {
    "a word that is not English, naming which place, is never skipped": [
        (H, "Visit the living room and the zorblax room.", "refuse:could not understand 'zorblax'"),
        (H, "Visit the living room and the sunny yellow room.",
         "F[0,inf] enter(living_room) & F[0,inf] enter(restroom)"),
        (O, "Robot 1: ingredient 1, then robot 2.", "refuse:names no place after 'then'"),
    ],
    "'lastly', 'finally' before a numbered room link the step; 'that sequence', 'each after the previous one'": [
        (H, "First room 6, then room 5, and lastly room 3.", SEQ),
        (H, "The gym, the living room, the master bedroom, that sequence.", SEQ),
        (H, "First room 6, subsequently room 5, lastly room 3, each visited after the previous one.", SEQ),
    ],
    "asides and small words: 'the pink one on the right, not the master bedroom', 'inside of', 'which ever'": [
        (H, "Stay 3 s in the bedroom, the pink one on the right-hand side, not the master bedroom.",
         "F[0,inf] G[0,3] enter(bedroom)"),
        (H, "Wait 5 seconds inside of room 2, then go to room 3.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "Visit the gym; under no circumstances enter the living room prior to that visit; then the living room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (W, "At the end every goal should be occupied by a robot, which ever one.",
         " & ".join(f"any(F[0,inf] G[0,inf] enter(g{i}))" for i in range(1, 5))),
    ],
    "a follow-up for each robot after their own event said again ('once they've got them, both ...')": [
        (O, "a1 does ingredient 1, a2 does ingredient 4, and once they've got them, both go to the cooking room.",
         TWO_DELIVERIES),
        (O, "Okay, robot 1 gets ingredient 1, robot 2 gets ingredient 4, and after you each grab yours, go to the "
            "cooking room.", TWO_DELIVERIES),
        (O, "a1 picks up ingredient 1 and a2 picks up ingredient 4. After they've got them, both go to the cooking room.",
         TWO_DELIVERIES),
    ],
    "terse and ornate forms: 'rm5', 'key1<door1', 'x 3 s', 'without leaving', 'either will suffice', 'which serves as'": [
        (H, "avoid rm5 till rm6, then rm5", "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (C, "key2<door2; goal2 \u00d73s", "not_enter(door2) U[0,inf] enter(key2) & F[0,inf] G[0,3] enter(goal2)"),
        (H, "Enter room 2 and linger there without leaving for five seconds, then go to room 3.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "Enter room 1 or room 8, either will suffice, and then head to room 4.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "Visit the cyan room, which serves as the kitchen, tucked away in the lower-left corner.",
         "F[0,inf] enter(kitchen)"),
        (H, "Visit the restroom coloured yellow (not the red one).", "F[0,inf] enter(restroom)"),
        (H, "Pick the kitchen, pop in there, upon completing it go to the bedroom.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
