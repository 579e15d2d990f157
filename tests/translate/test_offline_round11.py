"""Round-11 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import C, H, O, R, W, Rows, check_row, parametrized

CHOICE_THEN = "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"
GYM_FIRST = "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"
THEN = "F[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"
KITCHEN_BEDROOM = "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"
RECHARGE = "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"
TRANSMIT = " & ".join(f"any(F[0,inf] (enter(o{i}) & F[0,2] (enter(t1) | enter(t2))))" for i in range(1, 5))
EACH_GOAL = " & ".join(f"any(F[0,inf] enter(g{i}))" for i in range(1, 5))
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
        (H, "Go to the living room, not the kitchen.", "F[0,inf] enter(living_room) & G[0,inf] not_enter(kitchen)"),
        (H, "Go to the bedroom, not the grandiose one.", "refuse:could not understand 'grandiose'"),
    ],
    "'no rover away from a charger for more than N s' is a recharge every N s": [
        (R, "No robot may ever remain away from the charging stations for more than 4 seconds.", RECHARGE),
        (R, "Nobody can be away from the charging stations for more than 4 seconds.", RECHARGE),
        (R, "No rover can ever be more than 4 seconds away from its next stop at c1 or c2.", RECHARGE),
    ],
    "a count before a predicate and a colon, or of a kind, restates the list": [
        (H, "Three rooms must be visited, in no set order: the living room, the gym and the yellow restroom.",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
        (R, "Two observation spots, o2 in the upper left and o3 in the lower right, must each be visited by some rover.",
         "any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3))"),
        (H, "Three rooms must be visited: the living room and the gym.", "refuse:'three rooms' means 3 regions"),
    ],
    "an English word is not corrected into another word, only by a slip or into a place word": [
        (R, "Every spot observed by some rover, then sent from a transmitter within 2 s.", TRANSMIT),
        (H, "Stay 5 s in the restroom washed in vermilion.", "F[0,inf] G[0,5] enter(restroom2)"),
        (H, "Stay out of the dinning room.", "G[0,inf] not_enter(dining_room)"),
    ],
    "the event said again with no place, before a clause about the robot that did it": [
        (R, "Each spot has to get visited by some rover, and after visiting, that rover hits a transmitter within 2 s.",
         TRANSMIT),
        (R, "Every spot is visited by some rover; following each such visit, the visiting rover must reach t1 or t2 "
            "within 2 s.", TRANSMIT),
        (R, "Observe o1, o2, o3 and o4; for each observation, the rover responsible must then reach a transmitter "
            "within 2 s.", TRANSMIT),
    ],
    "verbs and words from data: 'guide', 'direct', 'lead', 'even', 'the remainder of', 'correspondingly'": [
        (C, "Please direct the robot to goal 2.", "F[0,inf] enter(goal2)"),
        (C, "Guide the robot to goal 1, and don't even touch a wall.", "F[0,inf] enter(goal1)"),
        (C, "Every key before the correspondingly numbered door.",
         " & ".join(f"not_enter(door{i}) U[0,inf] enter(key{i})" for i in range(1, 6))),
    ],
    "a heading before a colon that names nothing of the task is skipped": [
        (H, "Your task consists of two parts: go to the gym, and afterwards to the kitchen.", THEN),
        (H, "Quick one: the gym, then the kitchen.", THEN),
        (H, "Two rooms seem nice: the gym, then the kitchen.", THEN),
        (H, "The rooms: the gym, then the kitchen.", THEN),  # round 17: a definite plural head announces its list
    ],
    "conditions counted, then listed as first, second, third, are separate conditions": [
        (R, "Two conditions apply: first, every rover must recharge every 4 s; second, some rover observes o2.",
         f"{RECHARGE} & any(F[0,inf] enter(o2))"),
        (H, "Three rules: (a) visit the gym; (b) after that, the kitchen; (c) never enter the dining room.",
         f"{THEN} & G[0,inf] not_enter(dining_room)"),
    ],
    "'and then does likewise' says again what came after the last 'then'": [
        (O, "Robot 1 fetches ingredient 1 and then goes to the cooking room, and robot 2 fetches ingredient 4 and "
            "then does likewise.", "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & "
                                   "F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
        (O, "Robot 1 fetches ingredient 1, and robot 2 does likewise.", "refuse:could not understand 'does_the_same'"),
    ],
    "a quantified kind, then every place of it by name between commas: the kind, distributed": [
        (W, "Each of the blue goals along the top wall, g1, g2, g3 and g4, should be visited by some robot.", EACH_GOAL),
        (W, "For each goal, g1 through g4, there should be some robot that gets there.", EACH_GOAL),
    ],
    "a waived assignment of robots to a kind in general": [
        (W, "For each goal, some robot reaches it; no particular assignment of robots to goals is imposed.", EACH_GOAL),
        (H, "Visit the gym; no deadline for the kitchen.", "refuse:could not understand 'deadline' after 'no'"),
    ],
    "the choice and order of non-native and ornate wordings": [
        (H, "Stop in whichever is more convenient of the kitchen and the dining room, then go to the bedroom.", CHOICE_THEN),
        (H, "After to visit the kitchen or the dining room, robot have to go in the bedroom.", CHOICE_THEN),
        (H, "Enter the kitchen within 10 s; at some point after that, with no particular deadline, the dining room.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
    ],
    "a stay said with its time is not carried to the next verbless clause": [
        (C, "Head to goal 2 and stay there 3 s, and you need key 2 before door 2.",
         "F[0,inf] G[0,3] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
    ],
    "frames and asides that add nothing: start positions, rules announced, interjections, colour said as shown": [
        (C, "Beginning near keys 1, 3 and 6, the robot should reach goal 1.", "F[0,inf] enter(goal1)"),
        (C, "Reach goal 1; in doing so, respect the rule that door 2 stays shut until key 2 has been entered.",
         "F[0,inf] enter(goal1) & not_enter(door2) U[0,inf] enter(key2)"),
        (C, "Reach goal 2; note, however, that key 2 must be entered before door 2 is ever entered.",
         "F[0,inf] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
        (H, "The gym, then the kitchen whenever, yeah?", THEN),
        (H, "Visit the room shown in purple.", "F[0,inf] enter(dining_room)"),
        (C, "Without once brushing a wall, reach goal 1; key i before door i (for i = 1, ..., 2).",
         "F[0,inf] enter(goal1) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2)"),
    ],
    "the last stop and the strict 'before' of ornate wordings": [
        (H, "Start with the gym, proceed next to the living room, and conclude your tour in the green room.", SEQ),
        (H, "Visit the gym before setting foot in the living room, and then make your way into the living room.",
         GYM_FIRST),
    ],
    "times and orders said at length: 'within 10 s of starting', 'inside first 10 s', 'for as long as', 'second,'": [
        (H, "Reach the kitchen inside first 10 s; the dining room sometime after.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "Enter the kitchen within ten seconds of starting, then the dining room next door.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "Keep out of the living room for as long as the gym has not yet been reached; then go to the living room.",
         GYM_FIRST),
        (H, "Until such time as the gym has been entered, the living room is off limits; then go to the living room.",
         GYM_FIRST),
        (H, "First, visit the gym; second, the living room; and third, the master bedroom.", SEQ),
    ],
    "positions in an aside right after their place": [
        (C, "Reach goal 1 (top left) and goal 2 (on the right).", "F[0,inf] enter(goal1) & F[0,inf] enter(goal2)"),
        (R, "Spots o2 (top left) and o3 (bottom right) each require a visit from some rover.",
         "any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3))"),
    ],
    "a count said as an aside: 'there are four', 'seven of each', 'that's four:'": [
        (C, "Every goal, there are two, should be reached.", "F[0,inf] enter(goal1) & F[0,inf] enter(goal2)"),
        (H, "Visit every room that is not a bedroom or a restroom. That's four: the kitchen, the living room, the gym "
            "and the dining room.", " & ".join(f"F[0,inf] enter({r})" for r in ("kitchen", "living_room", "exercise_room",
                                                                                 "dining_room"))),
        (C, "Every goal, there are three, should be reached.", "refuse:'three' means 3 regions"),
    ],
    "'no X left unvisited' is every X visited": [
        (W, "It is required that no goal be left unvisited.", EACH_GOAL),
        (O, "No ingredient may remain uncollected after the five-second mark.",
         " & ".join(f"any(F[0,5] enter(ingredients{i}))" for i in range(1, 5))),
    ],
    "a choice of every robot by name is some robot": [
        (O, "Ingredients 1-4: each visited by a1 or a2, followed by that agent reaching the cooking room.",
         " & ".join(f"any(F[0,inf] (enter(ingredients{i}) & F[0,inf] enter(cooking_room)))" for i in range(1, 5))),
        (O, "Some agent (a1 or a2) should enter ingredient 1.", "any(F[0,inf] enter(ingredients1))"),
        (W, "Goal 1 is visited by a1 or a2.", "refuse:'or' between two tasks cannot be read"),
    ],
    "an order, a deadline and a colour said at length": [
        (H, "The visiting order is fixed: the gym comes first, the living room second, and the master bedroom last.", SEQ),
        (H, "Direct the robot to the yellow restroom (not the red one) so that it arrives within 20 seconds; thereafter "
            "a visit to the kitchen is expected.", "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen))"),
        (H, "Visit the kitchen; the gym remains untouched for the duration.",
         "F[0,inf] enter(kitchen) & G[0,inf] not_enter(exercise_room)"),
    ],
    "'each then (to) X': a terse follow-up for each robot or each visit just said": [
        (O, "a1 gets ingredient 1, a2 gets ingredient 4, each then to the cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & "
         "F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
        (R, "Observe o1-o4, each then a transmitter within 2 s.", TRANSMIT),
        (O, "The agent visiting a given ingredient subsequently proceeds to the cooking room; every ingredient is "
            "visited by some agent.", "refuse:'that robot' names no robot said before it"),
    ],
    "lists and exceptions said tersely: '...' between pairs, 'only X you don't need to visit', 'none of them can'": [
        (W, "Same-number pairing: robot 1 -> goal 1 ... robot 4 -> goal 4.",
         " & ".join(f"F[0,inf] enter(g{i}, a{i})" for i in range(1, 5))),
        (H, "Visit all the rooms, only the bedrooms and restrooms you don't need to visit.",
         " & ".join(f"F[0,inf] enter({r})" for r in ("kitchen", "living_room", "exercise_room", "dining_room"))),
        (R, "Keep all three rovers topped up; none of them can go more than 4 seconds without hitting a charger.",
         RECHARGE),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
