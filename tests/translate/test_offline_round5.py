"""Round-5 constructs of the offline translator: one table per class of phrasing, each row an
instruction of our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import C, H, O, R, TX, W, Rows, check_row, each, parametrized

KEYS_1_3 = each("not_enter(door{i}) U[0,inf] enter(key{i})", 1, 4)
KEYS_ALL = each("not_enter(door{i}) U[0,inf] enter(key{i})", 1, 6)
SOME_GOAL = each("any(F[0,inf] enter(g{i}))", 1, 5)
SOME_GOAL_AT_END = each("any(F[0,inf] G[0,inf] enter(g{i}))", 1, 5)

CONSTRUCTS: Rows = {
    "an index letter with its range": [
        (C, "Reach goal 1. Visit key k before door k, k = 1..3.", f"F[0,inf] enter(goal1) & {KEYS_1_3}"),
        (C, "For every n from one to three, go to key n before you go to door n.", KEYS_1_3),
        (C, "Go to key i before door i for each i.", KEYS_ALL),
        (C, "For i = 1..3: key i before door i.", KEYS_1_3),
        (W, "Robot n goes to goal n, n = 1..3.", "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3)"),
    ],
    "a list paired with a verb after before": [
        (C, "Key 1 and key 2 before going through door 1 and door 2.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2)"),
    ],
    "none of": [
        (R, "None of the rovers may ever enter t1.", "all(G[0,inf] not_enter(t1))"),
    ],
    "deadlines said another way": [
        (H, "Be in the kitchen at time 20 the latest.", "F[0,20] enter(kitchen)"),
        (H, "By second twenty be in the kitchen.", "F[0,20] enter(kitchen)"),
    ],
    "remarks that add nothing": [
        (H, "Visit every room in the house except the bedrooms and the restrooms.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(dining_room)"),
        (C, "Reach goal 1. Oh, and stay out of door 1.", "F[0,inf] enter(goal1) & G[0,inf] not_enter(door1)"),
        (C, "Is it possible that the robot reaches goal 1? There are five such pairs.", "F[0,inf] enter(goal1)"),
        (C, "Reach goal 2 and enter each key before its door. The keys and doors are numbered the same way.",
         f"F[0,inf] enter(goal2) & {KEYS_ALL}"),
        (W, "Get some robot to every goal, there are four of them.", SOME_GOAL),
        (W, "Get some robot to every goal; it does not matter which robot takes which.", SOME_GOAL),
        (O, "Every ingredient must be gathered by someone, no matter which robot fetches which.",
         each("any(F[0,inf] enter(ingredients{i}))", 1, 5)),
        (H, "It is needed that the kitchen and the gym are visited, no matter in which order.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room)"),
    ],
    "the door that shares its number": [
        (C, "Reach goal 1 and enter each key before the red door that shares its number.",
         f"F[0,inf] enter(goal1) & {KEYS_ALL}"),
    ],
    "a topic before a colon and a bare each": [
        (W, "goals 1-3: someone reaches each.", each("any(F[0,inf] enter(g{i}))", 1, 4)),
        (O, "ingredients 1-2: some robot fetches each, then back to the kitchen.",
         each("any(F[0,inf] (enter(ingredients{i}) & F[0,inf] enter(cooking_room)))", 1, 3)),
    ],
    "a numbered list as the subject": [
        (W, "goals 1, 2 and 3 are each reached by some robot.", each("any(F[0,inf] enter(g{i}))", 1, 4)),
        (R, "spots 1-3 each observed by some robot; transmitter within 2 s after.",
         each(f"any(F[0,inf] (enter(o{{i}}) & F[0,2] {TX}))", 1, 4)),
    ],
    "the same for other numbers": [
        (C, "Reach goal 2. Enter key 1 before door 1, and the same for keys and doors 2 through 3.",
         f"F[0,inf] enter(goal2) & {KEYS_1_3}"),
        (C, "Enter key one before door one, and likewise for keys and doors two and three.", KEYS_1_3),
        (C, "Get key 1 before door 1, and same for key 2 / door 2 and key 3 / door 3", KEYS_1_3),
        (W, "Robot 1 goes to goal 1, likewise for 2.", "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2)"),
        (W, "Robot 1 stays in goal 1 for 3 seconds, likewise for 2.", "refuse:could not understand 'likewise_for'"),
        (O, "Robot 1 fetches ingredient 1, and the same for 2.",
         "F[0,inf] enter(ingredients1, a1) & F[0,inf] enter(ingredients2, a2)"),
    ],
    "a visit by some robot that a named robot makes": [
        (W, "Every goal must be reached by some robot; send robot 1 to goal 1, robot 2 to goal 2, robot 3 to goal 3 "
            "and robot 4 to goal 4.", each("F[0,inf] enter(g{i}, a{i})", 1, 5)),
        (W, "Goals 1 and 2 must be reached by someone, and robot 1 goes to goal 1.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & F[0,inf] enter(g1, a1)"),
    ],
    "number words in a range": [
        (O, "Ingredients one to two must each be fetched by someone.", each("any(F[0,inf] enter(ingredients{i}))", 1, 3)),
        (O, "All two ingredient areas, one through two, must be visited.", each("any(F[0,inf] enter(ingredients{i}))", 1, 3)),
    ],
    "a deadline between commas goes with what follows": [
        (R, "Every spot must be observed by someone, and after observing, within 2 seconds, that rover has to get to a "
            "transmitter.", each(f"any(F[0,inf] (enter(o{{i}}) & F[0,2] {TX}))", 1, 5)),
    ],
    "going over N seconds without": [
        (R, "no rover goes over 4 seconds without a charger.", "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
    ],
    "get someone to": [
        (R, "get someone to observe spot 2 and someone to observe spot 3.", "any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3))"),
        (O, "Get robot 2 to fetch ingredient 4.", "F[0,inf] enter(ingredients4, a2)"),
        (W, "get to goal 1 and then goal 2.", "any(F[0,inf] (enter(g1) & F[0,inf] enter(g2)))"),
    ],
    "after fetching, each robot": [
        (O, "Robot 1 is to fetch ingredient 1 and robot 2 is to fetch ingredient 3; after fetching, each robot must "
            "return to the kitchen.", "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & "
                                       "F[0,inf] (enter(ingredients3, a2) & F[0,inf] enter(cooking_room, a2))"),
        (O, "Within 5 seconds, every ingredient must be gathered by someone; each gatherer must then go back to the kitchen.",
         each("any(F[0,5] (enter(ingredients{i}) & F[0,inf] enter(cooking_room)))", 1, 5)),
    ],
    "an example that ends with 'and so on'": [
        (C, "so there's five doors and five keys here. Never go into a door before its key (door 2 needs key 2 and so on).",
         KEYS_ALL),
    ],
    "'and that' before a new subject": [
        (H, "Never go in the kitchen, and that it stays 3 seconds in the pink room.",
         "G[0,inf] not_enter(kitchen) & F[0,inf] G[0,3] enter(bedroom)"),
    ],
    "a heading over a clause with its own subject": [
        (C, "the doors: it has to grab key 1 before it goes into door 1.", "not_enter(door1) U[0,inf] enter(key1)"),
        (O, "ingredients: robot 1 fetches ingredient 1.", "F[0,inf] enter(ingredients1, a1)"),
        (C, "doors: never enter them.", each("G[0,inf] not_enter(door{i})", 1, 6)),
    ],
    "an exception said as a need": [
        (H, "Visit all the rooms, but it is not needed for the bedrooms.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(restroom2) & F[0,inf] enter(living_room) & "
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom) & F[0,inf] enter(dining_room)"),
    ],
    "not X yet, Y first": [
        (H, "don't enter the kitchen yet, visit the gym first, and after that go to the kitchen.",
         "not_enter(kitchen) U[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
    ],
    "a gapped 'out of'": [
        (C, "Staying out of door 1 until key 1 has been entered and out of door 2 until key 2 has been entered, reach goal 1.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & F[0,inf] enter(goal1)"),
    ],
    "a fronted follow-up of each event": [
        (R, "Reaching a transmitter within 2 seconds after each observation, someone must observe every spot.",
         each(f"any(F[0,inf] (enter(o{{i}}) & F[0,2] {TX}))", 1, 5)),
    ],
    "any assignment, and a return without a deadline": [
        (W, "With any assignment of robots you like, goals 1 and 2 each get reached by some robot.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2))"),
        (O, "Every ingredient must be fetched by someone, and whoever fetches one goes back to the kitchen afterwards; "
            "the trip back can take longer.", each("any(F[0,inf] (enter(ingredients{i}) & F[0,inf] enter(cooking_room)))", 1, 5)),
        (O, "Make sure every ingredient is collected by someone, and that whichever robot collects an ingredient then "
            "returns to the kitchen.", each("any(F[0,inf] (enter(ingredients{i}) & F[0,inf] enter(cooking_room)))", 1, 5)),
    ],
    "a verbless last stop 'at the end' of a sequence": [
        (H, "First visit the gym, after that the kitchen, and the bedroom at the end.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)))"),
        (H, "Visit the gym, then the kitchen, and be in the bedroom at the end.",  # the robot ends at its goal point
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)))"),
        (H, "Visit the gym and the kitchen, and the bedroom at the end.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(bedroom)) & F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (C, "Visit key 1, and be in goal 1 at the end.",  # chip's robot has no goal point: it stays
         "F[0,inf] enter(key1) & F[0,inf] G[0,inf] enter(goal1)"),
    ],
    "any robot can do it": [
        (O, "every ingredient must be grabbed in the first 5 seconds (any robot can do it), and whoever grabs one goes back "
            "to the kitchen afterwards.", each("any(F[0,5] (enter(ingredients{i}) & F[0,inf] enter(cooking_room)))", 1, 5)),
    ],
    "finish in C closes a sequence": [
        (H, "Go to the gym, then the kitchen, and finish in the bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)))"),
        (H, "Finish in the kitchen.", "F[0,inf] enter(kitchen)"),
        (C, "Finish in goal 2.", "F[0,inf] G[0,inf] enter(goal2)"),
    ],
    "before ever entering, and off limits until": [
        (H, "Visit the gym before ever entering the kitchen.", "not_enter(kitchen) U[0,inf] enter(exercise_room)"),
        (H, "The kitchen stays off limits until the gym has been visited.", "not_enter(kitchen) U[0,inf] enter(exercise_room)"),
    ],
    "only after A may you enter B": [
        (H, "Only after the gym may you enter the kitchen.", "not_enter(kitchen) U[0,inf] enter(exercise_room)"),
        (C, "Only after key 2 may you enter door 2. Remain in goal 2 for 3 seconds.",
         "not_enter(door2) U[0,inf] enter(key2) & F[0,inf] G[0,3] enter(goal2)"),
    ],
    "until then at the front": [
        (H, "First the gym; until then, the kitchen is forbidden. Then go to the kitchen.",
         "not_enter(kitchen) U[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
    ],
    "later and no-go zones": [
        (H, "The kitchen must be reached within the first ten seconds, and the bedroom at some later point.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "Go to the kitchen. The living room is a no-go zone.", "F[0,inf] enter(kitchen) & G[0,inf] not_enter(living_room)"),
    ],
    "does the same with": [
        (O, "Robot 1 fetches ingredient 1 and brings it to the kitchen; robot 2 does the same with ingredient 4.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & "
         "F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
        (W, "Robot 1 goes to goal 1 and stays there; robot 2 does the same for goal 3.",
         "F[0,inf] G[0,inf] enter(g1, a1) & F[0,inf] G[0,inf] enter(g3, a2)"),
        (O, "Robot 1 fetches ingredient 1; robot 2 does the same.", "refuse:could not understand 'does_the_same'"),
    ],
    "plural numbered lists paired": [
        (C, "keys 1, 2 and 3 before doors 1, 2 and 3.", KEYS_1_3),
    ],
    "the observer, and after gathering each": [
        (R, "Each spot has to be observed; the observer must reach a transmitter no later than 2 seconds afterwards.",
         each(f"any(F[0,inf] (enter(o{{i}}) & F[0,2] {TX}))", 1, 5)),
        (O, "The first robot must gather ingredient 1, the second ingredient 4, and after gathering, each must return "
            "to the kitchen.", "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & "
                               "F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
    ],
    "each by some robot": [
        (O, "All ingredients must be collected, each by some robot.", each("any(F[0,inf] enter(ingredients{i}))", 1, 5)),
    ],
    "when you are done there is a sequence, not the end": [
        (H, "Go to the kitchen. When you are done, go to the bedroom.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "Go to the kitchen. When you're done there, head over to the bedroom.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
    ],
    "deadlines as nouns, routes, everywhere": [
        (H, "Kitchen (deadline 10 s), then dining room (no deadline).", "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "Go to the kitchen, with a deadline of 10 seconds.", "F[0,10] enter(kitchen)"),
        (O, "With a deadline of 5 seconds for each ingredient, some robot must fetch every ingredient.",
         "refuse:could not understand 'deadline'"),
        (H, "The route: the gym, the kitchen, the bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)))"),
        (H, "Go everywhere except the bedrooms and the restrooms.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(dining_room)"),
        (R, "Some rover observes each spot and then, within 2 seconds, reaches a transmitter.",
         each(f"any(F[0,inf] (enter(o{{i}}) & F[0,2] {TX}))", 1, 5)),
        (W, "Have robots reach all four goals; any robot may reach any goal.", SOME_GOAL),
    ],
    "a door needs its key": [
        (C, "Each door needs its key first.", KEYS_ALL),
        (C, "door 3 needs key 3.", "not_enter(door3) U[0,inf] enter(key3)"),
        (C, "the robot needs to reach goal 1.", "F[0,inf] enter(goal1)"),
    ],
    "each observation followed by a visit": [
        (R, "Rovers must observe all spots, each observation followed within 2 s by a transmitter.",
         each(f"any(F[0,inf] (enter(o{{i}}) & F[0,2] {TX}))", 1, 5)),
        (R, "Every spot is observed; each observation is followed by a transmitter visit within 2 s by the same rover.",
         each(f"any(F[0,inf] (enter(o{{i}}) & F[0,2] {TX}))", 1, 5)),
    ],
    "the end of time": [
        (W, "The final configuration must have a robot in each goal.", SOME_GOAL_AT_END),
        (W, "by the time we're done, every goal should have a robot in it", SOME_GOAL_AT_END),
        (W, "send some robot to each goal and have it stay there until the end.", SOME_GOAL_AT_END),
        (W, "When time runs out, every goal must have a robot in it.", SOME_GOAL_AT_END),
        (W, "At the final time, every goal is occupied by a robot.", SOME_GOAL_AT_END),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
