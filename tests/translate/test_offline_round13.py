"""Round-13 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import C, H, O, R, W, Rows, check_row, parametrized

GUARDED_DOOR = "not_enter(door2) U[0,inf] enter(key2)"
GYM_THEN_BEDROOM = "F[0,inf] (enter(exercise_room) & F[0,inf] enter(bedroom))"
KITCHEN_STAY_THEN_BEDROOM = "F[0,inf] (G[0,4] enter(kitchen) & F[0,inf] enter(bedroom))"

CONSTRUCTS: Rows = {
    "a guard said again ('no going through that door early') is the same guard; 'pending' is 'until'": [
        (C, "Reach goal 2 and wait there 3 s; key 2 before door 2, and stay out of that door too early.",
         f"F[0,inf] G[0,3] enter(goal2) & {GUARDED_DOOR}"),
        (C, "door 2 stays shut pending key 2", GUARDED_DOOR),
        (C, "door 2 is off limits pending key 2", GUARDED_DOOR),
    ],
    "'then, afterwards,' is one 'then'; a restatement after 'that is' makes no second route": [
        (H, "Go to the gym and then, afterwards, to the bedroom.", GYM_THEN_BEDROOM),
        (H, "The gym before the bedroom, that is, the gym and then, afterwards, the bedroom.", GYM_THEN_BEDROOM),
    ],
    "the stay said again ('having finished that wait', 'a dwell there is required') is 'then'": [
        (H, "Wait 4 s in the kitchen; having finished that wait, head to the bedroom.", KITCHEN_STAY_THEN_BEDROOM),
        (H, "Once the kitchen is reached, a four-second dwell there is required; then the bedroom.",
         KITCHEN_STAY_THEN_BEDROOM),
    ],
    "a visit right before a stay in the same place is the stay's own visit": [
        (H, "After reaching the gym, stay there for 2 s, then the bedroom.",
         "F[0,inf] (G[0,2] enter(exercise_room) & F[0,inf] enter(bedroom))"),
        (H, "Reach the gym within 5 s and stay there for 2 s.", "F[0,5] G[0,2] enter(exercise_room)"),
    ],
    "a place named again in a list (an aside) is one item, and an aside before its rank keeps the rank": [
        (H, "Visit the big blue room (the living room) first, then the green room.",
         "F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom))"),
        (H, "Go to the dining room, the purple one, and then the kitchen.",
         "F[0,inf] (enter(dining_room) & F[0,inf] enter(kitchen))"),
    ],
    "'the one' is a place, never a time, and a bare 'the one' must say which": [
        (H, "Go to the bedroom and also in the one painted red.", "F[0,inf] enter(bedroom) & F[0,inf] enter(restroom2)"),
        (W, "robot 1 to g1 and robot 2 to the one after it", "refuse:'the one' could mean g1 or g2 or g3 or g4"),
        (H, "The robot should grace with its presence at some juncture: the kitchen and the gym.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room)"),
    ],
    "a quantified 'rooms' with a word that restricts it: its list, or a refusal": [
        (H, "Visit all of the ground-floor rooms: the kitchen, the gym and the dining room.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room) & F[0,inf] enter(dining_room)"),
        (H, "Visit all of the upstairs rooms.", "refuse:could not understand 'upstairs', which says which of them"),
    ],
    "abbreviations of the scene's place words ('ing', 'liv', 'exer'); an unknown subject is refused": [
        (H, "liv rm, then exer rm", "F[0,inf] (enter(living_room) & F[0,inf] enter(exercise_room))"),
        (O, "a1: ing 1 then cooking rm", "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1))"),
        (O, "each zng collected by 5 s, then the cooking room", "refuse:could not understand 'zng' after 'each'"),
    ],
    "letters glued to a number start a word of the scene's places ('k1', 'd1', 'ingr4'); 'r2' stays robot 2": [
        (C, "g1 then g2; no d1 before k1",
         "F[0,inf] (enter(goal1) & F[0,inf] enter(goal2)) & not_enter(door1) U[0,inf] enter(key1)"),
        (O, "r2: ingr4 then the cooking room", "F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
    ],
    "a time (or predicate) after a comma list is the whole list's, not its last items'": [
        (H, "Visit room 2, room 3, room 4 and room 6 within 9 s.",
         "F[0,9] enter(restroom2) & F[0,9] enter(master_bedroom) & F[0,9] enter(bedroom) & F[0,9] enter(exercise_room)"),
        (H, "The gym, the kitchen, the bedroom and the dining room must be reached within 9 s.",
         "F[0,9] enter(exercise_room) & F[0,9] enter(kitchen) & F[0,9] enter(bedroom) & F[0,9] enter(dining_room)"),
        (H, "Go to the kitchen; the gym, the bedroom and the dining room are off limits.",
         "F[0,inf] enter(kitchen) & G[0,inf] not_enter(exercise_room) & G[0,inf] not_enter(bedroom) & "
         "G[0,inf] not_enter(dining_room)"),
    ],
    "a room named by what is done there ('where meals are cooked', 'those meant for sleeping'; words/activities.toml)": [
        (H, "Start at the spot where dinner gets cooked, then go to the room in which we usually eat.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "Visit the spot where people work out or the one where they dine, then the bedroom.",
         "F[0,inf] ((enter(exercise_room) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "Never enter the rooms used for sleeping; visit the place where people relax.",
         "G[0,inf] not_enter(master_bedroom) & G[0,inf] not_enter(bedroom) & F[0,inf] enter(living_room)"),
    ],
    "frames that name no place: 'begin your route at', 'coordinate the team so that', 'without any further deadline'": [
        (H, "Begin your tour at the gym and then go to the bedroom.", GYM_THEN_BEDROOM),
        (W, "Please organise the four of you so that g1 and g2 are each reached by some robot.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2))"),
        (H, "Get to the gym within 5 s; then, without any further deadline, the bedroom.",
         "F[0,5] (enter(exercise_room) & F[0,inf] enter(bedroom))"),
        (H, "Visit each of the following rooms - the gym, the kitchen and the bedroom - in any order.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen) & F[0,inf] enter(bedroom)"),
    ],
    "'respectively' pairs 'or' lists too, and each pair keeps the words that open its clause": [
        (C, "never go into door 2 or door 3 until you have been to key 2 or key 3 respectively",
         "not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] enter(key3)"),
        (C, "Visit goal 1, while never entering door 1 and door 4 before key 1 and key 4 respectively.",
         "F[0,inf] enter(goal1) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door4) U[0,inf] enter(key4)"),
        (C, "Before crossing door 1, door 2 or door 3, you must have touched key 1, key 2 or key 3 respectively.",
         " & ".join(f"not_enter(door{i}) U[0,inf] enter(key{i})" for i in (1, 2, 3))),
    ],
    "frames: 'while respecting the locks:', 'split the work however you want', 'which starts next to X', 'until finish'": [
        (C, "Reach goal 2 while respecting the maze's locks: key 2 before door 2.",
         f"F[0,inf] enter(goal2) & {GUARDED_DOOR}"),
        (O, "Split the work however you like between the two robots: ingredient 2 must be picked up by some robot.",
         "any(F[0,inf] enter(ingredients2))"),
        (C, "The robot, which starts near key 1, should reach goal 2.", "F[0,inf] enter(goal2)"),
        (W, "Each goal must get some robot who stays inside it until finish.",
         " & ".join(f"any(F[0,inf] G[0,inf] enter(g{i}))" for i in range(1, 5))),
        (H, "Stay 4 s in the kitchen; when this is finish, go to the bedroom.", KITCHEN_STAY_THEN_BEDROOM),
    ],
    "ornate frames and words: 'that room 2' (a clause, not a demonstrative), 'how you order them is up to you', "
    "'during your run', 'begin, if you would, by', '- without stepping out -', 'alcove', 'at intervals of'": [
        (H, "Please ensure that room 6 is entered within 9 s and that room 2 is never entered.",
         "F[0,9] enter(exercise_room) & G[0,inf] not_enter(restroom2)"),
        (H, "Visit the gym, the kitchen and the bedroom; how you order them is up to you.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen) & F[0,inf] enter(bedroom)"),
        (H, "Visit the gym and the kitchen during your run.", "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
        (H, "Begin, if you would, by calling at the gym, then the bedroom.", GYM_THEN_BEDROOM),
        (H, "Stay in room 6 for 4 seconds - without stepping out - then go to room 4.",
         "F[0,inf] (G[0,4] enter(exercise_room) & F[0,inf] enter(bedroom))"),
        (O, "Have some agent enter ingredient 3's alcove, then the cooking room.",
         "any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room)))"),
        (O, "robot 1 to alcove 2", "F[0,inf] enter(ingredients2, a1)"),
        (R, "observe o2, and every rover must recharge at intervals of no more than 4 s",
         "any(F[0,inf] enter(o2)) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "Kindly coordinate so that o3 is observed by some rover.", "any(F[0,inf] enter(o3))"),
    ],
    "each robot to the goal with its own number ('the goal bearing its own number', 'its matching goal'), the list "
    "that only spells the pairs out dropped; 'the rest' is neither a stay nor skipped": [
        (W, "Each robot should reach the goal bearing its own number: the first robot the first goal, the second the "
            "second, and so on.", " & ".join(f"F[0,inf] enter(g{i}, a{i})" for i in range(1, 5))),
        (W, "every agent heads to its corresponding goal", " & ".join(f"F[0,inf] enter(g{i}, a{i})" for i in range(1, 5))),
        (W, "a1 to g1 within 2 s, the rest later", "refuse:could not understand 'the_others'"),
    ],
    "non-native and casual avoidances: 'is not allow to enter', ', it's off limits', 'the bedroom that isn't the "
    "master'; 'not more late than every'": [
        (H, "Stay 3 s in the gym. Kitchen is not allow to enter.", "F[0,inf] G[0,3] enter(exercise_room) & G[0,inf] not_enter(kitchen)"),
        (H, "Gym then bedroom. Don't go through the kitchen, it's off limits.",
         f"{GYM_THEN_BEDROOM} & G[0,inf] not_enter(kitchen)"),
        (H, "The gym, then the bedroom that isn't the master.", GYM_THEN_BEDROOM),
        (R, "observe o2; all rovers must charging not more late than every 4 seconds",
         "any(F[0,inf] enter(o2)) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
    ],
    "an aside after a comma that describes the place just named ('door 2 - the red one -') is that place; "
    "with 'and', or naming another place, it is a second item": [
        (C, "Door 2 - the red one - stays shut until key 2, the yellow key that opens it.", GUARDED_DOOR),
        (C, "visit key 1 and the yellow one", "refuse:'the yellow one' could mean key1 or key2"),
        (H, "Go to every room but the master bedroom, the bedroom, the yellow restroom and the red restroom.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(dining_room)"),
    ],
    "terse and casual: '-> cook' is the cooking room, 'ing. 1', 'you two', 'stay till end', 'no need to bother with X'": [
        (O, "r2: ing. 4 -> cook.", "F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
        (O, "You two need to grab ingredient 3.", "any(F[0,inf] enter(ingredients3))"),
        (W, "final: g1 occupied by some robot, stay till end", "any(F[0,inf] G[0,inf] enter(g1))"),
        (H, "hit the kitchen and the gym. no need to bother with the bedrooms.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room)"),
    ],
    "the observation said again as a noun ('each observation followed within 2 s by a visit to', 'after each one "
    "they've got 2 s to'), only after the observations were asked for": [
        (R, "o1 and o2 must be observed by some rover, each observation followed within 3 s by a visit to t1.",
         "any(F[0,inf] (enter(o1) & F[0,3] enter(t1))) & any(F[0,inf] (enter(o2) & F[0,3] enter(t1)))"),
        (R, "Get someone to o1 and o2, and after each one they've got 3 seconds to get to t2.",
         "any(F[0,inf] (enter(o1) & F[0,3] enter(t2))) & any(F[0,inf] (enter(o2) & F[0,3] enter(t2)))"),
    ],
    "'for each door' before its subject and modal ('you have to get its key first'), and 'make sure you've grabbed'": [
        (C, "reach goal 1, and for each door you have to get its key first",
         "F[0,inf] enter(goal1) & " + " & ".join(f"not_enter(door{i}) U[0,inf] enter(key{i})" for i in range(1, 6))),
        (C, "reach goal 1, and for each door make sure you've grabbed the matching key first",
         "F[0,inf] enter(goal1) & " + " & ".join(f"not_enter(door{i}) U[0,inf] enter(key{i})" for i in range(1, 6))),
    ],
    "frames: 'carry out the following sequence with care:', '- consider it strictly forbidden'": [
        (H, "Please carry out the following sequence: first, room 6; then, room 4. Never pass through room 1 - consider it "
            "strictly forbidden for the whole run.", f"{GYM_THEN_BEDROOM} & G[0,inf] not_enter(kitchen)"),
        (H, "Carry out a simple two-stage visit: first the gym, then the bedroom.", GYM_THEN_BEDROOM),
    ],
    "a route said twice is one route: once with a deadline and once without, or a pair said again": [
        (H, "gym first, and you have 6 s to get there. bedroom after.",
         "F[0,6] (enter(exercise_room) & F[0,inf] enter(bedroom))"),
        (H, "The gym must come before the living room; then, having been to the gym, go to the living room.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "go to the bedroom, then after visiting the bedroom go to the gym",
         "F[0,inf] (enter(bedroom) & F[0,inf] enter(exercise_room))"),
    ],
    "orders said backwards: 'which in turn', 'last X; before that, A and then B', 'only after go to'": [
        (H, "The bedroom is to be reached after the gym, which in turn is to be visited after the kitchen.",
         "F[0,inf] (enter(kitchen) & F[0,inf] (enter(exercise_room) & F[0,inf] enter(bedroom)))"),
        (H, "Finish in the green room; before that, go to the kitchen and then the gym.",
         "F[0,inf] (enter(kitchen) & F[0,inf] (enter(exercise_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "wait 2 s in the gym, and only after go to the bedroom",
         "F[0,inf] (G[0,2] enter(exercise_room) & F[0,inf] enter(bedroom))"),
    ],
    "robots: 'don't let any rover' is every rover; '(any rover)' before a follow-up keeps it for each visit": [
        (R, "keep charging, every rover, never more than 4 s without hitting a charger; and get o3 observed",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] enter(o3))"),
        (R, "observe o3, and don't let any rover go over 4 s without a charger",
         "any(F[0,inf] enter(o3)) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "o1 and o2 each observed (any rover) -> t2 within 3 s",
         "any(F[0,inf] (enter(o1) & F[0,3] enter(t2))) & any(F[0,inf] (enter(o2) & F[0,3] enter(t2)))"),
    ],
    "teams: 'each robot, having collected its ingredient, then ...'; 'robot one to goal one, two to goal two'": [
        (O, "a1 takes ingredient 1 and a2 takes ingredient 4; each robot, having collected its ingredient, then heads "
            "to the cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & "
         "F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
        (W, "robot one to goal one, two to goal two, and so on up to four",
         " & ".join(f"F[0,inf] enter(g{i}, a{i})" for i in range(1, 5))),
    ],
    "terse headings and positions: 'final:', 'the far left'": [
        (W, "final: every goal occupied by some robot", " & ".join(f"any(F[0,inf] G[0,inf] enter(g{i}))" for i in range(1, 5))),
        (W, "robot 3 goes to the goal at the far left", "F[0,inf] enter(g1, a3)"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
