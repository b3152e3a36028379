"""Speed-ups keep the evolution: small runs on 9x9, 13x13 (deterministic and slip), 9x9 slip
and Boxman give, generation by generation, the fitness, genomes and species recorded
before them (tests/neat_trace.py says how the record was made)."""

import json

import pytest

from tests.neat_trace import TRACES, problems, trace

RECORDED = json.loads(TRACES.read_text())


def _check(got, want):
    assert got["q_digest"] == want["q_digest"], "the WVF inputs changed, not the evolution"
    assert len(got["generations"]) == len(want["generations"])
    for generation, (a, b) in enumerate(zip(got["generations"], want["generations"],
                                            strict=True)):
        assert a == b, f"first difference at generation {generation}"
    assert got["final_best"] == want["final_best"]


def test_every_case_is_recorded():
    assert set(RECORDED) == set(problems())


@pytest.mark.parametrize("name", sorted(problems()))
def test_a_run_reproduces_its_recorded_trace(name):
    want = RECORDED[name]
    _check(trace(name, params=want["params"]), want)


def test_a_run_with_workers_reproduces_its_recorded_trace():
    want = RECORDED["fr13_and"]
    _check(trace("fr13_and", n_jobs=2, params=want["params"]), want)


def test_exact_sampling_reproduces_its_trace_when_it_forgets_policy_values(monkeypatch):
    """Exact sampling remembers each policy row's value (OperatorProblem._exact_values); a
    cache small enough to be emptied every generation gives the same run."""
    from neatcomp import fitness

    monkeypatch.setattr(fitness, "_VALUE_CACHE_ROWS", 64)
    want = RECORDED["fr9_and_exact"]
    _check(trace("fr9_and_exact", params=want["params"]), want)
