# Wall (Sun et al., RA-L 2022; AutoTAMP, ICRA 2024, Fig. 3e): four agents through one gap to four goals.
# Walls are segments [x0, x1, y0, y1] thickened by 0.05 across; boxes are [xmin, xmax, ymin, ymax].
name: wall
family: wall
description: >-
  A divider with one gap (x from 4 to 5) splits a 10 x 4 room; four agents below it must each
  occupy a different goal (blue) on the top wall within 5 s, passing the gap one at a time.
workspace: [0, 10, 0, 4]
wall_half_width: 0.05
horizon: 5
time_limit: 5
planner: {segments: 6, bloat: 0.2, speed_norm: l1}

agents:
  - {name: a1, start: [2, 0.5], extent: 0.15, vmax: 3}
  - {name: a2, start: [4, 0.5], extent: 0.15, vmax: 3}
  - {name: a3, start: [6, 0.5], extent: 0.15, vmax: 3}
  - {name: a4, start: [8, 0.5], extent: 0.15, vmax: 3}

regions:
  - {name: g1, kind: goal, colour: blue, box: [1.5, 2.5, 3, 4]}
  - {name: g2, kind: goal, colour: blue, box: [3.5, 4.5, 3, 4]}
  - {name: g3, kind: goal, colour: blue, box: [5.5, 6.5, 3, 4]}
  - {name: g4, kind: goal, colour: blue, box: [7.5, 8.5, 3, 4]}
  - {name: wall1, kind: wall, segment: [0, 0, 0, 4]}
  - {name: wall2, kind: wall, segment: [10, 10, 0, 4]}
  - {name: wall3, kind: wall, segment: [0, 10, 0, 0]}
  - {name: wall4, kind: wall, segment: [0, 10, 4, 4]}
  - {name: wall5, kind: wall, segment: [0, 4, 2, 2]}
  - {name: wall6, kind: wall, segment: [5, 10, 2, 2]}

sampling:
  - {name: start-jitter, jitter: 0.1}

reference_spec: >-
  any(F[0,5] G[0,5] enter(g1)) & any(F[0,5] G[0,5] enter(g2))
  & any(F[0,5] G[0,5] enter(g3)) & any(F[0,5] G[0,5] enter(g4))

choices:
  - choice: each goal reached by some agent within 5 s, who then stays (any(F[0,5] G[0,5] enter(g_i)))
    reason: allocation is the truer reading of "occupy each goal"; four disjoint goals held at once need four different agents
  - choice: robot half-size 0.15
    reason: not published; with bloat 0.2 an agent passes the 1 m gap 0.15 clear of either side, and two cannot pass side by side (they keep 0.7 apart)
  - choice: time limit 5 s, the horizon
    reason: the published horizon is the scenario's time constraint
  - choice: goals listed before the walls
    reason: the prefix syntax's roomN counts regions in listing order
