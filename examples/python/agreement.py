#!/usr/bin/python3
"""hipbot against POT over problem size: time and plan difference, printed and plotted.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/agreement.py --out agreement.png

Registers POT's ot.sinkhorn_unbalanced as the solver `pot_sinkhorn`, shows it in
hipbot.compare beside the built-in solvers, then solves random point problems of growing size
with hipbot's sinkhorn_unbalanced and with POT (stopThr 1e-12), and plots both times and the
largest plan difference relative to the plan's mass."""
import argparse
import time

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import ot  # noqa: E402

import hipbot  # noqa: E402


def pot_sinkhorn(C, a, b, reg, reg_m_a, reg_m_b, options):
    return ot.sinkhorn_unbalanced(a, b, C, reg, reg_m_a, numItermax=1000000, stopThr=1e-12)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="agreement.png")
    parser.add_argument("--sizes", default="10,30,100,300,1000")
    args = parser.parse_args()

    hipbot.register_solver("pot_sinkhorn", pot_sinkhorn,
                           {"problems": ["unbalanced entropic"], "summary": "POT's sinkhorn_unbalanced"})
    rows = hipbot.compare()
    rows = rows.to_dict("records") if hasattr(rows, "to_dict") else rows
    print("hipbot.compare with POT registered (unbalanced cases):")
    for row in rows:
        if row["solver"] in ("pot_sinkhorn", "sinkhorn_unbalanced"):
            print(f"  {row['problem']:<34} {row['solver']:<20} {row['status']:<10} "
                  f"{row['time_s'] * 1e3:9.3f} ms  plan diff {row['plan_difference']}")

    rng = np.random.default_rng(0)
    sizes = [int(s) for s in args.sizes.split(",")]
    ours, theirs, differences = [], [], []
    print("\n| n = m | hipbot [ms] | POT [ms] | max plan diff / mass |")
    print("|---|---|---|---|")
    for n in sizes:
        x, y = rng.uniform(size=(n, 2)), rng.uniform(size=(n, 2))
        C = ((x[:, None, :] - y[None, :, :]) ** 2).sum(-1)
        C /= C.max()
        a, b = np.full(n, 1.0 / n), np.full(n, 1.0 / n)
        r = hipbot.solve(C, a=a, b=b, reg=0.05, reg_m=1.0)
        start = time.perf_counter()
        plan = ot.sinkhorn_unbalanced(a, b, C, 0.05, 1.0, numItermax=1000000, stopThr=1e-12)
        pot_time = time.perf_counter() - start
        difference = np.abs(r.plan - plan).max() / r.plan.sum()
        ours.append(r.time_s * 1e3)
        theirs.append(pot_time * 1e3)
        differences.append(difference)
        print(f"| {n} | {r.time_s * 1e3:.3f} | {pot_time * 1e3:.3f} | {difference:.1e} |")

    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 3.5))
    left.loglog(sizes, ours, "o-", label="hipbot sinkhorn_unbalanced")
    left.loglog(sizes, theirs, "s-", label="POT ot.sinkhorn_unbalanced")
    left.set_xlabel("n = m")
    left.set_ylabel("time [ms]")
    left.legend()
    right.loglog(sizes, differences, "o-")
    right.set_xlabel("n = m")
    right.set_ylabel("max |P - P_POT| / mass")
    fig.suptitle("points in [0,1]^2, reg 0.05, reg_m 1")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"\nplot: {args.out}")


if __name__ == "__main__":
    main()
