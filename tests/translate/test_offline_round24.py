"""Round-24 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import H, O, R, W, Rows, check_row, parametrized

C1, C2, C3 = "chip-env1", "chip-env2", "chip-env3"

CONSTRUCTS: Rows = {
    "'at any point thereafter' is 'thereafter', not 'always' (the kitchen had been visited within 10 s at every moment"
    " and the order lost: a wrong answer)": [
        (H, "Reach the kitchen before ten seconds have elapsed, and at any point thereafter pay a visit to the dining "
            "room.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "go to the gym, and at some time afterwards the kitchen",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
    ],
    "a colour and a room in brackets without an article say which room is meant, as with 'the' (the master bedroom had"
    " been read: a wrong answer)": [
        (H, "find the room that's almost red but not quite (pink bedroom) and hang there 3 seconds. no kitchen at all",
         "F[0,inf] G[0,3] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
        (H, "go to the bedroom (pink one) then kitchen (cyan colour)",
         "F[0,inf] (enter(bedroom) & F[0,inf] enter(kitchen))"),
    ],
    "each robot's own step after its own pick-up: 'upon doing so', 'both are then to', 'once you've each got yours "
    "just head' (one robot's return had been dropped or put before its pick-up: wrong answers)": [
        (O, "Robot 1 must collect ingredient 1 and, upon doing so, head to the cooking room; robot 2 must likewise "
            "collect ingredient 4 and head there afterwards.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (O, "It is the first robot that must collect the first ingredient, and the second robot the fourth; both are "
            "then to proceed to the red cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (O, "robot 1 you grab ingredient 1, robot 2 you grab ingredient 4, and once you've each got yours just head "
            "over to the cooking room k?",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (O, "all 4 ingredients grabbed by 5 s, whoever grabs one goes to the cooking room afterward (no deadline on "
            "that part)",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
    ],
    "the rover that observes reaches a transmitter after its observation: 'the one that observes', 'within 2 s of "
    "observing a spot, X' (the transmitter had not followed the observation: wrong answers)": [
        (R, "get all 4 spots observed, any rover's fine, but the one that observes has to reach a transmitter within 2"
            " secs",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (R, "Objective: cover observation spots 1 through 4. Requirement: within 2 s of observing a spot, the "
            "observing robot must be at either transmitter, t1 or t2.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
    ],
    "', all of you, and ...' says who the clause before it is about, not the one after (every rover had observed both "
    "spots: a wrong answer)": [
        (R, "hey rovers, keep charging every 4s or less, all of you, and get eyes on observation spots 2 and 3",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3))"),
    ],
    "bare number pairs after 'robot 2 goal 2' (no 'to') are said with its words (robots 3 and 4 had been dropped: a "
    "wrong answer)": [
        (W, "robot 1 go to goal 1, robot 2 goal 2, 3 to 3, 4 to 4. easy",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
    ],
    "a three-letter misspelling two swapped letters explain: 'edn' is 'end' (the stay at the end had been dropped: a "
    "wrong answer)": [
        (W, "Each goal must be ocupied by some robot at the edn.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] enter(g3)) & "
         "any(F[0,inf] G[0,inf] enter(g4))"),
        (H, "go to teh kitchen adn then the gym",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(exercise_room))"),
    ],
    "'each of the 4' with no noun counts the kind said last before it ('split up the ingredients ... each of the 4 "
    "gets picked up'; the ingredients had been dropped: a wrong answer)": [
        (O, "u two split up the ingredients however, just make sure each of the 4 gets picked up by someone who then "
            "goes to the cooking room",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
    ],
    "'once you have,' is 'once that is done' (the last visit had been dropped: a wrong answer); 'conclude your tour by"
    " visiting X' is the last step (its order had been lost: a wrong answer)": [
        (H, "so the living room is off limits until you've visited the exercise room. once you have, head on into it",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "ok so don't go in the living room yet, gotta hit the exercise room first — once you've done that, then "
            "yeah go on into the living room",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "Begin at the exercise room, continue to the living room, and conclude your tour by visiting the green "
            "master bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
    ],
    "'spot 2 and spot 3 each one must be observed' is 'must each be observed' (every spot had been visited by one "
    "rover: a wrong answer); 'each one' opening a sentence is unchanged": [
        (R, "All robots must recharge inside every 4 seconds, and the observation spot 2 and spot 3 each one must be "
            "observed by some robot.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3))"),
        (H, "Four rooms are on the list: the cyan kitchen, the blue living room, the blue exercise room and the purple"
            " dining room. Each one should be entered; any order.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
    ],
    "'must ultimately be visited' is 'eventually', not the last step of the key's chain (every goal had been put after"
    " each key: a wrong answer)": [
        (C2, "Each door only after its own key: every one of the three keys must be entered, none of the three doors "
            "may be entered earlier than its matching key, and all four goal regions must ultimately be visited.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3) & F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4)"),
    ],
    "'strict order' said alone between separators is 'in this order'": [
        (H, "exercise rm -> living rm -> green master bdrm. strict order.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "exercise rm, living rm, green master bdrm; strict sequence please",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
    ],
    "a count said again before its list: items parted by semicolons after a colon, 'the following three rooms: A; B; "
    "C', 'all 3 required' after the list, '(1) A, then (2) B', and a list item that turns out to open a clause of its "
    "own ('..., the pink bedroom, the living room remains forbidden')": [
        (H, "The following three rooms must all be visited, order unimportant: the azure living room; the azure "
            "exercise room; the lemon-yellow restroom.",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
        (H, "Four rooms are to be visited, in no prescribed order: the kitchen; the living room; the exercise room; "
            "and the dining room.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
        (H, "living rm + exercise rm + yellow restroom. all 3 req'd, seq free",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
        (H, "Your route should consist of two stops, taken in order: (1) the aqua-coloured kitchen, then (2) the pink "
            "bedroom, not to be confused with the master bedroom. The living room is to be avoided entirely.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)"),
        (H, "Your objective consists of two sequential visits, the cyan kitchen followed by the pink bedroom, subject "
            "to the standing constraint that the living room remains off-limits throughout.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)"),
        (H, "Objective: reach one of two rooms, the cyan kitchen or the purple dining room; thereafter, the "
            "rose-coloured bedroom is to be entered.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
    ],
    "times in ornate clauses: 'it is within a 5-second window that X' (a cleft), 'whose observation is subsequently "
    "relayed by reaching X', 'carries it on to', 'recharge regularly, ... at least once in every four-second window'": [
        (O, "It is within a 5-second window that each of the four ingredients must be gathered, by one robot or the "
            "other, which then carries it on to the red cooking room.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (R, "It is required that every blue observation spot be observed by some rover, whose observation is "
            "subsequently relayed by reaching one of the red transmitters inside a 2-second window.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (R, "Ensure that all rovers recharge regularly, visiting either charging station at least once in every "
            "four-second window, while between them covering all four observation spots, each observation being "
            "followed within two seconds by a visit to either transmitter.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
    ],
    "numbered pairs said in part: 'all the way to 5', 'likewise for the keys and doors numbered 3, 4 and 5', 'key N "
    "before door N for all 5', 'respect the key-before-door rule for all seven pairs:' before its pairs": [
        (C1, "ok so hit goal 1 and goal 2, and get every key, each one before its door - key 1 before door 1, key 2 "
            "before door 2, all the way to 5",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) "
         "U[0,inf] enter(key2) & not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & "
         "not_enter(door5) U[0,inf] enter(key5)"),
        (C1, "Under the constraint that no wall is ever touched, navigate to both goal regions while honouring the "
            "rule that key 1 precedes door 1, key 2 precedes door 2, and likewise for the keys and doors numbered 3, "
            "4 and 5.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) "
         "U[0,inf] enter(key2) & not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & "
         "not_enter(door5) U[0,inf] enter(key5)"),
        (C1, "both blue goals pls. rule: key N before door N for all 5, and stay off the walls",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) "
         "U[0,inf] enter(key2) & not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & "
         "not_enter(door5) U[0,inf] enter(key5)"),
        (C3, "Without ever brushing against a wall, bring the robot to every goal on the map. Throughout, respect the "
            "key-before-door rule for all seven pairs: door 1 only after key 1, door 2 only after key 2, and so forth"
            " up to door 7 only after key 7.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & F[0,inf] "
         "enter(goal5) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & "
         "not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] "
         "enter(key5) & not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) U[0,inf] enter(key7)"),
    ],
    "each robot to its own goal: a cleft ('it is to the goal bearing its own number that each robot must travel'), "
    "'send the robots to the goals in numerical correspondence', 'each of you ... your own number', 'the goal with "
    "your number on it', and '1 to 1, 2 to 2, etc' said after it": [
        (W, "It is to the goal bearing its own number that each robot must travel: the first robot to the first goal, "
            "the second to the second, and so forth through the fourth.",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
        (W, "Send the robots to the goals in numerical correspondence: the first robot to the first goal, the second "
            "to the second, and so on through the fourth.",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
        (W, "each of u head to the goal with ur own number pls - 1 to 1, 2 to 2, etc",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
        (W, "each of you go to the goal with your number on it pls",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
        (W, "robot 1 to goal 1, 2 to 2, etc",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
    ],
    "labels and headings: 'stage one, X; stage two, Y', 'Access rule:', 'big one:', 'the team's goal is to', 'your "
    "itinerary is a strict sequence of three stops:', 'it is in the following order that the rooms must be reached:', "
    "'Prohibition:' before a sentence that says the avoidance itself (the label alone goes)": [
        (H, "Your task comprises two stages: stage one, entering the kitchen by second 10; stage two, going on to the "
            "dining area.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (C2, "Objective: reach goal 1, goal 2, goal 3 and goal 4, in any order. Access rule: door 1 is forbidden until"
            " key 1 has been entered, door 2 until key 2, door 3 until key 3, and all three keys must eventually be "
            "entered.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & "
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3)"),
        (C3, "big one: visit every goal, collect all seven keys, and don't walk through any door til you've got its "
            "key. oh and stay off the walls",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & F[0,inf] "
         "enter(goal5) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & "
         "not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] "
         "enter(key5) & not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) U[0,inf] enter(key7)"),
        (O, "The team's goal is to gather every ingredient, and whichever robot collects one must then go to the "
            "cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (H, "Your itinerary is a strict sequence of three stops: the exercise room, then the living room, and lastly "
            "the master bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "Objective: reach the yellow restroom by the 20-second mark and subsequently go to the kitchen. "
            "Prohibition: the dining room may not be entered at any time.",
         "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen)) & G[0,inf] not_enter(dining_room)"),
        (H, "Prohibition: the dining room, at all times. Go to the kitchen.",
         "G[0,inf] not_enter(dining_room) & F[0,inf] enter(kitchen)"),
    ],
    "keys and doors in shorthand: 'key 1 then door 1 etc' after 'keys before doors', 'key1<door1', '(all keys)', 'key "
    "1/2/3 before door 1/2/3' and 'keys 1/2/3' (it had been 'keyss'), 'door 2 must not be entered before you do'": [
        (C2, "need u to reach every goal (there's 4). keys before doors pls, key 1 then door 1 etc, and grab all the "
            "keys",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & "
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3)"),
        (C2, "visit g1,g2,g3,g4 | key1<door1, key2<door2, key3<door3 (all keys)",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & "
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3)"),
        (C2, "ok so reach every goal (there are four) and make sure you grab key 1/2/3 before going through door "
            "1/2/3. walls are a no",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & "
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3)"),
        (C2, "reach every goal and grab keys 1/2/3 before going through doors 1/2/3",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & "
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3)"),
        (C1, "Collect key 2 (door 2 must not be entered before you do) and reach the second goal, lingering there for "
            "3 seconds.",
         "not_enter(door2) U[0,inf] enter(key2) & F[0,inf] G[0,3] enter(goal2)"),
        (C1, "Door 2 is to remain unentered until key 2 has been picked up, which must happen at some point, and the "
            "second goal is to be occupied without interruption for three seconds.",
         "not_enter(door2) U[0,inf] enter(key2) & F[0,inf] G[0,3] enter(goal2)"),
    ],
    "robots and their pick-ups: 'it falls to the first robot to gather X and to the second to gather Y', 'ingredient "
    "stations - 1, 2, 3 and 4 -', '1 gets ingredients 1 and 2 gets ingredients 4', 'which robot handles which "
    "ingredient is for you to decide', 'bot1>g1 / bot2>g2', 'any bot per goal', 'at some pt', '= ur call'": [
        (O, "It falls to the first robot to gather ingredient 1 and to the second to gather ingredient 4; once each "
            "has its ingredient, it must make its way to the red cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (O, "Objective: all four blue ingredient stations - 1, 2, 3 and 4 - must be visited, each by at least one "
            "robot that thereafter carries on to the cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "hey bots, 1 gets ingredients 1 and 2 gets ingredients 4, and then each of you brings yours back to the "
            "cooking room ok?",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (O, "Divide the gathering as you see fit between the two robots, so long as each of ingredients 1 through 4 "
            "gets collected by someone; every robot that collects an ingredient must subsequently head into the "
            "cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "No ingredient may be left behind: for each of the four blue alcoves, at least one robot must go there and"
            " then go on to the cooking room. Which robot handles which ingredient is for you to decide.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (W, "assignments fixed: bot1>g1 / bot2>g2 / bot3>g3 / bot4>g4.",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
        (W, "end state: all 4 blue goals taken, any bot per goal, parked there for good.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] enter(g3)) & "
         "any(F[0,inf] G[0,inf] enter(g4))"),
        (W, "g1-g4: each needs >=1 bot there at some pt. who takes which = ur call",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
        (W, "Send a robot to each goal.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
        (W, "The team's objective is simple: no blue goal on the top wall should go unvisited. Which robot reaches "
            "which goal is left entirely open.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
        (W, "It is required that, at the close of the run, each blue goal be occupied by a robot - one that, having "
            "arrived, never again leaves.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] enter(g3)) & "
         "any(F[0,inf] G[0,inf] enter(g4))"),
    ],
    "rovers: 'keeping every rover's time away from the chargers to 4 seconds at most', 'with each spot's observer "
    "reaching a transmitter inside 2 seconds after the observation', 'never letting more than 4 s pass before their "
    "next visit to', 'at intervals of no more than 4 seconds', 'a strict recharging schedule: a charging station at "
    "least every 4 seconds', 'any rover may take any spot'": [
        (R, "Keeping every rover's time away from the chargers to 4 seconds at most, have the rovers cover all four "
            "observation spots, with each spot's observer reaching a transmitter inside 2 seconds after the "
            "observation.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
        (R, "It is essential that all three rovers keep recharging, never letting more than 4 s pass before their next"
            " visit to a green station, while spots o2 and o3 are each observed by one rover or another.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3))"),
        (R, "spots o2 and o3 must each be observed by a rover, while all three rovers recharge at intervals of no more"
            " than 4 seconds.",
         "any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3)) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "Observe the second and third observation spots, using whichever rovers you like, while keeping all three "
            "rovers on a strict recharging schedule: a charging station at least every 4 seconds.",
         "any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3)) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "Please have the rovers observe spots o1, o2, o3 and o4 (any rover may take any spot), with the observing "
            "rover then transmitting from either t1 or t2 within 2 s; every rover must recharge within every 4 s.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2)))) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
    ],
    "HouseWorld phrasings: 'your next destination is X', 'after which X should be your next destination', 'pay a "
    "five-second visit to', 'make a three-second stop in', 'one of those two, A or B', 'sm blue rm', 'lg blue rm', "
    "'the lager blue room', an emoji": [
        (H, "Begin by navigating to the kitchen. Having reached it, your next destination is the bedroom (the pink "
            "one, not the master bedroom). Throughout, keep entirely clear of the blue living room in the centre of "
            "the house.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)"),
        (H, "Kindly pay a five-second visit to the red restroom, after which the master bedroom should be your next "
            "destination.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "Please make a three-second stop in the bedroom painted pink, keeping out of the cyan kitchen for the "
            "entire duration of the mission.",
         "F[0,inf] G[0,3] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
        (H, "first hit one of those two, kitchen or dining, and then make your way over to the bedroom",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "sm blue rm 1st, then lg blue rm, then green rm",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "First go to the smaler blue room, then the lager blue room, and finaly the green room.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "kitchen or dining room, your pick 😄 then bedroom after (regular one not master)",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (C1, "The second goal is your destination, where you are to linger for a full three seconds; door 2, however, "
            "remains forbidden until key 2 has been collected.",
         "F[0,inf] G[0,3] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
    ],
    "rovers' transmissions tied to their observations: 'that transmits - i.e. enters t1 or t2 - within two seconds of "
    "observing' (the deadline had been lost: a wrong answer), 'some robot that, within the next 2 s, reaches X', "
    "'after each one reach X', '(o2 and o3)' after the spots' description": [
        (R, "It is required that all three rovers return to a charging station (c1 or c2) within four seconds from any"
            " point in time, and that every observation spot be covered by some rover that transmits—i.e. enters t1 or"
            " t2—within two seconds of observing.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
        (R, "every observation spot be covered by some rover that enters t1 or t2 within two seconds of observing.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (R, "Objective: observe o1, o2, o3 and o4, each by some robot that, within the next 2 s, reaches a transmitter"
            " (t1 or t2). Standing constraint: no robot may ever go more than 4 s without visiting a green charging "
            "station.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2)))) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "ok rovers: cover all four blue spots (any of u), after each one reach a red transmitter in 2s or less, "
            "and nobody goes more than 4s without a charging stop",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2)))) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "observe all four spots between you, and after each one get to a transmitter within 2 secs",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (R, "It is required that the upper-left and lower-right observation spots (o2 and o3) each be observed by a "
            "rover, while all three rovers recharge at intervals of no more than 4 seconds.",
         "any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3)) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
    ],
    "the number as an index: 'for every number from 1 to 7, the door of that number ... the key of that number', 'for "
    "each number from 1 to 5, ... the key bearing the same number'; 'as for the seven doors, treat each as impassable "
    "until'; 'are ultimately reached' is 'eventually'; 'every ingr. (1-4)'": [
        (C3, "The robot must reach all five goals. In addition, each of the seven keys must be entered, and for every "
            "number from 1 to 7, the door of that number may not be entered before the key of that number.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & F[0,inf] "
         "enter(goal5) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & "
         "not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] "
         "enter(key5) & not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) U[0,inf] enter(key7)"),
        (C1, "Collect all five yellow keys and reach the two blue goals; for each number from 1 to 5, the red door of "
            "that number stays off-limits until you have visited the key bearing the same number. Do not touch the "
            "walls.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) "
         "U[0,inf] enter(key2) & not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & "
         "not_enter(door5) U[0,inf] enter(key5)"),
        (C3, "Visit each of the five goals; as for the seven doors, treat each as impassable until you have entered "
            "its matching key, and make sure that all seven keys are entered.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & F[0,inf] "
         "enter(goal5) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & "
         "not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] "
         "enter(key5) & not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) U[0,inf] enter(key7)"),
        (C1, "Before entering any door, obtain the key bearing the same number; see to it that all five keys are "
            "obtained at some point, and make sure both goals are ultimately reached.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5) & F[0,inf] "
         "enter(goal1) & F[0,inf] enter(goal2)"),
        (O, "every ingr. (1-4) collected by a robot, which then goes to cooking rm",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
    ],
    "remarks on the visits: '. No deadline applies to the second visit.', 'taking as long as required', 'Both visits "
    "are mandatory, and in that order.'": [
        (H, "Objective: enter the kitchen before 10 seconds have elapsed; subsequently, proceed to the dining room. No"
            " deadline applies to the second visit.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "Arrive at the kitchen within a 10-second window from the start; then, taking as long as required, "
            "continue to the dining room. Both visits are mandatory, and in that order.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "visit the kitchen and the dining room. Both visits are mandatory.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(dining_room)"),
    ],
    "an order word with only politeness after it: 'in that order please', 'in order please' (the order had been lost "
    "or read as free: wrong answers); 'as you please' still leaves the order free": [
        (H, "kitchen, gym, bedroom in that order please",
         "F[0,inf] (enter(kitchen) & F[0,inf] (enter(exercise_room) & F[0,inf] enter(bedroom)))"),
        (H, "kitchen, gym, bedroom, in order please",
         "F[0,inf] (enter(kitchen) & F[0,inf] (enter(exercise_room) & F[0,inf] enter(bedroom)))"),
        (H, "kitchen, gym, bedroom, in whatever order you please",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room) & F[0,inf] enter(bedroom)"),
    ],
    "probes 38 and 39 (read after one run): 'X is your eventual destination, but before you get there, Y', 'is visited"
    " after that restroom', 'having picked up the key before ever going through the door', 'delivers what it gathered "
    "to', 'every ingredient, once picked up, is brought by its collector to', 'transmit <=2s after each', 'for o1, o2,"
    " o3 and o4, some rover should observe the spot and then', 'by some rover each one', 'any robot may fill any "
    "goal', 'within 2 s of observing a spot' before another clause (all had been wrong answers)": [
        (H, "The bedroom is your eventual destination, but before you get there, you must pass through at least one of"
            " the following: the kitchen or the dining room.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "Please ensure the following: the yellow restroom is reached within 20 seconds, the kitchen is visited "
            "after that restroom, and the dining room is never entered.",
         "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen)) & G[0,inf] not_enter(dining_room)"),
        (H, "Visit exercise room, after this living room and last the master bedroom, in this order please.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (C1, "Make your way to the second goal and hold your position there for a span of three seconds, having picked"
            " up the second key before ever going through the second door.",
         "F[0,inf] G[0,3] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
        (O, "Each of the four ingredient stations must be visited by a robot that subsequently delivers what it "
            "gathered to the cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "Between the two of you, gather ingredients 1, 2, 3 and 4, making sure that every ingredient, once picked "
            "up, is brought by its collector to the cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (R, "- observe all 4 spots - transmit (t1 or t2) <=2s after each - every rover recharge within 4s, always",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2)))) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "At every moment, each rover must reach a charger (c1 or c2) within the following four seconds. Meanwhile,"
            " for o1, o2, o3 and o4, some rover should observe the spot and then transmit from t1 or t2 within 2 "
            "seconds.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & "
         "any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))"),
        (R, "Every rover must to recharge inside 4 seconds always, and the observation spot 2 and 3 must be observe by"
            " some rover each one.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3))"),
        (R, "Within two seconds of observing a spot, a rover must reach a transmitter, either t1 or t2, and every one "
            "of the spots o1 through o4 must be observed in this manner by some rover.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (W, "Ensure that each goal region eventually has a robot settled inside it permanently; any robot may fill any"
            " goal.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] enter(g3)) & "
         "any(F[0,inf] G[0,inf] enter(g4))"),
        (W, "r1 to g1, r2 to g2, 3 to 3 and 4 to 4",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
    ],
    "probes 38 and 39's refusals (read after one run): rovers ('each observation followed within 2 s by the same rover"
    " arriving at X', 'a charging schedule that never lets four seconds pass without a recharge', 'recharge interval "
    "4s max', 'keep all three rovers charged by having each of them visit'), robots and pick-ups ('the first robot "
    "collects from station 1, the second from station 4, and each, after collecting, must', 'and after grabbing, each "
    "of you heads', 'inside a five-second deadline'), goals ('each robot has its own assigned destination, matching "
    "its number:', 'match the robots to goals by index, so that', 'r1 goal1 / r2 goal2', 'no goal remains unvisited', "
    "'every goal region (1, 2, 3 and 4)'), keys ('key i < door i', 'treat doors 1-3 as impassable until'), a heading "
    "('Your objective comprises two ordered visits and one standing prohibition:') and 'never he enter'": [
        (R, "Have the rovers observe every observation spot between them, with each observation followed within 2 s by"
            " the same rover arriving at a transmitter.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (R, "Please make sure spot 2 and spot 3 are each observed by one of the rovers, while keeping every rover on a"
            " charging schedule that never lets four seconds pass without a recharge.",
         "any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3)) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "obs: o2 + o3 (anyone). recharge interval 4s max, all rovers",
         "any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3)) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "Keep all three rovers charged by having each of them visit c1 or c2 at least once in every 4-second "
            "window; additionally, ensure that o2 and o3 are each observed by some rover.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3))"),
        (O, "Assignments are as follows: the first robot collects from ingredient station 1, the second from "
            "ingredient station 4, and each, after collecting, must make its way to the cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (O, "robot 1 grab ingredient 1, robot 2 grab ingredient 4, and after grabbing, each of you heads to the "
            "cooking room",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (O, "Pick up all four ingredients, each one inside a five-second deadline and by any robot, and the robot "
            "responsible then goes to the cooking room.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (W, "Each robot has its own assigned destination, matching its number: a1 must reach g1, a2 must reach g2, a3 "
            "must reach g3, and a4 must reach g4.",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
        (W, "Match the robots to goals by index, so that the first robot enters the first goal, the second robot the "
            "second goal, and so on through the fourth.",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
        (W, "r1 goal1 / r2 goal2 / r3 goal3 / r4 goal4",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
        (W, "Make sure that no goal on the top wall remains unvisited: for every one of g1 through g4, some robot must"
            " enter it at some point.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
        (C2, "Ensure that every goal region (1, 2, 3 and 4) is eventually entered; ensure likewise that keys 1, 2 and "
            "3 are each visited before their matching doors are passed; and ensure that the walls are never touched.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & "
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3)"),
        (C3, "goals 1-5. keys 1-7 all; key i < door i. no wall contact",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & F[0,inf] "
         "enter(goal5) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & "
         "not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] "
         "enter(key5) & not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) U[0,inf] enter(key7)"),
        (C2, "Avoid the walls at all times. Within that constraint, enter each of the four goals, and treat doors 1-3 "
            "as impassable until you have entered their corresponding keys, all of which must be entered.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & "
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3)"),
        (H, "Your objective comprises two ordered visits and one standing prohibition: begin by entering the kitchen, "
            "subsequently enter the bedroom (the pink one, not the master bedroom), and throughout the entire mission "
            "keep out of the blue living room.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)"),
        (H, "Inside of 20 seconds the robot must arrive in the yellow restroom and then go to kitchen. Never he enter "
            "the dining room.",
         "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen)) & G[0,inf] not_enter(dining_room)"),
        (R, "every robot never stays more than 4 seconds without to recharge",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
    ],
    "'that it refrain from' is the robot, not the place named before it (the bedroom had been both visited and "
    "avoided); 'The living room, it is forbidden to enter'; 'door k (k = 1 to 7) may not be entered' (an index range "
    "before the verb)": [
        (H, "It is essential that the robot enter the kitchen and, at some later point, the bedroom, and equally "
            "essential that it refrain at all times from entering the living room.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)"),
        (H, "Robot should visiting the kitchen and then the bedroom, the pink one. The living room, it is forbidden to"
            " enter during all the time.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)"),
        (C3, "The robot must eventually reach goals 1, 2, 3, 4 and 5. Furthermore, door k (k = 1 to 7) may not be "
            "entered until key k has been entered, and every one of the seven keys has to be entered. Walls are to be"
            " avoided throughout.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & F[0,inf] "
         "enter(goal5) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & "
         "not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] "
         "enter(key5) & not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) U[0,inf] enter(key7)"),
        (O, "ingr i (i=1..4): collected within 5s by a1 or a2 → same agent to cooking room later.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
    ],
    "after the measurement: 'r1: fetch X and bring it to Y. r2: same thing but Z' says the labelled robot's task again"
    " with Z (robot 2's return had been dropped: a wrong answer of probe 39), and 'r2: same thing' with nothing to say"
    " again is refused, not skipped": [
        (O, "r1: fetch ingredient 1 and bring it to the cooking room. r2: same thing but ingredient 4 ok?",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (O, "robot 1: fetch ingredient 1 and bring it to the cooking room. robot 2: same thing but ingredient 4 ok?",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (O, "r1 fetches ingredient 1 and brings it to the cooking room; r2 does the same with ingredient 4",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (O, "r1: fetch ingredient 1 and bring it to the cooking room. r2: same thing ok?",
         "refuse:could not understand 'does_the_same'; say it in full"),
        (O, "a1, you grab the stuff from ingredients 1 and bring it over to the cooking room. a2, same deal but with "
            "ingredients 4 - pick it up then get to the cooking room too.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
