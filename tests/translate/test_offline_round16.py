"""Round-16 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import C, H, O, R, Rows, check_row, parametrized

C2, C3 = "chip-env2", "chip-env3"

CONSTRUCTS: Rows = {
    "a number before a noun phrase is a count, not a time ('go inside the two blue rooms' had become a 2 "
    "s deadline: a wrong answer); 'inside' is 'within' only before a time": [
        (H, "go inside the two blue rooms",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room)"),
        (H, "go within two blue rooms",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room)"),
        (H, "reach the kitchen inside a ten-second window, then the dining room",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
    ],
    "heldout21's wrong readings: '(key 1 for door 1, and so on up to 5)', 'once either has been "
    "reached', '(the pink room on the right, not the green master bedroom)', 'apart of', 'in which order "
    "you are doing it, is not important', 'when you've got it, go to' after two named robots, 'whenever "
    "a rover observes a spot, it'": [
        (C, "Grab each key before you go through its door (key 1 for door 1, and so on up to 5), and reach goal 1.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5) & F[0,inf] enter(goal1)"),
        (H, "Your first destination may be the kitchen or, alternatively, the dining room; once either has been "
            "reached, continue onward to the bedroom.",
         "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
        (H, "occupy the bedroom (the pink room on the right, not the green master bedroom) continuously for "
            "three seconds",
         "F[0,inf] G[0,3] enter(bedroom)"),
        (H, "Please visit all rooms apart of bedrooms and restrooms.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(dining_room)"),
        (H, "go into the two blue rooms and the yellow room. In which order you are doing it, is not important.",
         "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
        (O, "a1's on ingredient 1 and a2's on ingredient 4. when you've got it, go to the cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
        (R, "cover o1 and o2; whenever a rover observes a spot, it is required to reach t1 within two seconds.",
         "any(F[0,inf] (enter(o1) & F[0,2] enter(t1))) & any(F[0,inf] (enter(o2) & F[0,2] enter(t1)))"),
    ],
    "frames and phrasings: 'while respecting the lock system:', 'subject to two constraints:', 'two "
    "requirements hold:', 'checked off', 'not later of', 'its assigned item', 'first robot ... second "
    "robot', 'for the duration of the run', 'entire run', 'for no less than 3 s', 'go around to', 'after "
    "you grab one, take it to'": [
        (C, "visit goal 1 while respecting the lock system: door 1 stays off-limits until key 1 is entered.",
         "F[0,inf] enter(goal1) & not_enter(door1) U[0,inf] enter(key1)"),
        (C3, "visit goals 1 through 5, subject to two constraints: door i is forbidden until key i has been "
             "reached, for every i from 1 to 7, and no wall may be touched.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(goal3) & F[0,inf] enter(goal4) & F[0,inf] enter(goal5) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5) & not_enter(door6) U[0,inf] enter(key6) & not_enter(door7) U[0,inf] enter(key7)"),
        (R, "Two requirements hold: every rover recharges at least every 4 s, and the team must observe o2.",
         "all(G[0,inf] F[0,4] (enter(c1) | enter(c2))) & any(F[0,inf] enter(o2))"),
        (H, "once you've checked off the exercise room, head over to the living room",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "Be in yellow restroom not later of time 20, then visit kitchen.",
         "F[0,20] (enter(restroom) & F[0,inf] enter(kitchen))"),
        (O, "Agent 1 is to retrieve the first ingredient and agent 2 the fourth; once each has collected its "
            "assigned item, it should proceed to the cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
        (O, "First robot must take ingredient 1 and second robot ingredient 4, after that each one go back to "
            "cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
        (H, "Keeping away from the kitchen for the duration of the run, travel to the bedroom and linger there "
            "for no less than three seconds.",
         "G[0,inf] not_enter(kitchen) & F[0,inf] G[0,3] enter(bedroom)"),
        (H, "Go around to the kitchen and the gym.",
         "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room)"),
        (O, "all 4 ingredients need picking up by somebody, and after you grab one, take it to the cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
    ],
    "a team shares the places: 'you two split up the four ingredients however you want', 'dividing the "
    "work however it sees fit,'; asides and frames: 'numbered one through five', '(keys and doors are "
    "numbered 1 to 7)', 'so that the data can be sent', ', cool?', 'may it, and indeed should it,', "
    "'treating X as forbidden'": [
        (O, "You two split up the four ingredients however you want. Whoever grabs one has to bring it to the "
            "cooking room after.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (O, "The team is to gather all four ingredients, dividing the work however it sees fit, with the "
            "collecting robot then proceeding to the cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients2) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room))) & any(F[0,inf] (enter(ingredients4) & F[0,inf] enter(cooking_room)))"),
        (C, "Reach goal 1, and each red door, numbered one through five, must not be entered until its matching "
            "key has been collected.",
         "F[0,inf] enter(goal1) & not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & not_enter(door3) U[0,inf] enter(key3) & not_enter(door4) U[0,inf] enter(key4) & not_enter(door5) U[0,inf] enter(key5)"),
        (R, "o1 and o2 are visited, with every observing rover proceeding to t1 no more than two seconds later "
            "so that the data can be sent.",
         "any(F[0,inf] (enter(o1) & F[0,2] enter(t1))) & any(F[0,inf] (enter(o2) & F[0,2] enter(t1)))"),
        (O, "ok so robot 1 grabs ingredient 1 and robot 2 goes for ingredient 4, then they both bring their "
            "stuff back over to the cooking room, cool?",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))"),
        (H, "Before setting foot in the living room, the robot must call at the exercise room; only after that "
            "may it, and indeed should it, enter the living room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "Step one: visit room 6, the exercise room, while treating room 5, the living room, as forbidden. "
            "Step two: with that done, head into the living room.",
         "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
    ],
    "numbered steps after a heading ('Please follow this itinerary: 1) ... 2) ... 3) ...')": [
        (H, "Please follow this itinerary: 1) enter the exercise room; 2) subsequently enter the living room; 3) "
            "finally enter the green master bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"),
    ],
    "a 'respectively' list whose clause opens more than four words before it is left as it is, and "
    "refused (it had raised an AttributeError)": [
        (C2, "under no circumstances whatsoever should the robot go through doors 1, 2 or 3 until it has "
             "collected keys 1, 2 or 3 respectively",
         "refuse:'2' means 2 regions but 10 match: goal1, goal2, goal3, goal4, key1,"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)

