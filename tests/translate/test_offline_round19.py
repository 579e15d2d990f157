"""Round-19 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import H, O, R, W, Rows, check_row, parametrized

C2 = "chip-env2"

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
    "'steer around X' avoids X (it had visited the living room: a wrong answer); 'in order: (1) ...; (2) ...' "
    "is a sequence": [
        (H, "skirt around the living room at all times; your stops, in order: (1) the kitchen; (2) the bedroom.",
         "G[0,inf] not_enter(living_room) & F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
    ],
    "'except the bedrooms, which you need not enter' keeps the exception (every room had been visited: a "
    "wrong answer); 'neither X nor Y is required' asks for nothing (both had been avoided: a wrong answer)": [
        (H, "visit every room, except the bedrooms and the restrooms, which you do not need to enter.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & "
         "F[0,inf] enter(dining_room)"),
        (H, "go to the kitchen and the gym; neither bedroom nor the restrooms are needed.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room)"),
    ],
    "order said after the place: 'and the bedroom later', 'and after you go visiting X' at the end of a "
    "sentence, 'X, which you should reach after Y' (each had lost or reversed the order: wrong answers)": [
        (H, "keep out of the living room, while reaching the kitchen at some point and the bedroom later.",
         "G[0,inf] not_enter(living_room) & F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "within ten seconds be in the kitchen, and after you go visiting the dining room.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "your destination is the bedroom, which you must reach after the kitchen.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
    ],
    "'the former' is the place named before the last ('never enter the latter before the former' had "
    "dropped the guard: a wrong answer); 'any entry into X before Y ... is prohibited' keeps out of X "
    "until Y (it had visited Y twice)": [
        (H, "go to the gym and afterwards the living room, never entering the latter before the former.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "go to the gym, then the living room; entering the living room before the gym has been reached is "
            "forbidden.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "go to the kitchen within 10 s, then the dining room, with no deadline imposed on the latter.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
    ],
    "pairings said over a spelt list ('door 1, door 2 or door 3 before its key' had kept out of door 1 for "
    "good: a wrong answer) or 'prior to having entered the key of the same number'": [
        (C2, "never go through door 1, door 2 or door 3 before its key.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) "
         "U[0,inf] enter(key3)"),
        (C2, "avoid each door prior to having entered the key of the same number.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) "
         "U[0,inf] enter(key3)"),
    ],
    "who does what: 'X must be reached by both robots - by robot 1 after A, ...' with a dash; 'goal 1 is "
    "assigned to robot 1, goal 2 to robot 2, ...' (goal 4 had gone to robot 3 too: a wrong answer); 'until "
    "the horizon' is to the end (the stay had been lost: a wrong answer)": [
        (O, "the cooking room must be reached by both robots - by robot 1 after it has visited ingredient 1, and by "
            "robot 2 after it has visited ingredient 4.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) "
         "& F[0,inf] enter(cooking_room, a2))"),
        (W, "g1 is given to robot 1, g2 to robot 2, g3 to robot 3 and g4 to robot 4.",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
        (W, "from some point on, goals 1 to 4 each stay occupied by some robot till the horizon.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] enter(g3)) & "
         "any(F[0,inf] G[0,inf] enter(g4))"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
