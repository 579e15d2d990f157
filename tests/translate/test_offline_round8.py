"""Round-8 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import C, H, O, R, TX, W, Rows, check_row, each, parametrized

CONSTRUCTS: Rows = {
    "a lead-in cut from its clause is read with it": [
        (H, "Proceed, thereafter, to the bedroom.", "F[0,inf] enter(bedroom)"),
        (H, "Kindly proceed to visit the kitchen.", "F[0,inf] enter(kitchen)"),
        (H, "The gym first; then proceed onward, at your leisure, to the kitchen.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
    ],
    "a tail cut from its clause is read with it": [
        (H, "Visit the kitchen; the gym must remain strictly off-limits.",
         "F[0,inf] enter(kitchen) & G[0,inf] not_enter(exercise_room)"),
        (H, "Visit the kitchen, and in the gym never enter.",
         "F[0,inf] enter(kitchen) & G[0,inf] not_enter(exercise_room)"),
    ],
    "a stay verb before an avoidance only links it": [
        (H, "Visit the bedroom; the kitchen is to remain off-limits.",
         "F[0,inf] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
        (H, "Visit the bedroom while the kitchen stays avoided.",
         "F[0,inf] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
        (H, "Remain in the kitchen for 4 seconds.", "F[0,inf] G[0,4] enter(kitchen)"),
    ],
    "an avoidance of the next place lasts until the visit before it": [
        (H, "Go to the gym without passing through the living room, then into the living room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "Room 6 first, staying out of room 5; then room 5.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "Visit the kitchen, avoiding the bedroom, then the gym.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(exercise_room)) & G[0,inf] not_enter(bedroom)"),
    ],
    "a misspelt word is a word rather than a count when both are as close": [
        (H, "Go to the bedroom and stay thre for 3 seconds.", "F[0,inf] G[0,3] enter(bedroom)"),
    ],
    "a number before the robots restates the team": [
        (R, "All three rovers must visit a charger at least every 4 seconds.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
    ],
    "a non-native 'after' meaning 'afterwards'": [
        (H, "First you go in the gym, after in the kitchen.", "F[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
        (H, "Within 8 seconds you reach the gym, and after you go to the bedroom.",
         "F[0,8] (enter(exercise_room) & F[0,inf] enter(bedroom))"),
        (O, "Some robot must take ingredient 2, and this robot after must go in the cooking room.",
         "any(F[0,inf] (enter(ingredients2) & F[0,inf] enter(cooking_room)))"),
        (H, "Visit the gym and, once you have done that, the kitchen.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
    ],
    "non-native periods and delays": [
        (R, "Every rover must charge in each 4 seconds.", "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "Some rover observes o1 and must arrive to a transmitter during 2 seconds after.",
         f"any(F[0,inf] (enter(o1) & F[0,2] {TX}))"),
    ],
    "a definite phrase of a kind named just before": [
        (C, "Visit key 2; door 2 must stay shut until that key has been reached, and reach goal 1.",
         "not_enter(door2) U[0,inf] enter(key2) & F[0,inf] enter(goal1)"),
        (O, "For ingredients 2 and 3, some robot enters that ingredient station and then the cooking room.",
         "any(F[0,inf] (enter(ingredients2) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room)))"),
        (C, "Go to the key.", "refuse:could mean"),
    ],
    "a short misspelt word that completes a phrase": [
        (O, "Some robot goes to the cooking rom.", "any(F[0,inf] enter(cooking_room))"),
        (H, "Visit the dining rom.", "F[0,inf] enter(dining_room)"),
    ],
    "remarks that who does it is free": [
        (W, "Goal 1 must be reached by some robot, no matter which one.", "any(F[0,inf] enter(g1))"),
        (W, "Goal 2 must be reached by some robot, is not important which one.", "any(F[0,inf] enter(g2))"),
    ],
    "a place held for good": [
        (W, "Goal 3 permanently occupied by some robot.", "any(F[0,inf] G[0,inf] enter(g3))"),
        (H, "Occupy the kitchen forever.", "F[0,inf] G[0,inf] enter(kitchen)"),
        (W, "Some agent must enter goal 4 and never leave it again.", "any(F[0,inf] G[0,inf] enter(g4))"),
        (H, "Visit the bedroom and avoid the kitchen forever.",
         "F[0,inf] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
    ],
    "a door said after its key in an elaboration of a rule": [
        (C, "Visit goal 1; no door may be entered before its key: door 2 only after key 2, door 3 only after key 3.",
         "F[0,inf] enter(goal1) & " + each("not_enter(door{i}) U[0,inf] enter(key{i})", 1, 6)),
    ],
    "names in apposition to a kind of place": [
        (R, "Spots o2 and o3 must each be observed by some rover.",
         "any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3))"),
        (R, "Some rover reaches transmitter t2.", "any(F[0,inf] enter(t2))"),
        (W, "Goals g1 and g2 each get a visit from some robot.", each("any(F[0,inf] enter(g{i}))", 1, 3)),
        (O, "Some robot visits ingredients ingredients3.", "any(F[0,inf] enter(ingredients3))"),
    ],
    "the last item of a list after an Oxford comma": [
        (W, "Goals g1, g2, g3, and g4 must all be reached, each by some robot.", each("any(F[0,inf] enter(g{i}))", 1, 5)),
        (H, "The kitchen, the gym, and the bedroom are to be visited.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room) & F[0,inf] enter(bedroom)"),
        (R, f"Spots o1, o2, and o3 are each observed by some rover, which then reaches a transmitter within 2 s.",
         each(f"any(F[0,inf] (enter(o{{i}}) & F[0,2] {TX}))", 1, 4)),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
