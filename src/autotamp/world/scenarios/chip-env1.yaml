# Chip's Challenge, map 1 (AutoTAMP, ICRA 2024, Fig. 3b): keys open doors; reach every goal.
# Walls and doors are segments [x0, x1, y0, y1] thickened by 0.1 across; boxes are [xmin, xmax, ymin, ymax].
name: chip-env1
family: chip
description: >-
  A maze of five rooms behind five doors; door i stays closed until key i has been entered.
  The robot must reach both goals without touching a wall.
workspace: [0, 8, 0, 8]
wall_half_width: 0.1
horizon: 50
planner: {segments: 30, bloat: 0.18, speed_norm: l1}

agents:
  - {name: robot, start: [4.5, 2], extent: 0.12, vmax: 3}

regions:
  - {name: goal1, kind: goal, colour: blue, box: [0.5, 1.5, 6.5, 7.5]}
  - {name: goal2, kind: goal, colour: blue, box: [6.7, 7.5, 3.7, 4.5]}
  - {name: key1, kind: key, colour: yellow, box: [4.45, 5.55, 0.45, 1.55]}
  - {name: key2, kind: key, colour: yellow, box: [2.45, 3.55, 2.45, 3.55]}
  - {name: key3, kind: key, colour: yellow, box: [0.45, 1.55, 0.45, 1.55]}
  - {name: key4, kind: key, colour: yellow, box: [6.45, 7.55, 0.45, 1.55]}
  - {name: key5, kind: key, colour: yellow, box: [2.45, 3.55, 4.45, 5.55]}
  - {name: door1, kind: door, colour: red, segment: [2, 2, 0, 1]}
  - {name: door2, kind: door, colour: red, segment: [6, 6, 5, 6]}
  - {name: door3, kind: door, colour: red, segment: [6, 8, 2, 2]}
  - {name: door4, kind: door, colour: red, segment: [0, 2, 4, 4]}
  - {name: door5, kind: door, colour: red, segment: [7, 8, 6, 6]}
  - {name: wall1, kind: wall, segment: [0, 0, 0, 8]}
  - {name: wall2, kind: wall, segment: [8, 8, 0, 8]}
  - {name: wall3, kind: wall, segment: [0, 8, 0, 0]}
  - {name: wall4, kind: wall, segment: [0, 8, 8, 8]}
  - {name: wall5, kind: wall, segment: [0, 7, 6, 6]}
  - {name: wall6, kind: wall, segment: [2, 2, 1, 4]}
  - {name: wall7, kind: wall, segment: [2, 4, 4, 4]}
  - {name: wall8, kind: wall, segment: [4, 4, 4, 6]}
  - {name: wall9, kind: wall, segment: [6, 6, 0, 5]}

sampling:
  - {name: start-jitter, jitter: 0.1}

reference_spec: >-
  F[0,50] enter(goal1) & F[0,50] enter(goal2) & not_enter(door1) U[0,50] enter(key1)
  & not_enter(door2) U[0,50] enter(key2) & not_enter(door3) U[0,50] enter(key3)
  & not_enter(door4) U[0,50] enter(key4) & not_enter(door5) U[0,50] enter(key5)

choices:
  - choice: robot half-size 0.12 (the reference's robot size is 0.22), bloat 0.18 kept
    reason: a 0.22 robot cannot fit inside the 0.4-wide keys of env2 and env3; 0.12 leaves a 0.08 square in env2's key2 clear of both walls 0.1 beyond it
  - choice: vmax 3, horizon 50
    reason: not published; the logged trajectories peak at speed 3
  - choice: doors are not obstacles; walls are
    reason: as the paper models them, the task says not_enter(door_i) until enter(key_i)
  - choice: a door given as a segment is thickened by 0.1 like a wall
    reason: the note gives env1's doors as segments and the wall half-width 0.1
  - choice: goals, keys and doors listed before the walls, each in number order
    reason: the prefix syntax's roomN counts regions in listing order; the walls are never named in a task
  - choice: keys yellow, doors red, goals blue
    reason: the paper calls the goals blue; key and door colours are not published
  - choice: reference task - every goal reached, every door shut until its key is entered, walls never touched
    reason: the task in the design note, with until for the door-key order the published driver lost
