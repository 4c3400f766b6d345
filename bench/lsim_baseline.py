#!/usr/bin/env python3
"""Baseline for `hisnet bench`: one cost evaluation (bump 3 s + fishhook 8 s at 1 ms, benchmark
model) with scipy.signal.lsim, on the state space and inputs exported by

    build/bin/hisnet bench --export-model /tmp/hisnet_model.json
    /usr/bin/python3 bench/lsim_baseline.py /tmp/hisnet_model.json

Needs Debian's python3-scipy (apt-get install python3-scipy). Prints the median time and J,
peak roll so the results can be compared with hisnet's."""
import json
import statistics
import sys
import time

import numpy as np
from scipy import signal


def main(path):
    m = json.load(open(path))
    A, B, C, D = (np.array(m[k]) for k in ("A", "B", "C", "D"))
    iz, im = m["inputs"].index("z_rR"), m["inputs"].index("M_x")
    o_f, o_t = m["outputs"].index("F_R"), m["outputs"].index("theta")
    bump = signal.StateSpace(A, B[:, [iz]], C[[o_f], :], D[[o_f], [iz]].reshape(1, 1))
    roll = signal.StateSpace(A, B[:, [im]], C[[o_t], :], D[[o_t], [im]].reshape(1, 1))
    tb, zb = np.array(m["bump"]["t"]), np.array(m["bump"]["z_rR"])
    tf, mf = np.array(m["fishhook"]["t"]), np.array(m["fishhook"]["M_x"])

    def cost():
        _, yb, _ = signal.lsim(bump, zb, tb)
        _, yf, _ = signal.lsim(roll, mf, tf)
        return np.max(np.abs(yb)), np.max(np.abs(yf))

    times = []
    for _ in range(7):
        t0 = time.perf_counter()
        J, roll_peak = cost()
        times.append(time.perf_counter() - t0)
    print(json.dumps({"tool": "scipy.signal.lsim", "cost_evaluation_ms": 1e3 * statistics.median(times),
                      "J": J, "peak_roll_deg": np.degrees(roll_peak)}))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "/tmp/hisnet_model.json")
