#!/usr/bin/env python3
"""The hydro against the particles over seeds (docs/paper/README.md, "The hydro against the
particles"), from a finished sweep with `hydro = true` (cases/paper/validation.sweep.toml).
Per (r, phi), over the seeds of that grid point:
  - q = T/T_Haff of the particles (mean +- standard error) against the hydro and the mean
    field, at a few tau up to the particles' clustering onset;
  - the onset times of comparison.h5 /onset (shear, clustering) of the particles and the
    hydro, their paired difference (particles minus hydro, per seed), and the linear theory's;
    and the onset of a fourfold growth of S(k_min) over its tau = 0 value for the particles
    coarse-grained as the hydro's start and for the hydro (both start from the same field);
  - S(k_min) and S_T(k_min) of the particles at the hydro's resolution over the hydro's, at
    the samples nearest tau = 10 and 100;
  - growth rates per collision (slope of ln S against the mean field's collisions per particle
    C) of S(k_min) and S_T(k_min), particles, hydro and linear theory, over the linear window
    0 < tau <= the particles' onset of that instability in that seed;
  - the distances (Kolmogorov-Smirnov, L1) between the density PDFs of the particles at the
    hydro's resolution and of the hydro at tau = 0, 10 and 100 (comparison.h5 /density_pdf),
    and the relative spread std/mean of each field's packing fraction over its cells.
With --variants WORK (made by validation_knobs.py): for each knob variant of a grid point, the
paired shift of the hydro's onsets and rates against the base run, beside the base's
seed-to-seed standard error.

Usage: /usr/bin/python3 comparisons/report/validation_table.py SWEEP_OUT [--variants WORK]
           [--markdown]
"""
import argparse
import math
from collections import defaultdict
from pathlib import Path

import numpy as np

import freecool

COOLING_TAU = (0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0)
KINDS = ("shear", "clustering")
GROWTH_FACTOR = 4.0


def mean_se(values):
    """(mean, standard error, count) of the finite values; se is nan for fewer than two."""
    v = np.asarray([x for x in values if x is not None and np.isfinite(x)], dtype=float)
    if v.size == 0:
        return math.nan, math.nan, 0
    se = v.std(ddof=1) / math.sqrt(v.size) if v.size > 1 else math.nan
    return float(v.mean()), float(se), int(v.size)


def interpolate_log(tau, values, at):
    """values at tau = at, interpolated linearly in (ln tau, ln value); nan outside the run."""
    tau, values = np.asarray(tau, float), np.asarray(values, float)
    keep = (tau > 0) & (values > 0)
    if not keep.any() or at < tau[keep][0] or at > tau[keep][-1]:
        return math.nan
    return float(np.exp(np.interp(math.log(at), np.log(tau[keep]), np.log(values[keep]))))


def first_crossing(tau, values, threshold):
    """First tau at which values reach threshold, interpolated in log tau between samples
    (as comparisons/analysis.cpp); nan when never."""
    for i, (t, v) in enumerate(zip(tau, values)):
        if v < threshold:
            continue
        if i == 0:
            return float(t)
        a, b = values[i - 1], v
        fraction = (threshold - a) / (b - a) if b > a else 1.0
        if tau[i - 1] > 0:
            return float(math.exp(math.log(tau[i - 1]) + fraction * (math.log(t) - math.log(tau[i - 1]))))
        return float(tau[i - 1] + fraction * (t - tau[i - 1]))
    return math.nan


def growth_rate(tau, series, clock_tau, clock_collisions, tau_end):
    """Least-squares slope of ln(series) against C(tau) over the samples 0 < tau <= tau_end
    (all with tau_end nan); C interpolated from the mean field's (tau, collisions per
    particle). nan with fewer than three samples."""
    tau, series = np.asarray(tau, float), np.asarray(series, float)
    keep = (tau > 0) & (series > 0)
    if np.isfinite(tau_end):
        keep &= tau <= tau_end * (1 + 1e-9)
    if keep.sum() < 3:
        return math.nan
    collisions = np.interp(tau[keep], clock_tau, clock_collisions)
    return float(np.polyfit(collisions, np.log(series[keep]), 1)[0])


def onset_value(value):
    return float(value) if value >= 0 else math.nan


def point_measures(comparison):
    """What the tables need of one point's comparison.h5 (a freecool.ComparisonResult)."""
    c = comparison
    cooling, onset, spectra = c["cooling"], c["onset"], c["structure_factor"]
    linear, particles, hydro = spectra["linear"], spectra["particles"], spectra["hydro"]
    m = {"onset": {}, "q": {}, "rate": {}, "pdf": {}}
    kinds = list(onset["kind"])
    for name in ("particles", "hydro", "predicted"):
        values = onset["%s_tau" % name]
        m["onset"][name] = {k: onset_value(values[kinds.index(k)]) for k in KINDS}
    for name in ("particles", "hydro", "theory"):
        tau_key = "%s_tau" % name
        if tau_key in cooling:
            m["q"][name] = (cooling[tau_key], cooling["%s_q_haff" % name])
    clock = (linear["tau"], linear["collisions_per_particle"])
    for series, kind in (("density_kmin", "clustering"), ("transverse_kmin", "shear")):
        end = m["onset"]["particles"][kind]
        m["rate"][series] = {
            "particles": growth_rate(particles["tau"], particles[series], *clock, end),
            "hydro": growth_rate(hydro["tau"], hydro[series], *clock, end),
            "linear": growth_rate(linear["tau"], linear[series], *clock, end),
        }
    coarse = spectra.groups.get("particles_coarse")
    m["growth_onset"] = {}
    for name, group in (("coarse", coarse), ("hydro", hydro)):
        if group is None:
            continue
        s = np.asarray(group["density_kmin"], float)
        m["growth_onset"][name] = first_crossing(group["tau"], s / s[0], GROWTH_FACTOR)
    m["equal_resolution"] = {}
    if coarse is not None:
        for target in (10.0, 100.0):
            i = int(np.argmin(np.abs(np.log(np.maximum(coarse["tau"], 1e-300) / target))))
            j = int(np.argmin(np.abs(np.asarray(hydro["tau"]) - coarse["tau"][i])))
            m["equal_resolution"][target] = (float(coarse["tau"][i]),
                                              float(coarse["density_kmin"][i] / hydro["density_kmin"][j]),
                                              float(coarse["transverse_kmin"][i] / hydro["transverse_kmin"][j]))
    if "density_pdf" in c:
        pdf = c["density_pdf"]
        for i, target in enumerate(pdf["target_tau"]):
            m["pdf"][float(target)] = (float(pdf["tau"][i]), float(pdf["kolmogorov_smirnov"][i]),
                                       float(pdf["l1_distance"][i]),
                                       float(pdf["particles_deviation"][i] / pdf["particles_mean"][i]),
                                       float(pdf["hydro_deviation"][i] / pdf["hydro_mean"][i]))
    return m


def read_sweep(out):
    """{(r, phi): {seed: measures}} of the finished points of OUT/sweep.h5."""
    out = Path(out)
    sweep = freecool.read_result(out / "sweep.h5")
    points = sweep.points
    grid = defaultdict(dict)
    for i, name in enumerate(points["name"]):
        path = out / "points" / name / "comparison.h5"
        if not points["finished"][i] or not path.exists():
            continue
        comparison = freecool.read_result(path)
        if "hydro" not in comparison.attrs.get("engines", "") or "classification" not in comparison:
            continue
        key = (float(points["restitution"][i]), float(points["phi"][i]))
        grid[key][int(points["seed"][i])] = point_measures(comparison)
    return grid


def fmt(mean, se, digits=3):
    if not np.isfinite(mean):
        return "-"
    if not np.isfinite(se):
        return "%.*g" % (digits, mean)
    return "%.*g +- %.2g" % (digits, mean, se)


def cell(value, seeds, digits=3):
    """mean +- se of a (mean, se, count) triple, with [count] when not every seed has one
    (an onset not reached within the run)."""
    text = fmt(value[0], value[1], digits)
    return text + (" [%d]" % value[2] if value[2] < seeds and value[2] > 0 else "")


def summary(seeds):
    """The numbers of one grid point (mean +- se over its seeds)."""
    s = {"seeds": len(seeds), "q": [], "onset": {}, "rate": {}, "pdf": {}}
    values = list(seeds.values())
    end = mean_se([v["onset"]["particles"]["clustering"] for v in values])[0]
    for tau in COOLING_TAU:
        if np.isfinite(end) and tau > end:
            break
        row = [tau]
        for name in ("particles", "hydro", "theory"):
            row.append(mean_se([interpolate_log(*v["q"][name], tau) for v in values if name in v["q"]]))
        s["q"].append(row)
    for kind in KINDS:
        p = [v["onset"]["particles"][kind] for v in values]
        h = [v["onset"]["hydro"][kind] for v in values]
        s["onset"][kind] = {
            "particles": mean_se(p), "hydro": mean_se(h),
            "difference": mean_se([a - b for a, b in zip(p, h)]),
            "predicted": mean_se([v["onset"]["predicted"][kind] for v in values]),
        }
    s["growth_onset"] = {name: mean_se([v["growth_onset"].get(name, math.nan) for v in values])
                         for name in ("coarse", "hydro")}
    s["growth_onset"]["difference"] = mean_se(
        [v["growth_onset"].get("coarse", math.nan) - v["growth_onset"].get("hydro", math.nan) for v in values])
    for series in ("density_kmin", "transverse_kmin"):
        s["rate"][series] = {name: mean_se([v["rate"][series][name] for v in values])
                             for name in ("particles", "hydro", "linear")}
    s["equal_resolution"] = {}
    for target in (10.0, 100.0):
        got = [v["equal_resolution"][target] for v in values if target in v.get("equal_resolution", {})]
        if got:
            s["equal_resolution"][target] = tuple(mean_se([g[j] for g in got]) for j in range(3))
    targets = sorted({t for v in values for t in v["pdf"]})
    for target in targets:
        got = [v["pdf"][target] for v in values if target in v["pdf"]]
        s["pdf"][target] = tuple(mean_se([g[j] for g in got]) for j in range(5))
    return s


def print_point(key, s):
    r, phi = key
    print("r = %g, phi = %g: %d seeds" % (r, phi, s["seeds"]))
    print("  q = T/T_Haff         particles          hydro              theory")
    for tau, *columns in s["q"]:
        print("    tau = %-6g    " % tau + "".join("%-19s" % fmt(m, e, 4) for m, e, _ in columns))
    print("  onset (tau)          particles          hydro              particles - hydro  linear theory")
    for kind in KINDS:
        o = s["onset"][kind]
        print("    %-17s " % kind + "".join("%-19s" % cell(o[n], s["seeds"]) for n in ("particles", "hydro", "difference", "predicted")))
    g = s["growth_onset"]
    print("    S(k_min) x%g      %-19s%-19s%-19s(particles at the hydro's resolution)" % (
        GROWTH_FACTOR, cell(g["coarse"], s["seeds"]), cell(g["hydro"], s["seeds"]), cell(g["difference"], s["seeds"])))
    print("    [n]: only n seeds reached that onset within the run")
    print("  growth rate per collision, 0 < tau <= particles' onset")
    print("                       particles          hydro              linear theory")
    for series, label in (("density_kmin", "S(k_min)"), ("transverse_kmin", "S_T(k_min)")):
        rates = s["rate"][series]
        print("    %-17s " % label + "".join("%-19s" % fmt(*rates[n][:2]) for n in ("particles", "hydro", "linear")))
    for target, (tau, density, transverse) in sorted(s["equal_resolution"].items()):
        print("    at tau %-6g particles / hydro at equal resolution: S(k_min) %s, S_T(k_min) %s" % (
            tau[0], fmt(*density[:2]), fmt(*transverse[:2])))
    print("  density PDF, particles against hydro at equal resolution (std/mean of nu over cells)")
    for target, (tau, ks, l1, spread_p, spread_h) in sorted(s["pdf"].items()):
        print("    tau %-6g (sample %-6.3g)  KS %-18s L1 %-18s std/mean: particles %-18s hydro %s" % (
            target, tau[0], fmt(*ks[:2]), fmt(*l1[:2]), fmt(*spread_p[:2]), fmt(*spread_h[:2])))
    print()


def print_markdown(grid):
    print("| r | phi | clustering onset: particles / hydro / paired difference / linear theory "
          "| shear onset: particles / hydro / linear | rate of S(k_min): particles / hydro / linear "
          "| rate of S_T(k_min): particles / hydro / linear | PDF KS at tau 10 / 100 |")
    print("|---|---|---|---|---|---|---|")
    for key in sorted(grid):
        s = summary(grid[key])
        c, sh = s["onset"]["clustering"], s["onset"]["shear"]
        rd, rt = s["rate"]["density_kmin"], s["rate"]["transverse_kmin"]
        pdf = s["pdf"]
        ks = " / ".join(fmt(*pdf[t][1][:2], 2) if t in pdf else "-" for t in (10.0, 100.0))
        print("| %g | %g | %s | %s | %s | %s | %s |" % (
            key[0], key[1],
            " / ".join(cell(c[n], s["seeds"]) for n in ("particles", "hydro", "difference", "predicted")),
            " / ".join(cell(sh[n], s["seeds"]) for n in ("particles", "hydro", "predicted")),
            " / ".join(fmt(*rd[n][:2], 2) for n in ("particles", "hydro", "linear")),
            " / ".join(fmt(*rt[n][:2], 2) for n in ("particles", "hydro", "linear")), ks))


def knob_measures(m, engine="hydro"):
    """The numbers a knob may move (the hydro's): the two onsets and the two growth rates."""
    return {"shear onset": m["onset"][engine]["shear"],
            "clustering onset": m["onset"][engine]["clustering"],
            "rate of S(k_min)": m["rate"]["density_kmin"][engine],
            "rate of S_T(k_min)": m["rate"]["transverse_kmin"][engine]}


def read_variants(work, grid, out):
    """{(r, phi): {variant: {seed: measures}}} of WORK/<variant>/<point name>/comparison.h5."""
    sweep = freecool.read_result(Path(out) / "sweep.h5")
    points = sweep.points
    seed_of = {name: (float(points["restitution"][i]), float(points["phi"][i]), int(points["seed"][i]))
               for i, name in enumerate(points["name"])}
    variants = defaultdict(lambda: defaultdict(dict))
    for variant in sorted(p for p in Path(work).iterdir() if p.is_dir()):
        for folder in sorted(variant.iterdir()):
            path = folder / "comparison.h5"
            if folder.name not in seed_of or not path.exists():
                continue
            r, phi, seed = seed_of[folder.name]
            variants[(r, phi)][variant.name][seed] = point_measures(freecool.read_result(path))
    return variants


def knob_table(base, variants):
    """Rows (variant, measure, paired shift mean, its se, the hydro's seed-to-seed se, within
    it, the particles' seed-to-seed se)."""
    rows = []
    for variant, seeds in sorted(variants.items()):
        for measure in ("shear onset", "clustering onset", "rate of S(k_min)", "rate of S_T(k_min)"):
            shift = [knob_measures(seeds[s])[measure] - knob_measures(base[s])[measure]
                     for s in seeds if s in base]
            mean, se, _ = mean_se(shift)
            base_se = mean_se([knob_measures(b)[measure] for b in base.values()])[1]
            within = bool(np.isfinite(mean) and np.isfinite(base_se) and abs(mean) < base_se)
            particles_se = mean_se([knob_measures(b, "particles")[measure] for b in base.values()])[1]
            rows.append((variant, measure, mean, se, base_se, within, particles_se))
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out", help="the sweep's output folder (holds sweep.h5 and points/)")
    parser.add_argument("--variants", help="folder of validation_knobs.py runs")
    parser.add_argument("--markdown", action="store_true", help="one summary row per (r, phi)")
    args = parser.parse_args(argv)
    grid = read_sweep(args.out)
    if not grid:
        raise SystemExit("%s: no finished point with particles and hydro" % args.out)
    if args.markdown:
        print_markdown(grid)
    else:
        for key in sorted(grid):
            print_point(key, summary(grid[key]))
    if args.variants:
        for key, variants in sorted(read_variants(args.variants, grid, args.out).items()):
            print("knobs at r = %g, phi = %g: hydro's shift against the base run (paired over seeds)" % key)
            print("  variant           measure              shift (mean +- se)   hydro's se  "
                  "within it  particles' se")
            for variant, measure, mean, se, base_se, within, particles_se in knob_table(grid[key], variants):
                print("  %-17s %-20s %-20s %-11.2g %-10s %.2g" % (
                    variant, measure, fmt(mean, se), base_se, "yes" if within else "NO", particles_se))


if __name__ == "__main__":
    main()
