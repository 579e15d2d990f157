"""Round-11 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import H, Rows, check_row, parametrized

CHOICE_THEN = "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"
GYM_FIRST = "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"
KITCHEN_BEDROOM = "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"
SEQ = "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"

CONSTRUCTS: Rows = {
    "a choice said with a slash, or with the verb's preposition again, stays a choice": [
        (H, "One of room1 / room8 first, then room4.", CHOICE_THEN),
        (H, "Go to the kitchen, or to the dining room, and then to the pink bedroom.", CHOICE_THEN),
        (H, "Go to the kitchen, and to the gym.", "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room)"),
    ],
    "'before B is ever entered', 'before any B': B is kept out until then": [
        (H, "The gym before any living room entry; then the living room.", GYM_FIRST),
        (H, "The gym must be visited before the living room is ever entered, and the living room after that.",
         GYM_FIRST),
        (H, "Visit the gym before the living room.", "F[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
    ],
    "'after' as 'afterwards': after it and a bare verb, or a noun phrase after 'first'": [
        (H, "Reach the kitchen in 10 seconds, and after it go to the dining room.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "First go to the gym, after the bigger blue room, and at last the green room.", SEQ),
        (H, "Go to the dining room after the kitchen.", "F[0,inf] (enter(kitchen) & F[0,inf] enter(dining_room))"),
    ],
    "an aside that says which place is not meant asks for no avoidance": [
        (H, "Kitchen first, then the bedroom - the pink one, not the big master one.", KITCHEN_BEDROOM),
        (H, "Kitchen, then bedroom, not master.", KITCHEN_BEDROOM),
        (H, "Go to the kitchen, then to the pink bedroom (not the master one).", KITCHEN_BEDROOM),
        (H, "A stay of 3 s in the bedroom - not the master bedroom, but the pink one - is required.",
         "F[0,inf] G[0,3] enter(bedroom)"),
        (H, "Go to the room closest to red (not the red one) for 3 s.", "F[0,inf] G[0,3] enter(bedroom)"),
        (H, "Go to the gym, then the living room. Living room not before.", "refuse:'living room not before'"),
        (H, "Go to the living room, not the kitchen.", "F[0,inf] enter(living_room)"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
