"""Round-17 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import C, H, O, R, W, Rows, check_row, parametrized

C2, C3 = "chip-env2", "chip-env3"

CONSTRUCTS: Rows = {
    "an avoidance said with 'remains', cut at a comma before a visit, is not joined to that visit "
    "('Ensuring that the living room remains off-limits at all times, navigate to the kitchen' had "
    "avoided the kitchen and stayed in the living room: a wrong answer); a stay verb right before an "
    "avoidance only links it": [
        (H, "Ensuring that the living room remains off-limits at all times, go to the kitchen and afterwards to "
            "the bedroom.",
         "G[0,inf] not_enter(living_room) & F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "Making sure the dining room stays strictly forbidden, head to the yellow restroom.",
         "G[0,inf] not_enter(dining_room) & F[0,inf] enter(restroom)"),
    ],
    "a stay to the end that another visit follows is refused ('hold in the red restroom. Master bedroom "
    "next.' was unsatisfiable); 'hold inside 5 s' is a stay of 5 s": [
        (H, "Red restroom: hold inside 5 s. Master bedroom next.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "stay in the kitchen, then go to the bedroom",
         "refuse:'stay in the kitchen then go to the bedroom': it stays in the kitchen"),
        (H, "go to the kitchen and dwell there inside 3 seconds, then the bedroom",
         "F[0,inf] (G[0,3] enter(kitchen) & F[0,inf] enter(bedroom))"),
    ],
    "'the following must hold for each ...' is a frame ('hold' had become a stay to the end)": [
        (O, "The following must hold for each of the four ingredients: some robot enters it and later that same "
            "robot reaches the cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] "
         "(enter(ingredients2) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
    ],
    "'only after A may you enter B, and then you should enter it': 'it' is B (it had been read as A, and "
    "the visit of B dropped); 'at that point' is 'then'": [
        (H, "Only after a visit to the exercise room may you enter the living room, and at that point you should "
            "indeed enter it.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "go to the kitchen; at that point head to the bedroom",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
    ],
    "'the pink bedroom, not the green master bedroom' only says which bedroom (it had also avoided the "
    "master bedroom)": [
        (H, "After the kitchen, continue on to the pink-coloured bedroom, not the green master bedroom.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
    ],
    "an order said in a sentence of its own ('Strictly that sequence.') orders the list before it (it "
    "had been dropped); with no list or order said before it, it is refused": [
        (H, "Small blue room, big blue room, green room. Strictly that sequence.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "visit the kitchen; visit the bedroom. in that order.",
         "refuse:'in this order': the order it keeps is not a list said before it; say"),
        (H, "blue rooms x2 + the yellow one. order: any",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
    ],
    "places that 'may be skipped' are left out of a quantified visit; an unknown inflection of a verb of "
    "exception or avoidance ('skipped') is never skipped; a list whose last item starts with 'both' "
    "keeps its predicate": [
        (H, "visit every room; the bedroom, the master bedroom and both restrooms may be skipped.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
        (H, "visit every room; the bedroom gets omitted.",
         "refuse:could not understand 'omitted', which may negate what it is about;"),
    ],
    "'bring it to that same red room': a destination after 'to' (it had been a pick-up, and the delivery "
    "dropped); a verb phrase with no subject after a named robot's clause is that robot's": [
        (O, "robot 1 picks up ingredient 1 and carries it to the cooking room, and robot 2 picks up ingredient 4 "
            "and brings it to that same red room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] "
         "(enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
        (O, "robot 1 picks up ingredient 1 and goes to the cooking room.",
         "F[0,inf] enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)"),
    ],
    "', after every one go to the cooking room' is 'afterwards every robot'; 'every one goes' is every "
    "robot, not a period of one second": [
        (O, "robot 1 takes ingredient 1 and robot 2 takes ingredient 4, after every one go to the cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] "
         "(enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
        (O, "robot 1 takes ingredient 1 and robot 2 takes ingredient 4, afterwards every one goes to the cooking "
            "room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] "
         "(enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
    ],
    "a pairing's pairs said one by one after it ('each key before its door, key 1 for door 1 and so on "
    "up to 5') restate it (they had been read as a guard of every key and door)": [
        (C, "reach goal 1. grab each key before going through its door, key 1 for door 1 and so on up to 5.",
         "F[0,inf] enter(goal1) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] "
         "enter(key2) & not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & "
         "not_enter(door5) U[0,inf] enter(key5)"),
        (C, "no door may be entered before its key: door 1 waits on key 1, door 2 on key 2, door 3 on key 3, "
            "door 4 on key 4 and door 5 on key 5. reach goal 2.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) "
         "U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] "
         "enter(key5) & F[0,inf] enter(goal2)"),
    ],
    "'then, within a two-second window, enter ...': the time is the next visit's (it had been given to "
    "the visit before); '; transmitter within 2 s each' after a list follows each of its visits": [
        (R, "for every observation spot, some rover must enter it and then, within a two-second window, enter t1.",
         "any(F[0,inf] (enter(o1) & F[0,2] enter(t1))) & any(F[0,inf] (enter(o2) & F[0,2] enter(t1))) & "
         "any(F[0,inf] (enter(o3) & F[0,2] enter(t1))) & any(F[0,inf] (enter(o4) & F[0,2] enter(t1)))"),
        (R, "o1-o4 observed; transmitter within 2 s each.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
    ],
    "'a1 to g1 up to a4 to g4' is the pairs in between too (it had sent a1 to g4)": [
        (W, "everyone goes to their own numbered goal, a1 to g1 up to a4 to g4",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
    ],
    "a 'before' clause of two numbered places and no verb, after one said in full, is that one again "
    "with its verbs left out ('prior to door 2 key 2' had dropped door 2's guard: a wrong answer)": [
        (C2, "Prior to passing through door 1 you must have touched key 1, prior to door 2 key 2, and prior to "
             "door 3 key 3.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) "
         "U[0,inf] enter(key3)"),
    ],
    "'the second robot same but with ingredient 4' says the clause before again (it had dropped the "
    "second delivery)": [
        (O, "the first robot goes to ingredient 1 and then to the cooking room; the second robot same but with "
            "ingredient 4.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] "
         "(enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
    ],
    "'after 5 seconds spent in X' is a stay in X (it had become a visit after 5 s that stays to the end)": [
        (H, "after 5 seconds spent in the kitchen, go to the bedroom",
         "F[0,inf] (G[0,5] enter(kitchen) & F[0,inf] enter(bedroom))"),
    ],
    "'whichever robot enters it is then to proceed to X' goes on from that visit (it had lost the link)": [
        (O, "every ingredient is entered by some robot within 5 s; whichever robot enters it is then to proceed "
            "to the cooking room.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) "
         "& F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) "
         "& any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
    ],
    "a count aside that restates a kind said with 'each' ('(all five keys)') goes; a pairing then every "
    "place of its kind goes; a pairing listed beside places of its own kind is refused (each had made "
    "every door wait for every key)": [
        (C, "reach goal 1, and pick up each key before going through the matching door (all five keys).",
         "F[0,inf] enter(goal1) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] "
         "enter(key2) & not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & "
         "not_enter(door5) U[0,inf] enter(key5)"),
        (C3, "keep out of each door until you've been in its key (keys 1 to 7)",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) "
         "U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] "
         "enter(key5) & not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) U[0,inf] enter(key7)"),
        (C3, "keep out of each door until you've been in its key (keys 1 to 6)",
         "refuse:'its key , keys 1 and 2 and 3 and 4 and 5 and 6' lists a place that"),
    ],
    "'every rover remains within four seconds of its next recharge' is a recharge every 4 s (the "
    "recharge had become a visit after the transmitter)": [
        (R, "visit o1; every rover remains, at all times, within four seconds of its next recharge.",
         "any(F[0,inf] enter(o1)) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
    ],
    "'with each goal reached by at least one robot' is each goal by some robot; a place said twice in "
    "one clause is one place (one robot had been sent to all four goals)": [
        (W, "collectively, the robots reach every goal, with each goal reached by at least one robot.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
    ],
    "a list after a leading 'at the end' keeps its predicate for every item (goals 3 and 4 had lost the stay)": [
        (W, "At the end, goal 1, goal 2, goal 3 and goal 4 must each have a robot inside.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] "
         "enter(g3)) & any(F[0,inf] G[0,inf] enter(g4))"),
    ],
    "a word right before a plural kind restricts it ('the upstairs rooms' had been every room), unless "
    "the places follow ('the common areas, A, B and C')": [
        (H, "visit the upstairs rooms",
         "refuse:could not understand 'upstairs', which says which of them: name the"),
        (H, "cover the common areas, the kitchen, the dining room and the living room, each of which must be "
            "entered.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(dining_room) & F[0,inf] enter(living_room)"),
    ],
    "frames: 'please satisfy these requirements:', 'guide the robot, ..., through the maze so that', "
    "'arrange the robots such that'; numbered items under such a frame are separate conditions": [
        (C3, "Please satisfy these requirements: 1. Reach goal 1. 2. Reach goal 2.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2)"),
        (C2, "Guide the robot, which starts next to key 1, through the maze so that goal 1 is visited.",
         "F[0,inf] enter(goal1)"),
        (W, "Arrange the robots such that, eventually, each goal has a robot sitting in it permanently.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] "
         "enter(g3)) & any(F[0,inf] G[0,inf] enter(g4))"),
    ],
    "'all three' that counts the places named before it, and 'all three of the following', restate them; "
    "'room x1' is one room": [
        (H, "Visit the kitchen, the gym, the bedroom. All three, in any order.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room) & F[0,inf] enter(bedroom)"),
        (H, "Go to the gym before the kitchen, and to the kitchen before the bedroom, visiting all three.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)))"),
        (H, "call at all three of the following rooms: the kitchen, the gym and the bedroom.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room) & F[0,inf] enter(bedroom)"),
        (H, "Blue rooms x2, yellow room x1.",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
    ],
    "words about ordering are never skipped ('with a strict ordering'); 'no ordering constraint "
    "whatsoever', 'any ordering will do' and 'no constraint on their ordering' are any order": [
        (H, "visit the kitchen and the gym, no ordering constraint whatsoever",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room)"),
        (H, "visit the kitchen and the gym; any ordering will do",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room)"),
        (H, "visit the kitchen and the gym with a strict ordering",
         "refuse:could not tell what 'strict ordering' says about the order; say 'in"),
    ],
    "'door 2 is off until key 2', 'doors stay off-limits till their keys', ', and there are seven of each'": [
        (C2, "door 2 is off until you get key 2; reach goal 1",
         "not_enter(door2) U[0,inf] enter(key2) & F[0,inf] enter(goal1)"),
        (C3, "Doors stay off-limits till you've hit their keys, and there are seven of each.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) "
         "U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] "
         "enter(key5) & not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) U[0,inf] enter(key7)"),
    ],
    "an index letter's range in brackets ('key i before door i (1-7)'); not after 'for each ingredient i'": [
        (C3, "Key i before door i (1-7).",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) "
         "U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] "
         "enter(key5) & not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) U[0,inf] enter(key7)"),
    ],
    "'befor'; a pairing then every place of a kind said with 'each' ('each key before its door (keys 1-5)')": [
        (C, "enter each key befor its door (keys 1-5)",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) "
         "U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5)"),
    ],
    "'; second,', 'until this the ...', 'between you', 'whichever robot performed a given pickup'": [
        (H, "first, get to the kitchen; second, once you have been there, go to the dining room.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "First the gym, and until this the kitchen is not allowed. Then go to the kitchen.",
         "not_enter(kitchen) U[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
        (O, "Grab all four ingredients within 5 seconds between you, and whoever gets one takes it to the "
            "cooking room.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) "
         "& F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) "
         "& any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "ingredients 1 and 2 are each collected by some robot, with whichever robot performed a given pickup "
            "then returning to the cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] "
         "(enter(ingredients2) & F[0,inf] enter(cooking_room)))"),
    ],
    "'by the end, X has been entered' is a visit, not a stay at the end; 'regardless of assignment', "
    "'pairing fixed, no swaps:', 'from the leftmost to the rightmost', 'once in place'": [
        (W, "By the end of the run, every goal has been entered by some robot, regardless of assignment.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
        (W, "By the end of the run, every goal must hold a robot.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] "
         "enter(g3)) & any(F[0,inf] G[0,inf] enter(g4))"),
        (W, "Pairing fixed, no swaps: robot 1 to goal 1, robot 2 to goal 2, robot 3 to goal 3, robot 4 to goal 4.",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
        (W, "all four goals, from the leftmost to the rightmost, must each be visited by some robot.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
        (W, "every goal must be held by some robot, which, once in place, does not leave again.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] "
         "enter(g3)) & any(F[0,inf] G[0,inf] enter(g4))"),
    ],
    "'for doors 1 to 5, ... that red door' binds the doors one by one ('that red door' had been "
    "ambiguous); a pronoun after a verb of passing is the door, not the key just named": [
        (C, "For every door from 1 through 5, enter the matching key before passing through that red door.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) "
         "U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5)"),
        (C, "for each door, enter its key before going through it",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) "
         "U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5)"),
    ],
    "a verb of staying with 'out of' / 'away from' / 'clear of' before its place is an avoidance ('stay "
    "the heck out of the living room' had stayed in it: a wrong answer)": [
        (H, "visit the gym and stay the heck out of the living room",
         "F[0,inf] enter(exercise_room) & G[0,inf] not_enter(living_room)"),
    ],
    "'not only ... but' is no negation ('the living room not only becomes permissible but must be "
    "entered' had avoided it)": [
        (H, "the kitchen is forbidden until the gym has been visited; after that the kitchen not only becomes "
            "permissible but must be entered.",
         "not_enter(kitchen) U[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
    ],
    "'everything that is not a bedroom' is every place but the bedrooms; a pronoun of places is never "
    "skipped ('visit everything that is not a bedroom' had avoided the bedrooms and visited nothing)": [
        (H, "everything that isn't a bedroom or a bathroom, hit it once",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
        (H, "visit everything",
         "refuse:could not understand 'everything'; name the places, or say 'every"),
        (H, "visit the gym before having anything to do with the kitchen",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
    ],
    "STL's 'U' between a negated place and a place is 'until' ('\u00acdoor2 U key2' had read 'U' as 'you'), "
    "also with an index letter and a range ('\u2200i\u22081..3: \u00acdoor_i U key_i' had guarded every door)": [
        (C2, "goal 1. \u00acdoor2 U key2.",
         "F[0,inf] enter(goal1) & not_enter(door2) U[0,inf] enter(key2)"),
        (C, "\u2200i\u22081..3: \u00acdoor_i U key_i; reach goal1",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) "
         "U[0,inf] enter(key3) & F[0,inf] enter(goal1)"),
        (C, "for each i from 1 to 5, refrain from entering door i until key i has been reached",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) "
         "U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5)"),
    ],
    "'prior to that (collection)' is 'beforehand' (it had been dropped: the door avoided for good)": [
        (C2, "collect key 2, and do not enter door 2 prior to that collection",
         "not_enter(door2) U[0,inf] enter(key2)"),
        (C2, "collect key 2, and do not enter door 2 prior to this",
         "not_enter(door2) U[0,inf] enter(key2)"),
    ],
    "'once that vigil is over', 'at leisure', ', into which you must not wander beforehand'": [
        (H, "linger for five seconds in the red restroom, and once that vigil is over, call upon the master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "within 10 s, the kitchen; afterwards, at leisure, the dining room",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "exercise room first, and only then the living room, into which you must not wander beforehand",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
    ],
    "'the smaller' after a description is the smaller of those ('the larger of the two blue rooms, then "
    "the smaller' had gone to the dining room)": [
        (H, "visit the larger of the two blue rooms, then the smaller",
         "F[0,inf] (enter(living_room) & F[0,inf] enter(exercise_room))"),
    ],
    "'Robot 1, same deal but with ingredient 1'; 'whoever does has 2 s to'; ', within 2 s of observing'; "
    "', the upper-left and lower-right squares respectively,'; 'after you grab yours,'": [
        (O, "Robot 2, go get ingredient 4 then hit the cooking room. Robot 1, same deal but with ingredient 1.",
         "F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2)) & F[0,inf] "
         "(enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1))"),
        (R, "some rover observes each of o1 and o2, and whoever does has 2 secs to get to a transmitter",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2))))"),
        (R, "o1 and o2, any rover. Then zip to a transmitter, either one, within 2 secs of observing.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2))))"),
        (R, "spots 2 and 3, the upper-left and lower-right blue squares respectively, must each be visited by "
            "some rover.",
         "any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3))"),
        (O, "a1 you've got ingredient 1, a2 you've got ingredient 4. after you grab yours, both of you head to "
            "the cooking room",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] "
         "(enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
    ],
    "'X your third stop, Y your second, Z your first' orders by the ordinals (they had been read as "
    "'then'); 'the other, smaller blue room'": [
        (H, "the master bedroom should be your third stop, the living room your second, and the exercise room "
            "your first.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "the master bedroom comes last; ahead of it, the living room; and before that, the other, smaller "
            "blue room.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
    ],
    "a list of places each visited by some robot, then 'and then that robot ...', goes on from each "
    "place (it had become one robot visiting them in sequence: a wrong answer)": [
        (R, "o1 and o2 are each observed by some rover, and then that rover must reach a transmitter within 2 s",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2))))"),
    ],
    "frames: 'the following must be achieved (, in any order):', 'your mission, should you accept it:', "
    "'the following conditions govern your route:', 'needless to say'; 'in order: (a) ... (b) ...' is a sequence": [
        (H, "The following must be achieved: first, the kitchen is to be reached; subsequently, the bedroom.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "The following must be achieved, in order: (a) an entry into the kitchen or into the dining room; "
            "(b) an entry into the pink bedroom.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "Your mission, should you accept it: reach the exercise room, then the living room.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "The following conditions govern your route: (1) the exercise room is to be reached; (2) the kitchen "
            "must never be entered.",
         "F[0,inf] enter(exercise_room) & G[0,inf] not_enter(kitchen)"),
        (C2, "reach goal 1; the walls, needless to say, must never be touched.",
         "F[0,inf] enter(goal1)"),
    ],
    "phrasings: 'it matters not in what order', 'which order, not important', 'mix em up', 'is not "
    "allow', 'when finish,', 'upon its completion', 'following that arrival', 'by the twentieth second', "
    "'(the others are not)', 'X you can skip', 'in this precise order shall the rooms be visited:', 'to "
    "each robot its own goal, numbered alike:', 'never departed', 'onse', '(the bedroom, not the red bathroom)'": [
        (H, "It matters not in what order, but the kitchen and the gym must both be reached.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room)"),
        (H, "Enter the red restroom and wait inside it five second. When finish, move to master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "Stay in the red restroom for five seconds; only upon its completion should you proceed to the "
            "master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "The kitchen must be reached within 10 s; following that arrival, the dining room is to be entered.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "By the twentieth second at the latest, be in the yellow restroom; then the kitchen.",
         "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen))"),
        (H, "Four rooms are required of you (the others are not): the kitchen, the living room, the exercise "
            "room and the dining room.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
        (H, "visit every room; bedrooms and bathrooms you can skip",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
        (H, "In this precise order shall the rooms be visited: first, the exercise room; second, the living "
            "room; third, the master bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (W, "To each robot its own goal, numbered alike: a1 is to reach g1, a2 is to reach g2, a3 is to reach "
            "g3, and a4 is to reach g4.",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
        (W, "every goal is filled by a robot that arrived at some point and thereafter never departed.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] "
         "enter(g3)) & any(F[0,inf] G[0,inf] enter(g4))"),
        (H, "find the pinkish room (the bedroom, not the red bathroom) and hang out in it for 3 secs.",
         "F[0,inf] G[0,3] enter(bedroom)"),
    ],
    "a description by a place beside or beneath another ('the pink bedroom next to the master bedroom') "
    "only says which ('next to' had been 'then', and the other place visited: a wrong answer); 'A and, "
    "within 2 s, B' is within 2 s of A": [
        (H, "visit the pink bedroom next to the master bedroom",
         "F[0,inf] enter(bedroom)"),
        (R, "for each observation spot, some rover enters it and, within two seconds, enters a transmitter",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
    ],
    "'without having first entered X' keeps out of X (it had been read as a visit of X first: a wrong "
    "answer); a clause of nothing but 'then' gives its link to the next ('second, that at some moment "
    "after this, the dining room be reached')": [
        (H, "reach the exercise room without having first strayed into the living room; thereafter, proceed into "
            "that living room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "first, that the kitchen be reached within ten seconds; second, that at some moment after this, the "
            "dining room be reached as well.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
    ],
    "frames and words: 'be it known that', 'four in number', 'your call, just do one', 'two deliveries "
    "are expected:', 'until time 20 you reach', 'no later than second five', 'seconds of the run', 'a) "
    "... b) ...', 'the following assignment must be carried out:', 'rooms 1,5,6,8', 'start to finish', "
    "'lol', 'scoop up'": [
        (C2, "every goal, four in number, must be visited, and no door entered before its own key.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & "
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) "
         "U[0,inf] enter(key3)"),
        (H, "Kitchen or dining room, your call, just do one. Then the pink bedroom.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (O, "Two deliveries are expected: robot 1 takes ingredient 1 to the cooking room; robot 2 takes "
            "ingredient 4 to the cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] "
         "(enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
        (H, "Until time 20 you reach the yellow toilet, later you visit kitchen.",
         "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen))"),
        (O, "for each ingredient, some agent enters it no later than second five, and that same agent then "
            "reaches the cooking room.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) "
         "& F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) "
         "& any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (H, "The following must be achieved: a) the smaller blue room is to be entered; b) subsequently, the "
            "larger blue room.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (W, "The following assignment must be carried out: robot 4 \u2192 goal 4; robot 3 \u2192 goal 3; robot 2 \u2192 goal 2; "
            "robot 1 \u2192 goal 1.",
         "F[0,inf] enter(g4, a4) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g1, a1)"),
        (H, "rooms 1,5,6,8: each at least once, order free",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
        (H, "the living room is a no-go zone start to finish, lol; visit the kitchen.",
         "G[0,inf] not_enter(living_room) & F[0,inf] enter(kitchen)"),
        (O, "Five seconds to scoop up every ingredient between you two. Then whoever grabbed stuff goes to the "
            "cooking room.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) "
         "& F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) "
         "& any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
    ],
    "'before it you do not enter X', 'do not go through X before you have it', 'without break', ', if at "
    "all,', ': these are the whole of the requirements' (that last had made the door avoided for good: a "
    "wrong answer)": [
        (C2, "Stay in goal 2 during three seconds. You must take key 2, and before it you don't enter door 2.",
         "F[0,inf] G[0,3] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
        (C2, "go sit in goal 2 for 3 seconds. also grab key 2 at some point, and don't go through door 2 before "
             "you have it.",
         "F[0,inf] G[0,3] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
        (C2, "Three seconds spent without break inside goal 2, key 2 entered at some point, and door 2 untouched "
             "until then: these are the whole of the requirements.",
         "F[0,inf] G[0,3] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
        (C2, "collect key 2, entering door 2, if at all, only after key 2.",
         "not_enter(door2) U[0,inf] enter(key2)"),
    ],
    "a time that need not hold is refused, not given to the visit before ('(this later arrival need not "
    "fall within the five seconds)' had bounded the later arrival by 5 s: a wrong answer)": [
        (O, "some agent enters each ingredient within 5 s, and that agent then reaches the cooking room (this "
            "later arrival need not fall within the five seconds).",
         "refuse:'later need not within the five seconds': a time that need not hold"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
