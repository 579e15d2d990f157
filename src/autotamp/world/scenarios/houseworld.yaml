# HouseWorld1 (AutoTAMP, ICRA 2024, Fig. 3a): the LTLMoP house map, one robot, no hard time limit.
# Geometry and settings from shared/design/scenarios.md; boxes are [xmin, xmax, ymin, ymax].
name: houseworld
family: houseworld
description: >-
  A 3 m square house of eight rooms; one robot goes from a start to a goal, visiting and
  avoiding rooms as told (HouseWorld1: no hard time limit).
workspace: [-1.5, 1.5, -1.5, 1.5]
wall_half_width: 0.05
horizon: 50
planner: {segments: 20, bloat: 0.05, speed_norm: l1}

agents:
  - {name: robot, start: [1.3, -1.3], extent: 0.055, vmax: 1, goal: [0, 1.3]}

regions:
  - {name: kitchen, colour: cyan, function: kitchen, box: [-1.2, -0.8, -1.4, -0.7]}
  - {name: restroom2, colour: red, function: restroom, box: [0, 0.9, -1.4, -0.7]}
  - {name: master_bedroom, colour: green, function: master bedroom, box: [0.2, 1.43, 0.8, 1.43]}
  - {name: bedroom, colour: pink, function: bedroom, box: [0.6, 1.43, 0.2, 0.8]}
  - {name: living_room, colour: blue, function: living room, box: [-0.5, 0.5, -0.5, 0.5]}
  - {name: exercise_room, colour: blue, function: exercise room, box: [-1.2, -0.7, -0.05, 0.5]}
  - {name: restroom, colour: yellow, function: restroom, box: [-1.4, -0.2, 0.8, 1.43]}
  - {name: dining_room, colour: purple, function: dining room, box: [-0.7, -0.3, -1.4, -0.8]}
  - {name: wall1, kind: wall, function: left wall, segment: [-1.5, -1.5, -1.5, 1.5]}
  - {name: wall2, kind: wall, function: right wall, segment: [1.5, 1.5, -1.5, 1.5]}
  - {name: wall3, kind: wall, function: bottom wall, segment: [-1.5, 1.5, -1.5, -1.5]}
  - {name: wall4, kind: wall, function: top wall, segment: [-1.5, 1.5, 1.5, 1.5]}

sampling:
  - name: A
    starts: {robot: [1.2, 1.41, -1.41, -1.2]}
    goals: {robot: [-0.2, 0.2, 1.2, 1.41]}
    clear_of: [room]
  - name: B
    starts: {robot: [-1.4, -0.6, -0.6, -0.1]}
    goals: {robot: [-0.2, 0.2, 1.2, 1.41]}
    clear_of: [room]

reference_spec: F[0,50] (enter(kitchen) & F[0,50] enter(bedroom)) & G[0,50] not_enter(living_room)

choices:
  - choice: vmax 1
    reason: the published code passes 5 but its logged trajectories run at 1, and at 5 time limits mean nothing on a 3 m map
  - choice: rooms listed in the design table's order, then the walls
    reason: the prefix syntax's roomN counts regions in listing order, so the rooms an instruction names come first
  - choice: border walls centred on the workspace border, half outside it
    reason: the note puts the four walls of half-width 0.05 on the square's border; obstacles may cross the workspace edge
  - choice: robot box of half-size 0.055 must lie wholly inside a room to enter it
    reason: exact enter semantics (the reference shrinks rooms by a fixed 0.1 instead); every room is wide enough for it
  - choice: nominal start (1.3, -1.3) and goal (0, 1.3)
    reason: points of run A's start and goal boxes that are clear of the walls and rooms; cases draw their own
  - choice: draws keep clear of every room, not only of the walls
    reason: a task that forbids a room must not be violated at the start or the goal; most published draws pass this
  - choice: draws touching an inflated wall or room are redrawn
    reason: the published draws reach 1.41, inside the walls grown by extent plus bloat (1.345); the reference did not check
  - choice: reference task from the syntax note's first example
    reason: visit the kitchen, then the bedroom, never the living room, as the issue suggests
