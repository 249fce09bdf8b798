"""Refactor check of the controller (issue 12, item 6): the task/constraint stack reproduces
the outputs recorded from the monolithic ``Controller::step`` before it was restructured.

Not an oracle (the record is the old code's output, see controller_golden.py): the intent-based
tests (pinocchio, coal, osqp, safety) judge correctness; this one only says that the
restructuring changed nothing, to 1e-9 on qdot and q_command, exactly on status and counters.
"""

import json

import controller_golden as G
import numpy as np
import pytest

pytest.importorskip("safe_teleop_core")


@pytest.fixture(scope="module")
def record():
    data = np.load(G.RECORD)
    if str(data["urdf_sha256"]) != G.urdf_sha():
        pytest.fail("the URDF changed since %s was recorded: the record no longer applies "
                    "(re-record it only on a controller known to be unchanged)" % G.RECORD)
    return data


@pytest.fixture(scope="module")
def replayed(record):
    return G.run(json.loads(str(record["config"])))


@pytest.mark.parametrize("name", list(G.SEQUENCES))
def test_sequence_reproduces_the_record(record, replayed, name):
    status = record[name + "/status"]
    assert list(replayed[name + "/status"]) == list(status)
    for field in ("qdot", "q_command"):
        want, got = record[name + "/" + field], replayed[name + "/" + field]
        assert got.shape == want.shape
        err = np.abs(got - want).max() if want.size else 0.0
        assert err <= 1e-9, "%s %s differs by %.3g" % (name, field, err)
    np.testing.assert_allclose(replayed[name + "/counters"], record[name + "/counters"],
                               rtol=0, atol=1e-9)


def test_record_covers_the_cases(record):
    """The record exercises what the refactor must keep: damping rows, relaxation, dropped
    pairs, command scaling, idle and bad input."""
    counters = np.concatenate([record[k] for k in record.files if k.endswith("/counters")])
    statuses = set(np.concatenate([record[k] for k in record.files if k.endswith("/status")]))
    assert {"ok", "idle", "bad_input"} <= {str(s) for s in statuses}
    assert (counters[:, 0] > 0).sum() > 500   # damping rows
    assert (counters[:, 1] > 0).any()          # relaxed rows
    assert (counters[:, 2] > 0).any()          # dropped pairs
    assert (counters[:, 3] < 1).any()          # command scaled down
