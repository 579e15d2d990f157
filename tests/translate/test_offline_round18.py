"""Round-18 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import C, H, O, R, W, Rows, check_row, parametrized

C2, C3 = "chip-env2", "chip-env3"

CONSTRUCTS: Rows = {
    "a negation with no verb after a list of visits is not joined to it ('go to the kitchen, to the "
    "living room and to the dining room, not important in which order' had avoided the last two rooms: a "
    "wrong answer); a negation with its verb after fronted places still is ('in the living room never "
    "enter'); 'not important in which order' is 'in any order'": [
        (H, "go to the kitchen, to the living room and to the dining room, not all at once.",
         "refuse:could not tell which place 'not all at once' is"),
        (H, "go to the kitchen, to the living room and to the dining room, not important in which order.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(dining_room)"),
        (H, "Go to the pink bedroom, and in the living room never enter.",
         "F[0,inf] enter(bedroom) & G[0,inf] not_enter(living_room)"),
    ],
    "'as distinct from', 'not to be confused with' say which place is meant ('the pink one, as distinct "
    "from the green master bedroom' had visited the master bedroom: a wrong answer); an unread "
    "'distinct' is never skipped": [
        (H, "Go to the kitchen and later the bedroom, the pink one, as distinct from the green master bedroom.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "go to the kitchen, then the bedroom, not to be confused with the master bedroom.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
    ],
    "a choice in brackets at a clause start is one place of the list ('{kitchen | dining} first, pink "
    "bdrm after' had been read backwards: the bracket had cut off 'first')": [
        (H, "{kitchen | dining} first, pink bedroom after.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "(kitchen or dining room) first, then the pink bedroom.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
    ],
    "a participle after a comma says more of the clause before it ('head for the restroom, arriving "
    "within twenty seconds, and later go to the kitchen' had bounded the kitchen: a wrong answer)": [
        (H, "head for the yellow restroom, arriving within twenty seconds, and later go on to the kitchen.",
         "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen))"),
    ],
    "'nor may it touch a wall' after 'that door's key': 'it' is the robot (it had been read as the door, "
    "avoided for good: a wrong answer)": [
        (C2, "reach every goal; it may not pass any door before having picked up that door's key, nor may it ever "
             "touch a wall.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & "
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) "
         "U[0,inf] enter(key3)"),
    ],
    "a bare list joined by 'or' that 'each' then takes one by one lists its places ('g1/g2/g3/g4 - each "
    "needs a visitor' had sent one robot to any one goal: a wrong answer); 'either A or B' stays a choice": [
        (W, "g1/g2/g3/g4 - each needs a visitor, any bot.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
    ],
    "a count right before a noun for parts of a task ('two objectives', 'three legs', 'two conditions "
    "apply'; words/task_nouns.txt) is skipped with it (it had been read as a number of places and "
    "refused); 'as the last of the three' is 'finally'": [
        (H, "Two objectives, in sequence: first, the kitchen, within 10 seconds; second, the dining room.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "Your journey has three legs: begin with the exercise room, continue on to the living room, and, as "
            "the last of the three, pay a visit to the master bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (C, "Two conditions apply. First, stay in goal 2 for 3 seconds. Second, door 2 may not be entered before "
            "key 2.",
         "F[0,inf] G[0,3] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
    ],
    "'commencing with', 'beginning with', 'starting off with' say which place comes first": [
        (H, "Commencing with the exercise room, proceed to the living room, and from there to the master bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
    ],
    "a place set aside after a colour in brackets ('bedroom (pink, not master)') or after a dash ('the "
    "pink bedroom - not the master one, the regular bedroom') only says which (both had been refused); "
    "', mind you' inside such a bracket is dropped with it (it would have avoided the master bedroom)": [
        (H, "Kitchen -> bedroom (pink, not master). Living room: avoid always.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)"),
        (H, "go to the kitchen, then head over to the pink bedroom - not the master one, the regular bedroom",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "go to the kitchen, then to the pink bedroom (not the master bedroom, mind you).",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
    ],
    "'X? nope, never' keeps out of X; 'make an appearance in' is a visit; 'tackle them' visits them; "
    "'yo', 'ok team', 'mind you' carry nothing": [
        (H, "yellow restroom before t=20, kitchen sometime after that. dining room? nope, never",
         "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen)) & G[0,inf] not_enter(dining_room)"),
        (H, "Ensure that you have made an appearance in the kitchen and in the dining room.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(dining_room)"),
        (H, "yo, kitchen first and the pink bedroom after that, thx",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "pass through the exercise room, the living room and the yellow restroom; you may tackle them in any "
            "order you like.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(living_room) & F[0,inf] enter(restroom)"),
    ],
    "'not necessarily by the same rover' and 'the rover doing the observing' say which rover (they had "
    "been refused, or read as a second visit)": [
        (R, "Arrange for o1, o2, o3 and o4 to be visited, not necessarily by the same rover; the rover "
            "responsible must then enter t1 or t2 within 2 seconds.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
        (R, "Each observation spot needs to be observed by some rover, and the rover doing the observing must "
            "then get to a transmitter within two seconds.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
    ],
    "an unknown word about the order ('a subsequent visit', words/order_words.txt) is never skipped (the "
    "order had been lost: a wrong answer); 'a subsequent visit to X' is 'then a visit to X'; 'your "
    "initial task' is the first, 'its subsequent objective' the next": [
        (H, "Never enter the dining room. Two things are asked: arrival in the yellow restroom within 20 "
            "seconds, and a subsequent visit, with no deadline attached, to the kitchen.",
         "G[0,inf] not_enter(dining_room) & F[0,20] (enter(restroom) & F[0,inf] enter(kitchen))"),
        (H, "go to the bedroom, the kitchen being prior.",
         "refuse:could not tell what 'prior' says about the order; say 'in this order'"),
        (H, "Your initial task is to enter the kitchen; subsequently, go into the dining room.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(dining_room))"),
    ],
    "the visit right after one marked first, in its sentence and with no link of its own, comes after it "
    "('begin with the kitchen, go to the bedroom' had visited both in any order); a clause about the "
    "same place or a pronoun ('kitchen first, and you have 10 s to get there') is not a second visit": [
        (H, "begin with the kitchen, go to the bedroom",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "go to the kitchen first and stay in the bedroom for 3 s",
         "F[0,inf] (enter(kitchen) & F[0,inf] G[0,3] enter(bedroom))"),
        (H, "kitchen first, and you've got 10 sec to get there. dining room after.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
    ],
    "a verb with no place after a piece that ends in a second place with nothing between ('until you "
    "have reached it the living room | is strictly off-limits') takes that place as its subject (it had "
    "been refused)": [
        (H, "The exercise room must be your first stop, and until you have reached it the central living room is "
            "strictly off-limits.",
         "not_enter(living_room) U[0,inf] enter(exercise_room)"),
        (H, "until you have reached the exercise room the living room is strictly off-limits.",
         "not_enter(living_room) U[0,inf] enter(exercise_room)"),
    ],
    "'for as long as X remains unvisited' is 'until X has been visited'; 'not the yellow one near the "
    "top' only says which": [
        (H, "Consider the living room barred to you for as long as the exercise room remains unvisited; after "
            "that, go into the living room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "Please head to the red restroom - not the yellow one near the top - and remain there for five "
            "seconds; then go to the master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
    ],
    "'one of two opening destinations' is a choice of the two named; 'your chosen room' is that choice": [
        (H, "Choose one of two opening destinations: the kitchen or the dining room. Once you have called in at "
            "your chosen room, proceed to the pink bedroom.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
    ],
    "'not more than 2 seconds later' and '2 seconds later max' are within 2 s (both had been refused)": [
        (R, "All observation spots must be observed by some rover, and this rover must arrive at a transmitter "
            "not more than 2 seconds later.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
        (R, "cover all four observation spots, any rover. whoever observes gets to a transmitter like 2 seconds "
            "later max",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
    ],
    "'X comes second' ranks X ('X, in the centre, comes second' too); 'the order matters here' is 'in "
    "this order'; 'the ordinary bedroom' is the bedroom; 'which robot it's not important' says nothing": [
        (H, "The order matters here. The exercise room comes first; the living room, in the centre of the house, "
            "comes second; the green master bedroom comes third.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "spend three seconds in the ordinary bedroom; the kitchen is never to be visited.",
         "F[0,inf] G[0,3] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
        (W, "Every goal must be reached by some robot, which robot it's not important.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
    ],
    "'there are seven locked doors and seven keys to match them' only describes the scene": [
        (C3, "There are seven locked doors and seven keys to match them. No door may be entered before its key. "
             "Reach every goal.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) "
         "U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] "
         "enter(key5) & not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) U[0,inf] enter(key7) & "
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & "
         "F[0,inf] enter(goal5)"),
    ],
    "a sentence that opens with 'whoever observes' and goes on to a visit is that robot's next visit "
    "('whoever observes gets to a transmitter within 2 seconds' had been a visit from the start, the "
    "link to the observation lost: a wrong answer)": [
        (R, "cover all four observation spots, any rover. whoever observes gets to a transmitter within 2 seconds",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
    ],
    "arrows and pointers to the right by their Unicode names ('\u25b8', '\u00bb', '\u21e2') are 'then'; a scene's place "
    "word is read from its first letters ('kitch') or its consonants ('mstr'); 'order pls:' asks for the order": [
        (H, "kitch \u25b8 pink bdrm (that order). LR = off-limits, whole run.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)"),
        (H, "1st gym/exercise rm (no living rm b4 that) \u00bb then living rm.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "order pls: exercise rm, liv rm, mstr bdrm.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
    ],
    "a word made from a verb of avoidance or exception ('the avoidance of', 'the prohibition of', "
    "'exclusion') is never skipped (the avoided room had been visited: a wrong answer); 'the avoidance "
    "of X (is mandatory)' avoids X; 'the prohibition lifts' ends it": [
        (H, "The avoidance of the dining room is mandatory throughout; the kitchen must be entered.",
         "G[0,inf] not_enter(dining_room) & F[0,inf] enter(kitchen)"),
        (H, "the prohibition of the dining room holds throughout; go to the kitchen.",
         "G[0,inf] not_enter(dining_room) & F[0,inf] enter(kitchen)"),
        (H, "exclusion of the dining room throughout; go to the kitchen.",
         "G[0,inf] not_enter(dining_room) & F[0,inf] enter(kitchen)"),
        (H, "Keep out of the living room until the exercise room has been entered; after that the prohibition "
            "lifts, and you must go into the living room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
    ],
    "'eventually, and from then on (without interruption)' holds for good, and 'as must g2' after a "
    "place held for good holds g2 for good too (both had become plain visits: wrong answers)": [
        (W, "Eventually, and from then on without interruption, g1 must contain some robot, as must g2, g3 and g4.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] "
         "enter(g3)) & any(F[0,inf] G[0,inf] enter(g4))"),
        (W, "g1 must eventually contain some robot permanently, as must g2.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2))"),
    ],
    "'and then after visit X' is 'and then visit X' (it had been read as X first: a wrong answer); "
    "'which it must then go on to do' asks for the visit (it had been dropped)": [
        (H, "You must to reach the kitchen inside 10 seconds and then after visit dining room.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "Only once the exercise room has been visited may the robot enter the living room - which it must "
            "then go on to do.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
    ],
    "', that it enter key 1' is a clause of its own ('that it' had been read as a place: goal guarded by "
    "door 1, a wrong answer)": [
        (C3, "It is required of the robot that it visit goals 1 to 5, that it enter key i prior to door i for "
             "every i from 1 to 7, and that it never come into contact with a wall.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & "
         "F[0,inf] enter(goal5) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] "
         "enter(key2) & not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & "
         "not_enter(door5) U[0,inf] enter(key5) & not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) "
         "U[0,inf] enter(key7)"),
    ],
    "'X, which must be visited after Y' is 'X after Y', and 'M after L after E' is E, L, M (they had "
    "been read out of order: wrong answers)": [
        (H, "go to the living room, which must be visited after the exercise room.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "Before reaching the master bedroom, the robot must have passed through the living room, which in "
            "turn must be visited after the exercise room.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "go to the master bedroom after the living room after the exercise room.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
    ],
    "'bedroom (the pink one)' is the pink bedroom (the order said after it had been lost: a wrong answer)": [
        (H, "ok so kitchen first, bedroom (the pink one) after that, and stay out of the living room the whole "
            "time pls",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)"),
    ],
    "'never let any of you' is 'no robot may'; 'all be observed, each by some rover which then ...' "
    "keeps the follow-up with each; 'it is ingredient 1 that robot a1 must collect' is 'robot a1 must "
    "collect ingredient 1' (all three had been wrong answers)": [
        (R, "observe all the blue spots, whoever observed it gets to a red transmitter within 2 seconds after, "
            "and never let any of you go more than 4 secs without a charging station",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2)))) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "It is required that o1, o2, o3 and o4 all be observed, each by some rover which then arrives at t1 "
            "or t2 no more than two seconds later.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
        (O, "It is ingredient 1 that robot a1 must collect and ingredient 4 that robot a2 must collect, after "
            "which both are to make their way to the cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] "
         "(enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
    ],
    "nominal and conditional frames: 'a continuous three-second occupation of X' is a stay; 'if X is "
    "entered at any point, the task is failed' keeps out of X; 'in whatever order the robot prefers', "
    "'their ordering unconstrained', 'no ordering constraint imposed upon them' leave the order free; "
    "'subsequent to that' is 'after that'; 'in less of 2 seconds'; 'whatever route is chosen,' and 'no "
    "particular agent being assigned to any goal' say nothing": [
        (H, "A continuous five-second occupation of the red bathroom is required, after which the green room at "
            "the top right of the house must be reached.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "If the kitchen is entered at any point, the task is failed; beyond that, stay in the pink bedroom "
            "for three seconds.",
         "G[0,inf] not_enter(kitchen) & F[0,inf] G[0,3] enter(bedroom)"),
        (H, "Both of the blue rooms as well as the yellow restroom are to be visited, in whatever order the "
            "robot prefers.",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
        (H, "Three visits are demanded, their ordering unconstrained: the living room, the exercise room and the "
            "yellow restroom.",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
        (H, "The robot is required to reach the kitchen no later than ten seconds into the task and, subsequent "
            "to that, to proceed to the dining room.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "Whatever route is chosen, it must include the cyan room, the purple room, and the two blue rooms.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(dining_room) & F[0,inf] enter(living_room) & F[0,inf] "
         "enter(exercise_room)"),
        (R, "All observation spot must be observed by some rover, and this rover then reach one transmitter in "
            "less of 2 seconds.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
        (W, "It is required that goals g1, g2, g3 and g4 each be visited by some agent, no particular agent "
            "being assigned to any goal.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
    ],
    "'with door 2 avoided up to that point' keeps door 2 out until then (it had been avoided for good: a "
    "wrong answer)": [
        (C, "stay 3 s in goal 2; enter key 2, with door 2 avoided up to that point.",
         "F[0,inf] G[0,3] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
    ],
    "'only once key i has been entered may door i be crossed (i = 1, ..., 7), and every key must be "
    "entered' says the guard once per door and the rest once (the rest had been repeated with every door "
    "and refused); '(1 before 1, 2 before 2)' and '(key 1 until key 7)' restate the pairing": [
        (C3, "Only once key i has been entered may door i be passed through (i = 1, ..., 7), and every one of the "
             "seven keys must be entered; in addition, the five blue goals must all be visited.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) "
         "U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] "
         "enter(key5) & not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) U[0,inf] enter(key7) & "
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & "
         "F[0,inf] enter(goal5)"),
        (C2, "so: every goal, keys before their doors (1 before 1, 2 before 2, 3 before 3), no touching walls ok?",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & "
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) "
         "U[0,inf] enter(key3)"),
    ],
    "'a visit to A, a visit to B and a visit to C' is one list of visits, which 'in this exact order' "
    "orders; 'four visits are required: to A, to B, ...' counts the places of the list": [
        (H, "The route must comprise, in this exact order, a visit to the exercise room, a visit to the living "
            "room, and a visit to the master bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "Four visits are required: to the kitchen, to the living room, to the exercise room, and to the "
            "dining room.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
    ],
    "more frames from the development probes: 'at no point may four seconds elapse without it visiting "
    "c1 or c2' and 'never letting four seconds pass without a stop at c1' are a recharge; 'giving X a "
    "wide berth' avoids X; 'watch the walls'; 'should the robot wish to complete this task,'; "
    "'constitutes the task'; 'but not enter'; 'should the robot approach door 2, it must already have "
    "been in key 2'; 'respect the pairing of keys with doors, such that'": [
        (R, "Keep every rover on a short leash: at no point may four seconds elapse without it visiting c1 or "
            "c2. Make sure that o2 and o3 each receive a visit from some rover.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3))"),
        (H, "It is requested that the robot, while giving the central living room a wide berth for the whole of "
            "its run, first reach the kitchen and thereafter reach the pink bedroom.",
         "G[0,inf] not_enter(living_room) & F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (C2, "you'll need all the keys and no door before its key. also tag every goal. watch the walls",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) "
         "U[0,inf] enter(key3) & F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & "
         "F[0,inf] enter(goal4)"),
        (H, "Should the robot wish to complete this task, it must proceed first to the kitchen and then onward "
            "to the pink bedroom.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "Entry into the kitchen by the 10-second mark, followed thereafter by a visit to the dining room, "
            "constitutes the task.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (C, "Go to goal 2 and stay there 3 seconds, but not enter door 2 before you did enter key 2.",
         "F[0,inf] G[0,3] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
        (C, "Should the robot approach door 2, it must already have been in key 2; stay three seconds in goal 2 "
            "as well.",
         "not_enter(door2) U[0,inf] enter(key2) & F[0,inf] G[0,3] enter(goal2)"),
        (C3, "visit goals 1 to 5, and respect the pairing of keys with doors, such that no door is ever crossed "
             "before its own key has been collected.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & "
         "F[0,inf] enter(goal5) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] "
         "enter(key2) & not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & "
         "not_enter(door5) U[0,inf] enter(key5) & not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) "
         "U[0,inf] enter(key7)"),
    ],
    "'with X to follow thereafter' / 'with a trip to X following at some point' is 'then X' (the order "
    "had been lost: a wrong answer); 'it is the kitchen that must be visited first'": [
        (H, "It is the kitchen that must be visited first, with the bedroom (the pink one, not the master "
            "bedroom) to follow thereafter.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "Enter the red restroom and stay put there for 5 s, with a trip to the master bedroom following at "
            "some point thereafter.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
    ],
    "'these three rooms' after places named is those places, and refused when it counts another number "
    "of them (it had been every room: a wrong answer)": [
        (H, "visit the kitchen, the bedroom and the gym; these three rooms must be visited.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(bedroom) & F[0,inf] enter(exercise_room)"),
        (H, "visit the kitchen and the gym; these three rooms must be visited.",
         "refuse:'these three rooms' counts 3 places, but the places named before it"),
    ],
    "'upon entering X', 'having reached that', 'X before both', 'either the left or the right "
    "transmitter'; 'no sooner has X than Y' is never a negation (it had avoided every spot: a wrong answer)": [
        (H, "Upon entering the exercise room, make for the living room; having reached that, continue to the "
            "master bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "Visit the master bedroom last, the living room before it, and the exercise room before both.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (R, "For each observation spot, some rover should observe it and, having done so, reach either the left "
            "or the right transmitter within 2 seconds.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
        (R, "No sooner has a rover observed a spot than it must be at a transmitter, within 2 seconds; all four "
            "spots must be observed this way.",
         "refuse:read a visit of o1 right after a visit of o1: which place comes in"),
    ],
    "'X last, Y before that, Z first': a clause said 'before that' or 'after that' right after a ranked "
    "one is ranked beside it": [
        (H, "Visit the master bedroom last, the living room before that, and the exercise room first.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
    ],
    "a stay 'there' after visits of one sentence is on the visit it names ('enter key 2, go to goal 2 "
    "and spend 3 s there' had stayed in key 2 too: a wrong answer)": [
        (C, "enter key 2, go to goal 2 and spend three seconds there.",
         "F[0,inf] enter(key2) & F[0,inf] G[0,3] enter(goal2)"),
    ],
    "'X should be visited by both robots: by robot 1 after A, and by robot 2 after B' is each robot's "
    "visit after its own event; 'at some point after it has picked up X' keeps 'it' the robot (it had "
    "become 'after that': the order reversed, a wrong answer)": [
        (O, "The cooking room should be visited by both robots: by robot 1 at some point after it has picked up "
            "ingredient 1, and by robot 2 at some point after it has picked up ingredient 4.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] "
         "(enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
    ],
    "'the task is complete once X' / 'once X, the task is complete' asks for X; 'not until X may you Y' "
    "is 'you may Y only after X'": [
        (H, "The task is complete once you have entered the large blue room in the centre, the small blue room "
            "on the left and the yellow room in the upper-left corner, in any order.",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
        (W, "Once every one of g1 through g4 has been entered by some robot, the task is complete.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
        (H, "Not until you have entered the exercise room may you step into the living room; once you have been "
            "there, go to the living room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
    ],
    "'all four of these: A, B, C, D' announces its list, and 'all four of these' without one is the four "
    "places named before it, or refused (it had been every room: a wrong answer)": [
        (H, "The task is done when you have been inside all four of these: the large blue room in the centre, "
            "the small blue room on the left, the cyan room in the bottom-left corner and the purple room beside "
            "it, in any sequence.",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen) & F[0,inf] "
         "enter(dining_room)"),
        (H, "visit the kitchen and the gym; visit all four of these.",
         "refuse:'all four of these' means 4 regions but 8 match: kitchen, restroom2,"),
        (H, "visit the kitchen, the bedroom and the gym; all three of them, in any order",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(bedroom) & F[0,inf] enter(exercise_room)"),
    ],
    "'which must itself be preceded by Y' is 'after Y'; a subject with its apposition between commas or "
    "dashes before its verb ('the master bedroom - the green room at the top right - is to be the final "
    "destination') is one subject (the apposition had cut it off: the order had been wrong)": [
        (H, "The green room crowns this sequence, but it must be preceded by the larger of the two blue rooms, "
            "which must itself be preceded by the smaller.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "The master bedroom - the green room at the top right - is to be the final destination, reached "
            "after a visit to the central living room, which itself follows a visit to the exercise room on the "
            "left.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
    ],
    "'each +\u22642s to a transmitter' is 'each then within 2 s' (the follow-up had been lost: a wrong answer)": [
        (R, "4 obs spots, each +\u22642s to a transmitter, same rover",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] "
         "(enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
    ],
    "'the one whose hue comes nearest to red without actually being red' is the room closest to red but "
    "not red; colours left out stop at 'is' ('... but not red is the pink bedroom' had left the pink "
    "bedroom out too: a wrong answer) and go on over 'or' ('but not red or pink' had dropped pink)": [
        (H, "Of all the rooms, seek out the one whose hue comes nearest to red without actually being red - that "
            "is, the pink bedroom - and stay in it for three seconds.",
         "F[0,inf] G[0,3] enter(bedroom)"),
        (H, "the room closest to red but not red is the pink bedroom; go there and stay for three seconds.",
         "F[0,inf] G[0,3] enter(bedroom)"),
        (H, "go to the room closest to red but not red or pink",
         "F[0,inf] enter(dining_room)"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
