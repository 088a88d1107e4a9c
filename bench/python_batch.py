#!/usr/bin/env python3
"""Batch simulation from one Python thread against two (the GIL released inside batches): the same
poses, the same total work, timed in alternating rounds on one machine; prints the ratio per round.

    PYTHONPATH=build/python python3 bench/python_batch.py [--poses 20000] [--rounds 5]
"""
import argparse
import statistics
import threading
import time

import numpy as np

import cmdp


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--poses", type=int, default=20000)
    ap.add_argument("--rounds", type=int, default=5)
    args = ap.parse_args()
    scene = cmdp.Scene("peg_in_hole")
    sim = cmdp.Simulator(scene, analytic_free_space=False)  # every step in Box2D
    rng = np.random.default_rng(0)
    poses = np.column_stack([rng.uniform(-1.5, 1.5, 4 * args.poses), rng.uniform(0.6, 1.3, 4 * args.poses),
                             rng.uniform(-0.5, 0.5, 4 * args.poses)])
    poses = poses[sim.is_valid_batch(poses)][: args.poses]
    down = [0.0, -1.0, 0.0]

    def one_thread():
        for _ in range(2):
            sim.propagate_batch(poses, down)

    def two_threads():
        ts = [threading.Thread(target=sim.propagate_batch, args=(poses, down)) for _ in range(2)]
        for t in ts:
            t.start()
        for t in ts:
            t.join()

    ratios = []
    for r in range(args.rounds):
        t0 = time.perf_counter()
        one_thread()
        t1 = time.perf_counter()
        two_threads()
        t2 = time.perf_counter()
        ratios.append((t1 - t0) / (t2 - t1))
        print(f"round {r}: one thread {t1 - t0:.3f} s, two threads {t2 - t1:.3f} s, speed-up {ratios[-1]:.2f}x")
    print(f"{len(poses)} poses per batch, 2 batches; median speed-up {statistics.median(ratios):.2f}x")


if __name__ == "__main__":
    main()
