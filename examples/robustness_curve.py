#!/usr/bin/env python3
"""Load a plan file and evaluate it under noise other than it was planned for: success against
sigma (95% intervals), printed and plotted.

    build/cmdp plan --method composite -o plan.h5
    PYTHONPATH=build/python python3 examples/robustness_curve.py plan.h5 -o sigma.png
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import cmdp  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("plan", help="a plan file (cmdp plan -o, or Plan.save)")
    ap.add_argument("--sigmas", default="0.05,0.1,0.167,0.3,0.5,0.8", help="comma-separated noise sigmas")
    ap.add_argument("--noise", help="another noise model (uniform, student_t, ...) for every point")
    ap.add_argument("--trials", type=int, default=300)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("-o", "--output", default="robustness_sigma.png")
    args = ap.parse_args()

    plan = cmdp.Plan.load(args.plan)
    planned = plan.scene.noise
    sigmas = [float(s) for s in args.sigmas.split(",")]
    rows = []
    print(f"{plan} planned with {planned['model']} noise, sigma {planned['sigma']}")
    print(f"{'sigma':>7} {'success':>8} {'95% interval':>16} {'mean steps':>11}")
    for sigma in sigmas:
        perturb = {"sigma": sigma}
        if args.noise:
            perturb["noise"] = args.noise
        e = plan.evaluate(trials=args.trials, seed=args.seed, perturb=perturb)["evaluation"]
        lo, hi = e["success_ci95"]
        rows.append((sigma, e["success_rate"], lo, hi))
        steps = e["mean_steps"]
        print(f"{sigma:7.3f} {100 * e['success_rate']:7.1f}% {100 * lo:7.1f} - {100 * hi:5.1f}% "
              f"{steps if steps is not None else float('nan'):11.2f}")
    r = np.array(rows)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.errorbar(r[:, 0], 100 * r[:, 1], yerr=[100 * (r[:, 1] - r[:, 2]), 100 * (r[:, 3] - r[:, 1])],
                marker="o", capsize=3, label=f"{plan.method} plan ({args.trials} trials per point)")
    for s in set(planned["sigma"]):
        ax.axvline(s, color="0.6", ls="--", lw=1)
    ax.set_xlabel("noise sigma (per component of the unit command)" + (f", {args.noise}" if args.noise else ""))
    ax.set_ylabel("success (%)")
    ax.set_ylim(0, 102)
    ax.set_title(f"{plan.scene.name}: success against noise (dashed: as planned)")
    ax.legend(loc="lower left")
    fig.savefig(args.output, dpi=120, bbox_inches="tight")
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
