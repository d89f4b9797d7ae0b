#!/usr/bin/python3
"""The Python package's overhead and threads (BENCHMARKS.md, "The Python package").

Run with /usr/bin/python3 and PYTHONPATH=build/python (or an install's dist-packages). For each
problem: the median wall time of hipbot.solve from Python against the median of the C++
Solver::solve timed in the same process (hipbot._core.time_solve), and POT's
ot.sinkhorn_unbalanced run as in scripts/compare_pot.py; then two Python threads each solving
1000 x 1000 against one."""
import statistics
import threading
import time

import numpy as np
import ot

import hipbot
from hipbot import _core


def points_problem(n, m, rng):
    x, y = rng.uniform(size=(n, 2)), rng.uniform(size=(m, 2))
    C = ((x[:, None, :] - y[None, :, :]) ** 2).sum(-1)
    a, b = rng.uniform(0.1, 1.0, n), rng.uniform(0.1, 1.0, m)
    return C / C.max(), a / a.sum(), b / b.sum()


def median_wall(call, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    rng = np.random.default_rng(0)
    C8 = rng.uniform(size=(8, 1))
    a8, b8 = np.full(8, 1 / 8), np.full(1, 1.0)
    C1k, a1k, b1k = points_problem(1000, 1000, rng)
    print("| problem | calls | Python hipbot.solve | C++ Solver::solve | difference | POT | POT / Python |")
    print("|---|---|---|---|---|---|---|")
    for name, (C, a, b), repeats, pot_repeats in [("uniform 8x1", (C8, a8, b8), 10000, 200),
                                                  ("points 1000x1000", (C1k, a1k, b1k), 20, 3)]:
        options = {"tol": 1e-9}
        python = median_wall(lambda: hipbot.solve(C, a=a, b=b, reg=0.05, reg_m=1.0, **options), repeats)
        cpp = statistics.median(_core.time_solve(C, a, b, 0.05, 1.0, "sinkhorn_unbalanced", options, repeats))
        pot = median_wall(lambda: ot.sinkhorn_unbalanced(a, b, C, 0.05, 1.0, numItermax=1000000,
                                                          stopThr=1e-12), pot_repeats)
        print(f"| {name} | {repeats} | {python * 1e6:.2f} us | {cpp * 1e6:.2f} us | "
              f"{(python - cpp) * 1e6:+.2f} us ({python / cpp:.3f}x) | {pot * 1e3:.2f} ms | {pot / python:.0f}x |")

    def solve_many(count):
        for _ in range(count):
            hipbot.solve(C1k, a=a1k, b=b1k, reg=0.05, reg_m=1.0)

    per_thread = 6
    start = time.perf_counter()
    solve_many(per_thread)
    one = per_thread / (time.perf_counter() - start)
    threads = [threading.Thread(target=solve_many, args=(per_thread,)) for _ in range(2)]
    start = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    two = 2 * per_thread / (time.perf_counter() - start)
    print(f"\n1000x1000, one solver thread each: one Python thread {one:.1f} solves/s, "
          f"two Python threads {two:.1f} solves/s ({two / one:.2f}x)")


if __name__ == "__main__":
    main()
