# Wall instance 3: the gap moves from x 4..5 to x 6..7.
name: wall-v3
extends: wall
description: >-
  Wall with the gap in the divider at x from 6 to 7 instead of 4 to 5, off the middle, so the
  agents on the left travel farther and the goals are shared less evenly.
planner: {segments: 8, bloat: 0.2, speed_norm: l1}
regions:
  - {name: wall5, kind: wall, segment: [0, 6, 2, 2]}
  - {name: wall6, kind: wall, segment: [7, 10, 2, 2]}
choices:
  - choice: instance 3 moves the gap to x 6..7 (goals unchanged)
    reason: the paper evaluates three instances per environment; an off-centre gap changes who should take which goal
  - choice: planner segments 8 (the paper's Wall uses 6)
    reason: with the gap off the middle the agents queue longer at the gap; each wait needs a waypoint, and at 6 segments a collision-free plan takes 30 s or more to find (8 segments, about 4 s)
