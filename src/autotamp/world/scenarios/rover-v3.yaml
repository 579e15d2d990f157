# Rover instance 3: the observation spots move from the corners towards the middle of the top and bottom.
name: rover-v3
extends: rover
description: >-
  Rover with the four observation spots between the short walls and the I, near the top and
  bottom walls, closer to the charging stations and farther from the transmitters.
regions:
  - {name: o1, kind: observation, colour: blue, function: observation spot, box: [3.3, 4.7, 0.8, 2.2]}
  - {name: o2, kind: observation, colour: blue, function: observation spot, box: [3.3, 4.7, 8.8, 10.2]}
  - {name: o3, kind: observation, colour: blue, function: observation spot, box: [7.3, 8.7, 0.8, 2.2]}
  - {name: o4, kind: observation, colour: blue, function: observation spot, box: [7.3, 8.7, 8.8, 10.2]}
choices:
  - choice: instance 3 moves the spots to x 3.3..4.7 and 7.3..8.7, near the top and bottom walls
    reason: the paper evaluates three instances per environment; the transmit deadline is now the binding one
