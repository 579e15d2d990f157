# Overcooked instance 3: two ingredients moved out of their alcoves into corners of the ring.
name: overcooked-v3
extends: overcooked
description: >-
  Overcooked with ingredients 1 and 2 lying in the ring of corridors (bottom-left and top-right
  corners), so agents pass over ingredients and must share the corridors.
regions:
  - {name: ingredients1, kind: ingredient, colour: blue, function: ingredients, box: [1.1, 1.9, 1.1, 1.9]}
  - {name: ingredients2, kind: ingredient, colour: blue, function: ingredients, box: [3.1, 3.9, 3.1, 3.9]}
choices:
  - choice: instance 3 moves ingredients1 and ingredients2 into the ring's corners
    reason: the paper evaluates three instances per environment; ingredients in the corridors make agents meet more often
