# Drone window (designed anew after the AutoTAMP supplemental video): four quadrotors fly through one
# window in a wall. Boxes are [xmin, xmax, ymin, ymax, zmin, zmax], in metres.
name: drone-window
family: drone-window
description: >-
  A 10 x 6 x 4 m hall split by a wall at x = 5 with one 0.8 m window (red and blue panels beside
  it, yellow above, green below). Four drones start on the near side and must each fly through
  the window and land on a pad on the far side.
workspace: [0, 10, 0, 6, 0, 4]
horizon: 20
time_limit_rule: {speed_factor: 0.8}
planner: {segments: 8, bloat: 0.05, speed_norm: l1}

agents:
  - {name: d1, start: [1, 1.5, 0.5], extent: 0.1, vmax: 2}
  - {name: d2, start: [1, 2.5, 0.5], extent: 0.1, vmax: 2}
  - {name: d3, start: [1, 3.5, 0.5], extent: 0.1, vmax: 2}
  - {name: d4, start: [1, 4.5, 0.5], extent: 0.1, vmax: 2}

regions:
  - {name: window, kind: window, colour: white, function: window, box: [4.8, 5.2, 2.6, 3.4, 1.6, 2.4]}
  - {name: pad1, kind: goal, colour: orange, function: landing pad, box: [8, 9, 0.5, 1.5, 0, 0.6]}
  - {name: pad2, kind: goal, colour: orange, function: landing pad, box: [8, 9, 1.9, 2.9, 0, 0.6]}
  - {name: pad3, kind: goal, colour: orange, function: landing pad, box: [8, 9, 3.1, 4.1, 0, 0.6]}
  - {name: pad4, kind: goal, colour: orange, function: landing pad, box: [8, 9, 4.5, 5.5, 0, 0.6]}
  - {name: red_panel, kind: wall, colour: red, function: side panel of the wall, box: [4.8, 5.2, 0, 2.6, 0, 4]}
  - {name: blue_panel, kind: wall, colour: blue, function: side panel of the wall, box: [4.8, 5.2, 3.4, 6, 0, 4]}
  - {name: yellow_panel, kind: wall, colour: yellow, function: wall panel above the window, box: [4.8, 5.2, 2.6, 3.4, 2.4, 4]}
  - {name: green_panel, kind: wall, colour: green, function: wall panel below the window, box: [4.8, 5.2, 2.6, 3.4, 0, 1.6]}

sampling:
  - {name: start-jitter, jitter: 0.1}

reference_spec: >-
  all(F[0,20] enter(window)) & any(F[0,20] G[0,20] enter(pad1)) & any(F[0,20] G[0,20] enter(pad2))
  & any(F[0,20] G[0,20] enter(pad3)) & any(F[0,20] G[0,20] enter(pad4))

choices:
  - choice: hall 10 x 6 x 4 m, wall 0.4 m thick at x 4.8..5.2, window y 2.6..3.4, z 1.6..2.4
    reason: nothing is published but the video; the window is the only way through and sits at mid height, so height matters
  - choice: the wall is four coloured obstacle panels around a window region that is not an obstacle
    reason: as in the video (red and blue beside, yellow above, green below), and an instruction may name the window or a panel
  - choice: drone half-size 0.1, bloat 0.05, vmax 2, 8 segments, horizon 20
    reason: small quadrotors; a drone fits wholly inside the window (0.4 m deep), 0.05 clear of the panels
  - choice: four landing pads (orange) on the floor of the far side
    reason: a goal per drone makes "each drone lands on a pad" a team task with any()
  - choice: speed bound in the L1 norm, as in 2D
    reason: the planner's linear encoding; L2 or L-inf are available through speed_norm
  - choice: hard time limit per case from time_limit_rule (gold plan at 0.8 x vmax)
    reason: not published; the project's rule for unpublished limits
  - choice: every drone flies through the window; each pad ends up with some drone on it
    reason: all() for what every drone does, any() per pad lets the planner choose who lands where
