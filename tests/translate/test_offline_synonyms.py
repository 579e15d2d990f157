"""A scenario's own synonyms for its regions (``regions[].synonyms`` in a scenario file)."""

from __future__ import annotations

from dataclasses import replace

import pytest
from scenes import scenario

from autotamp.translate.offline import TranslationError, translate


def test_a_region_synonym_names_that_region() -> None:
    house = scenario("houseworld")
    regions = tuple(replace(r, synonyms=("scullery", "galley kitchen")) if r.name == "kitchen" else r
                    for r in house.regions)
    own = replace(house, regions=regions)
    assert translate("Go to the scullery, then the bedroom.", own).text == "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"
    assert translate("Avoid the galley kitchen; visit the gym.", own).text == (
        "G[0,inf] not_enter(kitchen) & F[0,inf] enter(exercise_room)")
    with pytest.raises(TranslationError):
        translate("Go to the scullery.", house)
