# Rover instance 2: the transmitters move from the side walls to above and below the I.
name: rover-v2
extends: rover
description: >-
  Rover with the transmitters above and below the central I-shaped wall instead of on the
  side walls, so a rover must cross the map's middle to send what it observed.
regions:
  - {name: t1, kind: transmitter, colour: red, function: transmitter, box: [5.3, 6.7, 9.4, 10.6]}
  - {name: t2, kind: transmitter, colour: red, function: transmitter, box: [5.3, 6.7, 0.4, 1.6]}
choices:
  - choice: instance 2 moves t1 above the I and t2 below it
    reason: the paper evaluates three instances per environment; every spot is then nearer one transmitter than the other
