#!/usr/bin/python3
"""hipbot's solvers side by side with POT (Debian's python3-pot) on the same problems, in one run.

Run with /usr/bin/python3 (Debian's numpy and POT). For each problem it prints hipbot's time (the
solver's own time_s, fastest of --repeat solves, via `hipbot solve`), POT's time (fastest of the
same number of calls, timed around the call), the speed-up POT / hipbot, and the largest plan difference
relative to the plan's mass.

POT is run to a comparable accuracy: numItermax large and stopThr 1e-12 on its relative change
(its defaults, 1000 and 1e-6, stop early), ot.emd with numItermax 1e7. POT's sinkhorn_unbalanced
works in the kernel domain: it is only run where exp(-C/reg) is representable.
"""
import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np
import ot

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def uniform_problem(n, m, rng):
    C = rng.uniform(size=(n, m))
    a = rng.uniform(0.1, 1.0, n)
    b = rng.uniform(0.1, 1.0, m)
    return C, a / a.sum(), b / b.sum()


def points_problem(n, m, rng):
    x, y = rng.uniform(size=(n, 2)), rng.uniform(size=(m, 2))
    C = ((x[:, None, :] - y[None, :, :]) ** 2).sum(-1)
    a = rng.uniform(0.1, 1.0, n)
    b = rng.uniform(0.1, 1.0, m)
    return C / C.max(), a / a.sum(), b / b.sum()


def hipbot_solve(binary, C, a, b, reg, reg_m, solver, repeat, threads):
    request = {"C": C.tolist(), "a": a.tolist(), "b": b.tolist(), "solver": solver,
               "options": {"tol": 1e-9, "max_iter": 100000}}
    if threads > 1:
        request["options"]["threads"] = threads
    if reg > 0:
        request["reg"] = reg
    if reg_m is not None:
        request["reg_m"] = reg_m
    out = subprocess.run([binary, "solve", "--repeat", str(repeat), "-"],
                         input=json.dumps(request), capture_output=True, text=True, check=True)
    result = json.loads(out.stdout)
    return np.array(result["plan"]), result["time_s"], result["status"], result["iterations"]


def pot_solve(kind, C, a, b, reg, reg_m, repeat):
    calls = {
        "sinkhorn_unbalanced": lambda: ot.sinkhorn_unbalanced(
            a, b, C, reg, reg_m, numItermax=1000000, stopThr=1e-12),
        "sinkhorn_log": lambda: ot.bregman.sinkhorn_log(
            a, b, C, reg, numItermax=1000000, stopThr=1e-12),
        "emd": lambda: ot.emd(a, b, C, numItermax=10000000),
    }
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        plan = calls[kind]()
        best = min(best, time.perf_counter() - start)
    return plan, best


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hipbot", default=os.path.join(ROOT, "build", "experiments", "hipbot"))
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--large", action="store_true", help="include the 1000 x 1000 problems")
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)

    # (name, problem, reg, reg_m, hipbot solver, POT call, repeats, hipbot thread counts)
    cases = [
        ("uniform 8x1 reg 0.05 reg_m 1", uniform_problem(8, 1, rng), 0.05, 1.0,
         "sinkhorn_unbalanced", "sinkhorn_unbalanced", 2000, [1]),
        ("uniform 12x2 reg 0.05 reg_m 1", uniform_problem(12, 2, rng), 0.05, 1.0,
         "sinkhorn_unbalanced", "sinkhorn_unbalanced", 2000, [1]),
        ("points 100x100 reg 0.05 reg_m 1", points_problem(100, 100, rng), 0.05, 1.0,
         "sinkhorn_unbalanced", "sinkhorn_unbalanced", 20, [1]),
        ("points 100x100 balanced reg 0.05", points_problem(100, 100, rng), 0.05, "inf",
         "sinkhorn_balanced", "sinkhorn_log", 20, [1]),
        ("points 100x100 exact", points_problem(100, 100, rng), 0.0, None, "exact_lp", "emd", 20,
         [1]),
    ]
    if args.large:
        cases += [
            ("points 1000x1000 reg 0.05 reg_m 1", points_problem(1000, 1000, rng), 0.05, 1.0,
             "sinkhorn_unbalanced", "sinkhorn_unbalanced", 5, [1, 2]),
            ("points 1000x1000 exact", points_problem(1000, 1000, rng), 0.0, None, "exact_lp",
             "emd", 3, [1]),
        ]

    print(f"POT {ot.__version__}, numpy {np.__version__}")
    print("| problem | hipbot solver | threads | status | sweeps | hipbot [ms] | POT call | POT [ms] | "
          "POT / hipbot | max abs plan diff / mass |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, (C, a, b), reg, reg_m, ours, theirs, repeat, thread_counts in cases:
        pot_plan, pot_time = pot_solve(theirs, C, a, b, reg, reg_m if reg_m != "inf" else None, repeat)
        for threads in thread_counts:
            plan, our_time, status, sweeps = hipbot_solve(args.hipbot, C, a, b, reg, reg_m, ours,
                                                          repeat, threads)
            diff = np.abs(plan - pot_plan).max() / plan.sum()
            print(f"| {name} | {ours} | {threads} | {status} | {sweeps} | {our_time * 1e3:.4f} | "
                  f"ot.{theirs} | {pot_time * 1e3:.4f} | {pot_time / our_time:.3g} | {diff:.1e} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
