"""Round-22 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import H, O, R, W, Rows, check_row, parametrized

C1, C2, C3 = "chip-env1", "chip-env2", "chip-env3"

CONSTRUCTS: Rows = {
    "'no X may be left behind' visits every X (each had been avoided: a wrong answer); ', only that some agent does "
    "and that this same agent ...' after a remark that the agent is free goes on from each visit": [
        (O, "no ingredient may be left behind, and whoever takes one goes to the cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "leave no ingredient behind; it does not matter which robot takes a given one, only that some robot does "
            "and that this same robot then reaches the cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (W, "no goal is to be left behind: some robot reaches each.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
    ],
    "'likewise, once robot 2 has Y, it too should head there': 'there' is where the clause before 'likewise' went (the"
    " cooking room had been lost: a wrong answer)": [
        (O, "once robot 1 has ingredient 1, it should go to the cooking room; likewise, once robot 2 has ingredient 4,"
            " it too should head there.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (O, "when a1 has picked up ingredient 1 it must proceed to the cooking room; likewise, when a2 has picked up "
            "ingredient 4, it must go there as well.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
    ],
    "'having first X, and not a moment sooner, ... Y' is 'only after X, Y' (the order had been lost: a wrong answer)": [
        (H, "having first visited the gym, and not a moment sooner, the robot should enter the living room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "having called at the kitchen, and not one second earlier, go into the dining room.",
         "not_enter(dining_room) U[0,inf] (enter(kitchen) & F[0,inf] enter(dining_room))"),
    ],
    "a means in brackets stays with its verb: 'transmitting (by reaching either transmitter) within two seconds' (the "
    "bound had been read apart: a wrong answer)": [
        (R, "observe all four spots, the observer in each case transmitting (by reaching either transmitter) within "
            "two seconds.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (R, "observe o2 and o3, each observer reporting (via t1 or t2) within 2 seconds.",
         "any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | "
         "enter(t2))))"),
    ],
    "'ultimately, and from that point onward without interruption', 'from that moment forward': eventually and for "
    "good (a plain visit had been read: a wrong answer)": [
        (W, "ultimately, and from that point onward without interruption, every goal must contain some robot.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] enter(g3)) & "
         "any(F[0,inf] G[0,inf] enter(g4))"),
        (W, "eventually, and from that moment forward, g1 and g2 must each be occupied by some robot.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2))"),
        (W, "each goal must eventually hold some robot, and from then onwards uninterrupted.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] enter(g3)) & "
         "any(F[0,inf] G[0,inf] enter(g4))"),
    ],
    "non-native phrasings: 'you must not go at no time' (a stressed negation, not two), 'before that you take its "
    "key', 'every door before its key you do not enter', 'after the observing the robot must', 'must all 4 seconds "
    "come'": [
        (H, "go to the gym. into the kitchen you must not go at no time.",
         "F[0,inf] enter(exercise_room) & G[0,inf] not_enter(kitchen)"),
        (H, "visit the dining room, and you do not enter the living room at no moment.",
         "F[0,inf] enter(dining_room) & G[0,inf] not_enter(living_room)"),
        (C2, "reach all goals and you do not enter any door before that you take its key.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & "
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3)"),
        (C3, "every door before its key you do not enter; all goals you reach.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5) & "
         "not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) U[0,inf] enter(key7) & F[0,inf] enter(goal1) & "
         "F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & F[0,inf] enter(goal5)"),
        (R, "o2 must be observed by some robot, and after the observing the robot must within 2 seconds be at a "
            "transmitter.",
         "any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | enter(t2))))"),
        (R, "every robot must all 4 seconds come to a charging station, and o1 is observed by some robot.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] enter(o1))"),
    ],
    "indexed forms with one name or glued names: 'some agent -> ingredient_i -> cooking room, i = 1..4' (one sequence "
    "per number), 'visit goal i, i = 1..4' (one list), 'ai reaches gi, i=1..4', 'a_i to g_i'": [
        (O, "each ingredient i = 1..4: some agent -> ingredients_i -> cooking room",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "for each ingredient i = 1..4, some agent -> ingredient i -> cooking room",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (W, "visit goal i, i=1..4",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
        (W, "every goal i (i = 1..4) must be reached by some robot",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
        (W, "ai reaches gi, i=1..4",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
        (W, "a_i -> g_i (i = 1..4)",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
    ],
    "STL shorthand as words: 'F<=10 X', 'F[0,10] X', 'G[0,3] X', 'G F[0,4] X', 'F X', '!X', 'X U Y' ('G !living_room' "
    "had visited the living room: a wrong answer); 'u' after a word that is not a name stays 'you'": [
        (H, "F<=10 kitchen, then dining rm",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "G !living_room, F kitchen",
         "G[0,inf] not_enter(living_room) & F[0,inf] enter(kitchen)"),
        (H, "F kitchen & F bedroom, never the gym",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(bedroom) & G[0,inf] not_enter(exercise_room)"),
        (C1, "F[0,inf] G[0,3] goal2; !door2 U key2",
         "F[0,inf] G[0,3] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
        (C3, "F goal1..goal5, !door_i U key_i (i=1-7)",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & F[0,inf] "
         "enter(goal5) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & "
         "not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] "
         "enter(key5) & not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) U[0,inf] enter(key7)"),
        (R, "G F[0,4] charger, all rovers; observe o2 & o3",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3))"),
        (H, "thank u, then u go to the kitchen",
         "F[0,inf] enter(kitchen)"),
    ],
    "terse and notation: '1st', '2nd: bedroom' after '1st stop:', '(blue, centre)', 'r1: g1 / r2: g2', 'keys 1-5 -> "
    "doors 1-5' (each key before its door; 'robot i -> goal i' stays an assignment), 'goals one, two, three and four',"
    " 'each before door', 'ingr 1,2,3,4', 'end config ->'": [
        (H, "kitchen 1st -> pink bedroom after; living rm (blue, centre) = no-go",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)"),
        (H, "1st stop: the gym or the kitchen. 2nd: the bedroom.",
         "F[0,inf] ((enter(exercise_room) | enter(kitchen)) & F[0,inf] enter(bedroom))"),
        (W, "r1: g1 / r2: g2 / r3: g3 / r4: g4.",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
        (O, "r1: ingr1 then cooking room / r2: ingr4 then cooking room",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (C1, "both goals. keys 1-5 -> doors 1-5.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) "
         "U[0,inf] enter(key2) & not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & "
         "not_enter(door5) U[0,inf] enter(key5)"),
        (W, "robot i -> goal i, i=1..4.",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
        (C2, "visit goals one, two, three and four, and each key before its door.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & "
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] "
         "enter(key3)"),
        (C3, "goals 1-5; keys 1-7 each before door",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & F[0,inf] "
         "enter(goal5) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & "
         "not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] "
         "enter(key5) & not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) U[0,inf] enter(key7)"),
        (O, "ingr 1,2,3,4: each picked up by some robot; that robot then goes to the cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (W, "end config -> every goal occupied by some robot.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] enter(g3)) & "
         "any(F[0,inf] G[0,inf] enter(g4))"),
    ],
    "the follow-up robot: 'the robot which is collecting', 'the agent that makes a given visit', 'each collecting "
    "agent', '(by either agent, in any allocation), with each collecting agent ...' (the cooking room had been visited"
    " by some robot on its own: wrong answers); 'following their respective pick-ups (ingredient 1 for a1, ingredient "
    "4 for a2)'": [
        (O, "all four ingredients are collected by any robot, and the robot which is collecting goes to the cooking "
            "room after that.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "each ingredient is visited by some agent, and the agent that makes a given visit then proceeds to the "
            "cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "within 5 s every ingredient is picked up (by either agent, in any allocation), with each collecting agent"
            " then going to the cooking room.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "following their respective pick-ups (ingredient 1 for a1, ingredient 4 for a2), both agents go to the "
            "cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (O, "it falls to a2 to gather ingredient 4 and to a1 to gather ingredient 1, after which each goes to the "
            "cooking room.",
         "F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2)) & F[0,inf] (enter(ingredients1, a1) & "
         "F[0,inf] enter(cooking_room, a1))"),
        (O, "split the 4 ingredients however you want, just make sure each one is grabbed by a robot that then goes to"
            " the cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "deadline 5 s for gathering each ingredient (either robot). the collector then goes to the cooking room.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
    ],
    "guards and orders: 'visit key 2, and before that do not enter door 2' is 'until then' (the door had been avoided "
    "for good: a wrong answer); 'by one member of the team' (read as a deadline of 1 s: a wrong answer); 'let no X "
    "remain uncollected beyond the 5-second mark' ('remain' had been read as part of the place)": [
        (C1, "go to goal 2. visit key 2, and before that do not enter door 2.",
         "F[0,inf] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
        (C1, "reach goal 1; pick up key 3, and before this don't go through door 3.",
         "F[0,inf] enter(goal1) & not_enter(door3) U[0,inf] enter(key3)"),
        (W, "each goal is reached by at least one member of the robot team.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
        (O, "let no ingredient remain uncollected beyond the 5-second mark; whoever collects one then goes to the "
            "cooking room.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (H, "go to the living room, but it must stay untouched until the gym has been visited.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
    ],
    "exceptions: 'apart from X, visit each of the remaining rooms' (the fronted 'apart from' had been read as 'as well"
    " as': the bedrooms visited, a wrong answer), 'the sleeping quarters and the lavatories' (both bedrooms)": [
        (H, "apart from the bedrooms, visit all remaining rooms, that is, the kitchen, the living room, the gym and "
            "the dining room.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
        (H, "leaving aside both bedrooms and both restrooms, you are to call at each of the remaining rooms.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
        (H, "with the exception of the sleeping quarters and the lavatories, visit every room.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
    ],
    "rover phrasings: 'observe o1,o2,o3,o4 -> transmit' (each observation followed; a sequence had been read), "
    "'observe (any rover), transmitter within 2 s', 'not more rare than every 4 s', 'none may go more than', 'standing"
    " requirement for all three rovers:'": [
        (R, "observe o1,o2,o3,o4 -> transmit within 2 s after.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (R, "spots 1-4: observe (any rover), transmitter within 2 s.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o2) & F[0,2] (enter(t1) | "
         "enter(t2)))) & any(F[0,inf] (enter(o3) & F[0,2] (enter(t1) | enter(t2)))) & any(F[0,inf] (enter(o4) & F[0,2]"
         " (enter(t1) | enter(t2))))"),
        (R, "every rover must recharge not more rare than every 4 seconds, and o2 is observed by some rover.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] enter(o2))"),
        (R, "standing requirement for all three rovers: none may go more than 4 s without a charger. o1 is observed by"
            " some rover.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] enter(o1))"),
    ],
    "house and wall phrasings: 'the bedroom which is pink', 'any one of the two', 'the order is egal', 'the blue room "
    "more small', 'for finish', 'bed/bath rooms', 'at the heart of the house', 'lining the upper wall', 'which robot "
    "is no problem', 'u get the idea', 'robot number 1', 'in same way', 'does not go out anymore', 'wihtout', 'stay "
    "their', 'the goal bearing the same number as itself'": [
        (H, "go to the kitchen or the dining room, any one of the two, and after that to the bedroom which is pink.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "visit the living room, the gym and the yellow restroom, the order is egal.",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
        (H, "first the blue room more small, then the blue room more big, and for finish the green room.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "kitchen + living rm + dining rm, any order (bed/bath rooms not req'd)",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(dining_room)"),
        (W, "each of the four goal zones lining the upper wall must be reached by some robot, which robot is no "
            "problem.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
        (W, "bot 1 to goal 1, bot 2 to goal 2, u get the idea, same for 3 and 4",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
        (W, "robot number 1 goes to goal number 1, and in same way robot 2 to goal 2.",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2)"),
        (W, "in the end each goal is occupied by one robot, who stays there and does not go out anymore.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] enter(g3)) & "
         "any(F[0,inf] G[0,inf] enter(g4))"),
        (W, "each goal must be occupied by some robot at the end, and it has to stay their wihtout leaving.",
         "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2)) & any(F[0,inf] G[0,inf] enter(g3)) & "
         "any(F[0,inf] G[0,inf] enter(g4))"),
        (W, "let every robot head to the goal bearing the same number as itself.",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
    ],
    "probe-33 phrasings: 'until 20 seconds' as a deadline where nothing is held or kept out ('wait there until 5 s' "
    "stays), 'in the final to', 'and like this until robot 4 in goal 4', 'blue goals x4 -> each' (goal 4 alone had "
    "been read: a wrong answer), '; after, each one goes'": [
        (H, "yellow restroom until 20 seconds you reach, then kitchen you visit.",
         "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen))"),
        (H, "wait in the gym until 5 s, then go to the kitchen.",
         "refuse:'then go to the kitchen wait in the gym': 'until' needs something to stay out of before it"),
        (H, "first you go to the gym, after to the living room, and in the final to the master bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (W, "each robot needs to arrive in the goal with the same number as it: robot 1 in goal 1, robot 2 in goal 2, "
            "and like this until robot 4 in goal 4.",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
        (W, "blue goals ×4 → each visited by any agent.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
        (O, "robot 1 must take ingredient 1 and robot 2 ingredient 4; after, each one goes to the cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (O, "each ingredient must be picked by some robot until 5 seconds, and after that robot goes to the cooking "
            "room.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
    ],
    "the development data's refusals: 'each robot that picked one up' and 'the agent who made it' are the robot of the"
    " visit before ('each robot' had been every robot: a wrong answer waiting), 'keeping every rover within 4 s of a "
    "charger, ...', 'left alone until', 'the same agent may handle more than one ingredient', 'whenever it manages'": [
        (O, "within 5 s every ingredient is picked up by some robot, and each robot that picked one up then heads to "
            "the cooking room.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "collect every ingredient; every pickup is followed by a trip to the cooking room by the agent who made "
            "it.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (R, "keeping every rover, at all times, within 4 s of a charger, have o2 observed by some rover.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] enter(o2))"),
        (C2, "visit goal 1; each door must be left alone until its key has been entered.",
         "F[0,inf] enter(goal1) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & "
         "not_enter(door3) U[0,inf] enter(key3)"),
        (O, "some agent enters each ingredient and then the cooking room; the same agent may handle more than one "
            "ingredient.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "every ingredient is taken by some robot, which then goes to the cooking room, whenever it manages.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
    ],
    "verb-final clauses: 'kitchen first go, then bedroom go' (the order had been reversed: a wrong answer), 'X first, "
    "then Y, last Z' (Z had been read apart), '3 seconds stay there'": [
        (H, "kitchen first go, then bedroom go.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "gym first visit, then living room, last master bedroom go.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (H, "gym first, then living room, last master bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
        (C1, "goal 2 go and 3 seconds stay there. door 2 do not enter before key 2 enter.",
         "F[0,inf] G[0,3] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
        (H, "pink bedroom go, 3 seconds stay there, kitchen never enter.",
         "F[0,inf] G[0,3] enter(bedroom) & G[0,inf] not_enter(kitchen)"),
    ],
    "probe-34 phrasings: '... and after it must go', 'and after, it must', '... and after to go to Y' (Y had come "
    "first: a wrong answer), '(pink, on the right, not the master bedroom)' (the master bedroom had been avoided), "
    "'the bedroom is to follow', 'bedrooms and restrooms no need' (they had been avoided), 'which one not important' "
    "(a place had been avoided), 'should any goal remain untouched, the task is incomplete' (every goal had been "
    "avoided), 'the agent 2 the same, but with the ingredients 4'": [
        (H, "the robot has to go to the red restroom and stay there during 5 seconds, and after it must go to the "
            "master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "enter the kitchen before 10 seconds, and after, it must visit the dining room.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (O, "for each ingredient, one of the robots must take it and after to go to the cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (H, "the kitchen or the dining room must be entered first; the bedroom (pink, on the right, not the master "
            "bedroom) is to follow.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "visit the kitchen, the living room, the gym and the dining room. bedrooms and restrooms no need.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] "
         "enter(dining_room)"),
        (H, "kitchen or dining room to go first, which one not important. then the bedroom.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (W, "should any goal remain untouched by all four agents, the task is incomplete; each is visited by some "
            "agent.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
        (O, "agent 1 must take ingredient 1 and after to go to the cooking room; the agent 2 the same, but with "
            "ingredient 4.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
    ],
    "'X stays unentered until Y; only then enter X' ('only' says the guard again: the clause had been refused); "
    "headings ('checklist, order unimportant:', 'assignments:', 'goal coverage:', 'sequence unconstrained'); bullets; "
    "'it is within 5 s that ...'": [
        (H, "the living room must remain unentered until the gym has been visited; only then go into the living room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "before setting foot in the living room, the robot must call at the gym; only after that should it enter "
            "the living room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "checklist, order unimportant: • kitchen • dining room • gym",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(dining_room) & F[0,inf] enter(exercise_room)"),
        (O, "assignments: • a1: ingredients1, then the cooking room; • a2: ingredients4, then the cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & "
         "F[0,inf] enter(cooking_room, a2))"),
        (W, "goal coverage: for each of g1-g4, at least one agent enters it at some time.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
        (H, "required visits, sequence unconstrained: living room; gym; yellow restroom.",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
        (O, "it is within five seconds that every ingredient has to be picked up by some agent, which then goes to the"
            " cooking room.",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) & "
         "F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & "
         "any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
    ],
    "non-native infinitives: 'and to stay there', 'it must to go' (a second visit of the restroom had been read: a "
    "wrong answer)": [
        (H, "the robot have to go to the restroom red and to stay there during 5 seconds, and after it must to go to "
            "the master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (C1, "the robot must to reach goal 1 and to stay there for 3 seconds.",
         "F[0,inf] G[0,3] enter(goal1)"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
