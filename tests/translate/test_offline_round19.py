"""Round-19 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import H, R, Rows, check_row, parametrized

CONSTRUCTS: Rows = {
    "a noun of prohibition is never skipped: the lemmas of the verbs of avoidance count ('a total ban on "
    "entering the kitchen' had visited the kitchen: a wrong answer); 'a ban on X' avoids X": [
        (H, "first a three-second stay in the pink bedroom; second, a complete ban on entering the kitchen.",
         "F[0,inf] G[0,3] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
        (H, "visit the pink bedroom; the kitchen ban stays in place.",
         "refuse:could not understand 'ban', which may negate"),
    ],
    "a lettered itinerary is a sequence ('your itinerary is as follows: (a) ...; (b) ...' had been read in "
    "any order: a wrong answer)": [
        (H, "Your itinerary is as follows: (a) the kitchen; (b) the living room; (c) the master bedroom.",
         "F[0,inf] (enter(kitchen) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
    ],
    "'X is not the one meant' only says which place is meant (the master bedroom had been avoided: a wrong "
    "answer)": [
        (H, "head over to the bedroom; note that the master bedroom is not the one meant.",
         "F[0,inf] enter(bedroom)"),
        (H, "go to the bedroom (the green one is not intended) and never enter the kitchen.",
         "F[0,inf] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
    ],
    "'before Y is entered for the first time', 'before you first enter Y' keep out of Y until then (the "
    "guard had been dropped: a wrong answer)": [
        (H, "the gym must be visited before the living room is entered for the first time; then the living room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "visit the exercise room before you first enter the living room, then the living room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "visit the exercise room before entering the living room for the first time, then the living room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
    ],
    "'the restroom that is coloured red' is the red restroom (both restrooms had been visited: a wrong "
    "answer)": [
        (H, "enter the restroom which is painted in red and wait there 5 seconds, then the master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
    ],
    "'by whichever rovers are convenient' is 'by some robot' (the observations had followed a recharge of "
    "one rover: a wrong answer)": [
        (R, "keep each rover no more than four seconds away from its next recharge at c1 or c2, while ensuring that o2 "
            "and o3 are observed by whichever rover is available.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3))"),
    ],
    "a place word shortened to its skeleton ('bedrm', 'lvg') is read; three letters only without a vowel "
    "('rom' is a slip of 'room')": [
        (H, "lvg rm, then master bedrm.", "F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom))"),
        (H, "go to the dining rom, then the kitchen.", "F[0,inf] (enter(dining_room) & F[0,inf] enter(kitchen))"),
    ],
    "'staying inside the whole time' after a stay for a time says the stay again (it had been a stay to the "
    "end, refused); 'in any time' is 'at any time'; 'the three rooms' are the three named before it": [
        (H, "wait in the red restroom for 5 s, remaining inside throughout, then go on to the master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "Stay 3 seconds in the bedroom pink, the kitchen is forbidden to enter in any time.",
         "F[0,inf] G[0,3] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
        (H, "Keep this order (kitchen, then living room, then dining room) as you go through the three rooms.",
         "F[0,inf] (enter(kitchen) & F[0,inf] (enter(living_room) & F[0,inf] enter(dining_room)))"),
        (H, "seq, strict: kitchen, dining room.", "F[0,inf] (enter(kitchen) & F[0,inf] enter(dining_room))"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
