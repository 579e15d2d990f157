"""Round-15 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

import pytest
from construct_rows import C, H, O, R, W, Rows, check_row, parametrized

from autotamp.translate.offline import TranslationError, read
from autotamp.world.files import load_scenario

C2, C3 = "chip-env2", "chip-env3"

CONSTRUCTS: Rows = {
    "a guard said as 'without ... before doing so'; 'after is go' and 'after it to' are 'then'; 'bring "
    "the tour to a close by' is 'finally'": [
        (C, "Pick up key 2, without setting foot in door 2 before doing so, and reach goal 2.",
         "not_enter(door2) U[0,inf] enter(key2) & F[0,inf] enter(goal2)"),
        (H, "Stay in the red restroom for five second, after is go to the master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "go to the kitchen first and after it to the bedroom",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "Start at room 6, go on to room 5, and bring the tour to a close by entering room 3.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
    ],
    "'and only after that, B' after two visits keeps the order or refuses (it had lost it)": [
        (H, "Visit the gym, go on to the living room, and only after that, travel to the master bedroom.",
         "refuse:'after that travel to the master bedroom': say 'do not enter Y until"),
    ],
    "choices: 'select whichever is nearest between A and B', '(pick one)'; a free order said with a "
    "count ('these three visits') or 'which one is first, it is not matter'": [
        (H, "Select whichever is nearest between the kitchen and the dining room, visit it, and then go to the "
            "pink bedroom.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "kitchen or dining rm (pick one) -> then the gym",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(exercise_room))"),
        (H, "Visit the kitchen, the gym and the yellow restroom; any ordering of these three visits is acceptable.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
        (H, "visit the gym and the kitchen, which one is first, it is not matter",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
    ],
    "teams: 'all of you' is every robot, 'between all of you' and ', between them,' say nothing; "
    "'whoever does it has to' and 'the one who picked it up' are that robot; 'then each robot' goes on "
    "from each named robot": [
        (R, "observe o1, and all of you have to recharge at least every 4 secs.",
         "any(F[0,inf] enter(o1)) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "between all of you, observe o1 and o2",
         "any(F[0,inf] enter(o1)) & any(F[0,inf] enter(o2))"),
        (R, "the rovers should, between them, observe o1 and o2",
         "any(F[0,inf] enter(o1)) & any(F[0,inf] enter(o2))"),
        (R, "observe o1, and whoever does it has to reach t1 within 2 secs.",
         "any(F[0,inf] (enter(o1) & F[0,2] enter(t1)))"),
        (O, "every ingredient must be picked up by some robot; then the one who picked it up goes to the cooking "
            "room",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "Robot 1, grab ingredient 1; robot 2, grab ingredient 4. Then each robot heads to the cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
        (O, "a1: ingr1 -> cook rm | a2: ingr4 -> cook rm",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
        (W, "rbt1 to g1, rbt2 to g2",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2)"),
        (W, "a1->g1, a2->g2 (fixed pairing)",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2)"),
    ],
    "avoidance: 'give X a wide berth', 'free of any contact with', 'never bump into the wall' (every "
    "wall), 'keep X off your route'; a skipped 'off' would drop an avoidance, so it is refused (not "
    "before 'to')": [
        (H, "visit the kitchen while giving the dining room a wide berth",
         "F[0,inf] enter(kitchen) & G[0,inf] not_enter(dining_room)"),
        (C, "reach goal 1 while staying free of any contact with door 1",
         "F[0,inf] enter(goal1) & G[0,inf] not_enter(door1)"),
        (C, "reach goal 1 and never bump into the wall",
         "F[0,inf] enter(goal1)"),
        (H, "Keep the kitchen strictly off your route, and go to the bedroom.",
         "G[0,inf] not_enter(kitchen) & F[0,inf] enter(bedroom)"),
        (H, "Keep the kitchen off, and go to the bedroom.",
         "refuse:could not understand 'off', which may negate what it is about; say"),
        (H, "stay in the gym 5 seconds, then off to the kitchen",
         "F[0,inf] (G[0,5] enter(exercise_room) & F[0,inf] enter(kitchen))"),
    ],
    "every place visited: 'no X goes unvisited'; ranges 'every key from 1 through 3'; stays 'for a stay "
    "lasting 3 s', 'sit ther'": [
        (R, "see to it that no observation spot goes unvisited",
         "any(F[0,inf] enter(o1)) & any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3)) & any(F[0,inf] enter(o4))"),
        (C3, "visit every key from 1 through 3",
         "F[0,inf] enter(key1) & F[0,inf] enter(key2) & F[0,inf] enter(key3)"),
        (H, "settle into the gym for a stay lasting three seconds",
         "F[0,inf] G[0,3] enter(exercise_room)"),
        (H, "go to the gym and sit ther for 5 seconds",
         "F[0,inf] G[0,5] enter(exercise_room)"),
    ],
    "a description, then its places: with an exception ('every room except ..., it means A, B, C and D') "
    "or a count ('the three rooms that are not ...: A, B and C', which must match); a count before "
    "places named by number ('three rooms: room 5, room 6 and room 7')": [
        (H, "Visit every room except the bedrooms and the restrooms, it means the kitchen, the living room, the "
            "gym and the dining room.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(dining_room)"),
        (H, "Visit the three rooms that are not bedrooms or restrooms: the kitchen, the living room and the gym.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room)"),
        (H, "Visit the two rooms that are not bedrooms or restrooms: the kitchen, the living room and the gym.",
         "refuse:'the two rooms that are not bedrooms or restrooms , the kitchen , the"),
        (H, "Tour three rooms: room 5, room 6 and room 7.",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
    ],
    "an avoidance said with 'on the way', 'before this' or 'while', beside a later visit of that place, "
    "lasts until the other visit; said beside that guard, it is the guard again; 'on the way' after a "
    "whole route is for good": [
        (H, "exercise room first (no living room on the way!), then living room",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "First you visit exercise room, before this not enter living room; after you go to the living room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "go to the gym. never enter the kitchen. go to the kitchen.",
         "F[0,inf] enter(exercise_room) & G[0,inf] not_enter(kitchen) & F[0,inf] enter(kitchen)"),
        (H, "Go to the gym first and only then to the living room; never enter the living room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "go to the kitchen and then the bedroom, never passing through the living room along the way.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)"),
    ],
    "'conclude by heading to', 'finish by entering' are 'finally'": [
        (H, "visit the gym, and then conclude by heading to the bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(bedroom))"),
        (H, "visit the gym and finish by entering the bedroom",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(bedroom))"),
    ],
    "guards: 'X first before Y', 'until you have.' (with a typo), 'without having passed through door 2 "
    "beforehand'; a guard of a place until that place itself is just its visit": [
        (C, "sit in goal 2 for 3 secs, and pick up key 2 first before going into door 2",
         "F[0,inf] G[0,3] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
        (C, "visit key 2, and do not enter door 2 untill you have.",
         "not_enter(door2) U[0,inf] enter(key2)"),
        (C, "pick up key 2 without having passed through door 2 beforehand, and reach goal 2",
         "not_enter(door2) U[0,inf] enter(key2) & F[0,inf] enter(goal2)"),
        (C2, "collect keys 1 through 3 so that no door is passed before its key.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] enter(key3)"),
    ],
    "teams and frames: 'each one of the goals' is each goal (it had been one of them); 'before doing the "
    "same' says the other robot's follow-up again (refused when there is none); 'proceed so that', "
    "'arranging for'": [
        (W, "For each one of the four goals, at least one robot has to arrive there.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
        (O, "robot 1 visits ingredient 1 before going on to the cooking room, and robot 2 visits ingredient 4 "
            "before doing the same.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
        (O, "robot 1 visits ingredient 1 and robot 2 visits ingredient 4 before doing the same.",
         "refuse:could not understand 'does_the_same'; say it in"),
        (R, "Proceed so that o2 receives a visit from some rover, all the while ensuring that no rover stays "
            "away from a charger for longer than 4 seconds.",
         "any(F[0,inf] enter(o2)) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "observe o1 while arranging for o2 to be observed",
         "any(F[0,inf] enter(o1)) & any(F[0,inf] enter(o2))"),
    ],
    "teams: 'that rover' after a clause that gave no robot a task is refused (an aside had made it some "
    "new robot); 'with each robot, following its pickup, heading to' and 'after both are going to' go on "
    "from each named robot; 'both go to X: robot 1 after A, robot 2 after B'; 'o2 and o3 should each be "
    "observed by some rover' (each place, not each robot)": [
        (R, "observe o1 - any rover is fine - and right after, within 2 seconds, that rover has to hit a "
            "transmitter.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2))))"),
        (R, "any rover is fine; that rover has to hit t1 within 2 seconds.",
         "refuse:'that rover has to hit t1 within 2 seconds': 'that robot' names no"),
        (O, "Ingredient 1 is gathered by robot 1 and ingredient 4 by robot 2, with each robot, following its "
            "pickup, heading to the cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
        (O, "Robot 1 must to take the ingredient 1 and robot 2 the ingredient 4, after both are going to cooking "
            "room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
        (O, "Both robots need to go to the cooking room: robot 1 after picking up ingredient 1, robot 2 after "
            "picking up ingredient 4.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
        (R, "every rover recharges at least every 4 s; o2 and o3 should each be observed by some rover.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3))"),
    ],
    "recharging said twice: 'keeps returning to c1 or c2 so that it is never more than 4 s away from its "
    "next charge'; a 'while' clause is not a follow-up; nonnative 'go to X during 2 s' is a deadline": [
        (R, "observe o2 while every rover keeps returning to c1 or c2 so that it is never more than four seconds "
            "away from its next charge.",
         "any(F[0,inf] enter(o2)) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "observe o1, and after this the same rover go to t1 during 2 seconds.",
         "any(F[0,inf] (enter(o1) & F[0,2] enter(t1)))"),
    ],
    "the observer said again: 'the rover making the observation', 'within 2 s of making it', 'each robot "
    "that makes such a visit', 'following every such visit'; 'that rover ... within 2 s' after the "
    "visits goes on from them; 'making its own way to'": [
        (R, "observe o1 and o2; the rover making each observation then reaches t1 within 2 s",
         "any(F[0,inf] (enter(o1) & F[0,2] enter(t1))) & any(F[0,inf] (enter(o2) & F[0,2] enter(t1)))"),
        (R, "observe o1, and the rover reaches t1 within two seconds of making the observation",
         "any(F[0,inf] (enter(o1) & F[0,2] enter(t1)))"),
        (R, "o1 must be visited by some rover; following every such visit, that same rover must reach t1 within 2 s",
         "any(F[0,inf] (enter(o1) & F[0,2] enter(t1)))"),
        (R, "o1 and o2 are each visited by one of the rovers, and that rover arrives at t1 within two seconds",
         "any(F[0,inf] (enter(o1) & F[0,2] enter(t1))) & any(F[0,inf] (enter(o2) & F[0,2] enter(t1)))"),
        (O, "robot 1 gathers ingredient 1 and robot 2 ingredient 4, with each of them then making its own way to "
            "the cooking room",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
    ],
    "corners: 'the observation points in the four corners', 'all four corner observation spots' (as many "
    "as the scene has, or refused); 'the four spots, bottom-left, top-left, bottom-right and top-right' "
    "(fewer corners say which: they stay); 'which robot takes which goal is left to you'": [
        (R, "every observation point in the four corners is visited by some rover",
         "any(F[0,inf] enter(o1)) & any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3)) & any(F[0,inf] enter(o4))"),
        (R, "send rovers to all four corner observation spots",
         "any(F[0,inf] enter(o1)) & any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3)) & any(F[0,inf] enter(o4))"),
        (R, "cover the four observation spots, bottom-left, top-left, bottom-right and top-right",
         "any(F[0,inf] enter(o1)) & any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3)) & any(F[0,inf] enter(o4))"),
        (R, "observe the two spots, top-left and bottom-right",
         "refuse:'the two spots' means 2 regions but 4 match: o1, o2, o3, o4; could not understand 'left'"),
        (W, "each goal must be reached by some robot; which robot takes which goal is left to you",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
    ],
    "each robot to 'the goal directly above its starting position' (by the scene's geometry: see the test below)": [
        (W, "Each robot should travel to the goal directly above its starting position: a1 to g1, a2 to g2, a3 "
            "to g3 and a4 to g4.",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
        (W, "each agent makes its way to the blue goal right above where it starts",
         "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3) & F[0,inf] enter(g4, a4)"),
    ],
    "'respectively' after a verb phrase with an apostrophe ('till you've picked up key 1, 2 or 3 "
    "respectively'), with singular lists; nonnative 'until 20 seconds you must be in'; a colour after "
    "its room ('the restroom red')": [
        (C2, "don't go through doors 1, 2 or 3 until you've picked up key 1, 2 or 3 respectively",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] enter(key3)"),
        (H, "Until 20 seconds you must be in the yellow restroom, after go to kitchen.",
         "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen))"),
        (H, "to the restroom red you must go and stay there five second; then to the master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
    ],
    "'every other room', 'each remaining room': every one but the places named before it ('leaving aside "
    "X', 'X need not be visited'); places 'not needed' leave a visit of every room; refused with nothing "
    "named before": [
        (H, "Leaving aside the two bedrooms and the two restrooms, make sure each remaining room is entered at "
            "least once.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(dining_room)"),
        (H, "The bedrooms and restrooms need not be visited, but every other room must be entered at least once.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(dining_room)"),
        (H, "visit every room; the bedrooms and the restrooms are not needed.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(dining_room)"),
        (H, "visit the kitchen and avoid every other room",
         "F[0,inf] enter(kitchen) & G[0,inf] not_enter(restroom2) & G[0,inf] not_enter(master_bedroom) & G[0,inf] not_enter(bedroom) & G[0,inf] not_enter(living_room) & G[0,inf] not_enter(exercise_room) & G[0,inf] not_enter(restroom) & G[0,inf] not_enter(dining_room)"),
        (H, "visit every other room",
         "refuse:'every room'"),
    ],
    "descriptions that only say where a place is ('the purple room just beside it', '(the pink one "
    "beneath the master suite)'); an aside that names another place than the one just named is refused "
    "('key 2, the yellow square in the middle', when that is key 1); 'or maybe', ', one of them,'; "
    "'culminate with a visit to', 'conclude your visits in'; 'whoever grabbed stuff'; 'steering "
    "permanently clear of'; a skipped 'clear' is refused": [
        (H, "enter the kitchen within 10 s, then the dining room, the purple room just beside it.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "stay 3 s in the smaller bedroom (the pink one beneath the master suite)",
         "F[0,inf] G[0,3] enter(bedroom)"),
        (C, "Collect key 2, the yellow square in the lower-left quadrant of the maze, before ever crossing door 2.",
         "refuse:'key 2' is named, then described as 'the yellow square in the lower"),
        (C, "Collect key 3, the yellow square in the lower-left quadrant of the maze, before ever crossing door 3.",
         "not_enter(door3) U[0,inf] enter(key3)"),
        (H, "Go to the kitchen or maybe the dining room, one of them, and after go to the bedroom.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "begin with a stop at the kitchen and culminate with a visit to the pink bedroom",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "reach the kitchen and subsequently conclude your visits in the bedroom",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (O, "grab all four ingredients within 5 s, then whoever grabbed stuff heads to the cooking room",
         "any(F[0,5] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients2) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & any(F[0,5] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (H, "Steering permanently clear of the dining room, go to the kitchen.",
         "G[0,inf] not_enter(dining_room) & F[0,inf] enter(kitchen)"),
        (H, "go to the kitchen and keep the dining room clear",
         "refuse:could not understand 'clear', which may negate what it is about; say"),
    ],
    "frames and times: a start position before any clause ('starting beside keys 1, 3 and 6, pick up "
    "...'), '(i) ... (ii) ...', 'passing through the gap in the dividing wall,'; 'before 10 seconds "
    "finish', 'without a delay exceeding 2 s', 'at intervals no greater than 4 s'; 'make it into', "
    "'whenever' at the end, 'is forbid', 'it makes no difference which', 'the collecting robot'": [
        (C3, "Starting beside keys 1, 3 and 6, pick up every key, and reach goal 1.",
         "F[0,inf] enter(key1) & F[0,inf] enter(key2) & F[0,inf] enter(key3) & F[0,inf] enter(key4) & F[0,inf] enter(key5) & F[0,inf] enter(key6) & F[0,inf] enter(key7) & F[0,inf] enter(goal1)"),
        (H, "tour the following, in any order: (i) the living room; (ii) the gym; (iii) the yellow restroom.",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
        (W, "Passing through the single gap in the dividing wall, the robots should see to it that each goal is "
            "entered by some robot.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
        (H, "Kitchen you must enter before 10 seconds finish, and after it you visit the dining room.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (R, "some rover must go to o1 and then, without a delay exceeding two seconds, arrive at a transmitter.",
         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2))))"),
        (R, "every rover returns to a charger at intervals no greater than four seconds",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (H, "you've got 10 secs to make it into the kitchen, then go hit the dining room whenever",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "Living room is forbid until you enter exercise room; then you go inside living room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "After calling at room 1 or room 8 - it makes no difference which - continue to room 4.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (O, "every ingredient is gathered by some robot; the collecting robot should then proceed to the cooking "
            "room",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
    ],
    "a permission lifts the avoidance said before it ('X is closed to you at first: only after you have "
    "visited Y may you go there'): 'there' there is X, not Y, and so is the 'there' of 'and go there you "
    "must'": [
        (H, "The living room is closed to you at first; only after you have visited the gym may you go there, "
            "and go there you must.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "Avoid the living room. Only after you have visited the gym may you go there.",
         "not_enter(living_room) U[0,inf] enter(exercise_room)"),
        (H, "after the gym, stay there for 5 s",
         "F[0,inf] G[0,5] enter(exercise_room)"),
    ],
    "headings and frames: 'The mission has three parts:', 'Please observe these rules:', 'Kindly carry "
    "out two steps in order:', 'as a standing rule,'; asides that say which place: '(the red one, not "
    "the yellow one)', '- not the master suite, but the smaller pink one -'": [
        (C2, "The mission has three parts: (a) visit every goal; (b) enter key 1 before door 1.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & not_enter(door1) U[0,inf] enter(key1)"),
        (C2, "Please observe these rules: (1) each goal must be reached; (2) key 1 before door 1.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & not_enter(door1) U[0,inf] enter(key1)"),
        (H, "Kindly carry out two steps in order: first, occupy restroom2 (the red one, not the yellow one) "
            "continuously for 5 s; second, head to the master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "call at the kitchen; afterwards, continue to the bedroom - not the master suite, but the smaller "
            "pink one below it; and, as a standing rule, never enter the living room",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)"),
    ],
    "terse notation: 'door1/2/3 locked until key1/2/3', 'key_i before door_i'; the observer said again: "
    "'with each observing rover proceeding to', 'transmit within 2 seconds of each one'; 'none ever goes "
    "more than 4 s without'": [
        (C2, "all goals; door1/2/3 locked until key1/2/3; walls: never.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] enter(key3)"),
        (C2, "goals 1-4. keys 1-3 (key_i before door_i). no walls.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] enter(key3)"),
        (R, "o1 and o2 are all covered, with each observing rover proceeding to t1 no more than two seconds later.",
         "any(F[0,inf] (enter(o1) & F[0,2] enter(t1))) & any(F[0,inf] (enter(o2) & F[0,2] enter(t1)))"),
        (R, "both spots o1 and o2 need observing, transmit within 2 seconds of each one",
         "refuse:'both spots o1' means 2 regions but 1 match:"),
        (R, "ensuring that none ever goes more than four seconds without entering a charger, have someone "
            "observe spot 2",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] enter(o2))"),
    ],
    "'that is to say', 'you don't need to bother with X', 'with the exception of', 'make X your next "
    "destination', 'stationed within'; 'every corner spot, top-left, top-right, bottom-left and "
    "bottom-right'": [
        (H, "visit every room apart from the bedrooms and the restrooms, that is to say, the kitchen, the living "
            "room, the gym and the dining room",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(dining_room)"),
        (H, "go through the kitchen, living room, exercise room and dining room; you don't need to bother with "
            "the bedrooms or toilets",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(dining_room)"),
        (H, "With the exception of the bedrooms and the restrooms, every room must be visited.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(dining_room)"),
        (H, "Begin with the exercise room; refrain from entering the living room before then, and afterwards "
            "make the living room your next destination.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "Having spent five seconds stationed within the red bathroom, make your way to the master bedroom.",
         "F[0,inf] (G[0,5] enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (R, "observe every corner spot - top-left, top-right, bottom-left and bottom-right",
         "any(F[0,inf] enter(o1)) & any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3)) & any(F[0,inf] enter(o4))"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)


def test_the_goal_above_each_start_is_read_from_where_the_robots_start() -> None:
    """'Each robot to the goal directly above its starting position' pairs by the scene's geometry,
    not by number: with a1 and a2 swapped, a1 goes to g2; a robot under no goal is refused."""
    wall = load_scenario("wall")
    swapped = wall.with_starts({"a1": (4.0, 0.5), "a2": (2.0, 0.5)})
    said = "each robot goes to the goal directly above its starting position"
    assert read(said, swapped).text == ("F[0,inf] enter(g2, a1) & F[0,inf] enter(g1, a2) & F[0,inf] enter(g3, a3) & "
                                        "F[0,inf] enter(g4, a4)")
    with pytest.raises(TranslationError, match="no region of g1, g2, g3, g4 lies straight above where a1 starts"):
        read(said, wall.with_starts({"a1": (3.0, 0.5)}))

