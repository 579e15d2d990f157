import pytest

from autotamp.world.files import load_scenario


@pytest.fixture(scope="session")
def houseworld():
    return load_scenario("houseworld")
