"""`safe-teleop bench controller` runs, reports p50/p99 per part, and rejects bad options."""

import json
import subprocess
import sys


def _bench(*args):
    cmd = [sys.executable, "-m", "safe_teleop.cli", "bench", "controller", "--json"] + list(args)
    return subprocess.run(cmd, capture_output=True, text=True)


def test_bench_reports_figures():
    proc = _bench("--obstacles", "0", "3", "--steps", "50", "--no-pink")
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert [r["obstacles"] for r in out["bridge"]] == [0, 3]
    for r in out["bridge"]:
        assert r["statuses"] == {"ok": 50}
        for part in ("step_time", "step_cpu", "kinematics", "distances", "qp1", "qp2"):
            assert 0 < r["%s_p50_us" % part] <= r["%s_p99_us" % part]
        assert r["self_pairs"] > 50


def test_bench_rejects_bad_options():
    proc = _bench("--obstacles", "-1")
    assert proc.returncode == 2 and "obstacles" in proc.stderr
