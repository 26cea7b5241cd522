#!/usr/bin/python3
"""Summary of the convergence study of docs/collapse.md (scripts/collapse_study.sh).

For each point and each rung of the regulariser ladder: the mean and standard error over the
seeds of T (1+tau)^2, the two kurtoses and the largest cluster's share of N at tau = 100 and
1000; against the reference rung (the first given, default: the default regulariser), the
difference of means, its standard error and the verdict "converged" (|difference| < 2 SE and
SE < the stated effect size), "unresolved" (|difference| < 2 SE but SE >= the effect size: the
seeds cannot tell) or "differs". Cluster-size distributions are compared by the
Kolmogorov-Smirnov distance of the pooled CDFs, against the same distance between two halves
of the reference rung's seeds (the noise level at this number of seeds).
Usage: collapse_study.py DIR [REFERENCE_RUNG (e.g. collision_time:0.01)]
"""
import json
import math
import pathlib
import sys

EFFECTS = {"scaled_temperature": 0.03, "largest_share": 0.05, "ks": 0.1}  # relative, absolute
PARTICLES = 6400


def load(path):
    runs = {}
    for line in path.read_text().splitlines():
        if not line.strip():
            continue
        r = json.loads(line)
        rung = f"{r['tc_units']}:{r['tc']:g}"
        if r.get("tc_speed"):
            rung += f"/speed{r['tc_speed']:g}"
        if r.get("elastic_speed"):
            rung += f"+v{r['elastic_speed']:g}"
        r["largest_share"] = max(r["sizes"]) / PARTICLES if r["sizes"] else 0.0
        runs.setdefault(rung, {}).setdefault(r["tau"], {})[r["seed"]] = r
    return runs


def mean_se(values):
    n = len(values)
    m = sum(values) / n
    if n < 2:
        return m, float("nan")
    var = sum((v - m) ** 2 for v in values) / (n - 1)
    return m, math.sqrt(var / n)


def cdf_distance(a, b):
    """Kolmogorov-Smirnov distance of the number CDFs of two pooled lists of cluster sizes."""
    if not a or not b:
        return float("nan")
    a, b = sorted(a), sorted(b)
    points = sorted(set(a) | set(b))
    ia = ib = 0
    worst = 0.0
    for x in points:
        while ia < len(a) and a[ia] <= x:
            ia += 1
        while ib < len(b) and b[ib] <= x:
            ib += 1
        worst = max(worst, abs(ia / len(a) - ib / len(b)))
    return worst


def pooled(runs, seeds):
    return [s for seed in seeds for s in runs[seed]["sizes"] if s >= 2]


def compare(point, runs, reference):
    print(f"\n## {point}")
    if reference not in runs:
        print(f"(no runs of the reference rung {reference})")
        return
    for tau in (10, 100, 1000):
        ref = runs[reference].get(tau, {})
        if not ref:
            continue
        print(f"\ntau = {tau}: reference {reference}, {len(ref)} seeds")
        for key in ("scaled_temperature", "kurtosis_component", "kurtosis_speed", "largest_share"):
            m, se = mean_se([r[key] for r in ref.values()])
            print(f"  {key:20s} {m:10.4g} +- {se:.3g}")
        seeds = sorted(ref)
        half = len(seeds) // 2
        noise = cdf_distance(pooled(ref, seeds[:half]), pooled(ref, seeds[half:]))
        for rung, by_tau in sorted(runs.items()):
            other = by_tau.get(tau, {})
            if rung == reference or not other:
                continue
            print(f"  against {rung} ({len(other)} seeds):")
            for key in ("scaled_temperature", "kurtosis_component", "kurtosis_speed", "largest_share"):
                m0, se0 = mean_se([r[key] for r in ref.values()])
                m1, se1 = mean_se([r[key] for r in other.values()])
                diff, se = m1 - m0, math.hypot(se0, se1)
                effect = EFFECTS.get(key)
                scale = abs(m0) if key == "scaled_temperature" else 1.0
                verdict = ""
                if effect is not None:
                    if abs(diff) >= 2 * se:
                        verdict = "differs"
                    else:
                        verdict = "converged" if se < effect * scale else "unresolved"
                print(f"    {key:20s} {m1:10.4g} +- {se1:.3g}  difference {diff:+.3g} +- {se:.3g}"
                      f" ({diff / m0:+.1%} +- {se / abs(m0):.1%}) {verdict}")
            ks = cdf_distance(pooled(ref, seeds), pooled(other, sorted(other)))
            verdict = "converged" if ks < EFFECTS["ks"] and noise < EFFECTS["ks"] else (
                "unresolved" if ks <= 2 * noise else "differs")
            print(f"    cluster-size CDF     KS distance {ks:.3f} (split-half noise {noise:.3f}) {verdict}")


def main():
    folder = pathlib.Path(sys.argv[1])
    reference = sys.argv[2] if len(sys.argv) > 2 else "collision_time:0.01"
    for path in sorted(folder.glob("*.jsonl")):
        compare(path.stem, load(path), reference)


if __name__ == "__main__":
    main()
