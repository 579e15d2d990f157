# Wall instance 2: the goals spread out to the ends of the top wall.
name: wall-v2
extends: wall
description: >-
  Wall with the four goals spread along the top wall (x 0.5..1.5, 2.5..3.5, 6.5..7.5, 8.5..9.5),
  so the agents that go to the ends travel farther after the gap.
planner: {segments: 8, bloat: 0.2, speed_norm: l1}
regions:
  - {name: g1, kind: goal, colour: blue, box: [0.5, 1.5, 3, 4]}
  - {name: g2, kind: goal, colour: blue, box: [2.5, 3.5, 3, 4]}
  - {name: g3, kind: goal, colour: blue, box: [6.5, 7.5, 3, 4]}
  - {name: g4, kind: goal, colour: blue, box: [8.5, 9.5, 3, 4]}
choices:
  - choice: instance 2 moves the goals towards the ends of the top wall
    reason: the paper evaluates three instances per environment; the far goals leave less slack for queueing at the gap
  - choice: planner segments 8 (the paper's Wall uses 6)
    reason: with the goals spread to the ends the agents queue longer at the gap; each wait needs a waypoint, and at 6 segments a collision-free plan takes 30 s or more to find (8 segments, about 4 s)
