#!/usr/bin/python3
"""Self-contained HTML report of one `freecool compare` run (figures embedded as base64 PNG,
readable offline). Reads RUN_DIR/{comparison,particles,stability}.h5 with the freecool Python
package (freecool.load; names of docs/interface.md) and writes RUN_DIR/report/index.html.

Figures follow the reference paper (Gonzalez, Thornton, Luding): T/T_Haff vs tau, kurtosis vs
1/Gamma, S(k_min, t) and shear-mode energy (particles vs hydro vs linear theory), cumulative
cluster-size distributions (plain and normalised by the largest cluster), the clusters' local
packing fraction, radius of gyration against size and fractal dimension, kinetic and potential
energy (with the kinetic-energy bump) and pressure, snapshots coloured by
kinetic energy (blue slow, yellow average, red fast), the state classification over time and
predicted vs measured onset times.

Usage: PYTHON make_report.py RUN_DIR   (with the freecool package importable: `freecool compare`
runs it so; by hand, PYTHONPATH=python/ from the source tree, or an installed freecool)
"""
import html
import os
import sys

import freecool
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LinearSegmentedColormap, LogNorm  # noqa: E402
from report_common import compressibility, embed, strings, write_page  # noqa: E402

# The paper's colour code: blue (slow), yellow (average), red (fast).
ENERGY_COLOURS = LinearSegmentedColormap.from_list("slow_average_fast", ["#1f3fbf", "#2fa8e0", "#f5e11b", "#f08a24", "#d7191c"])
STATE_LEVEL = {"HC": 0, "SS": 1, "SB": 2, "CL": 3}


def data(group, name):
    """A dataset of a freecool.Table as an array, None when absent."""
    if group is None or name not in group:
        return None
    return np.asarray(group[name])


def positive_log_axis(axis, tau):
    axis.set_xscale("symlog", linthresh=max(1e-3, float(np.min(tau[tau > 0])) if np.any(tau > 0) else 1e-3))


def figure_cooling(comparison):
    cooling = comparison["cooling"]
    fig, ax = plt.subplots(figsize=(6, 4))
    for label, prefix, style in (("particles", "particles", "o-"), ("hydro", "hydro", "s--"), ("theory", "theory", "-")):
        tau, q = data(cooling, prefix + "_tau"), data(cooling, prefix + "_q_haff")
        if tau is None or q is None or len(tau) == 0:
            continue
        keep = tau > 0
        ax.plot(tau[keep], q[keep], style, ms=3, label=label)
    ax.axhline(1.0, color="k", lw=0.8, label="Haff")
    ax.set_xscale("log")
    ax.set_xlabel(r"$\tau$")
    ax.set_ylabel(r"$T_g / T_{\rm Haff}$")
    ax.axvline(cooling.attrs.get("homogeneous_until_tau", np.nan), color="grey", ls=":", lw=0.8)
    ax.legend()
    ax.set_title("cooling, normalised by Haff's law")
    return embed(fig)


def figure_kurtosis(comparison):
    group = comparison["kurtosis"]
    x = data(group, "inverse_gamma")
    xlabel = r"$1/\Gamma = T_g/|\phi|$"
    if x is None:
        x, xlabel = data(group, "tau"), r"$\tau$ ($\phi = 0$: no $\Gamma$)"
    fig, ax = plt.subplots(figsize=(6, 4))
    for name, label in (("speed", r"speed $|v|$ (central $\mu_4/\mu_2^2$)"), ("component", r"component $\langle v_x^4\rangle/\langle v_x^2\rangle^2$")):
        y = data(group, name)
        if y is not None and x is not None:
            keep = x > 0
            ax.plot(x[keep], y[keep], ".-", ms=3, label=label)
    ax.axhline(group.attrs["maxwell_speed"], color="k", ls="--", lw=0.8, label="Maxwell, speed")
    ax.axhline(group.attrs["cooling_component"], color="grey", ls=":", lw=0.8, label=r"HCS, component $3(1+a_2)$")
    ax.set_xscale("log")
    if "inverse_gamma" in group:
        ax.invert_xaxis()  # time runs to the right, as in the paper
    ax.set_xlabel(xlabel)
    ax.set_ylabel(r"kurtosis $\beta_2$")
    ax.legend(fontsize=8)
    ax.set_title("velocity distribution")
    return embed(fig)


def figure_modes(comparison):
    spectra = comparison["structure_factor"]
    s_hom = comparison["classification"].attrs.get("homogeneous_structure_factor", 1.0)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for source, style in (("particles", "o-"), ("hydro", "s--"), ("linear", "-")):
        if source not in spectra:
            continue
        g = spectra[source]
        tau = data(g, "tau")
        keep = tau > 0
        axes[0].plot(tau[keep], data(g, "density_kmin")[keep] / s_hom, style, ms=3, label=source)
        axes[1].plot(tau[keep], data(g, "transverse_kmin")[keep], style, ms=3, label=source)
    axes[0].set_ylabel(r"$S(k_{\min}) / S_{\rm hom}$")
    axes[1].set_ylabel(r"$S_T(k_{\min})$ (shear-mode energy / thermal level)")
    for ax in axes:
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(r"$\tau$")
        ax.axhline(1.0, color="k", lw=0.6)
        ax.legend()
    axes[0].set_title("density mode at $k_{min}$")
    axes[1].set_title("shear mode at $k_{min}$")
    return embed(fig)


def pick(count, wanted):
    if count <= wanted:
        return list(range(count))
    return sorted(set(np.linspace(0, count - 1, wanted).round().astype(int).tolist()))


def figure_clusters(comparison):
    clusters = comparison["clusters"]
    names = sorted(k for k in clusters.groups if k.isdigit())
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    colours = plt.cm.viridis(np.linspace(0, 1, max(2, len(pick(len(names), 6)))))
    for colour, index in zip(colours, pick(len(names), 6)):
        g = clusters[names[index]]
        label = r"$\tau$ = %.3g" % g.attrs["tau"]
        axes[0].step(data(g, "size"), data(g, "cumulative"), where="post", color=colour, label=label)
        axes[1].step(data(g, "normalised_size"), data(g, "cumulative"), where="post", color=colour, label=label)
    axes[0].set_xscale("log")
    axes[1].set_xscale("log")
    axes[0].set_xlabel(r"cluster size $N_c$")
    axes[1].set_xlabel(r"$N_c / N_{\max}$")
    for ax in axes:
        ax.set_ylabel(r"CDF $P(\leq N_c)$")
        ax.legend(fontsize=8)
    axes[0].set_title("cumulative cluster-size distribution (paper fig. CDFatt)")
    axes[1].set_title("normalised by the largest cluster (fig. CDFattNorm)")
    return embed(fig)


def fitted_clusters(snapshot, minimum_size):
    """(size, R_g) of the clusters of one /clusters/NNNN group that the fractal fit uses."""
    size, radius = data(snapshot, "shape_size"), data(snapshot, "radius_of_gyration")
    keep = (size >= minimum_size) & (data(snapshot, "percolating") == 0) & (radius > 0)
    return size[keep], radius[keep]


def log_axes_or_note(ax, note, y=False):
    """Logarithmic axes when something is drawn on them, else the note in the middle."""
    if not ax.lines and not ax.collections:
        ax.text(0.5, 0.5, note, transform=ax.transAxes, ha="center", va="center", fontsize=9)
        return
    ax.set_xscale("log")
    if y:
        ax.set_yscale("log")


def panel_cluster_packing(ax, comparison):
    clusters = comparison["clusters"]
    tau = data(clusters, "tau")
    dimension = int(comparison.attrs["dimension"])
    large = "%d largest clusters of n \u2265 %d" % (clusters.attrs["largest_count"], clusters.attrs["minimum_size"])
    for name, style, label in (("largest_local_packing", "o-", "largest cluster"),
                               ("large_clusters_local_packing", "s-", large),
                               ("mean_local_packing", ".-", "all particles (mean)"),
                               ("local_packing_p90", "^-", "all particles (90th percentile)")):
        y = data(clusters, name)
        if y is None:
            continue
        shown = (tau > 0) & (y >= 0)
        ax.plot(tau[shown], y[shown], style, ms=3, label=label)
    ax.axhline(comparison.attrs["packing_fraction"], color="k", lw=0.8, ls=":", label=r"mean $\nu$")
    close = np.pi / (2 * np.sqrt(3)) if dimension == 2 else np.pi / (3 * np.sqrt(2))
    ax.axhline(close, color="grey", lw=0.8, ls="--", label="hexagonal" if dimension == 2 else "fcc")
    ax.set_xscale("log")
    ax.set_xlabel(r"$\tau$")
    ax.set_ylabel("local packing fraction (shell %.3g-%.3g d)" % (clusters.attrs["packing_inner_radius"], clusters.attrs["packing_radius"]))
    ax.legend(fontsize=7)
    ax.set_title("cluster density")


def panel_gyration(ax, clusters):
    names = sorted(k for k in clusters.groups if k.isdigit())
    chosen = pick(len(names), 4)
    colours = plt.cm.viridis(np.linspace(0, 1, max(2, len(chosen))))
    minimum = clusters.attrs["minimum_size"]
    for colour, index in zip(colours, chosen):
        g = clusters[names[index]]
        size, radius = data(g, "shape_size"), data(g, "radius_of_gyration")
        if size is None or len(size) == 0:
            continue
        d_f = g.attrs["fractal_dimension"]
        label = r"$\tau$ = %.3g" % g.attrs["tau"] + (", $d_f$ = %.2f" % d_f if d_f > 0 else "")
        wraps = data(g, "percolating") > 0
        ax.scatter(size[~wraps], np.maximum(radius[~wraps], 1e-2), s=6, color=colour, label=label)
        if np.any(wraps):  # joined to its own periodic image: R_g of a spanning tree, not fitted
            ax.scatter(size[wraps], radius[wraps], s=30, marker="x", color=colour, label="percolating")
        fit_size, fit_radius = fitted_clusters(g, minimum)
        if d_f > 0 and len(fit_size) > 0:
            n = np.array([fit_size.min(), fit_size.max()])
            offset = np.mean(np.log(fit_radius) - np.log(fit_size) / d_f)
            ax.plot(n, np.exp(offset) * n ** (1 / d_f), color=colour, lw=1.2)
    log_axes_or_note(ax, "no cluster of 2 or more particles", y=True)
    ax.set_xlabel(r"cluster size $n$")
    ax.set_ylabel(r"radius of gyration $R_g$ (d)")
    ax.legend(fontsize=7)
    ax.set_title(r"$R_g \sim n^{1/d_f}$ (lines: fits over $n \geq$ %d)" % minimum)


def panel_fractal_dimension(ax, comparison):
    clusters = comparison["clusters"]
    tau, d_f = data(clusters, "tau"), data(clusters, "fractal_dimension")
    shown = (tau > 0) & (d_f > 0)
    if np.any(shown):
        ax.plot(tau[shown], d_f[shown], "o-", ms=3)
    log_axes_or_note(ax, "not fitted:\nfewer than 3 size bins\nof clusters of $\\geq$ %d" % clusters.attrs["minimum_size"])
    ax.axhline(int(comparison.attrs["dimension"]), color="grey", lw=0.8, ls="--", label="compact")
    ax.axhline(1.0, color="grey", lw=0.8, ls=":", label="chain (1)")
    ax.set_xlabel(r"$\tau$")
    ax.set_ylabel(r"fractal dimension $d_f$")
    ax.legend(fontsize=7)
    ax.set_title("cluster compactness")


def figure_cluster_shapes(comparison):
    """Local packing fraction of the clusters against tau, R_g against cluster size with the
    fitted fractal dimension, d_f against tau (the paper's three-potentials figure: attractive
    clusters denser, repulsive more dilute). None for a file without them."""
    if "largest_local_packing" not in comparison["clusters"]:
        return None
    fig, axes = plt.subplots(1, 3, figsize=(15, 4))
    panel_cluster_packing(axes[0], comparison)
    panel_gyration(axes[1], comparison["clusters"])
    panel_fractal_dimension(axes[2], comparison)
    return embed(fig)


def figure_energy(comparison):
    """Kinetic and potential energy per particle, and the compressibility p/(n T_g) against
    the homogeneous hard-core gas, against tau; the kinetic-energy bump marked."""
    if "energy" not in comparison or len(data(comparison["energy"], "tau")) == 0:
        return None
    energy = comparison["energy"]
    particles = float(comparison.attrs["particles"])
    tau = data(energy, "tau")
    keep = tau > 0
    fig, axes = plt.subplots(1, 3, figsize=(15, 4))
    kinetic = data(energy, "kinetic_energy") / particles
    axes[0].plot(tau[keep], kinetic[keep], ".-", ms=3, label="particles")
    axes[0].plot(tau[keep], kinetic[0] / (1 + tau[keep]) ** 2, "k-", lw=0.8, label="Haff")
    if energy.attrs["bump_found"]:
        for name, marker in (("bump_onset_tau", "v"), ("bump_peak_tau", "^")):
            at = np.argmin(np.abs(tau - energy.attrs[name]))
            axes[0].plot(tau[at], kinetic[at], marker, color="C3", ms=8)
    axes[0].set_title("kinetic energy: bump height %.3g%s" % (energy.attrs["bump_height"], " (found)" if energy.attrs["bump_found"] else ""))
    axes[0].set_yscale("log")
    axes[0].set_ylabel(r"$E_{\rm kin}/N$ ($T_0$)")
    potential = data(energy, "potential_energy") / particles
    axes[1].plot(tau[keep], potential[keep], ".-", ms=3)
    axes[1].axhline(0.0, color="k", lw=0.6)
    axes[1].set_ylabel(r"$E_{\rm pot}/N$ ($T_0$)")
    axes[1].set_title("potential energy (< 0: pairs inside wells)")
    axes[1].ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
    z_tau, z = compressibility(energy)
    axes[2].plot(z_tau, z, ".-", ms=3, label="particles (virial)")
    axes[2].axhline(energy.attrs["hard_core_compressibility"], color="k", ls="--", lw=0.8, label="homogeneous hard core")
    axes[2].set_ylabel(r"$p/(n T_g)$")
    axes[2].set_title("pressure")
    axes[2].legend(fontsize=8)
    axes[0].legend(fontsize=8)
    for ax in axes:
        ax.set_xscale("log")
        ax.set_xlabel(r"$\tau$")
    return embed(fig)


def figure_snapshots(snapshots, dimension):
    chosen = pick(len(snapshots), 4)
    fig, axes = plt.subplots(1, len(chosen), figsize=(4 * len(chosen), 4.2), squeeze=False)
    norm = LogNorm(vmin=0.1, vmax=10.0)
    for ax, index in zip(axes[0], chosen):
        snapshot = snapshots[index]
        box_side = snapshot.box.side
        position = np.mod(snapshot.position, box_side)
        velocity = snapshot.velocity
        energy = (velocity ** 2).sum(axis=1)
        relative = np.clip(energy / max(energy.mean(), 1e-300), 1e-3, 1e3)
        # Marker area ~ one diameter at the figure's scale (2D); small dots for 3D projections.
        size = (72.0 * 4.0 / box_side) ** 2 if dimension == 2 else 1.0
        ax.scatter(position[:, 0], position[:, 1], c=relative, s=max(size, 0.3), cmap=ENERGY_COLOURS, norm=norm, linewidths=0)
        ax.set_xlim(0, box_side)
        ax.set_ylim(0, box_side)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(r"$\tau$ = %.3g, $T_g$ = %.3g" % (snapshot.tau, energy.mean() / dimension), fontsize=9)
    mappable = plt.cm.ScalarMappable(norm=norm, cmap=ENERGY_COLOURS)
    fig.colorbar(mappable, ax=axes[0].tolist(), fraction=0.02, label=r"$v^2 / \langle v^2 \rangle$ (blue slow, yellow average, red fast)")
    if dimension == 3:
        fig.suptitle("3D: projection on the x-y plane")
    return embed(fig)


def figure_classification(comparison):
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for name, style, label in (("classification", "o-", "particles"), ("hydro_classification", "s--", "hydro")):
        if name not in comparison:
            continue
        g = comparison[name]
        tau = data(g, "tau")
        states = strings(data(g, "state"))
        keep = tau > 0
        axes[0].plot(tau[keep], np.array([STATE_LEVEL[s] for s in states])[keep], style, ms=4, drawstyle="steps-post", label=label + " (sample)", alpha=0.5)
        persistent = np.array([STATE_LEVEL.get(s, np.nan) for s in strings(data(g, "persistent_state"))])
        axes[0].plot(tau[keep], persistent[keep], "-", lw=2.5, drawstyle="steps-post", label="%s persistent: %s" % (label, g.attrs["state_sequence"]))
        if name == "hydro_classification":
            axes[1].plot(tau[keep], data(g, "density_growth")[keep], "s--", ms=3, label=r"hydro $S/S(0)$")
            axes[1].plot(tau[keep], data(g, "shear_growth")[keep], "v--", ms=3, label=r"hydro $S_T/S_T(0)$")
        if name == "classification":
            axes[1].plot(tau[keep], data(g, "density_enhancement")[keep], "o-", ms=3, label=r"$S/S_{\rm hom}$ (|n| $\leq$ 2)")
            axes[1].plot(tau[keep], data(g, "shear_enhancement")[keep], "^-", ms=3, label=r"$S_T$ (|n| $\leq$ 2)")
            axes[1].plot(tau[keep], data(g, "band_anisotropy")[keep], "x-", ms=3, label="band anisotropy")
            axes[1].axhline(g.attrs["cluster_threshold"], color="C0", ls=":", lw=0.8)
            axes[1].axhline(g.attrs["shear_threshold"], color="C1", ls="--", lw=0.8)
            axes[1].axhline(g.attrs["band_threshold"], color="C2", ls=":", lw=0.8)
    axes[0].set_yticks(list(STATE_LEVEL.values()))
    axes[0].set_yticklabels(list(STATE_LEVEL.keys()))
    axes[0].legend(fontsize=8)
    axes[0].set_title("state over time (thick: persistent, over >= %.3g decade of tau)" % comparison["classification"].attrs["persistence_decades"])
    axes[1].set_xscale("log")
    axes[1].set_yscale("log")
    axes[1].set_xlabel(r"$\tau$")
    axes[1].legend(fontsize=8)
    axes[1].set_title("measured numbers behind the decision (hydro: growth over the first sample; thresholds dotted)")
    return embed(fig)


def fmt_tau(value):
    return "not reached" if value < 0 else "%.3g" % value


def cluster_shape_caption(clusters):
    last = data(clusters, "fractal_dimension")[-1]
    return ("Local packing fraction of a particle: the fraction of the shell %.3g-%.3g d around its centre covered by the others (the shell "
            "leaves out the particle and its depletion layer; a dilute gas reads &nu;, inside a hexagonal / fcc packing 0.9069 / 0.7405). R<sub>g</sub> of each cluster "
            "from its centres unwrapped through its contacts; clusters joined to their own periodic image are left out of the fit; "
            "d<sub>f</sub> fitted over logarithmic size bins of the clusters of &ge; %d particles. Last snapshot: d<sub>f</sub> = %s over n = %.0f-%.0f."
            % (clusters.attrs["packing_inner_radius"], clusters.attrs["packing_radius"], clusters.attrs["minimum_size"], "%.2f" % last if last > 0 else "not fitted",
               data(clusters, "fractal_minimum_size")[-1], data(clusters, "fractal_maximum_size")[-1]))


def energy_caption(energy):
    return ("Of the particles (particles.h5 /timeseries). Kinetic-energy bump: %s (height E(peak)/E(preceding minimum) = %.3g, "
            "threshold 1 + %.3g, after &tau; = %.3g; onset &tau; = %s, peak &tau; = %s). Pressure: the virial pressure over n T<sub>g</sub> "
            "(both averaged over the time since the previous sample; T<sub>g</sub> as the geometric mean at its ends, exact for Haff's law), "
            "against the homogeneous hard-core gas 1 + 2<sup>D-2</sup>(1+r)&nu;g(&nu;) = %.4g."
            % ("found" if energy.attrs["bump_found"] else "none", energy.attrs["bump_height"], energy.attrs["bump_minimum_rise"],
               energy.attrs["bump_after_tau"], fmt_tau(energy.attrs["bump_onset_tau"]), fmt_tau(energy.attrs["bump_peak_tau"]),
               energy.attrs["hard_core_compressibility"]))


def main(run_dir):
    run = freecool.load(run_dir)
    comparison, particles, stability = run.comparison, run.particles, run.stability
    if comparison is None:
        sys.exit("make_report.py: %s holds no comparison.h5" % run_dir)
    case_text = comparison.case_text
    dimension = comparison.box.dimension

    sections = []
    sections.append(("Cooling: T/T<sub>Haff</sub> vs &tau;", figure_cooling(comparison),
                     "Particles (event-driven), hydro (started from the coarse-grained particle state at &tau; = 0) and the mean-field theory. "
                     "Maximal relative deviation from the particles while they are homogeneous (&tau; &le; %.3g): hydro %.3g (compared up to &tau; = %.3g), "
                     "theory %.3g (up to &tau; = %.3g); -1 = fewer than two samples to compare."
                     % (comparison["cooling"].attrs["homogeneous_until_tau"], comparison["cooling"].attrs["hydro_max_relative_deviation"],
                        comparison["cooling"].attrs.get("hydro_compared_until_tau", 0.0),
                        comparison["cooling"].attrs["theory_max_relative_deviation"],
                        comparison["cooling"].attrs.get("theory_compared_until_tau", 0.0))))
    sections.append(("Kurtosis", figure_kurtosis(comparison),
                     "Both kinds are plotted and labelled: speed kurtosis (Maxwell 3.2451 in 2D, 3.1082 in 3D; the paper's 3.108) and component kurtosis (Maxwell 3)."))
    sections.append(("Density and shear modes", figure_modes(comparison),
                     "S(k) = |&rho;<sub>k</sub>|&sup2;/N and S<sub>T</sub> = |j<sub>&perp;,k</sub>|&sup2;/((D-1) N T) averaged over |n| = 1; 1 is the thermal level. "
                     "Linear: the particles' values at &tau; = 0 amplified by exp(2&int;&lambda; dC) of stability/linear.hpp along the mean-field cooling."))
    sections.append(("Cluster-size distributions", figure_clusters(comparison),
                     "Clusters: centres closer than %.3g d (minimum image), connected by union-find." % comparison["clusters"].attrs["contact_distance"]))
    shapes = figure_cluster_shapes(comparison)
    if shapes is not None:
        sections.append(("Cluster density and compactness", shapes, cluster_shape_caption(comparison["clusters"])))
    energies = figure_energy(comparison)
    if energies is not None:
        sections.append(("Energies and pressure", energies, energy_caption(comparison["energy"])))
    if particles is not None and particles.snapshots:
        sections.append(("Snapshots coloured by kinetic energy", figure_snapshots(particles.snapshots, dimension), ""))
    sections.append(("State classification", figure_classification(comparison),
                     html.escape(comparison["classification"].attrs["rule"])))

    onset = comparison["onset"]
    rows = "".join("<tr><td>%s</td><td>%s</td><td>%s</td><td>%s</td></tr>" % (kind, fmt_tau(p), fmt_tau(m), fmt_tau(h))
                   for kind, p, m, h in zip(strings(data(onset, "kind")), data(onset, "predicted_tau"), data(onset, "particles_tau"), data(onset, "hydro_tau")))
    table = ("<table><tr><th>instability</th><th>predicted (linear)</th><th>particles</th><th>hydro</th></tr>%s</table><p>%s</p>"
             % (rows, html.escape(onset.attrs["definition"])))
    critical = ""
    if stability is not None and "critical" in stability:
        attrs = stability.critical
        items = "".join("<tr><td>%s</td><td>%s</td></tr>" % (html.escape(k), html.escape(str(attrs[k]))) for k in sorted(attrs.keys()))
        critical = "<h2>Stability (stability.h5 /critical)</h2><table>%s</table>" % items

    classification = comparison["classification"]
    state_rows = "".join(
        "<tr><td>%.4g</td><td>%s</td><td>%s</td><td>%.3g</td><td>%.3g</td><td>%.3g</td><td>%.3g</td></tr>" % row
        for row in zip(data(classification, "tau"), strings(data(classification, "state")), strings(data(classification, "persistent_state")),
                       data(classification, "density_enhancement"), data(classification, "shear_enhancement"),
                       data(classification, "band_anisotropy"), data(classification, "shear_energy_fraction")))
    lines = "; ".join("T<sub>g</sub> &lt; %.3g: %s" % (t, s) + (" (&tau; = %.3g)" % tau if tau >= 0 else " (not reached)")
                      for t, s, tau in zip(data(classification, "temperature_lines/granular_temperature"),
                                           strings(data(classification, "temperature_lines/state")),
                                           data(classification, "temperature_lines/crossing_tau")))

    body = ["<h1>freecool compare: %s</h1>" % html.escape(os.path.basename(os.path.abspath(run_dir))),
            "<p>States (particles, each holding over &ge; %.3g decade of &tau;): <b>%s</b>, final state <b>%s</b>; at the T<sub>g</sub> lines: %s. "
            "freecool %s, created %s.</p>"
            % (classification.attrs["persistence_decades"], html.escape(comparison.attrs["state_sequence"]), comparison.attrs["final_state"], lines,
               comparison.attrs.get("freecool_version", "?"), comparison.attrs.get("created", "?"))]
    for title, image, caption in sections:
        body.append("<h2>%s</h2>%s<p>%s</p>" % (title, image, caption))
    body.append("<h2>Onset times (&tau;)</h2>" + table)
    body.append(critical)
    body.append("<h2>Classification, sample by sample</h2><table><tr><th>&tau;</th><th>state</th><th>persistent</th><th>S/S<sub>hom</sub></th>"
                "<th>S<sub>T</sub></th><th>band anisotropy</th><th>shear energy fraction</th></tr>%s</table>" % state_rows)
    body.append("<h2>Case</h2><pre>%s</pre>" % html.escape(case_text))
    page = ("<!DOCTYPE html><html><head><meta charset='utf-8'><title>freecool report</title><style>"
            "body{font-family:sans-serif;max-width:1150px;margin:auto;padding:1em}table{border-collapse:collapse}"
            "td,th{border:1px solid #bbb;padding:2px 8px;text-align:right}img{max-width:100%%}pre{background:#f4f4f4;padding:0.5em}"
            "</style></head><body>%s</body></html>" % "\n".join(body))
    out_dir = os.path.join(run_dir, "report")
    os.makedirs(out_dir, exist_ok=True)
    write_page(os.path.join(out_dir, "index.html"), page)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
