"""Round-21 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import H, O, R, W, Rows, check_row, parametrized

C1, C2, C3 = "chip-env1", "chip-env2", "chip-env3"

CONSTRUCTS: Rows = {
    "a heading may end with 'holds' and keep a marker for the whole run ('One firm restriction applies from start to "
    "finish:', 'Throughout, a single prohibition holds:'); its 'one' had stood for the places before it (a wrong "
    "answer), and 'holds throughout' had made the visit before it a stay": [
        (H, "go to the gym. one strict rule holds throughout: the kitchen is never to be entered.",
         "F[0,inf] enter(exercise_room) & G[0,inf] not_enter(kitchen)"),
        (H, "go to the gym; always, a single ban holds: do not enter the kitchen.",
         "F[0,inf] enter(exercise_room) & G[0,inf] not_enter(kitchen)"),
        (H, "first the kitchen, then the smaller of the two bedrooms, the pink one. one restriction applies: never the"
            " living room.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)"),
    ],
    "asides that say which place: 'the restroom, the red one,', '(the red one, not the yellow one)', '(room 2, not the"
    " yellow one)' (an avoidance of the yellow restroom: a wrong answer), '(not the master one, the pink one)'": [
        (H, "go to the restroom, the red one, and then the gym.",
         "F[0,inf] (enter(restroom2) & F[0,inf] enter(exercise_room))"),
        (H, "go to the restroom (the red one, not the yellow one), then the gym.",
         "F[0,inf] (enter(restroom2) & F[0,inf] enter(exercise_room))"),
        (H, "stay 5 s in the red restroom (room 2, not the yellow one), then go to the master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "kitchen, then bedroom (not the master one, the pink one).",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "start in the little blue room (the exercise one), then the dining room.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(dining_room))"),
    ],
    "'X is where you are ultimately headed' is 'finally go to X' (it had been a visit before the rest, and the "
    "restatement after the colon a second stay: a wrong answer); 'one of: A, B', 'one from A and B'": [
        (H, "the master bedroom is where you are ultimately headed, but it must come after the kitchen.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(master_bedroom))"),
        (H, "the master bedroom is where you are finally headed, but only after a five second stay in the red "
            "restroom: go there, stay for five seconds, and then go to the green room.",
         "not_enter(master_bedroom) U[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "one of: kitchen, dining room. then the bedroom.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "go to one from kitchen and dining room, then to the pink bedroom.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
    ],
    "pairings: 'that door's key' is 'its key' (every door had been avoided: a wrong answer); 'X only after A, B' keeps"
    " A with X (the door had been visited: a wrong answer); pairs restated after the pairing, in brackets, with "
    "'until' or bare numbers; 'before you have done so'; 'the matching key, key 3,'": [
        (C3, "never enter a door before you have got that door's key.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5) & "
         "not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) U[0,inf] enter(key7)"),
        (C2, "go through any door only after entering its key, every key must be entered.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3)"),
        (C1, "pick up every key before you pass through its door (key 1 before door 1, key 2 before door 2, and so on "
            "up to key 5 and door 5), and reach goal 1.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5) & F[0,inf] "
         "enter(goal1)"),
        (C1, "take each key before its door (key 1 for door 1 until key 5 for door 5).",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5)"),
        (C2, "pick up every key before using its door: 1 with 1, 2 with 2, 3 with 3.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3)"),
        (C1, "collect key 2, and do not enter door 2 before you have done so.",
         "not_enter(door2) U[0,inf] enter(key2)"),
        (C1, "stay out of door 3 until the matching key, key 3, has been picked up.",
         "not_enter(door3) U[0,inf] enter(key3)"),
        (C2, "the goals numbered one through four must each be reached.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4)"),
        (C1, "two rules apply, in no set order: one, take key 2 before door 2; the other, stay in goal 2 for 3 "
            "seconds.",
         "not_enter(door2) U[0,inf] enter(key2) & F[0,inf] G[0,3] enter(goal2)"),
        (C1, "reach goal 1 without making contact with any wall.",
         "F[0,inf] enter(goal1)"),
    ],
    "robots: 'and after each of them goes' and 'once a1 ... and a2 ..., both go' go on from each robot's own visit "
    "(the cooking room had come before a2's ingredient: a wrong answer); 'the one who observes' is 'whoever'; 'the "
    "robot who took it, he must'; 'any robot can handle any of them'; 'split the ingredients between you'; 'after its "
    "pick-up, the collecting robot'; '... | a2 -> ...'": [
        (O, "robot 1 fetches ingredient 1 and robot 2 ingredient 4, and after each of them goes to the cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (O, "once a1 has ingredient 1 and a2 has ingredient 4, both go to the cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (R, "observe o1, o2, o3 and o4. the one who observes a spot then has two seconds to reach a transmitter.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (O, "every ingredient must be taken by some robot, and the robot who took it, he must go afterwards to the "
            "cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "every ingredient must be gathered, and any robot can handle any of them; then that robot goes to the "
            "cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "split the ingredients between you as you like. each one is picked up by some robot, which then goes to "
            "the cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "there is a deadline of 5 s for the collection of every ingredient, by any robot, and after its pick-up, "
            "the collecting robot must go to the cooking room.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "a1 -> ingredient 1 -> cooking room | a2 -> ingredient 4 -> cooking room",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
    ],
    "HouseWorld phrasings: frames ('bearing all this in mind,', 'as a standing rule for the whole mission,', 'please "
    "tour the house as follows:', 'to round things off', 'arrange your route however you like'), guards ('keep you "
    "outside from', 'it only becomes accessible once', 'with no detour through', 'on the way'), times ('3 seconds or "
    "so', 'until the time 20'), 'do not enter at no moment', the order ('order immaterial', 'the sequence of visits is"
    " left to your discretion', a count before a list with a relative clause)": [
        (H, "bearing all this in mind, go to the kitchen.",
         "F[0,inf] enter(kitchen)"),
        (H, "go to the kitchen and, as a standing rule for the whole mission, avoid the dining room.",
         "F[0,inf] enter(kitchen) & G[0,inf] not_enter(dining_room)"),
        (H, "until you visit the gym, keep you outside from the kitchen, and then go to the kitchen.",
         "not_enter(kitchen) U[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
        (H, "wait in the pink bedroom for 3 seconds or so.",
         "F[0,inf] G[0,3] enter(bedroom)"),
        (H, "visit the gym, and the kitchen don't enter at no moment.",
         "F[0,inf] enter(exercise_room) & G[0,inf] not_enter(kitchen)"),
        (H, "the kitchen is off limits at first (it only becomes accessible once you have been to the gym), and then "
            "go into it.",
         "not_enter(kitchen) U[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
        (H, "please tour the house as follows: first the gym, then the kitchen, and, to round things off, the master "
            "bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(kitchen) & F[0,inf] enter(master_bedroom)))"),
        (H, "the gym first, with no detour through the kitchen beforehand, and then the kitchen.",
         "not_enter(kitchen) U[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
        (H, "go to the gym without passing through the kitchen on the way, and then go to the kitchen.",
         "not_enter(kitchen) U[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
        (H, "until the time 20 be in the yellow restroom.",
         "F[0,20] enter(restroom)"),
        (H, "bearing that in mind, arrange your route however you like, provided each is visited: the gym and the "
            "kitchen.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
        (H, "visit the gym and the kitchen; the sequence of visits is left to your discretion.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
        (H, "two stops are needed, in sequence: first the gym, which must be reached within ten seconds, and then the "
            "kitchen.",
         "F[0,10] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
        (H, "visit the gym and the kitchen, order immaterial.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
    ],
    "rovers and walls: 'at no time may any of the rovers be more than 4 s away from its next recharge', 'keep its "
    "stretches away from the chargers to no more than 4 s', 'recharging is mandatory and regular:', 'requires a visit "
    "from at least one rover', 'for all rovers, ... each one must reach', 'transmission must follow observation:', "
    "'each o_i', 'transmit (t1/t2)', 'during the next 2 seconds', 'of no concern which', 'taken together', 'a1/g1', "
    "'go.', 'each must reach its designated goal', 'sitting in it for good', 'for the remainder of the run'": [
        (R, "at no time may any of the rovers be more than four seconds away from its next recharge at c1 or c2.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "every rover must keep its stretches away from the chargers to no more than four seconds.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "recharging is mandatory and regular: each rover must reach a charger within every four seconds.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "each spot requires a visit from at least one rover, who must then reach a transmitter within 2 s.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (R, "for all rovers, at every moment each one must reach a charger within the next four seconds.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "transmission must follow observation quickly: each spot is observed by some rover, which reaches a "
            "transmitter within 2 s.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (R, "each o_i observed by some rover -> t1 or t2 within 2 s.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (R, "observe all 4 spots; transmit (t1/t2) within 2 s after.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (R, "every spot is observed by some rover, and after to observe that rover reaches a transmitter during the "
            "next 2 seconds.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (W, "it is of no concern which robot reaches which goal, provided that, taken together, the robots enter all "
            "four goals.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
        (W, "pairs: a1/g1, a2/g2, a3/g3, a4/g4. go.",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
        (W, "direct a2 to g2 and a1 to g1; each must reach its designated goal.",
         "F[0,inf] enter(g2, a2) & F[0,inf] enter(g1, a1)"),
        (W, "each goal ends with a robot sitting in it for good; whichever robot takes a given goal is immaterial.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] enter(g3)) & "
         "any(F[0,inf] G[0,inf] enter(g4))"),
        (W, "every goal is reached by some robot, which stays for the remainder of the run.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] enter(g3)) & "
         "any(F[0,inf] G[0,inf] enter(g4))"),
    ],
    "exceptions: 'every room except A, B, C and D' lists the exceptions (it had been read as a description and its "
    "places, the four rooms to visit: a wrong answer); a description then its places after 'namely' or 'that is', with"
    " an exception said before it ('apart from the bedrooms, all remaining rooms, that is, A and B', which had visited"
    " the bedrooms too: a wrong answer) or after it with 'but'; 'the bedrooms, by contrast, form no part of the "
    "assignment'": [
        (H, "go to every room except the master bedroom, the pink bedroom, the yellow restroom and the red restroom.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
        (H, "go to every room but the master bedroom, the pink bedroom, the yellow restroom and the red restroom.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
        (H, "apart from the bedrooms, all remaining rooms, that is, the kitchen and the gym, are to be entered.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room)"),
        (H, "all rooms but the bedrooms and the restrooms, namely the kitchen, the gym, the living room and the dining"
            " room, are to be entered.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room) & F[0,inf] enter(living_room) & F[0,inf] "
         "enter(dining_room)"),
        (H, "visit the kitchen and the gym; the bedrooms, by contrast, form no part of the assignment.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room)"),
    ],
    "order and guards: 'X, located just beneath Y,' describes X (Y had been visited: a wrong answer); 'before you must"
    " visit A, after it B' is 'first A'; 'twenty seconds is the deadline for reaching X' (a stay of 20 s had been "
    "read: a wrong answer); 'let the entry into X be postponed until Y, at which point said entry shall be carried "
    "out'; 'succeeded later by'; 'upon the conclusion of that sojourn'; 'a five-second residence'; 'dwelt'; 'the "
    "following order be respected:'; 'it must thereafter visit' after 'the robot'": [
        (H, "stay 3 s in the pink bedroom, located on the right just beneath the master bedroom, and avoid the "
            "kitchen.",
         "F[0,inf] G[0,3] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
        (H, "before you must visit the gym, after it the living room, and at the end the green room.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "ten seconds is the deadline for reaching the kitchen; then go to the dining room.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "let the entry into the kitchen be postponed until the gym has been visited, at which point said entry "
            "shall be carried out.",
         "not_enter(kitchen) U[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
        (H, "an entry into the kitchen, succeeded later by an entry into the gym.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(exercise_room))"),
        (H, "remain in the red restroom for five seconds; upon the conclusion of that sojourn, go to the master "
            "bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "once a three-second residence in the pink bedroom is over, go to the kitchen.",
         "F[0,inf] (G[0,3] enter(bedroom) & F[0,inf] enter(kitchen))"),
        (H, "go to the master bedroom only after you have dwelt for 5 seconds in the red restroom.",
         "not_enter(master_bedroom) U[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "the following order must be respected: first the gym, then the kitchen.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
        (H, "the robot must be in the yellow restroom within 20 s; it must thereafter visit the kitchen, and it may "
            "never enter the dining room.",
         "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen)) & G[0,inf] not_enter(dining_room)"),
        (H, "go to the gym; the kitchen must at no moment be entered, not even in passing.",
         "F[0,inf] enter(exercise_room) & G[0,inf] not_enter(kitchen)"),
        (H, "be in the yellow restroom latest at time 20, then the kitchen.",
         "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen))"),
    ],
    "keys and doors: 'the entry into any door must be preceded by the entry into its key', 'the entry into key 2 "
    "precede any entry into door 2', 'with the proviso that key 2 be entered and that door 2 stay unentered until "
    "then' (key 2 had been kept out of until the stay: a wrong answer), 'before it, door 2 is forbidden' (door 2 had "
    "been forbidden for good: a wrong answer), 'a door whose matching key it has not yet entered', 'door with number i"
    " ... him', 'key 2, the yellow key centred at (3, 3),'": [
        (C1, "reach goal 1; the entry into any door must be preceded by the entry into its key.",
         "F[0,inf] enter(goal1) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & "
         "not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] "
         "enter(key5)"),
        (C1, "it is imperative that the entry into key 2 precede any entry into door 2.",
         "not_enter(door2) U[0,inf] enter(key2)"),
        (C1, "stay in goal 2 for 3 s, with the proviso that key 2 be entered and that door 2 stay unentered until "
            "then.",
         "F[0,inf] G[0,3] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
        (C1, "key 2 must be taken, and before it door 2 is forbidden.",
         "not_enter(door2) U[0,inf] enter(key2)"),
        (C2, "never pass through a door whose matching key you have not yet entered.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3)"),
        (C3, "door with number i, do not enter him before key i.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5) & "
         "not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) U[0,inf] enter(key7)"),
        (C1, "enter key 2, the yellow key centred at (3, 3), before door 2.",
         "not_enter(door2) U[0,inf] enter(key2)"),
    ],
    "robots: 'ingredient 1 falls to robot 1 and ingredient 4 to robot 2' (robot 2 had gone to the cooking room first: "
    "a wrong answer); 'which after bring it', 'this same robot after must' (the cooking room had come first: wrong "
    "answers); 'one robot observes it' (only o1 had been read: a wrong answer); 'robot 1 must arrive at X after A, and"
    " robot 2 after B'; 'X is the destination of both robots: ... there'; 'robot one'; 'once each has made its pickup "
    "it must'; 'a rover that, no more than 2 s later, reaches'; 'the division of labour is entirely open'; 'only the "
    "pickup is subject to the deadline'": [
        (O, "ingredient 1 falls to robot 1 and ingredient 4 to robot 2; then each robot goes to the cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (O, "every ingredient is taken by some robot, which after brings it to the cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "each ingredient is collected by some robot, and this same robot after must go to the cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (R, "for every spot one robot observes it and then, within 2 s, reaches a transmitter.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (O, "robot 1 must arrive at the cooking room after visiting ingredient 1, and robot 2 after visiting "
            "ingredient 4.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (O, "the cooking room is the destination of both robots: the first robot must arrive there after ingredient 1,"
            " and the second after ingredient 4.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (O, "robot one takes ingredient one, robot two takes ingredient four, and then each goes to the cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (O, "ingredient 1 falls to robot 1, ingredient 4 to robot 2, and once each has made its pickup it must go to "
            "the cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (R, "each spot is visited by a rover that, no more than two seconds later, reaches a transmitter.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (O, "each ingredient is visited by some robot, which then reaches the cooking room; the division of labour is "
            "entirely open.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "each ingredient is entered by some robot within 5 s, which then reaches the cooking room; only the pickup"
            " is subject to the deadline.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
    ],
    "restatements and references: 'the living room should then be entered' keeps the living room with its verb (the "
    "gym had been visited after it: a wrong answer); 'A before B: B is off limits until A, and then enter it' and 'the"
    " latter ... until the former ..., after which head there' say B again (an extra visit of A had been asked: wrong "
    "answers); 'of the two blue rooms, the smaller one'; 'once both have been visited in this order,'": [
        (H, "visit the gym; the living room should then be entered, once the gym has been visited.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "visit the gym before the living room. the living room stays off-limits until the gym has been reached, "
            "and you are then to proceed into it.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "visit the gym before the living room: the latter is out of bounds until the former has been entered, "
            "after which head there.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "of the two blue rooms, the smaller one comes before the larger one; once both have been visited in this "
            "order, go to the green room.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
    ],
    "keys and stays: 'until key 2 (which you must do eventually), and also ...' keeps the next task apart (it had "
    "waited for key 2: a wrong answer); 'goal 2 is to be occupied for three seconds' is a stay (the verb had been lost"
    " and the door's avoidance read in its place: a wrong answer), and a clause with a time but no verb after an "
    "avoidance is refused; '5 seconds without to go out'; 'and only after you are going to'": [
        (C1, "keep out of door 2 until you have entered key 2 (which you must do eventually), and also stay in goal 2 "
            "for 3 s.",
         "not_enter(door2) U[0,inf] enter(key2) & F[0,inf] G[0,3] enter(goal2)"),
        (C1, "door 2 stays unentered until key 2 has been picked up, which must happen at some point, and goal 2 is to"
            " be occupied for three seconds.",
         "not_enter(door2) U[0,inf] enter(key2) & F[0,inf] G[0,3] enter(goal2)"),
        (H, "stay in the red restroom 5 seconds without to go out, and only after you are going to the master bedroom.",
         "not_enter(master_bedroom) U[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "avoid the kitchen, and the gym for 3 s.",
         "refuse:'the gym for 3 s' has a time but no verb, after an avoidance: say 'stay in"),
    ],
    "rovers: 'after observe he go to a transmitter' (the observations had come after the transmitter: a wrong answer);"
    " 'two goals for the team: first, A; second, B' are two tasks, not an order (the charger had come after the spots:"
    " a wrong answer); with 'in sequence' they stay an order": [
        (R, "every spot must be observed by some rover, after observe he go to a transmitter in 2 seconds.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (R, "two goals for the team: first, o2 and o3 each get observed by some rover; second, every rover recharges "
            "at least every four seconds.",
         "any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3)) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (H, "two objectives, in sequence: first, the kitchen; second, the dining room.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(dining_room))"),
    ],
    "tolerant reading: an unknown verb between separators that name no place, pronoun, time, robot or negation is "
    "skipped ('in whatever order proves most efficient', 'tick all', 'order you can decide yourself'); with a place "
    "beside it, it is still refused ('and sing the kitchen')": [
        (H, "in whatever order proves most efficient, visit the gym and the kitchen.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
        (H, "gym, kitchen -- tick all, any order.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
        (H, "visit the gym and the kitchen. order you can decide yourself.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
        (H, "visit the gym and sing the kitchen.",
         "refuse:could not understand 'sing': what should the robot do"),
    ],
    "relative clauses and asides: ', and never enter it' after a place (its 'and' had been read as the place: a wrong "
    "reading in waiting); ', which you are never to enter', ', which remains off-limits', 'thereafter, it is to be "
    "visited'; continuity after a stay ('for five seconds - without stepping out -', 'not merely pass through it', "
    "'neither leaving early nor stepping out'); 'hold that position'": [
        (H, "visit the kitchen, steering clear of the living room, and never enter it.",
         "F[0,inf] enter(kitchen) & G[0,inf] not_enter(living_room)"),
        (H, "visit the kitchen, and keep away from the living room, which you are never to enter.",
         "F[0,inf] enter(kitchen) & G[0,inf] not_enter(living_room)"),
        (H, "visit the kitchen; you may not pass through the living room, which remains off-limits for the whole run.",
         "F[0,inf] enter(kitchen) & G[0,inf] not_enter(living_room)"),
        (H, "until the gym has been entered, the kitchen is off-limits; thereafter, it is to be visited.",
         "not_enter(kitchen) U[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
        (H, "stay in the red restroom for five seconds - without stepping out - and then go to the master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "occupy the red restroom for five seconds, not merely pass through it, and then go to the master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "go to the red restroom and hold that position for five seconds, then the master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
    ],
    "times and frames: 'never more than 4 seconds away from a charger', 'within a mere two seconds', 'with a deadline "
    "of 5 s for each pickup, get ...', 'as you tour the house,', 'once things settle down,', 'remain inside from that "
    "point onward', ', choosing the order yourself', '- four rooms in total -', 'on the left or right side', 'and to "
    "relay each observation promptly:', a fronted 'within 2 s of observing a spot, the observing rover must ...'": [
        (R, "everybody keeps charging, never more than 4 seconds away from a charger, and o2 needs a visit from "
            "somebody.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] enter(o2))"),
        (R, "every spot is observed by some rover, which must then, within a mere two seconds, reach a transmitter.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (O, "with a deadline of 5 seconds for each pickup, get every ingredient collected by some robot, which then "
            "goes to the cooking room.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (H, "as you tour the house, visit the gym and the kitchen.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
        (W, "once things settle down, every goal has some robot in it for good.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] enter(g3)) & "
         "any(F[0,inf] G[0,inf] enter(g4))"),
        (W, "for every goal, some robot must enter it and remain inside from that point onward.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] enter(g3)) & "
         "any(F[0,inf] G[0,inf] enter(g4))"),
        (H, "go into every room that is neither a bedroom nor a restroom, choosing the order yourself.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
        (H, "call at each room that is neither a bedroom nor a restroom - four rooms in total - in any order.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
        (R, "every spot is observed by some rover, which then reaches a transmitter on the left or right side within 2"
            " s.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (R, "leave no observation spot unvisited, and relay each observation promptly: within two seconds of observing"
            " a spot, the observing rover must reach a transmitter.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
    ],
    "small phrasings: 'dwell uninterruptedly within goal 2', 'robot number one', 'and after, each one goes', 'staying "
    "and not going out more'": [
        (C1, "enter key 2 before door 2, and dwell uninterruptedly within goal 2 for 3 seconds.",
         "not_enter(door2) U[0,inf] enter(key2) & F[0,inf] G[0,3] enter(goal2)"),
        (O, "robot number one takes ingredient 1, robot number two takes ingredient 4, and after, each one goes to the"
            " cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (W, "in the end, in every goal there is some robot staying and not going out more.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] enter(g3)) & "
         "any(F[0,inf] G[0,inf] enter(g4))"),
    ],
    "rovers, keys and walls: 'keep to a charging schedule that never leaves them more than 4 s away from a visit to a "
    "charger', 'more than 4 s at a stretch without', 'its own key (key 1, key 2 and key 3 respectively)', 'goal2 >= "
    "3s', 'just none left unvisited'": [
        (R, "o2 must be observed, while all rovers keep to a charging schedule that never leaves them more than four "
            "seconds away from a visit to a charging station.",
         "any(F[0,inf] enter(o2)) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "no rover may go more than four seconds at a stretch without visiting a charger.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (C2, "door 1, door 2 and door 3 must each stay unentered until its own key (key 1, key 2 and key 3 "
            "respectively) has been entered.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3)"),
        (C1, "goal2 >= 3s; no door2 until key2",
         "F[0,inf] G[0,3] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
        (W, "cover all four goals; any robot per goal ok, just none left unvisited.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
    ],
    "probe 32's wrong readings: 'entry into X is forbidden prior to a visit to Y' (X had been visited first), 'as "
    "distinguished from the green master bedroom' (the master bedroom had been visited), 'no visit to A, B or either "
    "restroom is required' (every one of them had been avoided), 'delivery to X is expected from both robots: from "
    "robot 1 after ...' (the ingredients had been read as one chain for every robot), 'for every o1, o2, o3 and o4:' "
    "(one spot had been enough), 'but it must follow a visit to Y' (Y had come after)": [
        (H, "entry into the living room is forbidden prior to a visit to the gym. having visited the gym, go on into "
            "the living room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "first the kitchen; then a visit to the pink bedroom, as distinguished from the green master bedroom.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "the kitchen and the gym must each be entered; no visit to the master bedroom, the pink bedroom or either "
            "restroom is required.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room)"),
        (O, "delivery to the cooking room is expected from both robots: from robot 1 after it has picked up ingredient"
            " 1, and from robot 2 after it has picked up ingredient 4.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (R, "∀ o1–o4: some rover observes it -> t1 or t2 within 2 s.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (H, "a visit to the kitchen is required, but it must follow a visit to the gym.",
         "not_enter(kitchen) U[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
    ],
    "keys and doors said by index or symbol: 'its matching key (key i for door i)', 'K_i before D_i', 'D2 ✗ until K2',"
    " 'req'd', 'door number i', 'observing throughout the rule that', 'as a precondition for crossing door 2, key 2 "
    "must first be visited', 'let it be understood that', 'ahead of', 'subject thereto', 'an uninterrupted dwell', 'do"
    " not touch no wall', 'it is a standing requirement that', 'not later as'": [
        (C1, "reach goal 1; each door stays unentered until its matching key (key i for door i) has been entered.",
         "F[0,inf] enter(goal1) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & "
         "not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] "
         "enter(key5)"),
        (C1, "goal 1; K_i before D_i; no walls.",
         "F[0,inf] enter(goal1) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & "
         "not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] "
         "enter(key5)"),
        (C1, "goal2: hold 3s; K2 req'd, D2 ✗ until K2",
         "F[0,inf] G[0,3] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
        (C1, "door number i stays forbidden until key number i is entered.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5)"),
        (C2, "visit goal 1, observing throughout the rule that a door may not be entered until the key sharing its "
            "number has been.",
         "F[0,inf] enter(goal1) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & "
         "not_enter(door3) U[0,inf] enter(key3)"),
        (C1, "stay in goal 2 for 3 s. as a precondition for crossing door 2, key 2 must first be visited.",
         "F[0,inf] G[0,3] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
        (C1, "let it be understood that no door may be crossed ahead of its corresponding key; subject thereto, reach "
            "goal 1.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5) & F[0,inf] "
         "enter(goal1)"),
        (C1, "an uninterrupted dwell of three seconds in goal 2; and do not touch no wall.",
         "F[0,inf] G[0,3] enter(goal2)"),
        (R, "it is a standing requirement that each rover recharge at intervals of no more than 4 seconds.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "every rover must go to charge not later as 4 seconds, always.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
