#!/usr/bin/python3
"""Self-contained HTML report of one `freecool compare` run (figures embedded as base64 PNG,
readable offline). Reads RUN_DIR/{comparison,particles,stability}.h5 with the freecool Python
package (freecool.load; names of docs/interface.md) and writes RUN_DIR/report/index.html.

Figures follow the reference paper (Gonzalez, Thornton, Luding): T/T_Haff vs tau, kurtosis vs
1/Gamma, S(k_min, t) and shear-mode energy (particles vs hydro vs linear theory), cumulative
cluster-size distributions (plain and normalised by the largest cluster), snapshots coloured by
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
from report_common import embed, strings, write_page  # noqa: E402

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
