# Overcooked instance 2: the cooking room and the third ingredient swap alcoves.
name: overcooked-v2
extends: overcooked
description: >-
  Overcooked with the cooking room in the bottom alcove at x 1..2 and the third ingredient in
  the top-right alcove, so the agents cook far from where they start.
regions:
  - {name: ingredients3, kind: ingredient, colour: blue, function: ingredients, box: [3.1, 3.9, 4.1, 4.9]}
  - {name: cooking_room, kind: room, colour: red, function: cooking room, box: [1.1, 1.9, 0.1, 0.9]}
choices:
  - choice: instance 2 swaps the cooking room and ingredients3
    reason: the paper evaluates three instances per environment; moving the cooking room changes every round trip
