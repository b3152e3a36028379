import numpy as np
import pytest

from neatcomp.tasks import compositions, desired_matrix, pairwise_base_tasks


@pytest.mark.parametrize("n_goals,counts", [(4, (6, 12, 15, 6)), (12, (66, 660, 2145, 66))])
def test_composition_counts(n_goals, counts):
    base = desired_matrix(pairwise_base_tasks(n_goals), n_goals, bounds=False)
    assert len(base) == counts[0]
    assert [len(compositions(k, base)) for k in ("and", "or", "not")] == list(counts[1:])


def test_composition_targets_9x9():
    base = desired_matrix(pairwise_base_tasks(4), 4, bounds=False)
    # (G1 v G2) ^ (G2 v G4) = G2: base tasks (0,1) and (1,3) are rows 0 and 4.
    comps = compositions("and", base)
    k = [tuple(o) for o in comps.operands].index((0, 4))
    assert comps.target[k].tolist() == [False, True, False, False]
    assert comps.target.sum(axis=1).tolist() == [1] * 12
    orc = compositions("or", base)
    assert orc.target.sum(axis=1).min() == 3 and orc.target.sum(axis=1).max() == 4
    notc = compositions("not", base)
    assert (notc.target == ~base).all()


def test_bounds_rows():
    d = desired_matrix([(0, 1)], 3)
    assert d.tolist() == [[True, True, False], [False] * 3, [True] * 3]


def test_unknown_composition():
    with pytest.raises(ValueError, match="composition"):
        compositions("xor", np.eye(2, dtype=bool))
