# Drone window instance 3: the landing pads move onto a raised shelf in the far corner.
name: drone-window-v3
extends: drone-window
description: >-
  Drone window with the four landing pads on top of a 1.5 m shelf (black, an obstacle) in the
  far corner, so the drones land high after passing the mid-height window.
regions:
  - {name: pad1, kind: goal, colour: orange, function: landing pad, box: [8.2, 9, 3.2, 4, 1.5, 2.1]}
  - {name: pad2, kind: goal, colour: orange, function: landing pad, box: [9.1, 9.9, 3.2, 4, 1.5, 2.1]}
  - {name: pad3, kind: goal, colour: orange, function: landing pad, box: [8.2, 9, 4.2, 5, 1.5, 2.1]}
  - {name: pad4, kind: goal, colour: orange, function: landing pad, box: [9.1, 9.9, 4.2, 5, 1.5, 2.1]}
  - {name: shelf, kind: obstacle, colour: black, function: shelf, box: [8, 10, 3, 6, 0, 1.5]}
choices:
  - choice: instance 3 puts the pads on a shelf 1.5 m high at x 8..10, y 3..6
    reason: three instances as for the paper's multi-agent scenarios; the drones must reason about height to land
