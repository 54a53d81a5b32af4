"""Survival of a trained walker against push magnitude, from Python: forward pushes of 40 ms at a
chosen time, one episode per magnitude and start phase, on the walker's own training task.
Prints the survival curve (and draws it with matplotlib, if installed, into --plot).

    PYTHONPATH=build/python python3 examples/push_sweep.py --policy trained/walk --magnitudes 0 400 800 1200
"""
import argparse
import json

import numpy as np

import exoguard
from exoguard import envs


def survives(env, walker, seed, push, seconds):
    obs, _ = env.reset(seed=seed, options={"pushes": [push]})
    t = 0.0
    while t < seconds:
        obs, _, terminated, truncated, info = env.step(walker.act(obs))
        t = info["time_s"]
        if terminated:
            return False
        if truncated:
            break
    return True


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--policy", default="trained/walk")
    p.add_argument("--magnitudes", type=float, nargs="+", default=[0, 200, 400, 600, 800, 1000, 1200])
    p.add_argument("--direction", type=float, default=0.0, help="deg, 0 forward, +90 to the left")
    p.add_argument("--start", type=float, default=2.0, help="push start, s after the episode's")
    p.add_argument("--duration", type=float, default=0.04, help="s")
    p.add_argument("--after", type=float, default=3.0, help="walking after the push that counts as survived, s")
    p.add_argument("--phases", type=int, default=4, help="start phases (seeds) per magnitude")
    p.add_argument("--plot", help="PNG to draw the curve into (needs matplotlib)")
    args = p.parse_args()
    walker = exoguard.Walker(args.policy)
    env = envs.Walk(policy_dir=args.policy, push_scale=0.0)  # no drawn pushes: only ours
    curve = []
    for m in args.magnitudes:
        push = {"magnitude": m, "direction": args.direction, "start": args.start, "duration": args.duration}
        ok = [survives(env, walker, 1000 + k, push, args.start + args.duration + args.after) for k in range(args.phases)]
        curve.append({"magnitude_N": m, "trials": len(ok), "survived": int(np.sum(ok))})
    print(json.dumps({"policy": args.policy, "direction_deg": args.direction, "curve": curve}, indent=1))
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        x = [c["magnitude_N"] for c in curve]
        y = [c["survived"] / c["trials"] for c in curve]
        plt.plot(x, y, "o-")
        plt.xlabel("push magnitude [N], 40 ms")
        plt.ylabel(f"survival ({args.phases} start phases)")
        plt.savefig(args.plot, dpi=120)


if __name__ == "__main__":
    main()
