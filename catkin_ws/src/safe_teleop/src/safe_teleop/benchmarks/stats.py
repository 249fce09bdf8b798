"""Summary statistics for benchmark timings."""

from typing import Dict, Sequence

import numpy as np


def percentiles(samples: Sequence[float], unit: str = "ms") -> Dict[str, float]:
    """p50, p90, p99, min, max and count of ``samples`` (already in ``unit``)."""
    values = np.asarray(samples, dtype=float)
    if values.size == 0:
        return {"count": 0}
    return {
        "count": int(values.size),
        "p50_%s" % unit: float(np.percentile(values, 50)),
        "p90_%s" % unit: float(np.percentile(values, 90)),
        "p99_%s" % unit: float(np.percentile(values, 99)),
        "min_%s" % unit: float(values.min()),
        "max_%s" % unit: float(values.max()),
    }
