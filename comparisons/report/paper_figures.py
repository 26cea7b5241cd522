"""Draws the reference study's figures from freecool's own runs, one figure per call, each as
the paper draws it (the same axes and quantities), with the mean-field theory and the hydro
beside the particles where the paper shows a theory line. Writes FIGURE.png, a small
FIGURE.h5 (the plotted series, each with the provenance attributes of the run it came from)
and prints the numbers the figure's section in docs/paper/README.md quotes.

    paper_figures.py cooling-attractive RUN OUT          # fig. coolingAtt: a sweep folder
    paper_figures.py kurtosis-attractive RUN OUT         # fig. gammaKurtosisAtt: a sweep folder
    paper_figures.py kurtosis-repulsive RUN OUT          # fig. gammaKurtosisRep: a sweep folder
    paper_figures.py cooling-repulsive RUN3D RUN2D OUT   # fig. cooling2and3d: two compare folders
    paper_figures.py snapshots RUN OUT --name NAME       # figs. 55, 56, 57 (the paper's labels): a compare folder
    paper_figures.py cluster-sizes RUN_LEFT RUN_RIGHT OUT   # fig. CDFatt: two compare folders
    paper_figures.py dense-widths RUN OUT                # fig. denseCoolingW: a sweep over the width

Results are read through the freecool package (docs/python.md) only."""
import argparse
import math
import os
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

import freecool  # noqa: E402
from validation_table import interpolate_log  # noqa: E402,F401  (y at x, linear in log-log)

PROVENANCE = ("freecool_version", "git_commit", "created", "command_line", "host", "case",
              "hdf5_version", "petsc_version", "sundials_version", "fftw_version")


# The paper's claim for each snapshot figure, by its file name (stored in the .h5).
SNAPSHOT_CLAIMS = {
    "transient-clusters-repulsive": "r = 0.6 with a weak shoulder: homogeneous, transient clusters (the kurtosis "
                                    "peaks), homogeneous again once T ~ phi",
    "strong-attraction-r0.99": "r = 0.99 with a strong well: homogeneous until Gamma ~ 1, then clusters appear "
                               "homogeneously, as in cluster-cluster aggregation",
    "clusters-attractive-r0.6": "r = 0.6 with a weak well: dissipative clusters form before the well acts, then "
                                "keep their shape",
}


# ---- reduced series (tests/comparisons/test_paper_figures.py) ----

def positive(x, *series):
    """x and the series at the samples where x > 0 and every value is finite."""
    x = np.asarray(x, dtype=float)
    series = [np.asarray(s, dtype=float) for s in series]
    keep = x > 0
    for s in series:
        keep &= np.isfinite(s)
    return (x[keep],) + tuple(s[keep] for s in series)


def first_crossing(x, y, level, above=True):
    """The first x (in sample order) at which y reaches level from below (above=True) or from
    above (above=False), linear in log x between the two samples; the first sample's x when
    it already is past the level; nan when y never gets there."""
    x, y = positive(x, y)
    past = y >= level if above else y <= level
    hits = np.flatnonzero(past)
    if len(hits) == 0:
        return float("nan")
    i = hits[0]
    if i == 0:
        return float(x[0])
    fraction = (level - y[i - 1]) / (y[i] - y[i - 1])
    return float(np.exp(np.log(x[i - 1]) + fraction * (np.log(x[i]) - np.log(x[i - 1]))))


def nearest_log(values, target):
    """Index of the positive value nearest to target in log."""
    values = np.asarray(values, dtype=float)
    distance = np.where(values > 0, np.abs(np.log(np.where(values > 0, values, 1.0)) - np.log(target)), np.inf)
    return int(np.argmin(distance))


def smallest_cooling_exponent(tau, energy, floor, span=0.25, after_tau=0.1):
    """(smallest -d ln E / d ln(1 + tau) over a span of 10^span in tau, tau at its end) over the
    samples after after_tau whose E and E(tau / 10^span) both exceed floor: 2 for Haff's law,
    0 on a plateau, below 0 on a rise; (nan, nan) when no sample qualifies."""
    tau, energy = positive(tau, energy)
    best = (math.nan, math.nan)
    for t, e in zip(tau, energy):
        earlier_tau = t / 10.0 ** span
        earlier = interpolate_log(tau, energy, earlier_tau)
        if t < after_tau or not (e > floor and earlier > floor):
            continue
        exponent = -math.log(e / earlier) / math.log((1.0 + t) / (1.0 + earlier_tau))
        if not (best[0] <= exponent):
            best = (exponent, t)
    return best


def transient_frames(tau, states, enhancement):
    """Three sample indices for a row of snapshots: the last homogeneous (HC) sample before the
    first structured one, the sample where the density enhancement peaks after it, and the last
    sample. A run that never leaves HC gives its first, middle and last samples."""
    tau = np.asarray(tau, dtype=float)
    enhancement = np.asarray(enhancement, dtype=float)
    structured = [i for i, s in enumerate(states) if s != "HC" and tau[i] > 0]
    last = len(tau) - 1
    if not structured:
        return 0, last // 2, last
    onset = structured[0]
    before = max(onset - 1, 0)
    peak = onset + int(np.argmax(enhancement[onset:]))
    if peak == last and last - before >= 2:
        # a structure that keeps growing: the middle frame halfway in log tau
        peak = before + 1 + nearest_log(tau[before + 1:last], np.sqrt(max(tau[before], tau[1]) * tau[last]))
    return before, peak, last


# ---- reading ----

def fail(message):
    """Bad input: the message on stderr, exit status 2."""
    print("paper_figures.py: " + message, file=sys.stderr)
    sys.exit(2)


def load_folder(run_dir):
    if not os.path.isdir(run_dir):
        fail("%s: no such run folder" % run_dir)
    try:
        return freecool.load(run_dir)
    except FileNotFoundError as error:
        fail(str(error))

def provenance(result):
    """The provenance attributes of a result object (run file or sweep.h5)."""
    return {key: result.attrs[key] for key in PROVENANCE if key in result.attrs}


def sweep_points(run_dir):
    """(point attributes, comparison) of each finished point of a sweep folder."""
    run = load_folder(run_dir)
    if run.sweep is None:
        fail("%s: no sweep.h5 (expected a `freecool sweep` folder)" % run_dir)
    points = []
    for name in run.sweep.point_names:
        point = run.points[name]
        if point.comparison is not None:
            points.append((dict(run.sweep.points.groups[name].attrs), point.comparison))
    return run, points


def load_compare(run_dir):
    run = load_folder(run_dir)
    if run.particles is None or run.comparison is None:
        fail("%s: no particles.h5 and comparison.h5 (expected a `freecool compare` folder)" % run_dir)
    return run


def attribute(value):
    """A value HDF5 can store as an attribute (numpy strings become str)."""
    if isinstance(value, (str, np.str_)):
        return str(value)
    if isinstance(value, np.ndarray) and value.dtype.kind == "U":
        return value.astype(h5py.string_dtype())
    return value


class Summary:
    """The figure's small HDF5 file: one group per series, provenance on each group."""

    def __init__(self, path, figure, claim):
        self.path = path
        self.partial = path + ".partial"
        self.file = h5py.File(self.partial, "w")
        self.file.attrs["figure"] = figure
        self.file.attrs["paper_claim"] = claim
        self.file.attrs["drawn_by"] = "comparisons/report/paper_figures.py"

    def series(self, name, attrs, source, **arrays):
        group = self.file.create_group(name)
        for key, value in arrays.items():
            value = np.asarray(value)
            if value.dtype.kind == "U":
                group[key] = value.astype(h5py.string_dtype())
            elif value.size > 64:
                group.create_dataset(key, data=value, compression="gzip", shuffle=True)
            else:
                group[key] = value
        for key, value in list(attrs.items()) + list(provenance(source).items()):
            group.attrs[key] = attribute(value)
        return group

    def close(self):
        self.file.close()
        os.replace(self.partial, self.path)
        print("wrote", self.path, "(%d kB)" % (os.path.getsize(self.path) // 1024))


def save(figure, path):
    figure.savefig(path, dpi=90, bbox_inches="tight")
    plt.close(figure)
    print("wrote", path)


def label(attrs):
    return r"r = %.3g, $\phi$ = %.3g" % (attrs["restitution"], attrs["phi"])


# ---- the figures ----

def cooling_attractive(run_dir, out_dir):
    """T/T_Haff against tau for the wells at r = 0.99, with the mean field of each."""
    sweep, points = sweep_points(run_dir)
    points.sort(key=lambda p: abs(p[0]["phi"]))
    summary = Summary(os.path.join(out_dir, "cooling-attractive.h5"), "coolingAtt",
                      "onset of the deviation from Haff well predicted; later the particles cool faster "
                      "than the mean field; the curves saturate near q = 0.1 around tau = 100")
    figure, ax = plt.subplots(figsize=(6.5, 4.8))
    print("| phi | q = 0.9 reached at tau: particles | theory | q at tau = 50: particles | theory "
          "| q at tau = 100: particles | theory | smallest q of the particles (at tau) | states |")
    for index, (attrs, comparison) in enumerate(points):
        colour = plt.cm.viridis(index / max(len(points) - 1, 1))
        c = comparison.cooling
        tau, q = positive(c["particles_tau"], c["particles_q_haff"])
        ttau, tq = positive(c["theory_tau"], c["theory_q_haff"])
        ax.plot(tau, q, "o-", ms=2.5, lw=1, color=colour, label=r"$|\phi|$ = %.0e" % abs(attrs["phi"]))
        ax.plot(ttau, tq, "--", lw=0.9, color=colour)
        summary.series("phi_%g" % attrs["phi"], attrs, comparison, particles_tau=tau, particles_q_haff=q,
                       theory_tau=ttau, theory_q_haff=tq)
        print("| %g | %.3g | %.3g | %.3g | %.3g | %.3g | %.3g | %.3g (%.3g) | %s |" % (
            attrs["phi"], first_crossing(tau, q, 0.9, above=False), first_crossing(ttau, tq, 0.9, above=False),
            interpolate_log(tau, q, 50.0), interpolate_log(ttau, tq, 50.0),
            interpolate_log(tau, q, 100.0), interpolate_log(ttau, tq, 100.0), q.min(), tau[np.argmin(q)],
            attrs.get("state_sequence", "")))
    for key, value in provenance(sweep.sweep).items():
        summary.file.attrs[key] = attribute(value)
    summary.close()
    ax.axhline(1.0, color="k", lw=1.2, label="Haff")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"$\tau$")
    ax.set_ylabel(r"$T_g/T_{\rm Haff}$")
    ax.set_title("r = 0.99, wells; dashed: mean-field theory of each", fontsize=10)
    ax.legend(fontsize=8, loc="lower left")
    save(figure, os.path.join(out_dir, "cooling-attractive.png"))


# The (r, phi) pairs the paper's repulsive kurtosis figure draws (solid, dashed, dotted).
REPULSIVE_KURTOSIS_PAIRS = ((0.99, 1e-3), (0.95, 1e-4), (0.9, 1e-5))


def kurtosis_at(inverse_gamma, kurtosis, at):
    """The kurtosis where 1/Gamma first falls to at (time order), interpolated in log 1/Gamma
    between the two samples around it; nan when the run never gets there or starts below it."""
    x, y = positive(inverse_gamma, kurtosis)
    below = np.flatnonzero(x <= at)
    if len(below) == 0:
        return float("nan")
    i = below[0]
    if i == 0:
        return float(y[0]) if np.isclose(x[0], at) else float("nan")
    fraction = (np.log(at) - np.log(x[i - 1])) / (np.log(x[i]) - np.log(x[i - 1]))
    return float(y[i - 1] + fraction * (y[i] - y[i - 1]))


def structure_peak(classification, phi):
    """(largest density enhancement, 1/Gamma there) of a classification series."""
    tau, enhancement, temperature = positive(classification["tau"], classification["density_enhancement"],
                                             classification["granular_temperature"])
    i = int(np.argmax(enhancement))
    return enhancement[i], temperature[i] / abs(phi)


def kurtosis_row(attrs, x, y, tau, peak, classification):
    """The table row of one point: its kurtosis peak and density-enhancement peak (repulsive)
    or its kurtosis at 1/Gamma = 10, 1, 0.1 (attractive), and its end."""
    head = "| %g | %g | " % (attrs["restitution"], attrs["phi"])
    tail = " | %.3g | %.3g | %s |" % (y[-1], x[-1], attrs.get("state_sequence", ""))
    if peak:
        i = int(np.argmax(y))
        return head + "%.3g | %.3g | %.3g | %.3g (%.3g)" % (y[i], x[i], tau[i], *structure_peak(
            classification, attrs["phi"])) + tail
    return head + " | ".join("%.3g" % kurtosis_at(x, y, at) for at in (10.0, 1.0, 0.1)) + tail


def kurtosis_axes(ax, maxwell):
    if maxwell is not None:
        ax.axhline(maxwell, color="k", lw=0.7, ls=":", label="Maxwell (%.3f)" % maxwell)
    ax.set_xscale("log")
    low, high = ax.get_ylim()
    ax.set_yscale("log" if high > 3.0 * max(low, 1.0) else "linear")
    ax.invert_xaxis()
    ax.set_xlabel(r"$\Gamma^{-1} = T_g/|\phi|$ (time runs to the right)")
    ax.set_ylabel(r"speed kurtosis $\beta_2 = \mu_4/\mu_2^2$")
    ax.legend(fontsize=7)


def kurtosis_figure(run_dir, out_dir, name, claim, peak, highlight=()):
    """Speed kurtosis against 1/Gamma for every point of a sweep (the x axis runs from large
    1/Gamma, early, to small, late, as in the paper); the (r, phi) pairs in highlight are
    drawn bold, the others thin."""
    sweep, points = sweep_points(run_dir)
    points.sort(key=lambda p: (-p[0]["restitution"], -abs(p[0]["phi"])))
    summary = Summary(os.path.join(out_dir, name + ".h5"), name, claim)
    figure, ax = plt.subplots(figsize=(6.5, 4.8))
    restitutions = sorted({p[0]["restitution"] for p in points}, reverse=True)
    magnitudes = sorted({abs(p[0]["phi"]) for p in points}, reverse=True)
    maxwell = None
    print("| r | phi | %s | kurtosis at the end | 1/Gamma at the end | states |" % (
        "peak kurtosis | at 1/Gamma | at tau | peak density enhancement (at 1/Gamma)" if peak else "kurtosis at 1/Gamma = 10 | 1 | 0.1"))
    for attrs, comparison in points:
        k = comparison.kurtosis
        if "inverse_gamma" not in k:  # the hard core has no Gamma
            continue
        maxwell = k.attrs.get("maxwell_speed", maxwell)
        tau, x, y = positive(k["tau"], k["inverse_gamma"], k["speed"])  # from the first sample after tau = 0
        bold = not highlight or any(np.isclose(attrs["restitution"], r) and np.isclose(attrs["phi"], f)
                                    for r, f in highlight)
        ax.plot(x, y, ("-", "--", ":", "-.")[min(magnitudes.index(abs(attrs["phi"])), 3)], lw=1.8 if bold else 0.7,
                alpha=1.0 if bold else 0.5, color=plt.cm.tab10(restitutions.index(attrs["restitution"])),
                label=label(attrs))
        summary.series("r_%g_phi_%g" % (attrs["restitution"], attrs["phi"]), attrs, comparison,
                       inverse_gamma=x, speed_kurtosis=y, tau=tau)
        print(kurtosis_row(attrs, x, y, tau, peak, comparison.classification))
    if "kurtosis_collapse" in sweep.sweep:
        collapse = sweep.sweep["kurtosis_collapse"]
        group = summary.file.create_group("kurtosis_collapse")
        for key in ("restitution", "phi_sign", "spread_inverse_gamma", "spread_tau", "ratio"):
            group[key] = np.asarray(collapse[key])
        for row in zip(*(np.asarray(collapse[key]) for key in ("restitution", "phi_sign", "ratio"))):
            print("collapse r = %g, sign of phi %+d: spread against 1/Gamma over against tau = %.3g" % row)
    for key, value in provenance(sweep.sweep).items():
        summary.file.attrs[key] = attribute(value)
    summary.close()
    kurtosis_axes(ax, maxwell)
    save(figure, os.path.join(out_dir, name + ".png"))


def temperature_series(run):
    """(tau, T) of the particles, the hydro and the theory, and T_Haff on the theory's samples."""
    p = run.particles.timeseries
    series = {"particles": positive(p["tau"], p["granular_temperature"])}
    if run.hydro is not None:
        h = run.hydro.timeseries
        series["hydro"] = positive(h["tau"], h["granular_temperature"])
    t = run.theory.cooling
    tau, temperature, q = positive(t["tau"], t["granular_temperature"], t["q_haff"])
    series["theory"] = (tau, temperature)
    series["haff"] = (tau, temperature / q)
    return series


def ratio_to(tau, temperature, reference_tau, reference):
    """temperature / reference at the samples of tau inside the reference's range, the
    reference interpolated in (log tau, log T)."""
    inside = (tau >= reference_tau[0]) & (tau <= reference_tau[-1])
    at = np.exp(np.interp(np.log(tau[inside]), np.log(reference_tau), np.log(reference)))
    return tau[inside], temperature[inside] / at


COOLING_STYLE = {"particles": dict(ls=":", marker="o", ms=2.5, color="tab:blue", label="particles"),
                 "hydro": dict(ls="-", lw=1, color="tab:green", label="hydro (with psi)"),
                 "theory": dict(ls="--", lw=1.4, color="m", label="mean field (with psi)"),
                 "haff": dict(ls="-", lw=1.2, color="k", label="Haff")}


def cooling_repulsive(dir_3d, dir_2d, out_dir):
    """T against tau (top) and T over the mean field's T (bottom) of the homogeneous
    shoulders, 3D left, 2D right, with the hydro and Haff's law."""
    summary = Summary(os.path.join(out_dir, "cooling-repulsive.h5"), "cooling2and3d",
                      "the mean field with psi = exp(-Gamma) fits the homogeneous 3D cooling; in 2D the "
                      "theory under-predicts the cooling at long times")
    figure, axes = plt.subplots(2, 2, figsize=(11, 7), sharex="col", gridspec_kw={"height_ratios": [2, 1]})
    print("| D | phi | T/T_Haff at the end: particles | T_theory/T_particles - 1: largest, at the end "
          "| T_hydro/T_particles - 1: largest, at the end | states |")
    for column, run_dir in enumerate((dir_3d, dir_2d)):
        run = load_compare(run_dir)
        system, phi = run.case["system"], run.case["potential"]["phi"]
        series = temperature_series(run)
        ptau, ptemp = series["particles"]
        deviation = {}
        for key, (tau, temperature) in series.items():
            axes[0, column].plot(tau, temperature, **COOLING_STYLE[key])
            if key in ("particles", "hydro"):
                axes[1, column].plot(*ratio_to(tau, temperature, *series["theory"]), **COOLING_STYLE[key])
            if key in ("hydro", "theory"):
                _, ratio = ratio_to(ptau, 1.0 / ptemp, tau, 1.0 / temperature)  # T_other / T_particles
                ratio = ratio - 1.0
                deviation[key] = "%+.3g, %+.3g" % (ratio[np.argmax(np.abs(ratio))], ratio[-1])
            source = {"particles": run.particles, "hydro": run.hydro}.get(key, run.theory)
            summary.series("%s/%s" % (("left", "right")[column], key), {"dimension": system["dimension"]},
                           source, tau=tau, granular_temperature=temperature)
        _, q = ratio_to(ptau, ptemp, *series["haff"])
        print("| %d | %g | %.3g | %s | %s | %s |" % (system["dimension"], phi, q[-1], deviation["theory"],
                                                  deviation.get("hydro", "-"), run.comparison.state_sequence))
        axes[0, column].set_title(r"%dD, $\nu$ = %g, r = %g, $\phi$ = %g" % (
            system["dimension"], system["packing_fraction"], system["restitution"], phi), fontsize=10)
        axes[1, column].axhline(1.0, color="m", ls="--", lw=1)
        for row, text in enumerate((r"$T_g$", r"$T_g/T_{\rm mean\ field}$")):
            axes[row, column].set_xscale("log")
            axes[row, column].set_yscale("log" if row == 0 else "linear")
            axes[row, column].set_ylabel(text)
        axes[1, column].set_xlabel(r"$\tau$")
    axes[0, 0].legend(fontsize=8)
    summary.close()
    save(figure, os.path.join(out_dir, "cooling-repulsive.png"))


def kinetic_colours(velocity):
    """Each particle's kinetic energy over the mean, for the colour scale of the paper's
    snapshots (blue slow, yellow average, red fast)."""
    energy = (np.asarray(velocity, dtype=float) ** 2).sum(axis=1)
    mean = energy.mean()
    return np.clip(energy / mean if mean > 0 else np.ones_like(energy), 1e-2, 1e2)


def draw_frame(ax, snapshot, phi, state):
    """One snapshot: each disk at its size, coloured by kinetic energy; returns the scatter
    and the frame's 1/Gamma."""
    position = snapshot.position
    side = snapshot.box.side
    size = (72.0 * 4.0 / side) ** 2  # marker area of a disk one diameter wide in a ~4 inch panel
    image = ax.scatter(position[:, 0], position[:, 1], s=max(size, 0.3), c=kinetic_colours(snapshot.velocity),
                       cmap="jet", norm=LogNorm(1e-2, 1e2), linewidths=0)
    inverse_gamma = snapshot.granular_temperature / phi if phi > 0 else float("inf")
    ax.set_title(r"$\tau$ = %.3g, $\Gamma^{-1}$ = %.3g, %s" % (snapshot.tau, inverse_gamma, state), fontsize=10)
    ax.set_xlim(0, side)
    ax.set_ylim(0, side)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    return image, inverse_gamma


def history_panel(ax, comparison, frame_tau):
    """Density enhancement (left axis) and speed kurtosis (right axis) against tau, with the
    cluster threshold and the frames marked."""
    classification = comparison.classification
    tau, enhancement = positive(classification["tau"], classification["density_enhancement"])
    ax.plot(tau, enhancement, "o-", ms=3, color="tab:red", label="density enhancement")
    threshold = classification.attrs.get("cluster_threshold", 4.0)
    ax.axhline(threshold, color="tab:red", lw=0.7, ls=":", label="cluster threshold")
    for at in frame_tau:
        ax.axvline(at, color="0.5", lw=0.8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"$\tau$")
    ax.set_ylabel("density enhancement", color="tab:red")
    right = ax.twinx()
    ktau, kurtosis = positive(comparison.kurtosis["tau"], comparison.kurtosis["speed"])
    right.plot(ktau, kurtosis, "-", color="tab:blue", lw=1)
    right.set_ylabel(r"speed kurtosis $\beta_2$", color="tab:blue")
    ax.set_title("states: %s" % comparison.state_sequence, fontsize=10)
    ax.legend(fontsize=8, loc="upper left")
    return ktau, kurtosis


def snapshots(run_dir, out_dir, name, claim):
    """Three particle snapshots of a compare run (transient_frames), coloured by kinetic
    energy, above the density enhancement and the kurtosis against tau."""
    run = load_compare(run_dir)
    classification = run.comparison.classification
    tau = np.asarray(classification["tau"])
    states = list(classification["state"])
    frames = transient_frames(tau, states, classification["density_enhancement"])
    available = run.particles.snapshots
    chosen = [available[nearest_log([s.tau for s in available], tau[f]) if tau[f] > 0 else 0] for f in frames]
    phi = abs(run.case["potential"]["phi"])
    clusters = run.comparison.clusters
    summary = Summary(os.path.join(out_dir, name + ".h5"), name, claim)
    figure = plt.figure(figsize=(13.5, 7.6))
    grid = figure.add_gridspec(2, 3, height_ratios=[1.6, 1])
    print("| frame | tau | 1/Gamma | state | density enhancement | largest contact cluster | densest 10%: local packing |")
    for column, (frame, snapshot) in enumerate(zip(frames, chosen)):
        ax = figure.add_subplot(grid[0, column])
        image, inverse_gamma = draw_frame(ax, snapshot, phi, states[frame])
        at = nearest_log(np.asarray(clusters["tau"]), snapshot.tau) if snapshot.tau > 0 else 0
        summary.series("frame_%d" % column, {"tau": snapshot.tau, "inverse_gamma": inverse_gamma, "state": states[frame],
                                             "box_side": snapshot.box.side},
                       run.particles, position=snapshot.position.astype(np.float32),
                       kinetic_energy_over_mean=kinetic_colours(snapshot.velocity).astype(np.float32))
        print("| %d | %.3g | %.3g | %s | %.3g | %d | %.3g |" % (
            column, snapshot.tau, inverse_gamma, states[frame], classification["density_enhancement"][frame],
            int(clusters["largest"][at]), float(clusters["local_packing_p90"][at])))
    bar = figure.colorbar(image, ax=[figure.axes[i] for i in range(3)], fraction=0.02, pad=0.01)
    bar.set_label("kinetic energy / mean")
    ktau, kurtosis = history_panel(figure.add_subplot(grid[1, :]), run.comparison, [s.tau for s in chosen])
    i = int(np.argmax(kurtosis))
    print("speed kurtosis: peak %.3g at tau = %.3g, at the end %.3g; states %s" % (
        kurtosis[i], ktau[i], kurtosis[-1], run.comparison.state_sequence))
    summary.series("history", {"state_sequence": run.comparison.state_sequence}, run.comparison, tau=tau,
                   state=np.array(states), density_enhancement=classification["density_enhancement"],
                   shear_enhancement=classification["shear_enhancement"],
                   granular_temperature=classification["granular_temperature"], kurtosis_tau=ktau,
                   speed_kurtosis=kurtosis)
    summary.close()
    save(figure, os.path.join(out_dir, name + ".png"))


def cluster_sizes(dir_left, dir_right, out_dir, stages=5):
    """The cumulative cluster-size distribution P(size <= n) at several stages of two runs,
    against n (top) and against n / N_max (bottom)."""
    summary = Summary(os.path.join(out_dir, "cluster-sizes.h5"), "CDFatt",
                      "homogeneous aggregation (left) has a broader size distribution and about ten times fewer "
                      "single particles than inelastic clustering (right) at a similar largest cluster; "
                      "normalised by N_max the homogeneous case approaches a straight line in log n")
    figure, axes = plt.subplots(2, 2, figsize=(11, 8))
    print("| run | tau | 1/Gamma | clusters | single particles | largest cluster | P(size <= 1) | P(size <= N_max/10) |")
    for column, run_dir in enumerate((dir_left, dir_right)):
        run = load_compare(run_dir)
        clusters = run.comparison.clusters
        tau = np.asarray(clusters["tau"])
        phi = abs(run.case["potential"]["phi"])
        classification = run.comparison.classification
        if not np.allclose(np.asarray(classification["tau"]), tau):
            fail("%s: the cluster and classification samples differ" % run_dir)
        first = transient_frames(tau, list(classification["state"]), classification["density_enhancement"])[0]
        chosen = np.unique(np.linspace(max(first, 1), len(tau) - 1, stages).round().astype(int))
        for stage, i in enumerate(chosen):
            group = clusters.groups["%04d" % i]
            size, cumulative, count = np.asarray(group["size"]), np.asarray(group["cumulative"]), np.asarray(group["count"])
            colour = plt.cm.plasma(stage / max(len(chosen) - 1, 1))
            text = r"$\tau$ = %.3g" % tau[i]
            axes[0, column].step(size, cumulative, where="post", color=colour, label=text)
            axes[1, column].step(size / size.max(), cumulative, where="post", color=colour, label=text)
            inverse_gamma = classification["granular_temperature"][i] / phi if phi > 0 else float("inf")
            summary.series("%s/stage_%d" % ("left" if column == 0 else "right", stage),
                           {"tau": tau[i], "inverse_gamma": inverse_gamma}, run.comparison,
                           size=size, count=count, cumulative=cumulative)
            singles = count[size == 1].sum() if (size == 1).any() else 0
            print("| %s | %.3g | %.3g | %d | %d | %d | %.3g | %.3g |" % (
                os.path.basename(os.path.normpath(run_dir)), tau[i], inverse_gamma, count.sum(), singles, size.max(),
                cumulative[0] if size[0] == 1 else 0.0, np.interp(size.max() / 10.0, size, cumulative)))
        case = run.case
        axes[0, column].set_title(r"r = %g, $\phi$ = %g" % (case["system"]["restitution"], case["potential"]["phi"]), fontsize=10)
        for row in range(2):
            axes[row, column].set_xscale("log")
            axes[row, column].set_ylabel(r"$P(N_c \leq n)$")
        axes[0, column].set_xlabel(r"cluster size $n$")
        axes[1, column].set_xlabel(r"$n / N_{\rm max}$")
        axes[0, column].legend(fontsize=8, loc="lower right")
    summary.close()
    save(figure, os.path.join(out_dir, "cluster-sizes.png"))


def dense_widths(run_dir, out_dir):
    """The kinetic energy over its start against tau for each well width of a dense 3D sweep,
    every seed drawn; the table gives each run's bump (comparison.h5 /energy) and its smallest
    cooling exponent over a quarter decade while the kinetic energy exceeds N |phi|."""
    sweep, points = sweep_points(run_dir)
    points.sort(key=lambda p: (p[0]["width"], p[0].get("seed", 0)))
    widths = sorted({p[0]["width"] for p in points})
    summary = Summary(os.path.join(out_dir, "dense-widths.h5"), "denseCoolingW",
                      "dense 3D (nu = 0.157, r = 0.85, |phi| = 0.1): the kinetic energy decays monotonically for "
                      "narrow wells and shows a peak from omega_p ~ 2.25, earlier for wider wells")
    figure, ax = plt.subplots(figsize=(6.5, 4.8))
    print("| width | seed | bump: found, height (onset tau, peak tau) | smallest cooling exponent "
          "-d ln E / d ln(1 + tau) (at tau) | states |")
    for attrs, comparison in points:
        energy = comparison.energy
        tau, kinetic = positive(energy["tau"], energy["kinetic_energy"])
        start = np.asarray(energy["kinetic_energy"], float)[0]
        colour = plt.cm.viridis(widths.index(attrs["width"]) / max(len(widths) - 1, 1))
        seed = int(attrs.get("seed", 1))
        ax.plot(tau, kinetic / start, "-", lw=1, color=colour,
                label=r"$\omega$ = %g" % attrs["width"] if seed == 1 else None)
        floor = comparison.attrs["particles"] * abs(attrs["phi"])
        flat, flat_tau = smallest_cooling_exponent(tau, kinetic, floor)
        bump = energy.attrs
        summary.series("width_%g_seed_%d" % (attrs["width"], seed), attrs, comparison, tau=tau,
                       kinetic_energy=kinetic, potential_energy=np.asarray(energy["potential_energy"], float)[
                           np.asarray(energy["tau"], float) > 0])
        print("| %g | %d | %s, %.3g (%.3g, %.3g) | %.2f (%.3g) | %s |" % (
            attrs["width"], seed, "yes" if bump["bump_found"] else "no", bump["bump_height"],
            bump["bump_onset_tau"], bump["bump_peak_tau"], flat, flat_tau, attrs.get("state_sequence", "")))
    for key, value in provenance(sweep.sweep).items():
        summary.file.attrs[key] = attribute(value)
    summary.close()
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(left=0.1)
    ax.set_ylim(bottom=1e-5)
    ax.set_xlabel(r"$\tau$")
    ax.set_ylabel(r"$E_{\rm kin}/E_{\rm kin}(0)$")
    ax.set_title(r"3D, $\nu$ = 0.157, r = 0.85, well $|\phi|$ = 0.1", fontsize=10)
    ax.legend(fontsize=8, loc="lower left")
    save(figure, os.path.join(out_dir, "dense-widths.png"))


def parse_arguments(arguments):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("figure", choices=("cooling-attractive", "kurtosis-attractive", "kurtosis-repulsive",
                                           "cooling-repulsive", "snapshots", "cluster-sizes",
                                           "dense-widths"))
    parser.add_argument("folders", nargs="+", help="the run folder(s), then the output folder")
    parser.add_argument("--name", help="snapshots: the figure's file name (without .png)")
    parser.add_argument("--claim", help="snapshots: the paper's claim, stored in the .h5 (default: the "
                        "claim of the figure of that name)")
    args = parser.parse_args(arguments)
    wanted = 3 if args.figure in ("cooling-repulsive", "cluster-sizes") else 2
    if len(args.folders) != wanted:
        parser.error("%s takes %d folders (the run folder(s), then the output folder), got %d"
                     % (args.figure, wanted, len(args.folders)))
    if args.figure == "snapshots" and not args.name:
        parser.error("snapshots needs --name NAME (the figure's file name)")
    return args


def main(arguments):
    args = parse_arguments(arguments)
    *runs, out_dir = args.folders
    os.makedirs(out_dir, exist_ok=True)
    if args.figure == "cooling-attractive":
        cooling_attractive(runs[0], out_dir)
    elif args.figure == "kurtosis-attractive":
        kurtosis_figure(runs[0], out_dir, "kurtosis-attractive",
                        "different wells collapse on one curve against 1/Gamma for large r, departing from "
                        "Maxwell once 1/Gamma < 1; below r_c dissipative clusters raise the kurtosis first", peak=False)
    elif args.figure == "kurtosis-repulsive":
        kurtosis_figure(runs[0], out_dir, "kurtosis-repulsive",
                        "a kurtosis peak near 1/Gamma = 10 from transient clusters; the kurtosis falls as Gamma "
                        "approaches 1", peak=True, highlight=REPULSIVE_KURTOSIS_PAIRS)
    elif args.figure == "cooling-repulsive":
        cooling_repulsive(runs[0], runs[1], out_dir)
    elif args.figure == "snapshots":
        snapshots(runs[0], out_dir, args.name, args.claim if args.claim is not None else SNAPSHOT_CLAIMS.get(args.name, ""))
    elif args.figure == "dense-widths":
        dense_widths(runs[0], out_dir)
    else:
        cluster_sizes(runs[0], runs[1], out_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
