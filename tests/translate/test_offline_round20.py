"""Round-20 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import H, O, R, W, Rows, check_row, parametrized

C1, C3 = "chip-env1", "chip-env3"

CONSTRUCTS: Rows = {
    "'your arrival at X occurs within 10 s, and a visit to Y follows thereafter' bounds X (the deadline had "
    "gone to Y: a wrong answer)": [
        (H, "make sure your arrival at the kitchen happens within ten seconds, and that a visit to the dining room "
            "follows.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
    ],
    "'and then, <a remark>, B' opens B's clause (the order had been lost: a wrong answer); 'having visited "
    "your choice' is after it; 'bring the sequence to a close at X' is 'finally X'": [
        (H, "go to the kitchen and then, whenever you like, go to the pink bedroom.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "pick the kitchen or the dining room; having visited your choice, go on to the bedroom.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "start at the gym, go on to the living room and bring the tour to a close at the master bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
    ],
    "pairings: 'the key of it' is 'its key' (every door had waited for every key: a wrong answer); a "
    "three-second stay that is 'spent' is one stay (the key before it had been held to the end: a wrong "
    "answer)": [
        (C3, "no door you may enter before you have collected the key of it.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) "
         "U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5) & "
         "not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) U[0,inf] enter(key7)"),
        (C1, "keep out of door 2 until you have entered key 2, and spend a continuous three-second stay in goal 2.",
         "not_enter(door2) U[0,inf] enter(key2) & F[0,inf] G[0,3] enter(goal2)"),
    ],
    "rovers: a comma list before 'each' lists its places (it had been a sequence: a wrong answer); 'reach "
    "after a transmitter', 'they have got 2 s after to reach', 'inside each four seconds', 'at intervals "
    "never exceeding four seconds'": [
        (R, "observe o1, o2, o3, o4, each then within 2 s reach a transmitter.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
        (R, "each observation spot must be observed by some rover, and that rover must reach after a transmitter "
            "in two seconds at most.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
        (R, "every rover must recharge inside each four seconds.", "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "all 4 spots observed by somebody, and they've got 2 seconds after to reach a transmitter.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
        (R, "all rovers visit c1 or c2 at intervals not exceeding four seconds.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
    ],
    "phrasings of deadlines, durations and order: 'until the second 20', 'before that ten seconds pass', "
    "'five seconds, no fewer,', 'the order ... is of no consequence', 'a 5 second limit to pick up'": [
        (H, "until the second 20 be in the yellow restroom, then the kitchen.",
         "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen))"),
        (H, "enter the kitchen before ten seconds pass, then the dining room.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "stay five seconds, no less, in the red restroom, then the master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "visit both blue rooms and the yellow restroom; the order you take is not important.",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
        (O, "a 5 second limit to gather every ingredient, by any robot, which then goes to the cooking room.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
    ],
    "frames that add nothing: 'plan a route that', 'among the rooms,', ', located in the middle of the "
    "house,', 'one of two', 'each robot making for the goal that shares its index'; 'hold your position' "
    "is a stay": [
        (H, "plan a route that first passes through the kitchen and then the bedroom.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "go to the kitchen; the living room, located in the centre of the house, is off limits.",
         "F[0,inf] enter(kitchen) & G[0,inf] not_enter(living_room)"),
        (H, "go to the red restroom and hold your position for five seconds, then the master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (W, "g2 is reached by a2 and g1 by a1, each robot heading for the goal with its number.",
         "F[0,inf] enter(g2, a2) & F[0,inf] enter(g1, a1)"),
    ],
    "from the second development probe: 'go to X, but it is off-limits until Y' keeps the visit (it had "
    "been lost: a wrong answer); 'and after, the bedroom', 'after then' keep the order (reversed before); "
    "'no time limit for X' after X was named asks for nothing (X had been avoided: a wrong answer)": [
        (H, "go to the living room, but it is off-limits until the gym has been visited.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "visit the kitchen and after, the pink bedroom.", "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "reach kitchen in 10 seconds, after then go dining room, no time limit for dining room.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
    ],
    "'as the final leg' is 'finally'; 'whether you start with A, B or C matters not' visits them in any order "
    "(it had been read as a sequence: a wrong answer); 'deliver it by entering X' is 'enter X' (the return "
    "had been lost); 'a five-second window in which' is a deadline (it had been a stay: a wrong answer)": [
        (H, "go to the gym first, then the living room, and, as the last step, the master bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "whether you begin with the kitchen, the gym or the dining room does not matter; the three rooms must all be "
            "visited.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room) & F[0,inf] enter(dining_room)"),
        (O, "each ingredient must be fetched by some robot, who then delivers it by entering the cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "there is a five-second window in which every ingredient must be gathered by some robot, which then goes "
            "to the cooking room.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
    ],
    "non-native rovers: '2 second inside go to', 'always 4 seconds inside must reach', 'point of "
    "observation' (a stay, a stay, one spot for all: wrong answers)": [
        (R, "every rover always 4 seconds inside must reach a charger.", "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "each point of observation observed by some rover; after observe, 2 second inside go to a transmitter.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
    ],
    "refusals of the probe now read: asides between dashes or commas ('- no less -', ', uninterrupted,'), "
    "'a total prohibition on entering X', 'the order is not negotiable', 'order no problem', 'your goal is "
    "to', 'wrap it up in X', 'do not even think about X till Y', 'X is no longer forbidden', 'inside of two "
    "seconds', 'in not more than 2 seconds', 'the delivery itself is not bound by the limit', 'in this maze'": [
        (H, "stay in the red restroom for five seconds - no less - and then go to the master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "linger in the red restroom, uninterrupted, for five seconds; afterwards, the master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "stay three seconds in the pink bedroom, and a total prohibition on entering the kitchen.",
         "F[0,inf] G[0,3] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
        (H, "the gym, then the living room, then the master bedroom; the order is fixed.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "go kitchen and dining room, order no problem.", "F[0,inf] enter(kitchen) & F[0,inf] enter(dining_room)"),
        (H, "the kitchen is off-limits; your aim is to spend three seconds inside the pink bedroom.",
         "G[0,inf] not_enter(kitchen) & F[0,inf] G[0,3] enter(bedroom)"),
        (H, "gym first, then the living room, then wrap it up at the master bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "don't even think about the living room till you've been to the gym.",
         "not_enter(living_room) U[0,inf] enter(exercise_room)"),
        (H, "keep out of the living room until you have visited the gym; once that is done, the living room is no "
            "longer off-limits, and you must then go there.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (R, "each spot must be observed by some rover, which then must come to a transmitter in not more than 2 seconds.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
        (O, "some robot collects each ingredient within five seconds and then goes to the cooking room; the return "
            "itself is not bound by the time limit.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (C1, "every door in this maze stays shut until its key; reach both goals.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5) & "
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2)"),
    ],
    "refusals of heldout25 now read: 'adn'; 'target:'; 'to round off the task'; 'to be taken in precisely "
    "that order'; 'except of'; 'the order is like you want'; 'two visits and one prohibition:'; ', for its "
    "part,'; 'the dining room never enter in it'; 'and so until key 5'; 'whoever's closest'; 'swing through'": [
        (H, "go to the kitchen adn then the dining room.", "F[0,inf] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "target: pink bedroom, dwell 3 s. kitchen entry: never.",
         "F[0,inf] G[0,3] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
        (H, "stay five seconds in the red restroom, after which a visit to the master bedroom is needed to wrap up the "
            "task.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "three stops (the gym, the living room, the master bedroom) to be visited in exactly that order.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "visit each room except of bedrooms and restrooms, the order is as you like.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & "
         "F[0,inf] enter(dining_room)"),
        (H, "two stops and one ban: the kitchen; then the bedroom; and never the living room.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)"),
        (H, "go to the kitchen; the dining room, for its part, is off-limits.",
         "F[0,inf] enter(kitchen) & G[0,inf] not_enter(dining_room)"),
        (H, "go to the kitchen. the dining room you never enter in it.",
         "F[0,inf] enter(kitchen) & G[0,inf] not_enter(dining_room)"),
        (C1, "key 1 before door 1, and so until key 5 before door 5.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5)"),
        (H, "swing through the dining room and then the pink bedroom.",
         "F[0,inf] (enter(dining_room) & F[0,inf] enter(bedroom))"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
