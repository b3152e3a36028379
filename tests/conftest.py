import numpy as np
import pytest

from neatcomp.envs.fourrooms import FourRoomsEnv
from neatcomp.mdp import tabular_model, value_iteration_wvf
from neatcomp.tasks import desired_matrix, pairwise_base_tasks
from neatcomp.wvf import WVFSet


def _vi_set(layout, reward="standard", slip=0.0):
    env = FourRoomsEnv(layout=layout, reward=reward, slip=slip)
    model = tabular_model(env)
    desired = desired_matrix(pairwise_base_tasks(model.n_goals), model.n_goals)
    q = value_iteration_wvf(model, desired)
    return model, WVFSet(q, desired, model.goals, {"env": env.config()})


@pytest.fixture(scope="session")
def vi9():
    return _vi_set("9x9")


@pytest.fixture(scope="session")
def vi13():
    return _vi_set("13x13")


@pytest.fixture(scope="session")
def vi9_nonviable():
    return _vi_set("9x9", reward="nonviable")


@pytest.fixture
def rng():
    return np.random.default_rng(12345)
