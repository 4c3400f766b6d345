#!/usr/bin/env python3
"""Design one candidate branch with hisnet from Python, then inspect the design.

Optimises one network at the accumulator inlet (against the benchmark and the optimised
benchmark, as `hisnet design --network` does), binds the optimum as a hisnet.Model and shows
its bump response and the Bode diagram of F_R / z_rR beside the optimised benchmark's. With
matplotlib (Debian's python3-matplotlib) it also draws both into one PNG.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/design_and_inspect.py \\
        --network 'C | (R + I)' --out /tmp/study --png /tmp/design.png

docs/PYTHON.md explains each call.
"""
import argparse
import math

import numpy as np

import hisnet


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--network", default="C | (R + I)", help="the candidate (an expression or an id)")
    parser.add_argument("--out", default="hisnet-python-out", help="the study's output folder")
    parser.add_argument("--budget", type=int, default=3000, help="evaluations per candidate")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--png", help="draw the bump response and the Bode diagram into this PNG")
    args = parser.parse_args()

    report = hisnet.design(network=[args.network], out=args.out, budget=args.budget,
                           threads=args.threads)
    candidate = report["candidates"][0]
    reference = report["optimised_benchmark"]
    print(f"{candidate['network']}: J = {candidate['J']:.1f} N "
          f"({candidate['improvement_vs_optimised_benchmark_pct']:+.2f} % vs the optimised "
          f"benchmark, J = {reference['J']:.1f} N), peak roll {candidate['peak_roll_deg']:.3f} deg, "
          f"certified: {candidate['certified']}")
    print("values:", ", ".join(f"{k} = {v:.4g}" for k, v in candidate["values"].items()))

    # The optimum as a model: the report's values are the element values and C_A.
    designs = {
        "candidate": hisnet.Model(args.network, values=candidate["values"]),
        "optimised benchmark": hisnet.Model("R", values=reference["values"]),
    }
    responses = {name: m.simulate("bump") for name, m in designs.items()}
    bode = {name: m.bode(0.1, 30.0, 300, output="F_R", input="z_rR") for name, m in designs.items()}
    for name, r in responses.items():
        f_r = r["y"][:, r["output_names"].index("F_R")]
        print(f"{name:>20}: peak |F_R| over the bump {r['peak']['F_R']:.1f} N "
              f"(sampled max {np.max(np.abs(f_r)):.1f} N), RMS {r['rms']['F_R']:.1f} N")
        b = bode[name]
        k = int(np.argmax(b["magnitude"]))
        print(f"{'':>20}  |F_R/z_rR| peaks at {b['f'][k]:.2f} Hz: {b['magnitude'][k]:.4g} N/m")

    if args.png:
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            print("matplotlib is not installed (apt-get install python3-matplotlib): no PNG")
            return
        fig, (ax_t, ax_f) = plt.subplots(1, 2, figsize=(11, 4))
        for name, r in responses.items():
            ax_t.plot(r["t"], r["y"][:, r["output_names"].index("F_R")], label=name)
            ax_f.loglog(bode[name]["f"], bode[name]["magnitude"], label=name)
        ax_t.set(xlabel="t (s)", ylabel="F_R (N)", title="single-wheel bump")
        ax_f.set(xlabel="f (Hz)", ylabel="|F_R / z_rR| (N/m)", title="Bode magnitude")
        for ax in (ax_t, ax_f):
            ax.grid(True, which="both", alpha=0.3)
            ax.legend()
        fig.tight_layout()
        fig.savefig(args.png, dpi=120)
        print("wrote", args.png)


if __name__ == "__main__":
    main()
