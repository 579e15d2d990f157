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
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
