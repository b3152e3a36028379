"""Every parameter's value has a stated source (neatcomp.param_sources), and a value the
thesis gives is marked ours where the profile changes it."""

import pytest

from neatcomp.param_sources import LIBRARY, OURS, THESIS, source
from neatcomp.report import flatten
from stages.compose import compose, profiles


@pytest.mark.parametrize("profile", profiles())
def test_every_param_of_every_profile_has_a_source(profile):
    params = compose([f"profile={profile}"])
    unnamed = [k for k, v in flatten(params) if source(k, v) is None]
    assert not unnamed


def test_a_thesis_value_is_the_thesis_only_at_its_value():
    assert source("neat.population", 300) == (THESIS, "§4.1: 300")
    kind, note = source("neat.population", 60)
    assert kind == OURS and "the thesis' §4.1: 300" in note
    assert source("experiments.not_optimality.runs", [0, 1, 2, 3, 4])[0] == THESIS
    assert source("experiments.not_optimality.runs", [0, 1])[0] == OURS
    assert source("experiments.and_plateau.runs", list(range(10)))[0] == OURS


def test_a_neat_value_equal_to_the_librarys_default_is_the_librarys():
    assert source("neat.survival_threshold", 0.2) == (LIBRARY, "neat-python's default")
    assert source("neat.survival_threshold", 0.3)[0] == OURS
    assert source("neat.max_stagnation", 15)[0] == LIBRARY  # neat-python's own 15
    assert source("no_such.key", 1) is None
