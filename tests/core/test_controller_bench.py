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


def test_bench_times_pink_with_its_collision_barrier():
    proc = _bench("--obstacles", "0", "2", "--steps", "20", "--pink-steps", "10")
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    if "skipped" in out.get("pink", {}):
        return  # pink is not installed: the bridge rows above still ran
    rows = out["pink_barriers"]
    assert [r.get("obstacles") for r in rows] == [0, 2], rows
    for r, bridge in zip(rows, out["bridge"]):
        assert r["collision"] is True and r["steps"] == 10 and r["dofs"] == 15
        assert r["self_pairs"] == bridge["self_pairs"]
        assert r["obstacle_pairs"] == 29 * r["obstacles"]
        assert r["barrier_rows"] == 40 and r["d_min_m"] == 0.03
        assert 0 < r["step_p50_us"] <= r["step_with_update_p50_us"]
        assert r["over_bridge_p50"] > 0 and r["cpu_over_bridge_cpu_p50"] > 0
