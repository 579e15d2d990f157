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
    "', next to the living room,' after 'first to the gym' is the next step, not where the gym lies (the living room "
    "had been dropped: a wrong answer)": [
        (H, "Proceed first to the exercise room, next to the living room, and lastly to the master bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "the pink bedroom, located on the right just beneath the master bedroom, then the kitchen",
         "F[0,inf] (enter(bedroom) & F[0,inf] enter(kitchen))"),
    ],
    "terse sequences: 'seq: A, B', 'seq(A, B, C)', 'step1: A. step2: B', bare numbers ('order: 1 gym, 2 living room, 3"
    " master bedroom'); 'any of {A, B}' is a choice (several had been read without their order or as a sequence of "
    "both: wrong answers)": [
        (H, "seq: small blue rm, big blue rm. don't enter big one before small.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "seq(exercise, living, green room)",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "step1: kitchen/dining rm (either). step2: bedroom (pink)",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "order: 1 gym, 2 living room, 3 master bedroom",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "1 exer rm 2 living rm 3 master bdrm",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "any of {kitchen, dining} then bdrm (pink, not master)",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "restroom(yellow) <=20s, kitchen after, no purple rm",
         "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen)) & G[0,inf] not_enter(dining_room)"),
        (W, "each robot goes to the goal with its number: 1 to 1, 2 to 2, 3 to 3, 4 to 4",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
    ],
    "'bedroom only, not master bedroom' says which bedroom (the master bedroom had been avoided: a wrong answer)": [
        (H, "Kindly go to kitchen first and after that go to bedroom only, not master bedroom. Living room you should "
            "not enter at any time itself.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)"),
    ],
    "headings: 'Deadline: 20 s for arriving at X', 'deadline 10s: X', 'Prohibition: X', 'Follow-up step (untimed):', "
    "'after: X', 'then: X' ('Prohibition: the dining room' had visited it and the deadline had been a stay: a wrong "
    "answer)": [
        (H, "Deadline: 20 s for arriving at the yellow restroom. Afterwards: a visit to the kitchen, with no deadline."
            " Prohibition: the dining room, at all times.",
         "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen)) & G[0,inf] not_enter(dining_room)"),
        (H, "deadline 10s: cyan rm. after: purple rm",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "deadline 20s: yellow restroom. then: kitchen. avoid: dining (always)",
         "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen)) & G[0,inf] not_enter(dining_room)"),
        (H, "Time-critical step: arrive in the kitchen by the 10-second mark. Follow-up step (untimed): go on to the "
            "dining room next door.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "Objective: arrive in the kitchen before ten seconds have elapsed. Follow-up: once the kitchen has been "
            "visited, make for the violet dining room; no deadline applies to this second leg.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (O, "pickup deadline 5 s for all 4 ingredients; delivery to cooking room after (no limit)",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
    ],
    "remarks on the order: 'Order: unconstrained', 'Visit list (unordered):', 'the sequence is entirely up to the "
    "planner', 'in whichever sequence you find most expedient', 'which one first no problem', 'this ordering is "
    "mandatory'": [
        (H, "Objective: enter the living room, the exercise room, and the golden-yellow restroom. Order: "
            "unconstrained.",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
        (H, "Visit list (unordered): living room; exercise room; yellow restroom.",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
        (H, "the robot passes through the yellow restroom, the living room and the exercise room. The sequence is "
            "entirely up to the planner.",
         "F[0,inf] enter(restroom) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room)"),
        (H, "Visit the kitchen, the living room, the exercise room and the dining room, in whichever sequence you find"
            " most expedient.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
        (H, "Need to go living room, exercise room and yellow restroom, which one first no problem.",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
        (H, "Route plan: exercise room, followed by living room, followed by master bedroom - this ordering is "
            "mandatory.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
    ],
    "', and before taking X, do not enter Y' starts a clause of its own (the door had been avoided for good: a wrong "
    "answer); a bare verb after 'before' in non-native writing": [
        (C2, "take the keys, and before taking key 2, do not enter door 2.",
         "F[0,inf] enter(key1) & F[0,inf] enter(key3) & not_enter(door2) U[0,inf] enter(key2)"),
        (C2, "Must go to all four goal. Three key also must take, and before take key number i, cannot enter door "
            "number i.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & "
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3)"),
    ],
    "rover rules: 'with no gap exceeding 4 s' is 'at least every 4 s' (a stay had been read: a wrong answer); ', while"
    " every rover keeps recharging so that it is never more than 4 s from its next visit' is a rule of its own (each "
    "observation had been followed by a charge: a wrong answer)": [
        (R, "Two goals: (1) o2 and o3 observed, by any rover; (2) all three rovers periodically recharge at c1 or c2, "
            "with no gap exceeding 4 s.",
         "any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3)) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "the top-left observation spot and the bottom-right observation spot each be reached by some rover, while "
            "every rover keeps recharging so that it is never more than four seconds from its next charging-station "
            "visit.",
         "any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3)) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
    ],
    "a fronted object before its robot: 'each ingredient, some robot has to collect within 5 seconds' (the deadline "
    "had moved to the cooking room: a wrong answer)": [
        (O, "Each ingredient, some robot has to collect within 5 seconds only, and then same robot must go to cooking "
            "room, no time limit for that.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
    ],
    "notation: '¬living_room U exercise_room' (names with an underscore), 'red WC × 5 s'": [
        (H, "¬living_room U exercise_room; then living_room",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (C1, "¬door_i U key_i (i=1..5); reach g1 & g2",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5) & F[0,inf] "
         "enter(goal1) & F[0,inf] enter(goal2)"),
        (H, "red WC × 5 s, then green master bdrm",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
    ],
    "descriptions and headings: 'the bedroom whose walls are pink', 'on the left wall' (a position: wall1 had been "
    "visited), 'three rooms are to be visited in strict order:', 'a three-stage tour:', 'at a stretch', 'lil'": [
        (H, "The bedroom whose walls are pink should host the robot for three seconds without interruption; the "
            "kitchen, by contrast, must not be entered at any point.",
         "F[0,inf] G[0,3] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
        (H, "Three rooms are to be visited in strict order: the exercise room on the left wall, then the central "
            "living room, and then the green master bedroom in the top-right corner.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "Objective: a three-stage tour: first the exercise room, second the living room, and lastly the emerald "
            "master bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "the robot must remain within the pink bedroom for at least three seconds at a stretch, while the kitchen "
            "is to be avoided at all times.",
         "F[0,inf] G[0,3] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
        (H, "swing by the lil blue room first, then the big blue room",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
    ],
    "terse forms: '1st kitchen ...; 2nd dining' (ordinals as steps after 'first', not for robots), 'pre-gym', 'goal:' "
    "as a heading, 'X kitchen' (avoid), '[ ] cyan [ ] blue (big)', 'rms', 'bedrms'": [
        (H, "1st kitchen within 10 sec; 2nd dining",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "gym => living rm; living rm forbidden pre-gym",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "goal: bedroom (pink) >=3 s | avoid: kitchen (always)",
         "F[0,inf] G[0,3] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
        (H, "-> smaller bedroom, wait 3s; X kitchen",
         "F[0,inf] G[0,3] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
        (H, "[ ] cyan [ ] blue (big) [ ] blue (small) [ ] purple",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
        (H, "all rms minus bedrms & restrooms, order free",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
        (O, "first bot fetches ingr. 1, second bot ingr. 4, both then cook room",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
    ],
    "checklists and set notation: '☐ living room ☐ gym', 'all rooms − {bedrooms, restrooms}' (the bedrooms and "
    "restrooms had been visited: a wrong answer); 'Mission brief. Deadline: X by t = 20 s. ... Prohibited area: Y'; "
    "'in the 20 first seconds', 'the room of exercise'": [
        (H, "☐ living room ☐ gym ☐ yellow WC (any order)",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
        (H, "all rooms − {bedrooms, restrooms}",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
        (H, "Mission brief. Deadline: yellow restroom by t = 20 s. Next: the cyan kitchen, with no time limit. "
            "Prohibited area: the dining room, at all times.",
         "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen)) & G[0,inf] not_enter(dining_room)"),
        (H, "In the 20 first seconds go to the yellow restroom, then kitchen, and dining room is forbidden always.",
         "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen)) & G[0,inf] not_enter(dining_room)"),
        (H, "You go first to the room of exercise, and until this the living room is forbidden; then enter to living "
            "room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
    ],
    "'Set aside X, which need not be visited, and enter every remaining room', 'Leaving aside X, call at each of the "
    "remaining rooms (A, B, C and D) in whatever order suits you'": [
        (H, "Set aside the bedrooms and restrooms, which need not be visited, and make sure that every remaining room "
            "is entered at least once.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
        (H, "Leaving aside both bedrooms and both restrooms, you are to call at each of the remaining rooms (kitchen, "
            "living room, exercise room and dining room) in whatever order suits you.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
    ],
    "logic notation: 'G F[0,4](c1|c2)' (a bracket glued to the operator), '∀ rover:' and '∃ rover:', a doubled bar "
    "between tasks": [
        (R, "∀ rover: G F[0,4](c1|c2). ∃ rover: o2. ∃ rover: o3.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3))"),
        (O, "a1: grab ingr. #1, then cooking rm || a2: grab ingr. #4, then cooking rm.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
    ],
    "labels with a spelt number ('Requirement one:', 'Requirement two:'), 'over the course of the run' (fragments the "
    "round-22 measurement skipped)": [
        (H, "Requirement one: a continuous three-second stay in the bedroom on the right-hand side. Requirement two: "
            "the cyan kitchen is out of bounds throughout.",
         "F[0,inf] G[0,3] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
        (W, "The team should arrange that, over the course of the run, all four goal regions have been entered by some"
            " robot or other.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
