# HouseWorld2 (AutoTAMP, ICRA 2024): HouseWorld1's map and tasks with a hard time limit per case.
name: houseworld2
extends: houseworld
description: >-
  HouseWorld1 with a hard time limit per case: the finish time of the correct (gold-spec,
  time-optimal) trajectory planned at 0.8 x vmax.
time_limit_rule: {speed_factor: 0.8}
choices:
  - choice: no fixed time_limit in the file; each case's limit comes from time_limit_rule
    reason: the paper sets the limit per case from the gold trajectory at 0.8 x vmax, which depends on the case's start and goal
