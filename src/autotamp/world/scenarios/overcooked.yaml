# Overcooked (AutoTAMP, ICRA 2024, Fig. 3c): agents gather the ingredients and bring them to the cooking room.
# Walls are segments [x0, x1, y0, y1] thickened by 0.05 across; boxes are [xmin, xmax, ymin, ymax].
name: overcooked
family: overcooked
description: >-
  A small kitchen: a ring of corridors around a black square nobody may cross, four alcoves
  with ingredients and a cooking room. Every ingredient must be gathered by some agent, and an
  agent that gathered one must then reach the cooking room.
workspace: [0, 4, 0, 5]
wall_half_width: 0.05
horizon: 10
time_limit_rule: {speed_factor: 0.8}
planner: {segments: 10, bloat: 0.1, speed_norm: l1}

agents:
  - {name: a1, start: [1.5, 2.5], extent: 0.11, vmax: 5}
  - {name: a2, start: [2.5, 1.5], extent: 0.11, vmax: 5}

regions:
  - {name: ingredients1, kind: ingredient, colour: blue, function: ingredients, box: [0.1, 0.9, 1.1, 1.9]}
  - {name: ingredients2, kind: ingredient, colour: blue, function: ingredients, box: [0.1, 0.9, 3.1, 3.9]}
  - {name: ingredients3, kind: ingredient, colour: blue, function: ingredients, box: [1.1, 1.9, 0.1, 0.9]}
  - {name: ingredients4, kind: ingredient, colour: blue, function: ingredients, box: [2.1, 2.9, 0.1, 0.9]}
  - {name: cooking_room, kind: room, colour: red, function: cooking room, box: [3.1, 3.9, 4.1, 4.9]}
  - {name: obstacle, kind: obstacle, colour: black, function: inadmissible square, box: [2, 3, 2, 3]}
  - {name: wall1, kind: wall, segment: [0, 0, 1, 2]}
  - {name: wall2, kind: wall, segment: [0, 0, 3, 4]}
  - {name: wall3, kind: wall, segment: [1, 1, 2, 3]}
  - {name: wall4, kind: wall, segment: [1, 1, 0, 1]}
  - {name: wall5, kind: wall, segment: [2, 2, 0, 1]}
  - {name: wall6, kind: wall, segment: [3, 3, 0, 1]}
  - {name: wall7, kind: wall, segment: [3, 3, 4, 5]}
  - {name: wall8, kind: wall, segment: [4, 4, 1, 5]}
  - {name: wall9, kind: wall, segment: [1, 3, 0, 0]}
  - {name: wall10, kind: wall, segment: [0, 1, 1, 1]}
  - {name: wall11, kind: wall, segment: [3, 4, 1, 1]}
  - {name: wall12, kind: wall, segment: [0, 1, 2, 2]}
  - {name: wall13, kind: wall, segment: [0, 1, 3, 3]}
  - {name: wall14, kind: wall, segment: [0, 3, 4, 4]}
  - {name: wall15, kind: wall, segment: [3, 4, 5, 5]}

sampling:
  - {name: start-jitter, jitter: 0.1}

reference_spec: >-
  any(F[0,10] (enter(ingredients1) & F[0,10] enter(cooking_room)))
  & any(F[0,10] (enter(ingredients2) & F[0,10] enter(cooking_room)))
  & any(F[0,10] (enter(ingredients3) & F[0,10] enter(cooking_room)))
  & any(F[0,10] (enter(ingredients4) & F[0,10] enter(cooking_room)))

choices:
  - choice: two agents, at (1.5, 2.5) and (2.5, 1.5)
    reason: the third robot at (3.5, 3.5) stays idle in the published plan; two keep the narrow corridors solvable
  - choice: workspace [0, 4] x [0, 5]
    reason: not published; the smallest box holding every wall
  - choice: robot half-size 0.11, bloat 0.1
    reason: agents then keep 0.42 apart (2 x 0.11 + 2 x 0.1), the published clearance, and pass the 0.9 m openings 0.21 clear of the walls
  - choice: vmax 5, 10 segments, horizon 10
    reason: vmax and segments as published; the longest gather-and-cook round takes about 2 s, so 10 s leaves room
  - choice: hard time limit per case from time_limit_rule (gold plan at 0.8 x vmax)
    reason: the limit is not published; the project's rule for unpublished limits
  - choice: the black square is an obstacle region named obstacle
    reason: the paper calls it inadmissible; agents avoid it always
  - choice: every ingredient is gathered by some agent who then reaches the cooking room
    reason: the task in the design note; any() lets the planner choose who gathers what
  - choice: regions listed ingredients, cooking room, obstacle, then walls
    reason: the prefix syntax's roomN counts regions in listing order
