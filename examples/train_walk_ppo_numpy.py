"""A few PPO iterations on ExoGuard's walking task, in NumPy alone: how to train the walker with
your own RL code. The task is the one `exoguard train walk` trains on (exoguard.envs.Walk); the
policy here is linear-Gaussian for brevity (the trainer's is a 2x128 MLP), so expect it to learn
little in a few iterations. It shows the loop: collect with the env, advantages by GAE, the
clipped surrogate, a gradient step.

    PYTHONPATH=build/python python3 examples/train_walk_ppo_numpy.py --iterations 3 --steps 512
"""
import argparse
import json

import numpy as np

import exoguard
from exoguard import envs


def collect(env, W, log_std, v, mean, std, steps, rng, seed):
    """`steps` transitions with the Gaussian policy a ~ N(W o~, exp(log_std)^2)."""
    data = {k: [] for k in ("obs", "act", "logp", "rew", "val", "done")}
    obs, _ = env.reset(seed=seed)
    returns, ret = [], 0.0
    for t in range(steps):
        o = np.clip((obs - mean) / std, -10, 10)
        mu = W @ o
        a = mu + np.exp(log_std) * rng.standard_normal(mu.shape)
        logp = -0.5 * np.sum(((a - mu) / np.exp(log_std)) ** 2 + 2 * log_std + np.log(2 * np.pi))
        obs, r, terminated, truncated, _ = env.step(a)
        for k, x in zip(data, (o, a, logp, r, v @ o, terminated)):
            data[k].append(x)
        ret += r
        if terminated or truncated:
            returns.append(ret)
            ret = 0.0
            obs, _ = env.reset(seed=seed + 1 + t)
    last = v @ np.clip((obs - mean) / std, -10, 10)
    return {k: np.array(x) for k, x in data.items()}, last, returns


def gae(rew, val, done, last, gamma=0.99, lam=0.95):
    adv = np.zeros_like(rew)
    next_val, running = last, 0.0
    for t in reversed(range(len(rew))):
        nonterminal = 0.0 if done[t] else 1.0
        delta = rew[t] + gamma * next_val * nonterminal - val[t]
        running = delta + gamma * lam * nonterminal * running
        adv[t] = running
        next_val = val[t]
    return adv, adv + val


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--iterations", type=int, default=3)
    p.add_argument("--steps", type=int, default=512, help="transitions per iteration")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--lr", type=float, default=3e-3)
    p.add_argument("--json", action="store_true", help="print the learning curve as JSON")
    args = p.parse_args()
    if args.iterations < 1 or args.steps < 2:
        raise SystemExit("--iterations >= 1 and --steps >= 2 expected")
    env = envs.Walk(push_scale=0.0)  # the default task's person (young), no pushes
    n, k = env.observation_space.shape[0], env.action_space.shape[0]
    rng = np.random.default_rng(args.seed)
    W, log_std, v = np.zeros((k, n)), np.full(k, np.log(0.2)), np.zeros(n)
    mean, std = np.zeros(n), np.ones(n)
    curve = []
    for it in range(args.iterations):
        data, last, returns = collect(env, W, log_std, v, mean, std, args.steps, rng, args.seed * 100000 + it * 1000)
        # Observation statistics from this batch (the trainer keeps running ones).
        raw = data["obs"] * std + mean
        mean, std = raw.mean(0), raw.std(0) + 1e-6
        adv, ret = gae(data["rew"], data["val"], data["done"], last)
        adv = (adv - adv.mean()) / (adv.std() + 1e-8)
        o, a = data["obs"], data["act"]
        for _ in range(4):  # epochs over the batch
            mu = o @ W.T
            sigma = np.exp(log_std)
            logp = -0.5 * np.sum(((a - mu) / sigma) ** 2 + 2 * log_std + np.log(2 * np.pi), axis=1)
            ratio = np.exp(logp - data["logp"])
            clipped = (ratio < 0.8) & (adv < 0) | (ratio > 1.2) & (adv > 0)
            g = np.where(clipped, 0.0, ratio * adv) / len(adv)  # d surrogate / d log pi
            W += args.lr * ((g[:, None] * (a - mu) / sigma**2).T @ o)
            log_std += args.lr * np.sum(g[:, None] * (((a - mu) / sigma) ** 2 - 1), axis=0)
            v += args.lr * ((ret - o @ v) @ o) / len(ret)
        row = {"iteration": it + 1, "episodes": len(returns),
               "mean_return": float(np.mean(returns)) if returns else None,
               "mean_reward_per_step": float(data["rew"].mean())}
        curve.append(row)
        if not args.json:
            print(row)
    if args.json:
        print(json.dumps(curve))


if __name__ == "__main__":
    main()
