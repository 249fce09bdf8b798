#!/usr/bin/env python3
"""Regenerate the CSV streams of this folder from the scripted operator (deterministic).

    source scripts/env.sh && python tests/data/vr/make_streams.py

They are generated, not recorded from hardware: the scripted operator
(safe_teleop.vr.backends.scripted_backend) sampled at 90 Hz, the Vive's controller rate.
"""

from pathlib import Path

from safe_teleop.vr.backends.replay_backend import write_csv
from safe_teleop.vr.backends.scripted_backend import ScriptedOperator
from safe_teleop.vr.buttons import load_mapping
from safe_teleop.vr.params import ScriptedParams

HERE = Path(__file__).resolve().parent
STREAMS = {
    "sweep.csv": ScriptedParams(scenario="sweep", duration_s=20.0),
    "tracking_loss.csv": ScriptedParams(scenario="tracking_loss", duration_s=20.0),
    "clutch_cycles.csv": ScriptedParams(scenario="clutch_cycles", duration_s=14.0),
    "sweep_8s.csv": ScriptedParams(scenario="sweep", duration_s=8.0, period_s=3.0),
    "tracking_loss_8s.csv": ScriptedParams(scenario="tracking_loss", duration_s=8.0,
                                           period_s=3.0),
}


def main() -> None:
    mapping = load_mapping()
    for name, params in STREAMS.items():
        write_csv(ScriptedOperator(params, mapping).generate(90.0), str(HERE / name), mapping)
        print(HERE / name)


if __name__ == "__main__":
    main()
