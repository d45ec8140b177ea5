#!/usr/bin/python3
"""Fit the rational tanh of models/simd_math.inc: tanh(x) ~ x P(x^2) / Q(x^2) on [0, C].

1. A near-minimax fit of the error in ulps, in double: linearised least squares
   (x (P - g Q) / Q_prev, g = tanh(x) / x, Q(0) = 1), reweighted by Lawson's rule
   (w <- w |e|) until the error equioscillates; the best iterate is kept.
2. The coefficients rounded to float, then each moved by a few ulp at a time (coordinate
   descent) while that lowers the worst error of the float evaluation, Horner's rule as the
   kernel runs it (with FMA first, then without), on every STRIDE-th float of [1e-3, C].
3. The clamp: the largest float c where the float evaluation gives exactly 1 with and without
   FMA and no smaller x gives more than 1.

Prints the coefficients (P's from x^0 up, then Q's) and the clamp. Checking every float is
bench_fitness --activation-ulps, on the kernel itself.
usage: tools/fit_tanh.py [--p-degree 4] [--q-degree 4] [--fit-range 8.3] [--stride 1024]
"""
import argparse
import sys

import numpy as np


def near_minimax(np_, nq, c):
    x = np.linspace(1e-4, c, 40001)
    t, f = x * x, np.tanh(x)
    g = f / x
    ulp = np.exp2(np.floor(np.log2(f)) - 23)
    w, q_prev, best = np.ones_like(t) / len(t), np.ones_like(t), None
    for _ in range(600):
        a = np.hstack([np.vander(t, np_ + 1, increasing=True), -g[:, None] * np.vander(t, nq + 1, increasing=True)[:, 1:]])
        s = np.sqrt(w) * x / (ulp * q_prev)
        sol = np.linalg.lstsq(a * s[:, None], g * s, rcond=None)[0]
        p, q = sol[:np_ + 1], np.concatenate([[1.0], sol[np_ + 1:]])
        q_prev = np.polyval(q[::-1], t)
        e = (x * np.polyval(p[::-1], t) / q_prev - f) / ulp
        if best is None or np.abs(e).max() < best[0]:
            best = (np.abs(e).max(), p, q)
        w = w * np.abs(e)
        w /= w.sum()
    return best


def horner(coefficients, x2, fma):
    """Horner's rule in float: with fma, each step rounded once (the product of two floats is
    exact in double), without, the product and the sum each rounded."""
    acc = np.full_like(x2, coefficients[-1])
    for k in coefficients[-2::-1]:
        if fma:
            acc = (acc.astype(np.float64) * x2.astype(np.float64) + np.float64(k)).astype(np.float32)
        else:
            acc = acc * x2 + k
    return acc


def evaluate(k, n_p, x, fma, clamp=np.inf):
    x = np.minimum(x, np.float32(clamp))
    x2 = x * x
    return x * (horner(k[:n_p], x2, fma) / horner(k[n_p:], x2, fma))


def ulps(a, b):
    return np.abs(a.view(np.int32).astype(np.int64) - b.view(np.int32).astype(np.int64))


def worst(k, n_p, x, ref, fma, clamp=np.inf):
    return ulps(evaluate(k, n_p, x, fma, clamp), ref).max()


def polish(k, n_p, x, ref):
    def score(k):
        return worst(k, n_p, x, ref, True) * 1000 + worst(k, n_p, x, ref, False)
    s = score(k)
    for _ in range(30):
        moved = False
        for i in range(len(k)):
            for d in (-64, -16, -4, -2, -1, 1, 2, 4, 16, 64):
                trial = k.copy()
                trial.view(np.int32)[i] += d
                st = score(trial)
                if st < s:
                    s, k, moved = st, trial, True
        if not moved:
            break
    return k


def largest_exact_clamp(k, n_p):
    x = np.arange(np.float32(6).view(np.int32), np.float32(9).view(np.int32), dtype=np.int32).view(np.float32)
    a, b = evaluate(k, n_p, x, True), evaluate(k, n_p, x, False)
    over = np.nonzero((a > 1) | (b > 1))[0]
    end = over[0] if len(over) else len(x)
    exact = np.nonzero((a[:end] == 1) & (b[:end] == 1))[0]
    if not len(exact):
        sys.exit("fit_tanh.py: no float in [6, 9] where the rational gives exactly 1")
    return x[exact[-1]]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--p-degree", type=int, default=4, help="P's degree in x^2")
    parser.add_argument("--q-degree", type=int, default=4, help="Q's degree in x^2")
    parser.add_argument("--fit-range", type=float, default=8.3, help="fit on [0, this]")
    parser.add_argument("--stride", type=int, default=1024, help="polish on every STRIDE-th float")
    a = parser.parse_args()
    if a.p_degree < 1 or a.q_degree < 1 or a.stride < 1 or not 1 < a.fit_range < 20:
        sys.exit("fit_tanh.py: degrees and stride must be at least 1 and --fit-range in (1, 20)")
    m, p, q = near_minimax(a.p_degree, a.q_degree, a.fit_range)
    print(f"near-minimax error in exact arithmetic: {m:.3f} ulp", file=sys.stderr)
    k = np.concatenate([p, q]).astype(np.float32)
    def sample(high):
        x = np.arange(np.float32(1e-3).view(np.int32), np.float32(high).view(np.int32) + 1, a.stride, dtype=np.int32).view(np.float32)
        return x, np.tanh(x.astype(np.float64)).astype(np.float32)
    k = polish(k, a.p_degree + 1, *sample(a.fit_range))
    clamp = largest_exact_clamp(k, a.p_degree + 1)
    x, ref = sample(12)
    print(f"worst on the sample of [1e-3, 12], clamped: {worst(k, a.p_degree + 1, x, ref, True, clamp):.0f} ulp with FMA, "
          f"{worst(k, a.p_degree + 1, x, ref, False, clamp):.0f} without", file=sys.stderr)
    print("P:", " ".join(f"{v:.9g}" for v in k[:a.p_degree + 1]))
    print("Q:", " ".join(f"{v:.9g}" for v in k[a.p_degree + 1:]))
    print(f"clamp: {clamp:.9g}")


if __name__ == "__main__":
    main()
