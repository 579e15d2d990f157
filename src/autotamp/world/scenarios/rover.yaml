# Rover (Sun et al., RA-L 2022; AutoTAMP, ICRA 2024, Fig. 3d): observe every spot, transmit, keep charged.
# Walls are segments [x0, x1, y0, y1] thickened by 0.1 across; boxes are [xmin, xmax, ymin, ymax].
name: rover
family: rover
description: >-
  Three rovers around a central I-shaped wall must observe four spots (blue), send each
  observation from a transmitter (red) soon after, and never stay away from a charging station
  (green) too long.
workspace: [0, 12, 0, 11]
wall_half_width: 0.1
horizon: 10
time_limit_rule: {speed_factor: 0.8}
planner: {segments: 10, bloat: 0.1, speed_norm: l1}

agents:
  - {name: a1, start: [4.5, 6.5], extent: 0.2, vmax: 5}
  - {name: a2, start: [4.5, 4.5], extent: 0.2, vmax: 5}
  - {name: a3, start: [7.5, 6.5], extent: 0.2, vmax: 5}

regions:
  - {name: o1, kind: observation, colour: blue, function: observation spot, box: [0.8, 2.2, 0.8, 2.2]}
  - {name: o2, kind: observation, colour: blue, function: observation spot, box: [0.8, 2.2, 8.8, 10.2]}
  - {name: o3, kind: observation, colour: blue, function: observation spot, box: [9.8, 11.2, 0.8, 2.2]}
  - {name: o4, kind: observation, colour: blue, function: observation spot, box: [9.8, 11.2, 8.8, 10.2]}
  - {name: t1, kind: transmitter, colour: red, function: transmitter, box: [0.8, 2.2, 4.8, 6.2]}
  - {name: t2, kind: transmitter, colour: red, function: transmitter, box: [9.8, 11.2, 4.8, 6.2]}
  - {name: c1, kind: charger, colour: green, function: charging station, box: [4, 6, 4, 7]}
  - {name: c2, kind: charger, colour: green, function: charging station, box: [6, 8, 4, 7]}
  - {name: wall1, kind: wall, segment: [0, 0, 0, 11]}
  - {name: wall2, kind: wall, segment: [12, 12, 0, 11]}
  - {name: wall3, kind: wall, segment: [0, 12, 0, 0]}
  - {name: wall4, kind: wall, segment: [0, 12, 11, 11]}
  - {name: wall5, kind: wall, segment: [3, 3, 3, 4]}
  - {name: wall6, kind: wall, segment: [3, 3, 7, 8]}
  - {name: wall7, kind: wall, segment: [9, 9, 3, 4]}
  - {name: wall8, kind: wall, segment: [9, 9, 7, 8]}
  - {name: wall9, kind: wall, segment: [6, 6, 2, 9]}
  - {name: wall10, kind: wall, segment: [5, 7, 2, 2]}
  - {name: wall11, kind: wall, segment: [5, 7, 9, 9]}

sampling:
  - {name: start-jitter, jitter: 0.2}

reference_spec: >-
  any(F[0,10] (enter(o1) & F[0,2] (enter(t1) | enter(t2))))
  & any(F[0,10] (enter(o2) & F[0,2] (enter(t1) | enter(t2))))
  & any(F[0,10] (enter(o3) & F[0,2] (enter(t1) | enter(t2))))
  & any(F[0,10] (enter(o4) & F[0,2] (enter(t1) | enter(t2))))
  & all(G[0,10] F[0,4] (enter(c1) | enter(c2)))

choices:
  - choice: wall half-width 0.1
    reason: not published for Rover; 0.1 as in Chip's Challenge, thin beside the 12 x 11 map
  - choice: robot half-size 0.2, bloat 0.1
    reason: not published; rovers 0.4 m wide keep 0.3 from walls and 0.6 from each other, and two fit in a charging station
  - choice: vmax 5, 10 segments
    reason: as published
  - choice: charging station colour green
    reason: not published; green is free (spots are blue, transmitters red)
  - choice: horizon 10
    reason: not published; the shortest plans finish in about 5 s at 0.8 x vmax
  - choice: hard time limit per case from time_limit_rule (gold plan at 0.8 x vmax)
    reason: the limit is not published; the project's rule for unpublished limits
  - choice: transmit within td = 2 s of observing
    reason: not published; the longest shortest spot-to-transmitter path of the three instances (L1 length 4.5, rover-v3) takes 1.1 s at 0.8 x vmax
  - choice: back at a charging station within tc = 4 s, always (G F[0,4] at a station)
    reason: not published; the longest shortest station-spot-transmitter-station round of the three instances (L1 length 11.6, rover-v2) takes 2.9 s at 0.8 x vmax
  - choice: the same td and tc in every instance
    reason: the instructions, and so the task, are shared by the three instances
  - choice: every spot observed by some agent, which then transmits; every agent keeps charged
    reason: the task in the design note; any() lets the planner choose who observes what
  - choice: regions listed spots, transmitters, stations, then walls
    reason: the prefix syntax's roomN counts regions in listing order
