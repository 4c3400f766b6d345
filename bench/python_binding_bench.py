#!/usr/bin/env python3
"""The Python binding's cost (issue 18; docs/BENCHMARKS.md "Python binding").

Times `import hisnet`, Model construction, one tf call, tf on 1000 points, ss and one bump
simulation from Python. Beside each call: the same C++ call timed in a C++ loop inside this
process (hisnet._native_seconds_per_call; blocks interleaved with the Python ones, so both see
the same allocator, caches and load), and the overhead per call, Python minus C++. Also runs
build/bin/python_binding_reference_bench, the same C++ calls in a process without Python.
Medians over repetitions.

    make bench-python      (or: /usr/bin/python3 bench/python_binding_bench.py build)
"""
import json
import os
import statistics
import subprocess
import sys
import time

build = sys.argv[1] if len(sys.argv) > 1 else "build"
sys.path.insert(0, os.path.join(build, "python"))


def per_call(calls, f):
    t = time.perf_counter()
    for _ in range(calls):
        f()
    return (time.perf_counter() - t) / calls


def import_seconds(repeats=9):
    code = ("import time; t = time.perf_counter(); import hisnet; "
            "print(time.perf_counter() - t)")
    env = dict(os.environ, PYTHONPATH=os.path.join(build, "python"))
    return statistics.median(
        float(subprocess.run([sys.executable, "-c", code], env=env, check=True,
                             capture_output=True, text=True).stdout) for _ in range(repeats))


import hisnet  # noqa: E402
import numpy as np  # noqa: E402

values = {"R": 1e8, "I": 1e5, "C": 2e-10}
model = hisnet.Model("N17", values=values)
cases = {  # name: (repetitions, calls per block, the Python call, the C++ call, its options)
    "tf": (21, 20000, lambda: model.tf(9.42j, "F_R", "z_rR"), "tf", []),
    "ss": (21, 2000, model.ss, "ss", []),
    "simulate_bump": (41, 20, lambda: model.simulate("bump"), "simulate", ["--scenario", "bump"]),
    # 0.6 s of bump at 10 ms (61 samples): the same binding cost on a call ~40x shorter.
    "simulate_short": (41, 200, lambda: model.simulate("bump", bump_duration=0.6, step=0.01),
                       "simulate", ["--scenario", "bump", "--bump-duration", "0.6", "--step",
                                    "0.01"]),
}
rows = []
for name, (repeats, calls, f, what, options) in cases.items():
    python, native, overhead = [], [], []
    for _ in range(repeats):
        p = per_call(calls, f)
        n = hisnet._native_seconds_per_call(model, what, calls, options)
        python.append(p)
        native.append(n)
        overhead.append(p - n)
    rows.append((name, statistics.median(python), statistics.median(native),
                 statistics.median(overhead)))

s = 1j * 0.1 * np.arange(1, 1001)
other = {
    "import hisnet": import_seconds(),
    "Model(N17)": statistics.median(per_call(20, lambda: hisnet.Model("N17", values=values))
                                    for _ in range(15)),
    "tf, 1000 points": statistics.median(per_call(50, lambda: model.tf(s)) for _ in range(15)),
}
reference = json.loads(subprocess.run(
    [os.path.join(build, "bin", "python_binding_reference_bench")], check=True,
    capture_output=True, text=True).stdout)

print(f"{'call':<16} {'Python':>11} {'C++ here':>11} {'overhead':>11} {'C++ alone':>11}")
for name, p, n, o in rows:
    print(f"{name:<16} {p * 1e6:>9.2f}us {n * 1e6:>9.2f}us {o * 1e6:>9.2f}us "
          f"{reference[name] * 1e6 if name in reference else float('nan'):>9.2f}us")
print(f"{'Model(N17)':<16} {other['Model(N17)'] * 1e6:>9.2f}us {'':>11} {'':>11} "
      f"{reference['model'] * 1e6:>9.2f}us")
print(f"{'tf, 1000 points':<16} {other['tf, 1000 points'] * 1e6:>9.2f}us {'':>11} {'':>11} "
      f"{reference['tf_1000'] * 1e6:>9.2f}us")
print(f"{'import hisnet':<16} {other['import hisnet'] * 1e3:>9.2f}ms")
