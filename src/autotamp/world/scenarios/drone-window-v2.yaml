# Drone window instance 2: the window moves high and to one side.
name: drone-window-v2
extends: drone-window
description: >-
  Drone window with the window high up and off centre (y 1.2..2.0, z 2.8..3.6), so drones climb
  to pass it and descend to land.
regions:
  - {name: window, kind: window, colour: white, function: window, box: [4.8, 5.2, 1.2, 2.0, 2.8, 3.6]}
  - {name: red_panel, kind: wall, colour: red, function: side panel of the wall, box: [4.8, 5.2, 0, 1.2, 0, 4]}
  - {name: blue_panel, kind: wall, colour: blue, function: side panel of the wall, box: [4.8, 5.2, 2.0, 6, 0, 4]}
  - {name: yellow_panel, kind: wall, colour: yellow, function: wall panel above the window, box: [4.8, 5.2, 1.2, 2.0, 3.6, 4]}
  - {name: green_panel, kind: wall, colour: green, function: wall panel below the window, box: [4.8, 5.2, 1.2, 2.0, 0, 2.8]}
choices:
  - choice: instance 2 moves the window to y 1.2..2.0, z 2.8..3.6
    reason: three instances as for the paper's multi-agent scenarios; a high window makes height part of every path
