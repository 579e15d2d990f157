"""One table per construct of the offline translator, with rows on every scenario family.

Each row is an instruction and the exact STL it must become (the translator is deterministic, so
the canonical text is the contract); every result must also check against its scenario.  A row
whose expected text starts with ``refuse:`` must raise :class:`TranslationError` containing that
text (comparatives and closest colours where the scene cannot tell regions apart).
"""

from __future__ import annotations

import pytest
from scenes import FAMILIES, scenario

from autotamp.stl.check import check
from autotamp.translate.offline import TranslationError, translate

H, C, O, R, W = "houseworld", "chip-env1", "overcooked", "rover", "wall"
TX = "(enter(t1) | enter(t2))"

CONSTRUCTS: dict[str, list[tuple[str, str, str]]] = {
    "grounding by name": [
        (H, "Go to restroom2.", "F[0,inf] enter(restroom2)"),
        (C, "Go to key3.", "F[0,inf] enter(key3)"),
        (O, "Robot 1 goes to ingredients2.", "F[0,inf] enter(ingredients2, a1)"),
        (R, "a2 goes to o4.", "F[0,inf] enter(o4, a2)"),
        (W, "a3 goes to g2.", "F[0,inf] enter(g2, a3)"),
    ],
    "grounding by function synonym": [
        (H, "Visit the gym, then the sleeping quarters.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(bedroom))"),
        (H, "Go to the culinary space and then the eating area.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "Visit the lounge.", "F[0,inf] enter(living_room)"),
        (C, "Reach target 2.", "F[0,inf] enter(goal2)"),
        (O, "Some robot must go to the kitchen.", "any(F[0,inf] enter(cooking_room))"),
        (R, "Some robot must visit a charger.", "any(F[0,inf] (enter(c1) | enter(c2)))"),
        (W, "Robot 1 must reach the first destination.", "F[0,inf] enter(g1, a1)"),
    ],
    "grounding by colour": [
        (H, "Go to the crimson washroom.", "F[0,inf] enter(restroom2)"),
        (H, "Visit the mustard room and the lavender room.", "F[0,inf] enter(restroom) & F[0,inf] enter(dining_room)"),
        (H, "Go to the teal room.", "F[0,inf] enter(kitchen)"),
        (H, "Go to the emerald room.", "F[0,inf] enter(master_bedroom)"),
        (H, "Visit the light pink room.", "F[0,inf] enter(bedroom)"),
        (H, "Head to the washroom that is red, and hang around there for 4 seconds.",
         "F[0,inf] G[0,4] enter(restroom2)"),
        (C, "Visit every azure region.", "F[0,inf] enter(goal1) & F[0,inf] enter(goal2)"),
        (O, "Some robot must visit the scarlet room.", "any(F[0,inf] enter(cooking_room))"),
        (R, "Some robot must visit an emerald station.", "any(F[0,inf] (enter(c1) | enter(c2)))"),
        (W, "Some robot must reach each navy goal.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
    ],
    "closest colour": [
        (H, "Go to the room whose colour is closest to red but not red.", "F[0,inf] enter(bedroom)"),
        (H, "Stay for three seconds in the room with the colour most similar to red, other than red.",
         "F[0,inf] G[0,3] enter(bedroom)"),
        (C, "Visit a region whose colour is closest to orange.",
         "F[0,inf] (enter(key1) | enter(key2) | enter(key3) | enter(key4) | enter(key5))"),
        (O, "Some robot must go to the room closest in colour to pink.", "any(F[0,inf] enter(cooking_room))"),
        (R, "Some robot must go to a region whose colour is closest to teal.", "any(F[0,inf] (enter(c1) | enter(c2)))"),
        (W, "Some robot must reach the goal closest in colour to purple.", "refuse:could mean g1 or g2 or g3 or g4"),
        (H, "Visit the room nearest to red without being red.", "F[0,inf] enter(bedroom)"),
        (H, "Visit the room closest in colour to red (not the red one), then the gym.",
         "F[0,inf] (enter(bedroom) & F[0,inf] enter(exercise_room))"),
    ],
    "counts and sets": [
        (H, "Visit both blue rooms.", "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room)"),
        (H, "Visit all rooms except the kitchen and the bedrooms.",
         ("F[0,inf] enter(restroom2) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & "
         "F[0,inf] enter(restroom) & F[0,inf] enter(dining_room)")),
        (H, "Visit both bathrooms.", "F[0,inf] enter(restroom2) & F[0,inf] enter(restroom)"),
        (C, "Visit every key except key 2.",
         "F[0,inf] enter(key1) & F[0,inf] enter(key3) & F[0,inf] enter(key4) & F[0,inf] enter(key5)"),
        (C, "Visit all the goals.", "F[0,inf] enter(goal1) & F[0,inf] enter(goal2)"),
        (O, "Some robot must visit every ingredient except ingredients 3.",
         "any(F[0,inf] enter(ingredients1)) & any(F[0,inf] enter(ingredients2)) & any(F[0,inf] enter(ingredients4))"),
        (R, "Some robot must visit both transmitters.", "any(F[0,inf] enter(t1)) & any(F[0,inf] enter(t2))"),
        (W, "Some robot must visit all goals except g4.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3))"),
        ("chip-env2", "Visit both goals.", "refuse:'both goals' means 2 regions but 4 match"),
        (H, "Apart from the blue rooms, each room must be visited.",
         ("F[0,inf] enter(kitchen) & F[0,inf] enter(restroom2) & F[0,inf] enter(master_bedroom) & "
          "F[0,inf] enter(bedroom) & F[0,inf] enter(restroom) & F[0,inf] enter(dining_room)")),
        (H, "Go to one of the following: the gym or the lounge.",
         "F[0,inf] (enter(exercise_room) | enter(living_room))"),
        (C, "Visit one of the two: goal 1 or goal 2.", "F[0,inf] (enter(goal1) | enter(goal2))"),
        (H, "The blue rooms: visit both of them.", "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room)"),
        (H, "Besides the kitchen, visit the gym.", "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room)"),
    ],
    "comparatives": [
        (H, "Go to the smaller blue room.", "F[0,inf] enter(exercise_room)"),
        (H, "Go to the smaller of the two blue rooms, then to the larger one.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "Go to the largest room.", "F[0,inf] enter(living_room)"),
        (C, "Go to the smaller goal.", "F[0,inf] enter(goal2)"),
        (O, "Some robot must go to the smaller ingredient station.", "refuse:are the same size"),
        (R, "Some robot must visit the bigger charger.", "refuse:c1, c2 are the same size"),
        (W, "Some robot must reach the largest goal.", "refuse:g1, g2, g3, g4 are the same size"),
    ],
    "numbered objects": [
        (H, "Go to restroom 2.", "F[0,inf] enter(restroom2)"),
        (C, "Visit key1, then door 1, then goal 2.",
         "F[0,inf] (enter(key1) & F[0,inf] (enter(door1) & F[0,inf] enter(goal2)))"),
        (C, "Visit the third key and key number 4.", "F[0,inf] enter(key3) & F[0,inf] enter(key4)"),
        (O, "Some robot must visit ingredient 3 and the fourth ingredient.",
         "any(F[0,inf] enter(ingredients3)) & any(F[0,inf] enter(ingredients4))"),
        (R, "Some robot must visit spot 2 and the second transmitter.", "any(F[0,inf] enter(o2)) & any(F[0,inf] enter(t2))"),
        (W, "Some robot must reach goal 3 and the fourth goal.", "any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
        (H, "Visit the first blue room and then the second.",
         "F[0,inf] (enter(living_room) & F[0,inf] enter(exercise_room))"),
    ],
    "sequences": [
        (H, "Go to the kitchen, then the bedroom.", "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "First visit the kitchen, after that the bedroom, and finally the living room.",
         "F[0,inf] (enter(kitchen) & F[0,inf] (enter(bedroom) & F[0,inf] enter(living_room)))"),
        (H, "Enter the kitchen; afterwards, visit the bedroom; lastly, go to the gym.",
         "F[0,inf] (enter(kitchen) & F[0,inf] (enter(bedroom) & F[0,inf] enter(exercise_room)))"),
        (H, "Visit the kitchen before the bedroom.", "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "Once you have visited the kitchen, go to the bedroom.", "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (H, "Go to the bedroom after the kitchen.", "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        (C, "Go to goal 1, then goal 2.", "F[0,inf] (enter(goal1) & F[0,inf] enter(goal2))"),
        (O, "Robot 1 goes to ingredients 1 and then to the cooking room.",
         "F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1))"),
        (R, "Robot 2 visits o1, afterwards t1.", "F[0,inf] (enter(o1, a2) & F[0,inf] enter(t1, a2))"),
        (W, "Robot 1 goes to g1 and then to g2.", "F[0,inf] (enter(g1, a1) & F[0,inf] enter(g2, a1))"),
        (H, "Visit the lounge first, the kitchen second and the gym third.",
         "F[0,inf] (enter(living_room) & F[0,inf] (enter(kitchen) & F[0,inf] enter(exercise_room)))"),
        (H, "Visit the kitchen, then the gym, but not before.",
         "not_enter(exercise_room) U[0,inf] (enter(kitchen) & F[0,inf] enter(exercise_room))"),
        (H, "Visit the bedroom, then the kitchen, then the gym (not before).", "refuse:say 'do not enter Y until X'"),
        ("chip-env2", "Visit each key before its goal.",
         " & ".join(f"F[0,inf] (enter(key{i}) & F[0,inf] enter(goal{i}))" for i in range(1, 4))),
        ("chip-env2", "Visit the goals after their keys.", "refuse:no region has the number of goal4"),
        (H, "Go to the kitchen. Go to the gym after visiting the kitchen.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(exercise_room))"),
        (H, "Start in the kitchen and continue to the gym.", "F[0,inf] (enter(kitchen) & F[0,inf] enter(exercise_room))"),
        (H, "Go to the kitchen, the gym and finally the bedroom.",
         "F[0,inf] (enter(kitchen) & F[0,inf] (enter(exercise_room) & F[0,inf] enter(bedroom)))"),
        (H, "Visit the kitchen and the gym in that order.", "F[0,inf] (enter(kitchen) & F[0,inf] enter(exercise_room))"),
        (C, "Visit goal 2 and goal 1, one after the other.", "F[0,inf] (enter(goal2) & F[0,inf] enter(goal1))"),
        (H, "Visit the kitchen, the gym and the bedroom in that order, then the lounge.",
         ("F[0,inf] (enter(kitchen) & F[0,inf] (enter(exercise_room) & F[0,inf] (enter(bedroom) & "
          "F[0,inf] enter(living_room))))")),
    ],
    "avoidance": [
        (H, "Avoid the kitchen.", "G[0,inf] not_enter(kitchen)"),
        (H, "Never enter the living room.", "G[0,inf] not_enter(living_room)"),
        (H, "Stay out of the dining room.", "G[0,inf] not_enter(dining_room)"),
        (H, "Steer clear of the bedroom.", "G[0,inf] not_enter(bedroom)"),
        (H, "Do not touch the kitchen.", "G[0,inf] not_enter(kitchen)"),
        (H, "Go to the bedroom without passing through the living room.",
         "F[0,inf] enter(bedroom) & G[0,inf] not_enter(living_room)"),
        (C, "Never enter door 3.", "G[0,inf] not_enter(door3)"),
        (C, "Never touch a wall.", "true"),
        (O, "Every robot must avoid the cooking room.", "all(G[0,inf] not_enter(cooking_room))"),
        (R, "No robot may enter t1.", "all(G[0,inf] not_enter(t1))"),
        (W, "Robot 2 must never enter g1.", "G[0,inf] not_enter(g1, a2)"),
        (H, "Under no circumstances set foot in the dining room.", "G[0,inf] not_enter(dining_room)"),
        (W, "On no account may robot3 set foot in g1.", "G[0,inf] not_enter(g1, a3)"),
        (H, "Keep well away from the lounge.", "G[0,inf] not_enter(living_room)"),
    ],
    "durations": [
        (H, "Stay in the kitchen for 5 seconds.", "F[0,inf] G[0,5] enter(kitchen)"),
        (H, "Go to the bedroom and remain there for ten seconds.", "F[0,inf] G[0,10] enter(bedroom)"),
        (H, "Linger in the gym for 3 s.", "F[0,inf] G[0,3] enter(exercise_room)"),
        (C, "Stay in goal 1 for 2 seconds.", "F[0,inf] G[0,2] enter(goal1)"),
        (O, "Robot 1 must stay in the cooking room for 2 seconds.", "F[0,inf] G[0,2] enter(cooking_room, a1)"),
        (R, "Robot 3 must remain at c2 for 3 seconds.", "F[0,inf] G[0,3] enter(c2, a3)"),
        (W, "Robot 4 must stay in g4 for 1 second.", "F[0,inf] G[0,1] enter(g4, a4)"),
        (H, "Stay in the kitchen for more than 4 seconds.", "F[0,inf] G[0,4] enter(kitchen)"),
    ],
    "deadlines": [
        (H, "Reach the kitchen within 10 seconds.", "F[0,10] enter(kitchen)"),
        (H, "Be in the bedroom by time 20.", "F[0,20] enter(bedroom)"),
        (H, "Go to the kitchen in under fifteen seconds, then the bedroom within 5 seconds.",
         "F[0,15] (enter(kitchen) & F[0,5] enter(bedroom))"),
        (H, "Within 20 seconds, reach the bedroom.", "F[0,20] enter(bedroom)"),
        (C, "Reach goal 2 within 20 seconds.", "F[0,20] enter(goal2)"),
        (O, "Robot 2 must reach ingredients 4 within 3 seconds.", "F[0,3] enter(ingredients4, a2)"),
        (R, "Some robot must reach o3 within 6 seconds.", "any(F[0,6] enter(o3))"),
        (W, "Every goal must be reached by some robot within 4 seconds.",
         "any(F[0,4] enter(g1)) & any(F[0,4] enter(g2)) & any(F[0,4] enter(g3)) & any(F[0,4] enter(g4))"),
        (H, "Be in the gym before 15 seconds have passed.", "F[0,15] enter(exercise_room)"),
        (R, "Some rover must reach a transmitter before 6 seconds have elapsed.",
         "any(F[0,6] (enter(t1) | enter(t2)))"),
        (H, "Make it to the gym in 8 seconds or less.", "F[0,8] enter(exercise_room)"),
    ],
    "precedence": [
        (H, "Do not enter the bedroom until you have visited the kitchen.", "not_enter(bedroom) U[0,inf] enter(kitchen)"),
        (H, "Do not go to the kitchen before the dining room.", "not_enter(kitchen) U[0,inf] enter(dining_room)"),
        (H, "Visit the kitchen only after the gym.",
         "not_enter(kitchen) U[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
        (C, "Do not enter door 1 until key 1.", "not_enter(door1) U[0,inf] enter(key1)"),
        (C, "Pick up each key before going through its door.",
         " & ".join(f"not_enter(door{i}) U[0,inf] enter(key{i})" for i in range(1, 6))),
        (C, "Door 3 is locked until key 3 has been collected.", "not_enter(door3) U[0,inf] enter(key3)"),
        (O, "Robot 1 must not enter the cooking room until it has visited ingredients 1.",
         "not_enter(cooking_room, a1) U[0,inf] enter(ingredients1, a1)"),
        (R, "Robot 1 may only enter t2 after visiting o4.", "not_enter(t2, a1) U[0,inf] enter(o4, a1)"),
        (W, "Robot 3 must stay out of g4 until it has reached g3.", "not_enter(g4, a3) U[0,inf] enter(g3, a3)"),
        (C, "Key j before door j.", " & ".join(f"not_enter(door{i}) U[0,inf] enter(key{i})" for i in range(1, 6))),
        (C, "Door 3 only after key 3.", "not_enter(door3) U[0,inf] enter(key3)"),
        ("chip-env2", "Door n stays locked until key n has been entered.",
         " & ".join(f"not_enter(door{i}) U[0,inf] enter(key{i})" for i in range(1, 4))),
        ("chip-env2", "Doors: only after their keys.",
         " & ".join(f"not_enter(door{i}) U[0,inf] enter(key{i})" for i in range(1, 4))),
        ("chip-env2", "Reach goal 1, keys first for each door.",
         "F[0,inf] enter(goal1) & " + " & ".join(f"not_enter(door{i}) U[0,inf] enter(key{i})" for i in range(1, 4))),
    ],
    "either/or": [
        (H, "Go to either the kitchen or the dining room.", "F[0,inf] (enter(kitchen) | enter(dining_room))"),
        (C, "Reach goal 1 or goal 2.", "F[0,inf] (enter(goal1) | enter(goal2))"),
        (O, "Robot 2 goes to either ingredients 3 or ingredients 4.",
         "F[0,inf] (enter(ingredients3, a2) | enter(ingredients4, a2))"),
        (R, "Some robot must go to o1 or o2.", "any(F[0,inf] (enter(o1) | enter(o2)))"),
        (W, "Robot 1 must reach g1 or g2.", "F[0,inf] (enter(g1, a1) | enter(g2, a1))"),
        (H, "The dining room or the kitchen, whichever you prefer.", "F[0,inf] (enter(dining_room) | enter(kitchen))"),
    ],
    "end location": [
        (H, "End in the bedroom.", "F[0,inf] G[0,inf] enter(bedroom)"),
        (H, "Visit the kitchen and conclude in the living room.",
         "F[0,inf] enter(kitchen) & F[0,inf] G[0,inf] enter(living_room)"),
        (C, "End in goal 1.", "F[0,inf] G[0,inf] enter(goal1)"),
        (O, "Robot 1 must end in the cooking room.", "F[0,inf] G[0,inf] enter(cooking_room, a1)"),
        (R, "Every robot must end at a charging station.", "all(F[0,inf] (G[0,inf] enter(c1) | G[0,inf] enter(c2)))"),
        (W, "Robot 2 ends in g2.", "F[0,inf] G[0,inf] enter(g2, a2)"),
        (W, "Finish with robot 2 in g4.", "F[0,inf] G[0,inf] enter(g4, a2)"),
        (W, "Finish with a robot in each goal.",
         " & ".join(f"any(F[0,inf] G[0,inf] enter(g{i}))" for i in range(1, 5))),
        (H, "Visit the gym and finish with the kitchen.", "F[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
    ],
    "numbers in words": [
        (H, "Stay in the kitchen for twenty five seconds.", "F[0,inf] G[0,25] enter(kitchen)"),
        (C, "Reach goal two within thirty seconds.", "F[0,30] enter(goal2)"),
        (O, "Robot two must reach ingredient one within four seconds.", "F[0,4] enter(ingredients1, a2)"),
        (R, "Robot three must stay at c2 for two seconds.", "F[0,inf] G[0,2] enter(c2, a3)"),
        (W, "Robot four must reach goal four within five seconds.", "F[0,5] enter(g4, a4)"),
    ],
    "multi-agent phrasings": [
        (O, "Every ingredient must be gathered by some robot, which then returns to the cooking room.",
         " & ".join(f"any(F[0,inf] (enter(ingredients{i}) & F[0,inf] enter(cooking_room)))" for i in range(1, 5))),
        (O, "Robot 1 must fetch ingredient 1 and robot 2 ingredient 4; then each returns to the cooking room.",
         ("F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & "
         "F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))")),
        (R, ("Every observation spot must be observed by some robot; after observing, it must reach a transmitter "
            "within 2 seconds."),
         " & ".join(f"any(F[0,inf] (enter(o{i}) & F[0,2] {TX}))" for i in range(1, 5))),
        (R, "Every robot must recharge within 4 seconds.", "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
        (R, "The second robot observes o1 and then transmits within 2 seconds.",
         "F[0,inf] (enter(o1, a2) & F[0,2] (enter(t1, a2) | enter(t2, a2)))"),
        (W, "Each goal must be reached by some robot.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
        (W, "Each robot must reach the goal with its own number.",
         " & ".join(f"F[0,inf] enter(g{i}, a{i})" for i in range(1, 5))),
        (W, "The second robot must reach g3.", "F[0,inf] enter(g3, a2)"),
        (C, "Robot 2 goes to goal 1.", "refuse:this scenario has one robot"),
        (H, "The second robot goes to the kitchen.", "refuse:this scenario has one robot"),
        (O, "robot2 gathers ingredient 3 and brings it back to the cooking room.",
         "F[0,inf] (enter(ingredients3, a2) & F[0,inf] enter(cooking_room, a2))"),
        (O, "Ingredient 2 must be gathered by some robot, and the robot that picked it up returns to the kitchen.",
         "any(F[0,inf] (enter(ingredients2) & F[0,inf] enter(cooking_room)))"),
        (R, "No rover may stay away from a charger for more than 5 seconds.",
         "all(G[0,inf] F[0,5] (enter(c1) | enter(c2)))"),
        (R, "No rover may go more than 5 seconds without recharging.", "all(G[0,inf] F[0,5] (enter(c1) | enter(c2)))"),
        (R, "No rover may go more than 5 seconds.", "refuse:say where the robot must keep coming back to"),
        (W, "robot4 to g2 and robot1 to g3.", "F[0,inf] enter(g2, a4) & F[0,inf] enter(g3, a1)"),
        (W, "The first robot goes to the third goal, the second to the fourth.",
         "F[0,inf] enter(g3, a1) & F[0,inf] enter(g4, a2)"),
        (R, "Observe o1 and o2 (some rover each), and transmit after observing.",
         f"any(F[0,inf] (enter(o1) & F[0,inf] {TX})) & any(F[0,inf] (enter(o2) & F[0,inf] {TX}))"),
        (W, "Reach g1 (some robot), then g2.", "any(F[0,inf] (enter(g1) & F[0,inf] enter(g2)))"),
        (R, "All observation spots need a visit, each by some rover which then gets to a transmitter.",
         " & ".join(f"any(F[0,inf] (enter(o{i}) & F[0,inf] {TX}))" for i in range(1, 5))),
        (O, "For every ingredient, some robot has to pick it up and bring it to the cooking room.",
         " & ".join(f"any(F[0,inf] (enter(ingredients{i}) & F[0,inf] enter(cooking_room)))" for i in range(1, 5))),
        (O, "Some robot must bring ingredient 1 to the cooking room.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room)))"),
        (O, "Robot 1 picks up ingredient 2 and brings it to the kitchen.",
         "F[0,inf] (enter(ingredients2, a1) & F[0,inf] enter(cooking_room, a1))"),
        (W, "The third robot goes to g1 and the last to g2.", "F[0,inf] enter(g1, a3) & F[0,inf] enter(g2, a4)"),
    ],
}

ROWS = [(construct, *row) for construct, rows in CONSTRUCTS.items() for row in rows]


@pytest.mark.parametrize(("construct", "name", "instruction", "expected"), ROWS,
                         ids=[f"{c}:{n}:{i[:40]}" for c, n, i, _ in ROWS])
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    world = scenario(name)
    if expected.startswith("refuse:"):
        with pytest.raises(TranslationError, match=expected.removeprefix("refuse:")):
            translate(instruction, world)
        return
    result = translate(instruction, world)
    assert result.text == expected
    checked = check(result.text, world.region_names, world.agent_names)
    assert checked.valid, checked.errors


def test_every_construct_has_rows_on_every_scenario_family() -> None:
    family_of = {name: family for family, names in FAMILIES.items() for name in names}
    for construct, rows in CONSTRUCTS.items():
        assert {family_of[row[0]] for row in rows} == set(FAMILIES), construct
