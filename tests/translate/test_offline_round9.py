"""Round-9 constructs of the offline translator: one table per mechanism, each row an instruction of
our own and the exact STL it must become (or ``refuse:`` and the error's text)."""

from __future__ import annotations

from construct_rows import C, H, O, R, W, Rows, check_row, each, parametrized

SEQ = "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom)))"
GATED = "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"

CONSTRUCTS: Rows = {
    "a position on the map picks the region that lies there": [
        (C, "Reach the goal on the left.", "F[0,inf] enter(goal1)"),
        (C, "Go to the right-hand goal and wait there for 2 seconds.", "F[0,inf] G[0,2] enter(goal2)"),
        (C, "Both the upper-left goal and the goal on the right side must be reached.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2)"),
        (H, "Visit the bedroom in the upper right, then the gym on the left side of the house.",
         "F[0,inf] (enter(master_bedroom) & F[0,inf] enter(exercise_room))"),
        (H, "Visit the room on the left.", "refuse:'the room on the left': kitchen and exercise_room are about as far"),
        (H, "Visit the pink bedroom on the right, then the exercise room on the left.",
         "F[0,inf] (enter(bedroom) & F[0,inf] enter(exercise_room))"),
        (H, "Go to the kitchen on the right.", "refuse:'the kitchen on the right': none of kitchen lies there"),
        (W, "Each goal along the top wall gets a robot.", each("any(F[0,inf] enter(g{i}))", 1, 5)),
        (C, "Reach the lower goal.", "refuse:'the lower goal': none of goal1, goal2 lies there"),
    ],
    "a position word that places nothing keeps its other sense": [
        (C, "Reach goal 1 within 10 s tops.", "F[0,10] enter(goal1)"),
        (H, "Go to the kitchen right after the gym.", "F[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
    ],
    "a free choice of order or robot is the default reading": [
        (H, "See the gym and the kitchen, in whatever sequence pleases you.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
        (H, "The gym and the kitchen; the order is left to your discretion.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
        (W, "Goals g1 and g2 each reached by some robot, who does which: your choice.",
         each("any(F[0,inf] enter(g{i}))", 1, 3)),
    ],
    "a modifier alone names the region of a two-word function": [
        (H, "Living, then exercise.", "F[0,inf] (enter(living_room) & F[0,inf] enter(exercise_room))"),
        (O, "Some robot visits ingredients1 and then cooking.",
         "any(F[0,inf] (enter(ingredients1) & F[0,inf] enter(cooking_room)))"),
    ],
    "a list whose last item comes with 'and then' is a sequence": [
        (H, "Visit the gym, the living room and then the master bedroom.", SEQ),
        (H, "Visit the gym and the living room, then the master bedroom.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(master_bedroom)) & "
         "F[0,inf] (enter(living_room) & F[0,inf] enter(master_bedroom))"),
        (H, "In strict succession: the gym, the living room, the master bedroom.", SEQ),
    ],
    "'before you ever set foot in' keeps the place shut until then": [
        (H, "Reach the gym before you ever step into the living room, and after that go into the living room.", GATED),
        (H, "Visit the gym, keeping out of the living room until then, and afterwards the living room.", GATED),
    ],
    "numbers listed after a kind of place": [
        (C, "Enter keys 1, 2 and 3, never going through door 1, 2 or 3 before its key.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & "
         "not_enter(door3) U[0,inf] enter(key3)"),
        (C, "Door 1, door 2 and door 3 stay closed until keys 1, 2 and 3 respectively.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & "
         "not_enter(door3) U[0,inf] enter(key3)"),
        (C, "Both goals (2 in total); for every i from 1 to 2, key i before door i.",
         "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & not_enter(door1) U[0,inf] enter(key1) & "
         "not_enter(door2) U[0,inf] enter(key2)"),
    ],
    "'both A and B' names two places, not a count of two": [
        (H, "Visit both the kitchen and the gym.", "F[0,inf] enter(kitchen) & F[0,inf] enter(exercise_room)"),
        (H, "Visit both blue rooms.", "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room)"),
    ],
    "a preposition 'within' before a place is 'in'": [
        (H, "Spend four seconds within the gym.", "F[0,inf] G[0,4] enter(exercise_room)"),
        (H, "Reach the gym within four seconds.", "F[0,4] enter(exercise_room)"),
    ],
    "a time before 'to' and a visit verb is the time it may take": [
        (O, "4 seconds to fetch ingredient 1, then the cooking room.",
         "any(F[0,4] (enter(ingredients1) & F[0,inf] enter(cooking_room)))"),
        (H, "Your deadline for reaching the gym is 12 seconds.", "F[0,12] enter(exercise_room)"),
        (H, "A 12-second limit on getting to the gym.", "F[0,12] enter(exercise_room)"),
        (H, "Reach the gym within the opening twelve seconds.", "F[0,12] enter(exercise_room)"),
    ],
    "a word that the stay is unbroken adds nothing": [
        (H, "Spend a solid four seconds in the gym.", "F[0,inf] G[0,4] enter(exercise_room)"),
        (H, "A 4-second uninterrupted stay in the gym.", "F[0,inf] G[0,4] enter(exercise_room)"),
    ],
    "holding a key is having collected it": [
        (C, "Do not enter door 3 unless you hold key 3.", "not_enter(door3) U[0,inf] enter(key3)"),
        (C, "Hold key 3 for 2 seconds.", "F[0,inf] G[0,2] enter(key3)"),
    ],
    "the end room of a robot that must end at its goal point is its last visit": [
        (H, "Visit the gym, and wrap up the route in the kitchen.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
        (W, "Robot 1 ends in g1.", "F[0,inf] G[0,inf] enter(g1, a1)"),
    ],
    "'permanently' said apart from its clause": [
        (W, "Goals g1 and g2 each held by a robot, permanently.", each("any(F[0,inf] G[0,inf] enter(g{i}))", 1, 3)),
    ],
    "two positions share one head noun": [
        (R, "Both the lower-left and the upper-right observation spots get observed by some rover.",
         "any(F[0,inf] enter(o1)) & any(F[0,inf] enter(o4))"),
    ],
    "a restatement of the place just visited is the same visit": [
        (H, "Visit the gym and, once you are there, go on to the kitchen.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
    ],
    "the team said as 'you two', 'some member of the team', 'no goal left unvisited'": [
        (O, "Between the two of you, visit ingredients 1 and 2.",
         "any(F[0,inf] enter(ingredients1)) & any(F[0,inf] enter(ingredients2))"),
        (W, "Let no goal be left unvisited by some member of the team.", each("any(F[0,inf] enter(g{i}))", 1, 5)),
    ],
    "a visit by some robot of places every robot keeps coming back to is already made": [
        (R, "Keep the batteries topped up: each rover visits a charger at least every 3 seconds.",
         "all(G[0,inf] F[0,3] (enter(c1) | enter(c2)))"),
    ],
    "the robot that made a visit, said in other words, goes on from it": [
        (R, "Spots o1 and o2 are all visited, each by at least one rover, which then reaches t1 within 2 seconds.",
         each("any(F[0,inf] (enter(o{i}) & F[0,2] enter(t1)))", 1, 3)),
        (R, "Some rover observes o1; after every observation, the rover responsible reaches t2 within 2 seconds.",
         "any(F[0,inf] (enter(o1) & F[0,2] enter(t2)))"),
        (R, "Some rover should enter o3 and, within 2 seconds of that, enter t2.",
         "any(F[0,inf] (enter(o3) & F[0,2] enter(t2)))"),
        (O, "Robot 1 visits ingredient 2 and robot 2 visits ingredient 3, both then going to the cooking room after "
            "their respective pickups.",
         "F[0,inf] (enter(ingredients2, a1) & F[0,inf] enter(cooking_room, a1)) & "
         "F[0,inf] (enter(ingredients3, a2) & F[0,inf] enter(cooking_room, a2))"),
        (O, "Ingredient 3 is gathered by some robot; whichever robot does the gathering then heads to the cooking room.",
         "any(F[0,inf] (enter(ingredients3) & F[0,inf] enter(cooking_room)))"),
    ],
    "non-native 'after' for 'afterwards', 'each N s', an object before 'never enter'": [
        (O, "Ingredient 2 must be take by one robot, and the robot who take it go after to the cooking room.",
         "any(F[0,inf] (enter(ingredients2) & F[0,inf] enter(cooking_room)))"),
        (R, "Every rover come to a charger each 3 seconds at least.", "all(G[0,inf] F[0,3] (enter(c1) | enter(c2)))"),
        (H, "Be in the gym, after visit kitchen, and bedroom never enter.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen)) & G[0,inf] not_enter(bedroom)"),
    ],
    "ranges of names, windows of any N seconds, an interval that has elapsed": [
        (W, "Reach g1..g3, each by some robot.", each("any(F[0,inf] enter(g{i}))", 1, 4)),
        (R, "Each rover visits a charger at least once in any 3-second window.",
         "all(G[0,inf] F[0,3] (enter(c1) | enter(c2)))"),
        (H, "Stay in the gym for 2 s; once that period has passed, go to the kitchen.",
         "F[0,inf] (G[0,2] enter(exercise_room) & F[0,inf] enter(kitchen))"),
    ],
    "a visit right after a visit of the same place is one visit": [
        (H, "Visit the gym, after it the kitchen, after it the bedroom, in this order.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)))"),
    ],
    "a counted list said again by name ('three places, namely ...'), a fronted 'before setting foot in'": [
        (H, "Call at two places, namely the gym and the kitchen.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
        (H, "Before setting foot in the kitchen, first visit the gym, and then go into the kitchen.",
         "not_enter(kitchen) U[0,inf] (enter(exercise_room) & F[0,inf] enter(kitchen))"),
    ],
    "a clause naming two places or robots by an index is said once per number": [
        (W, "Robot k reaches goal k, k = 2..3.", "F[0,inf] enter(g2, a2) & F[0,inf] enter(g3, a3)"),
        (C, "Door i stays shut until key i (i = 1..2); reach goal 1.",
         "not_enter(door1) U[0,inf] enter(key1) & not_enter(door2) U[0,inf] enter(key2) & F[0,inf] enter(goal1)"),
    ],
    "'per', a range after a singular noun, 'never more than N s away from'": [
        (W, "Goals g1 and g2 visited; any robot per goal.", each("any(F[0,inf] enter(g{i}))", 1, 3)),
        (O, "Per ingredient 2-3: some robot collects it.", each("any(F[0,inf] enter(ingredients{i}))", 2, 4)),
        (R, "Each rover is never more than 3 seconds away from a charger.", "all(G[0,inf] F[0,3] (enter(c1) | enter(c2)))"),
        (H, "Stay in the gym for 3-5 seconds.", "refuse:'3' is said but no place, robot or count"),
    ],
    "a count with no head takes the kind of place its verb implies": [
        (R, "Observe all 4.", each("any(F[0,inf] enter(o{i}))", 1, 5)),
        (R, "Spots 2 and 3 observed by whoever; no rover >3 s without a charger.",
         "any(F[0,inf] enter(o2)) & any(F[0,inf] enter(o3)) & all(G[0,inf] F[0,3] (enter(c1) | enter(c2)))"),
    ],
    "the team said as 'your team', 'the fleet'": [
        (W, "Your team must accomplish the following: every goal reached by some robot.",
         each("any(F[0,inf] enter(g{i}))", 1, 5)),
    ],
    "size words, 'rather than', 'almost red', 'proceed from A to B'": [
        (H, "Go from the compact blue room to the spacious blue room.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "Visit the pink bedroom rather than the master bedroom.", "F[0,inf] enter(bedroom)"),
        (H, "Wait 2 s in the room that is nearly red but not quite.", "F[0,inf] G[0,2] enter(bedroom)"),
        (H, "Stay 2 s in the bedroom, the one coloured pink.", "F[0,inf] G[0,2] enter(bedroom)"),
    ],
    "'until you have' with its verb left out": [
        (C, "Visit key 3, and do not enter door 3 until you have.", "not_enter(door3) U[0,inf] enter(key3)"),
    ],
    "'X requires Y' needs a place before it": [
        (R, "The task requires that some rover observes o2.", "any(F[0,inf] enter(o2))"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
