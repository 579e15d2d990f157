"""Round-10 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import C, H, O, R, W, Rows, check_row, each, parametrized

THEN = "F[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"
SEQ = "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"
KEYS = ("not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & "
        "not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & "
        "not_enter(door5) U[0,inf] enter(key5)")

CONSTRUCTS: Rows = {
    "the place before a passive verb is its subject": [
        (H, "The gym must be entered and the kitchen be visited after it.", THEN),
        (H, "The gym must be entered by time 20 and the kitchen be visited after that.",
         "F[0,20] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
    ],
    "'follows' orders the visit it is said of": [
        (H, "Enter the gym, and a visit to the kitchen follows it.", THEN),
        (H, "The gym first; the kitchen follows at any later moment.", THEN),
        (H, "A visit to the kitchen is to follow a visit to the gym.", THEN),
        (H, "The gym must be entered within 10 s, and a visit to the kitchen is to follow.",
         "F[0,10] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
        (H, "The gym, as follows: the kitchen.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
    ],
    "a verb of order the translator cannot place is never skipped": [
        (H, "The kitchen, the gym succeeding it.", "refuse:could not tell what 'succeeding' puts in order"),
    ],
    "a count that restates the places named beside it": [
        (H, "Visit three rooms in strict sequence: first the gym, next the living room, lastly the master bedroom.", SEQ),
        (H, "Go first to one of two rooms, the kitchen or the dining room, then to the bedroom.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "2 stops: the gym and the kitchen.", "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
        (C, "Each key before its door (5 of em).", KEYS),
        (C, "Keys before their doors, all 5 of them.", KEYS),
        (H, "Call upon three locations, namely the gym, the kitchen and the bedroom.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen) & F[0,inf] enter(bedroom)"),
        (H, "Visit three rooms: the gym and the kitchen.", "refuse:'three rooms' means 3 regions but 8 match"),
        (C, "Each key before its door (4 of em).", "refuse:'4' means 4 regions but 12 match"),
    ],
    "an event said again as 'that' keeps its mark": [
        (C, "Key 2 must be entered, and door 2 must not be entered until that has happened.", "not_enter(door2) U[0,inf] enter(key2)"),
        (C, "Visit key 2; door 2 is not entered before that happens.", "not_enter(door2) U[0,inf] enter(key2)"),
        (C, "Visit key 2, and stay out of door 2 until it has done so.", "not_enter(door2) U[0,inf] enter(key2)"),
    ],
    "a place said to stay unentered": [
        (C, "Door 2 stays unentered until key 2 has been entered.", "not_enter(door2) U[0,inf] enter(key2)"),
        (C, "door2 untouched until key2", "not_enter(door2) U[0,inf] enter(key2)"),
        (C, "Key 2, and door 2 barred until then.", "not_enter(door2) U[0,inf] enter(key2)"),
    ],
    "index notation: subscripts, listed values, signs of logic, names split by a slash": [
        (C, "key_i before door_i, i=1..2.", "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2)"),
        (C, "Key i before door i for i = 1, 2, and never touch a wall.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2)"),
        (C, "Key i before door i for i = 1, 3.", "refuse:could not understand '='"),
        (R, "∀ o_i: some rover, then a transmitter.", "refuse:could not understand 'o_i'"),
        (H, "{kitchen ∨ dining room} first → bedroom later.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (R, "o1 then t1/t2 within 2 s, by some rover.", "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2))))"),
    ],
    "a 'first' cut off by brackets ends the clause before it": [
        (H, "(kitchen or dining room) first, then the bedroom.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
    ],
    "a free choice said with a constraint's verb or about what is chosen": [
        (H, "Visit the gym and the kitchen. No particular order is imposed.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
        (H, "Visit the gym and the kitchen; no sequence is prescribed.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
        (H, "Visit the gym and the kitchen, though you are free to choose the order in which you visit them.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
        (H, "hit the gym and the kitchen, whatever order works", "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
        (H, "Visit the gym and the kitchen, in whichever order you visit the bedroom.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen) & F[0,inf] enter(bedroom)"),
        (W, "g1 and g2 are visited, it not mattering which robot visits which goal.", each("any(F[0,inf] enter(g{i}))", 1, 3)),
        (W, "g1 and g2 get a robot each; which robot ends up in which goal is not specified.",
         each("any(F[0,inf] enter(g{i}))", 1, 3)),
        (W, "g1 and g2 get a robot each. don't care who ends up where", each("any(F[0,inf] enter(g{i}))", 1, 3)),
    ],
    "an end state said as 'until the end' or 'eventually always'": [
        (W, "Every goal has a robot in it, staying there until the end.", each("any(F[0,inf] G[0,inf] enter(g{i}))", 1, 5)),
        (W, "eventually always: each goal has a robot.", each("any(F[0,inf] G[0,inf] enter(g{i}))", 1, 5)),
        (W, "End state: g1, g2, g3, g4 each occupied by a robot.", each("any(F[0,inf] G[0,inf] enter(g{i}))", 1, 5)),
    ],
    "a list of names before 'each' is one list": [
        (W, "g1, g2, g3 each visited by a robot.", each("any(F[0,inf] enter(g{i}))", 1, 4)),
    ],
    "a kind of place before a noun the scene has none of": [
        (W, "every one of the 4 blue goal spots gets a robot for good", each("any(F[0,inf] G[0,inf] enter(g{i}))", 1, 5)),
    ],
    "ornate lead-ins, destinations and verbs of avoidance": [
        (H, "Never enter the gym; subject to that restriction, visit the kitchen.",
         "G[0,inf] not_enter(exercise_room) & F[0,inf] enter(kitchen)"),
        (H, "Visit the kitchen, all while keeping entirely clear of the gym.",
         "F[0,inf] enter(kitchen) & G[0,inf] not_enter(exercise_room)"),
        (H, "Visit the kitchen and refrain, without exception, from entering the gym.",
         "F[0,inf] enter(kitchen) & G[0,inf] not_enter(exercise_room)"),
        (H, "The kitchen is your eventual destination; before reaching it, visit the gym.", THEN),
        (H, "If you are to succeed, visit the kitchen; please plan your route accordingly.", "F[0,inf] enter(kitchen)"),
    ],
    "a subject before 'first' goes with its verb": [
        (H, "At no point may the robot enter the gym; it should first visit the kitchen, then the bedroom.",
         "G[0,inf] not_enter(exercise_room) & F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
    ],
    "a stay said after a visit that a 'before' clause follows": [
        (H, "Before reaching the kitchen, go to the gym and stay there for 5 seconds.",
         "F[0,inf] (G[0,5] enter(exercise_room) & F[0,inf] enter(kitchen))"),
        (H, "Go to the gym, then the kitchen, and stay there 3 s.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] G[0,3] enter(kitchen))"),
    ],
    "a misspelling by the scene's places": [
        (C, "Enter each key before its dor, and never tuoch a wal.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] enter(key3)"
         " & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5)"),
        (O, "Each of the four ingrediants has to be picked up by some robot.", each("any(F[0,inf] enter(ingredients{i}))", 1, 5)),
        (H, "Go to the kitchen and then to the bdx.", "refuse:could not understand 'bdx' after 'the'"),
    ],
    "an unknown noun where the place of a task clause should be is never skipped": [
        (O, "Each of the four ingredoxes has to be picked up by some robot.", "refuse:could not understand 'ingredoxes' after 'the'"),
        (H, "At some moment of the run, visit the kitchen.", "F[0,inf] enter(kitchen)"),
    ],
    "two orders that share a visit are one route": [
        (H, "Call at the gym before the living room, and at the living room before the master bedroom.", SEQ),
        (O, "Some robot visits ingredients1 then the cooking room; some robot visits the cooking room then ingredients2.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(cooking_room) & F[0,inf] enter(ingredients2)))"),
    ],
    "a list said with commas only, then its last item, is a sequence; 'that order'": [
        (H, "Gym, living room, then master bedroom.", SEQ),
        (H, "Visit the gym and the living room, then the master bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(master_bedroom)) & "
         "F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom))"),
        (H, "room6, room5, room3 - that order.", SEQ),
    ],
    "permanence said apart from its clause": [
        (W, "Final: every goal occupied, any robot, permanently.", each("any(F[0,inf] G[0,inf] enter(g{i}))", 1, 5)),
        (W, "Eventually and forever: some robot in each goal.", each("any(F[0,inf] G[0,inf] enter(g{i}))", 1, 5)),
    ],
    "numbered pairs said after a first pair in full": [
        (W, "robot 1 to goal 1, 2 to 2, 3 to 3. easy", "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3)"),
        (W, "robot 1 goes to goal 1, 2 to goal 3 and 3 to 2", "F[0,inf] enter(g1, a1) & F[0,inf] enter(g3, a2) & F[0,inf] enter(g2, a3)"),
        (W, "Each robot reaches its own goal, so 1 to 1, 2 to 2, 3 to 3, 4 to 4.",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
    ],
    "a robot's kind before its name is in apposition": [
        (W, "Robot a1 is to reach goal g1, a2 goal g2.", "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2)"),
        (O, "Agent a2 visits ingredients4, then the cooking room.",
         "F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
    ],
    "'or' between two tasks": [
        (H, "Go to the kitchen or go to the dining room, then go to the bedroom.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "Go to the kitchen or either to the dining room, and after go to bedroom.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "Visit the kitchen or avoid the gym.", "refuse:'or' between two tasks cannot be read"),
    ],
    "a place said before the verb it is the object of": [
        (H, "Visit the kitchen, the dining room never go.", "F[0,inf] enter(kitchen) & G[0,inf] not_enter(dining_room)"),
        (H, "Visit the kitchen. The gym, not enter it at any time.",
         "F[0,inf] enter(kitchen) & G[0,inf] not_enter(exercise_room)"),
    ],
    "a list said before a clause about 'it' is not a sequence": [
        (R, "For each of o1 and o2, some rover should visit it and then, within two seconds, arrive at t1.",
         "any(F[0,inf] (enter(o1) & F[0,2] enter(t1))) & any(F[0,inf] (enter(o2) & F[0,2] enter(t1)))"),
    ],
    "'has N s to' is a deadline; the event of 'whoever' keeps its verb": [
        (R, "o1 and o2 observed by some rover, and whoever looks has 2 secs to get to t1.",
         "any(F[0,inf] (enter(o1) & F[0,2] enter(t1))) & any(F[0,inf] (enter(o2) & F[0,2] enter(t1)))"),
        (R, "Observe o1, and whoever peeks must reach t1 within 2 s.", "refuse:could not understand 'peeks'"),
    ],
    "casual contact verbs, 'stay ther', 'key before door every time'": [
        (C, "Key 1 before door 1, and don't bump the walls.", "not_enter(door1) U[0,inf] enter(key1)"),
        (H, "Go to the gym and stay ther for 5 seconds.", "F[0,inf] G[0,5] enter(exercise_room)"),
        (C, "Both goals, key before door every time.", "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & " + KEYS),
    ],
    "bare plurals of kinds numbered alike go by number": [
        (C, "Both goals; keys before doors.", "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & " + KEYS),
        (C, "Both goals; do not enter any door until you have all the keys.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & " + " & ".join(
             f"(not_enter(door1) & not_enter(door2) & not_enter(door3) & not_enter(door4) & not_enter(door5)) U[0,inf] enter(key{i})"
             for i in range(1, 6))),
    ],
    "what is transmitted is not a place; the robot named by its deed": [
        (R, "Observe o1 and then transmit it from t1 within 2 s.", "any(F[0,inf] (enter(o1) & F[0,2] enter(t1)))"),
        (R, "Observe o1 and then beam it from t1 within 2 s, whoever does it.", "any(F[0,inf] (enter(o1) & F[0,2] enter(t1)))"),
        (R, "o1 and o2 are observed, and the rover observing a given spot transmits from t1 within 2 s.",
         "any(F[0,inf] (enter(o1) & F[0,2] enter(t1))) & any(F[0,inf] (enter(o2) & F[0,2] enter(t1)))"),
        (R, "o1 is observed, and the observing rover then reaches t1 within 2 s.", "any(F[0,inf] (enter(o1) & F[0,2] enter(t1)))"),
    ],
    "'making its way', a plural counted after 'the' and a number, a route a named robot makes": [
        (O, "ingredients1 is visited by some robot, with that same robot then making its way to the cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room)))"),
        (R, "Every observation spot in the four quadrants gets a visit.", "refuse:could not understand 'quadrants' after 'four'"),
        (R, "Every observation spot in the four corners gets a visit.",  # round 15: the scene has four, so they restate it
         "any(F[0,inf] enter(o1)) & any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3)) & any(F[0,inf] enter(o4))"),
        (O, "Robot 2 retrieves ingredient four and robot 1 ingredient one, with both of them then making their way to the cooking room.",
         "F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2)) & "
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1))"),
    ],
    "'get' before places and what is done to them; a deadline after a lead-in of fillers": [
        (O, "get ingredients 1 and 2 picked up within 5 seconds by some robot.",
         "any(F[0,5] enter(ingredients1)) & any(F[0,5] enter(ingredients2))"),
        (O, "Please ensure that, no later than 5 seconds into the task, ingredient 1 has been picked up by some robot; "
            "the robot that picked up a given ingredient should then proceed to the cooking room.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room)))"),
    ],
    "'may' without 'only' asks politely; 'the following' places; the robot of an earlier deed": [
        (H, "Reach the gym within 10 s; once there, you may proceed at your leisure to the kitchen.",
         "F[0,10] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
        (H, "You may enter the kitchen only after the gym.", "not_enter(kitchen) U[0,inf] enter(exercise_room)"),
        (H, "Visit each of the following rooms in any order: the gym and the kitchen.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
        (O, "Some robot collects ingredients1, but a robot that has collected one must then go to the cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room)))"),
        (R, "o2 and o3 each visited by some rover, possibly different ones.", "any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3))"),
    ],
    "an aside between dashes; a visit said as the way to do what the verb before says": [
        (R, "o1 observed by some rover, the data transmitted - by reaching t1 - within 2 s.",
         "any(F[0,inf] (enter(o1) & F[0,2] enter(t1)))"),
        (R, "Every rover kept topped up by visiting c1 at least every 4 seconds.", "all(G[0,inf] F[0,4] enter(c1))"),
    ],
    "'take X' without a destination is a pick-up": [
        (C, "Go to both goals and take the five keys.", "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & "
         + " & ".join(f"F[0,inf] enter(key{i})" for i in range(1, 6))),
        (O, "Some robot takes ingredient 1 to the cooking room.", "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room)))"),
    ],
    "verbs of assignment": [
        (O, "Agent a1 is assigned ingredient 1 and agent a2 is assigned ingredient 4.",
         "F[0,inf] enter(ingredients1, a1) & F[0,inf] enter(ingredients4, a2)"),
        (O, "Assign the first robot to ingredients1.", "F[0,inf] enter(ingredients1, a1)"),
        (W, "Each robot is assigned the goal bearing its own number: robot 1 must reach goal 1 and robot 2 goal 2.",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
    ],
    "the initials of a region's phrase of two or more words": [
        (H, "LR off-limits till the gym is reached; LR after that.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (O, "Some robot: ingredients1, then CR.", "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room)))"),
    ],
    "exceptions said as a description then its places, 'but not X and not Y', 'but X you need not visit'": [
        (H, "Stop by every room that is neither a bedroom nor a restroom, namely the kitchen, living room, exercise room and dining room.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(dining_room)"),
        (H, "Visit all the rooms but not the bedrooms and not the restrooms.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(dining_room)"),
        (H, "Please visit all the rooms, but the bedrooms and the restrooms you not need to visit.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(dining_room)"),
        (H, "visit all the rooms except bedrooms and bathrooms, u dont have to do those",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(dining_room)"),
    ],
    "ornate frames: 'encompasses', 'twofold: first, A; second, B', 'X = off limits'": [
        (C, "Your mission encompasses both goals.", "F[0,inf] enter(goal1) & F[0,inf] enter(goal2)"),
        (H, "Your objective is twofold: first, call at the kitchen; second, the gym must remain off-limits.",
         "F[0,inf] enter(kitchen) & G[0,inf] not_enter(exercise_room)"),
        (H, "kitchen first, dining room = off limits", "F[0,inf] enter(kitchen) & G[0,inf] not_enter(dining_room)"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
