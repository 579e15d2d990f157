# Chip's Challenge, map 3 (AutoTAMP, ICRA 2024): env2's walls with seven doors, seven keys, five goals.
# Walls are segments [x0, x1, y0, y1] thickened by 0.1 across; doors, keys and goals are boxes.
name: chip-env3
family: chip
description: >-
  Chip map 2's walls with seven doors; door i stays closed until key i has been entered.
  The robot starts beside keys 1, 3 and 6 and must reach all five goals without touching a wall.
workspace: [0, 8, 0, 8]
wall_half_width: 0.1
horizon: 50
planner: {segments: 30, bloat: 0.18, speed_norm: l1}

agents:
  - {name: robot, start: [3.5, 4.5], extent: 0.12, vmax: 3}

regions:
  - {name: goal1, kind: goal, colour: blue, box: [0.5, 1.5, 6.5, 7.5]}
  - {name: goal2, kind: goal, colour: blue, box: [2.5, 3.5, 1.7, 2.7]}
  - {name: goal3, kind: goal, colour: blue, box: [4.5, 5.5, 2, 3]}
  - {name: goal4, kind: goal, colour: blue, box: [0.5, 1.5, 3.5, 4.5]}
  - {name: goal5, kind: goal, colour: blue, box: [6.5, 7.1, 0.2, 0.8]}
  - {name: key1, kind: key, colour: yellow, box: [2.5, 2.9, 4.5, 4.9]}
  - {name: key2, kind: key, colour: yellow, box: [3.2, 3.8, 7.2, 7.8]}
  - {name: key3, kind: key, colour: yellow, box: [3.4, 3.8, 5.4, 5.8]}
  - {name: key4, kind: key, colour: yellow, box: [6.5, 7.5, 1.5, 2.5]}
  - {name: key5, kind: key, colour: yellow, box: [4.5, 5.5, 6.5, 7.5]}
  - {name: key6, kind: key, colour: yellow, box: [2.2, 2.9, 5.2, 5.9]}
  - {name: key7, kind: key, colour: yellow, box: [7.3, 7.8, 0.2, 0.7]}
  - {name: door1, kind: door, colour: red, box: [2.5, 3.5, 5.9, 6.1]}
  - {name: door2, kind: door, colour: red, box: [7, 8, 5.9, 6.1]}
  - {name: door3, kind: door, colour: red, box: [5.9, 6.1, 5, 6]}
  - {name: door4, kind: door, colour: red, box: [4, 5, 0.9, 1.1]}
  - {name: door5, kind: door, colour: red, box: [6, 8, 0.9, 1.1]}
  - {name: door6, kind: door, colour: red, box: [0, 2, 2.9, 3.1]}
  - {name: door7, kind: door, colour: red, box: [0, 2, 1.9, 2.1]}
  - {name: wall1, kind: wall, segment: [0, 0, 0, 8]}
  - {name: wall2, kind: wall, segment: [8, 8, 0, 8]}
  - {name: wall3, kind: wall, segment: [0, 8, 0, 0]}
  - {name: wall4, kind: wall, segment: [0, 8, 8, 8]}
  - {name: wall5, kind: wall, segment: [3.5, 7, 6, 6]}
  - {name: wall6, kind: wall, segment: [0, 2.5, 6, 6]}
  - {name: wall7, kind: wall, segment: [2, 4, 1, 1]}
  - {name: wall8, kind: wall, segment: [5, 6, 1, 1]}
  - {name: wall9, kind: wall, segment: [2, 2, 1, 4]}
  - {name: wall10, kind: wall, segment: [2, 4, 4, 4]}
  - {name: wall11, kind: wall, segment: [4, 4, 4, 6]}
  - {name: wall12, kind: wall, segment: [2, 2, 4, 6]}
  - {name: wall13, kind: wall, segment: [6, 6, 0, 5]}

sampling:
  - {name: start-jitter, jitter: 0.1}

reference_spec: >-
  F[0,50] enter(goal1) & F[0,50] enter(goal2) & F[0,50] enter(goal3) & F[0,50] enter(goal4)
  & F[0,50] enter(goal5) & not_enter(door1) U[0,50] enter(key1) & not_enter(door2) U[0,50] enter(key2)
  & not_enter(door3) U[0,50] enter(key3) & not_enter(door4) U[0,50] enter(key4)
  & not_enter(door5) U[0,50] enter(key5) & not_enter(door6) U[0,50] enter(key6)
  & not_enter(door7) U[0,50] enter(key7)

choices:
  - choice: start (3.5, 4.5) +- U(-0.1, 0.1), in the key1/key3/key6 room, not the reference's (4.5, 2)
    reason: from (4.5, 2) the robot is shut in the room [2,6]x[1,4] + [4,6]x[4,6] whose exits (door3, door4) need keys 3 and 4 from outside; env2's Fig. 1 start is used instead
  - choice: start y 4.5 rather than Fig. 1's 4.4
    reason: the wall at y = 4 (to 4.1) grown by extent plus bloat (0.3) reaches y = 4.4, so Fig. 1's point would touch it
  - choice: robot half-size 0.12 (the reference's robot size is 0.22), bloat 0.18 kept
    reason: a 0.22 robot cannot fit inside the 0.4-wide keys key1 and key3; 0.12 leaves a 0.08 square in key3 clear of both walls 0.1 beyond it
  - choice: vmax 3, horizon 50
    reason: not published; the logged trajectories peak at speed 3
  - choice: doors are not obstacles; walls are
    reason: as the paper models them, the task says not_enter(door_i) until enter(key_i)
  - choice: goals, keys and doors listed before the walls, each in number order
    reason: the prefix syntax's roomN counts regions in listing order; the walls are never named in a task
  - choice: keys yellow, doors red, goals blue
    reason: the paper calls the goals blue; key and door colours are not published
  - choice: reference task - every goal reached, every door shut until its key is entered, walls never touched
    reason: the task in the design note, with until for the door-key order the published driver lost
