#!/usr/bin/python3
"""The reference paper's two phase diagrams from a `freecool sweep` (OUT/sweep.h5):
  (1) r-phi plane: each point marked by its final persistent state (HC, CL, SS, SB; with
      several seeds per grid point, the most probable one and its probability), a point whose
      states went through a transient structure (e.g. HC>CL>HC) ringed and labelled with its
      sequence, with the transition lines phi_c = Gamma*_c(r) T_g for the sweep's temperatures
      (paper fig. "phase"); and one panel per temperature line with the state of each point
      when its T_g first fell below that line, beside that line alone;
  (2) r-Gamma* plane: the invariant lines Gamma*_c(r) for each given r_c (paper fig. "phase2"),
      with every point's path Gamma*(t) = phi / T_g(t) coloured by its persistent state.
  (3) with the hydro (sweep key hydro = true, or the hydro alone: particle_runs = false): the
      r-phi plane of the hydro's final persistent states (growth against the first sample),
      and, when the particles ran too or another sweep's sweep.h5 of the particles is given
      (--compare-with), the two side by side with a map of where they agree: where continuum
      theory with psi holds and where it fails.
States and their persistence: comparisons/state_history.hpp. Writes phase_diagram_r_phi.png,
phase_diagram_temperatures.png, phase_diagram_r_gamma.png, sweep_cooling_kurtosis.png (with
particles), phase_diagram_hydro.png and phase_diagram_agreement.png (with hydro) and
phase_diagram.html (figures embedded, readable offline) beside the sweep file. Reads the files
with the freecool Python package.

Usage: PYTHON phase_diagram.py OUT [SWEEP_FILE] [--compare-with PARTICLE_SWEEP_FILE]
(SWEEP_FILE: default OUT/sweep.h5, e.g. a reclassification written by `freecool sweep
--collect --result FILE`; PARTICLE_SWEEP_FILE: the sweep.h5 of a particle sweep over the same
grid, for the agreement map of a hydro-only sweep; with the freecool package importable:
`freecool sweep` runs it so; by hand, PYTHONPATH=python/ from the source tree, or an installed
freecool)
"""
import html
import os
import sys

import freecool
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from report_common import compressibility, embed, strings, write_page  # noqa: E402

STATE_STYLE = {"HC": ("o", "#2c7bb6"), "CL": ("s", "#d7191c"), "SS": ("^", "#fdae61"), "SB": ("D", "#7b3294"), "none": ("x", "#999999")}
LINE_COLOURS = ["#d7191c", "#1a9641", "#2b83ba", "#fdae61", "#7b3294"]
PHI_CUTOFF = 1e-6  # the paper cuts the log axis at |phi| = 1e-6 and puts phi = 0 on the axis


def save(fig, path):
    return embed(fig, alt="phase diagram", also_save=path)


def diagram_states(sweep):
    """(r, phi, state, label, transient) of each marker: every point with its final state (and
    its sequence when it had a transient), or with several seeds per grid point each grid point
    with its most probable final state, that state's probability and the fraction of
    realisations with a transient."""
    if "grid" in sweep and np.max(np.asarray(sweep["grid"]["realisations"])) > 1:
        grid = sweep["grid"]
        states = strings(grid["most_probable_state"])
        transient = np.asarray(grid["transient_fraction"])
        labels = ["%s %.2g" % (s, grid["probability_" + s][i]) if s != "none" else s for i, s in enumerate(states)]
        labels = [label + (", transient %.2g" % t if t > 0 else "") for label, t in zip(labels, transient)]
        return np.asarray(grid["restitution"]), np.asarray(grid["phi"]), states, labels, transient > 0
    points = sweep["points"]
    states = strings(points["final_state"])
    transient = np.asarray(points["transient"]) > 0
    labels = [q if t else "" for q, t in zip(strings(points["state_sequence"]), transient)]
    return np.asarray(points["restitution"]), np.asarray(points["phi"]), states, labels, transient


def temperature_states(sweep, line):
    """(r, phi, state) of each marker at temperature line `line`: the state of every point when
    its T_g first fell below the line ("none": not reached), or the most probable over seeds."""
    if "grid" in sweep and np.max(np.asarray(sweep["grid"]["realisations"])) > 1:
        grid = sweep["grid"]
        at = grid["at_temperature/%02d" % line]
        return np.asarray(grid["restitution"]), np.asarray(grid["phi"]), strings(at["most_probable_state"])
    points = sweep["points"]
    states = []
    for name in strings(points["name"]):
        group = points.groups.get(name)
        states.append(strings(group["temperature_lines/state"])[line] if group is not None else "none")
    return np.asarray(points["restitution"]), np.asarray(points["phi"]), states


def draw_lines(ax, sweep, rows):
    lines = sweep["lines/r_phi"]
    temperatures = np.asarray(sweep["lines/temperatures"])
    for sign in ("shoulder", "well"):
        if sign not in lines:
            continue
        g = lines[sign]
        rr = np.asarray(g["restitution"])
        phis = np.asarray(g["phi"])
        for row in rows:
            label = r"$T_g = 10^{%d}$" % round(np.log10(temperatures[row])) if sign == "shoulder" else None
            keep = np.abs(phis[row]) >= PHI_CUTOFF
            ax.plot(phis[row][keep], rr[keep], color=LINE_COLOURS[row % len(LINE_COLOURS)], label=label)


def draw_states(ax, r, phi, states, size=60):
    for state, (marker, colour) in STATE_STYLE.items():
        chosen = [i for i, s in enumerate(states) if s == state]
        if chosen:
            edges = {} if marker == "x" else {"edgecolors": "k"}  # "x" has no face to edge
            ax.scatter(phi[chosen], r[chosen], marker=marker, c=colour, s=size, label=state, zorder=3, **edges)


def phi_axes(ax):
    ax.set_xscale("symlog", linthresh=PHI_CUTOFF)
    ax.axvline(0.0, color="k", lw=0.6)
    ax.set_xlabel(r"$\phi$ (step height / $T_0$; $<0$ well, $>0$ shoulder)")
    ax.set_ylabel(r"restitution $r$")


def r_phi_diagram(sweep, out_dir):
    r, phi, states, labels, transient = diagram_states(sweep)
    fig, ax = plt.subplots(figsize=(7, 5))
    draw_lines(ax, sweep, range(len(np.asarray(sweep["lines/temperatures"]))))
    draw_states(ax, r, phi, states)
    if np.any(transient):
        ax.scatter(phi[transient], r[transient], marker="o", s=220, facecolors="none", edgecolors="#333333",
                   linewidths=1.2, label="transient (e.g. HC>CL>HC)", zorder=2)
    for x, y, s in zip(phi, r, labels):
        if s:
            ax.annotate(s, (x, y), textcoords="offset points", xytext=(-12, -14), fontsize=6)
    phi_axes(ax)
    ax.set_title(r"r-$\phi$ phase diagram: final persistent states, lines $\phi_c = \Gamma^*_c T_g$ for $r_c$ = %.4g"
                 % sweep["lines/r_phi"].attrs["critical_restitution"], fontsize=9)
    ax.legend(fontsize=8, loc="lower left")
    return save(fig, os.path.join(out_dir, "phase_diagram_r_phi.png"))


def temperature_diagrams(sweep, out_dir):
    """One r-phi panel per temperature line: the states when T_g first fell below it, beside
    that line: the paper's diagram read at each of its times."""
    temperatures = np.asarray(sweep["lines/temperatures"])
    if len(temperatures) == 0:
        return ""
    fig, axes = plt.subplots(1, len(temperatures), figsize=(5 * len(temperatures), 4.5), squeeze=False, sharex=True, sharey=True)
    for line, ax in enumerate(axes[0]):
        r, phi, states = temperature_states(sweep, line)
        draw_lines(ax, sweep, [line])
        draw_states(ax, r, phi, states, size=45)
        phi_axes(ax)
        ax.set_title(r"state when $T_g$ first < %.3g (x: not reached)" % temperatures[line], fontsize=9)
        ax.legend(fontsize=7, loc="lower left")
    return save(fig, os.path.join(out_dir, "phase_diagram_temperatures.png"))


def r_gamma_diagram(sweep, out_dir):
    fig, ax = plt.subplots(figsize=(7, 5))
    group = sweep["lines/r_gamma"].groups if "lines/r_gamma" in sweep else {}
    for index, name in enumerate(sorted(group)):
        g = group[name]
        colour = LINE_COLOURS[index % len(LINE_COLOURS)]
        for sign in ("shoulder", "well"):
            if sign in g:
                ax.plot(np.asarray(g[sign]["restitution"]), np.asarray(g[sign]["gamma_star"]), color=colour,
                        label=r"$r_c$ = %.3g" % g.attrs["critical_restitution"] if sign == "shoulder" else None)
    points = sweep["points"]
    seen = set()
    for name in strings(points["name"]):
        if name not in points.groups:
            continue
        g = points.groups[name]
        phi = g.attrs["phi"]
        if phi == 0.0:
            continue  # Gamma* = 0 at every time
        gamma = phi / np.maximum(np.asarray(g["granular_temperature"]), 1e-300)
        r = np.full_like(gamma, g.attrs["restitution"])
        labels = strings(g["persistent_state"])
        ax.plot(r, gamma, color="#bbbbbb", lw=0.8, zorder=1)
        for state, (marker, colour) in STATE_STYLE.items():
            chosen = [i for i, s in enumerate(labels) if s == state]
            if chosen:
                ax.scatter(r[chosen], gamma[chosen], marker=marker, c=colour, s=18, zorder=2,
                           label=state if state not in seen else None)
                seen.add(state)
    ax.set_yscale("symlog", linthresh=1e-3)
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel(r"restitution $r$")
    ax.set_ylabel(r"$\Gamma^* = \phi / T_g$")
    ax.set_title(r"r-$\Gamma^*$ phase diagram: lines for given $r_c$, paths of the sweep points (persistent states)", fontsize=9)
    ax.legend(fontsize=8)
    return save(fig, os.path.join(out_dir, "phase_diagram_r_gamma.png"))


def has_particles(sweep):
    return int(sweep.attrs.get("particle_runs", 1)) == 1


def has_hydro(sweep):
    return "points" in sweep and "hydro_final_state" in sweep["points"]


def final_states(sweep, engine):
    """{(r, phi): state} of one engine ("particles" or "hydro"): each point's final persistent
    state, or with several seeds per grid point the most probable one over them."""
    if np.max(np.asarray(sweep["grid"]["realisations"])) > 1:
        grid = sweep["grid"]
        states = strings((grid["hydro"] if engine == "hydro" else grid)["most_probable_state"])
        r, phi = np.asarray(grid["restitution"]), np.asarray(grid["phi"])
    else:
        points = sweep["points"]
        states = strings(points["hydro_final_state" if engine == "hydro" else "final_state"])
        r, phi = np.asarray(points["restitution"]), np.asarray(points["phi"])
    return {(round(float(a), 9), round(float(b), 12)): st for a, b, st in zip(r, phi, states)}


def state_panel(ax, sweep, states, title):
    keys = sorted(states)
    r = np.array([k[0] for k in keys])
    phi = np.array([k[1] for k in keys])
    draw_lines(ax, sweep, range(len(np.asarray(sweep["lines/temperatures"]))))
    draw_states(ax, r, phi, [states[k] for k in keys], size=45)
    phi_axes(ax)
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7, loc="lower left")


def hydro_diagram(sweep, out_dir):
    """The r-phi plane of the hydro's final persistent states (its growth over the first sample)."""
    fig, ax = plt.subplots(figsize=(7, 5))
    state_panel(ax, sweep, final_states(sweep, "hydro"),
                r"hydro: final persistent states (growth against the first sample; x: none)")
    return save(fig, os.path.join(out_dir, "phase_diagram_hydro.png"))


def agreement_diagram(hydro_sweep, particle_sweep, out_dir):
    """Particles, hydro, and where their final states agree, at the (r, phi) both hold; returns
    the figure and (agreeing, compared) counts."""
    hydro, particles = final_states(hydro_sweep, "hydro"), final_states(particle_sweep, "particles")
    common = sorted(k for k in hydro if k in particles and "none" not in (hydro[k], particles[k]))
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.8), sharex=True, sharey=True)
    state_panel(axes[0], hydro_sweep, {k: particles[k] for k in common}, "particles: final persistent states")
    state_panel(axes[1], hydro_sweep, {k: hydro[k] for k in common}, "hydro: final persistent states")
    same = [k for k in common if hydro[k] == particles[k]]
    differ = [k for k in common if hydro[k] != particles[k]]
    ax = axes[2]
    draw_lines(ax, hydro_sweep, range(len(np.asarray(hydro_sweep["lines/temperatures"]))))
    for chosen, marker, colour, label in ((same, "o", "#1a9641", "same state"), (differ, "X", "#d7191c", "different")):
        if chosen:
            ax.scatter([k[1] for k in chosen], [k[0] for k in chosen], marker=marker, c=colour, s=70,
                       edgecolors="k", label=label, zorder=3)
    for k in differ:
        ax.annotate("%s/%s" % (particles[k], hydro[k]), (k[1], k[0]), textcoords="offset points",
                    xytext=(-12, -14), fontsize=6)
    phi_axes(ax)
    ax.set_title("agreement: %d of %d points (labels: particles/hydro)" % (len(same), len(common)), fontsize=9)
    ax.legend(fontsize=7, loc="lower left")
    return save(fig, os.path.join(out_dir, "phase_diagram_agreement.png")), (len(same), len(common))


def hydro_section(sweep, figure_dir, compare_with):
    """The hydro's diagram and, with particles here or in `compare_with`, the agreement map."""
    if not has_hydro(sweep):
        return ""
    parts = ["<h2>The hydro</h2>", hydro_diagram(sweep, figure_dir)]
    # A sweep.h5 under any name (e.g. the shipped docs/paper/phase-diagram.h5).
    particle_sweep = freecool.SweepResult(compare_with) if compare_with else (sweep if has_particles(sweep) else None)
    if particle_sweep is not None:
        figure, (same, compared) = agreement_diagram(sweep, particle_sweep, figure_dir)
        parts += ["<h2>Hydro against the particles</h2><p>Final persistent states agree at %d of %d points "
                  "classified by both%s.</p>" % (same, compared, " (particles: %s)" % html.escape(compare_with)
                                                 if compare_with else ""), figure]
    return "".join(parts)


def point_label(group):
    return r"r=%.3g, $\phi$=%.3g, $\omega$=%.3g" % (group.attrs["restitution"], group.attrs["phi"], group.attrs.get("width", 1.5))


def overlays(sweep, out_dir, figure_dir):
    """T/T_Haff vs tau and kurtosis vs 1/Gamma of every point, overlaid like the paper's
    cooling (coolingAtt, cooling2and3d, denseCoolingW) and kurtosis (gammaKurtosisAtt/Rep) figures."""
    points = sweep["points"]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    drawn = 0
    for index, name in enumerate(strings(points["name"])):
        path = os.path.join(out_dir, "points", name, "comparison.h5")
        if name not in points.groups or not os.path.exists(path):
            continue
        comparison = freecool.read_result(path)
        colour = plt.cm.tab10(index % 10)
        cooling = comparison.cooling
        tau, q = np.asarray(cooling["particles_tau"]), np.asarray(cooling["particles_q_haff"])
        keep = tau > 0
        axes[0].plot(tau[keep], q[keep], ".-", ms=3, color=colour, label=point_label(points.groups[name]))
        ttau, tq = np.asarray(cooling["theory_tau"]), np.asarray(cooling["theory_q_haff"])
        axes[0].plot(ttau[ttau > 0], tq[ttau > 0], "--", lw=0.8, color=colour)
        kurtosis = comparison.kurtosis
        if "inverse_gamma" in kurtosis and "speed" in kurtosis:
            x, y = np.asarray(kurtosis["inverse_gamma"]), np.asarray(kurtosis["speed"])
            axes[1].plot(x[x > 0], y[x > 0], ".-", ms=3, color=colour, label=point_label(points.groups[name]))
        drawn += 1
    if drawn == 0:
        plt.close(fig)
        return ""
    axes[0].axhline(1.0, color="k", lw=0.8)
    axes[0].set_xscale("log")
    axes[0].set_xlabel(r"$\tau$")
    axes[0].set_ylabel(r"$T_g/T_{\rm Haff}$ (particles; dashed: mean-field theory)")
    axes[1].set_xscale("log")
    axes[1].invert_xaxis()
    axes[1].set_xlabel(r"$1/\Gamma = T_g/|\phi|$")
    axes[1].set_ylabel(r"speed kurtosis $\mu_4/\mu_2^2$")
    annotate_collapse(axes[1], sweep)
    for ax in axes:
        ax.legend(fontsize=7)
    return save(fig, os.path.join(figure_dir, "sweep_cooling_kurtosis.png"))


def point_comparisons(sweep, out_dir):
    """(index, name, point Table, comparison.h5) of every finished point."""
    points = sweep["points"]
    for index, name in enumerate(strings(points["name"])):
        path = os.path.join(out_dir, "points", name, "comparison.h5")
        if name in points.groups and os.path.exists(path):
            yield index, name, points.groups[name], freecool.read_result(path)


def bump_families(sweep):
    """{(r, phi, N, nu, D): [(width, height, found), ...]} over the finished points with a
    measured bump, seeds averaged (height: mean; found: the fraction of seeds)."""
    points = sweep["points"]
    if "bump_height" not in points:
        return {}
    collected = {}
    for i, height in enumerate(np.asarray(points["bump_height"])):
        if height < 0:
            continue
        key = tuple(float(points[k][i]) for k in ("restitution", "phi", "particles", "packing_fraction", "dimension"))
        collected.setdefault(key, {}).setdefault(float(points["width"][i]), []).append((height, float(points["bump_found"][i])))
    return {key: [(w, np.mean([h for h, _ in v]), np.mean([f for _, f in v])) for w, v in sorted(widths.items())]
            for key, widths in collected.items() if len(widths) >= 2}


def onset_width(rows, minimum_rise):
    """The width at which the bump appears: height - 1 interpolated linearly to minimum_rise
    between the last width without a bump and the first with one; None when not bracketed."""
    for (w0, h0, f0), (w1, h1, f1) in zip(rows, rows[1:]):
        if f0 < 0.5 <= f1:
            return w0 + (w1 - w0) * (1 + minimum_rise - h0) / (h1 - h0) if h1 > h0 else w1
    return None


def bump_against_width(sweep, figure_dir):
    """Height of the kinetic-energy bump against the well width (paper fig. denseCoolingW: the
    cooling turns from monotone to peaked at omega_p ~ 2.25). '' when the widths do not vary."""
    families = bump_families(sweep)
    if not families:
        return "", ""
    minimum_rise = sweep["points"].attrs.get("bump_minimum_rise", 0.05)
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    notes = []
    for index, (key, rows) in enumerate(sorted(families.items())):
        widths, heights, found = (np.array(c) for c in zip(*rows))
        colour = plt.cm.tab10(index % 10)
        label = r"r=%.3g, $\phi$=%.3g, N=%d" % (key[0], key[1], key[2])
        ax.plot(widths, heights - 1, "-", color=colour, label=label)
        ax.scatter(widths[found >= 0.5], heights[found >= 0.5] - 1, color=colour, s=40, zorder=3)
        ax.scatter(widths[found < 0.5], heights[found < 0.5] - 1, facecolors="none", edgecolors=colour, s=40, zorder=3)
        omega = onset_width(rows, minimum_rise)
        notes.append("%s: &omega;<sub>p</sub> = %s" % (html.escape(label.replace("$", "").replace("\\phi", "phi")), "%.3g" % omega if omega else "not bracketed"))
        if omega:
            ax.axvline(omega, color=colour, ls=":", lw=0.8)
    ax.axhline(minimum_rise, color="k", ls="--", lw=0.8, label="threshold")
    ax.axvline(2.25, color="grey", lw=0.8, label=r"paper $\omega_p \approx 2.25$")
    ax.set_xlabel(r"well width $\omega$ (d)")
    ax.set_ylabel(r"bump height $E_{\rm kin}$(peak)/$E_{\rm kin}$(preceding min) $- 1$")
    ax.set_title("kinetic-energy bump against the width (filled: found)")
    ax.legend(fontsize=7)
    return save(fig, os.path.join(figure_dir, "sweep_energy_bump.png")), "; ".join(notes)


def collapse_rows(sweep):
    """The /kurtosis_collapse families as dicts (empty without the group)."""
    if "kurtosis_collapse" not in sweep:
        return []
    g = sweep["kurtosis_collapse"]
    names = ("restitution", "phi_sign", "particles", "seed", "spread_inverse_gamma", "spread_tau", "ratio")
    return [dict(zip(names, values)) for values in zip(*(np.asarray(g[n]) for n in names))]


def annotate_collapse(ax, sweep):
    """The collapse measure of each phi family, written under the kurtosis overlay."""
    lines = []
    for row in collapse_rows(sweep):
        lines.append(r"r=%.3g %s: spread vs $1/\Gamma$ %.3g, vs $\tau$ %.3g, ratio %s"
                     % (row["restitution"], "wells" if row["phi_sign"] < 0 else "shoulders", row["spread_inverse_gamma"],
                        row["spread_tau"], "%.2g" % row["ratio"] if row["ratio"] >= 0 else "-"))
    if lines:  # below the axis label, clear of the curves and the legend
        ax.text(0.0, -0.16, "kurtosis collapse:\n" + "\n".join(lines), transform=ax.transAxes, va="top", fontsize=7)


def energy_overlays(sweep, out_dir, figure_dir):
    """Kinetic and potential energy per particle and p/(n T_g) of every point against tau."""
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
    drawn = 0
    for index, name, group, comparison in point_comparisons(sweep, out_dir):
        if "energy" not in comparison or len(np.asarray(comparison["energy"]["tau"])) == 0:
            continue
        energy = comparison["energy"]
        colour = plt.cm.tab10(index % 10)
        particles = float(comparison.attrs["particles"])
        tau = np.asarray(energy["tau"])
        keep = tau > 0
        axes[0].plot(tau[keep], np.asarray(energy["kinetic_energy"])[keep] / particles, ".-", ms=3, color=colour, label=point_label(group))
        axes[1].plot(tau[keep], np.asarray(energy["potential_energy"])[keep] / particles, ".-", ms=3, color=colour)
        axes[2].plot(*compressibility(energy), ".-", ms=3, color=colour)
        axes[2].axhline(energy.attrs["hard_core_compressibility"], color=colour, ls="--", lw=0.6)
        drawn += 1
    if drawn == 0:
        plt.close(fig)
        return ""
    axes[0].set_yscale("log")
    for ax, label in zip(axes, (r"$E_{\rm kin}/N$", r"$E_{\rm pot}/N$", r"$p/(n T_g)$ (dashed: homogeneous hard core)")):
        ax.set_xscale("log")
        ax.set_xlabel(r"$\tau$")
        ax.set_ylabel(label)
    axes[0].legend(fontsize=7)
    return save(fig, os.path.join(figure_dir, "sweep_energy_pressure.png"))


def collapse_table(sweep):
    """HTML table of the kurtosis collapse of each phi family ('' without families)."""
    rows = collapse_rows(sweep)
    if not rows:
        return ""
    cells = "".join("<tr><td>%.4g</td><td>%s</td><td>%d</td><td>%d</td><td>%.3g</td><td>%.3g</td><td>%s</td></tr>"
                    % (r["restitution"], "well" if r["phi_sign"] < 0 else "shoulder", r["particles"], r["seed"],
                       r["spread_inverse_gamma"], r["spread_tau"], "%.3g" % r["ratio"] if r["ratio"] >= 0 else "undefined")
                    for r in rows)
    return ("<h2>Kurtosis collapse against 1/&Gamma;</h2><p>%s</p><table><tr><th>r</th><th>sign of phi</th><th>N</th><th>seed</th>"
            "<th>spread vs 1/&Gamma;</th><th>spread vs &tau;</th><th>ratio</th></tr>%s</table>"
            % (html.escape(sweep["kurtosis_collapse"].attrs.get("definition", "")), cells))


def cluster_density_overlay(sweep, out_dir, figure_dir):
    """Local packing fraction of every point against tau: the mean over the particles, the
    densest 10% (90th percentile) and the largest contact cluster (the paper's three-potentials
    figure: attractive clusters denser, repulsive more dilute)."""
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5), sharey=True)
    drawn = 0
    for index, name, group, comparison in point_comparisons(sweep, out_dir):
        clusters = comparison["clusters"]
        if "local_packing_p90" not in clusters:
            continue
        colour = plt.cm.tab10(index % 10)
        tau = np.asarray(clusters["tau"])
        for ax, key in zip(axes, ("mean_local_packing", "local_packing_p90", "largest_local_packing")):
            y = np.asarray(clusters[key])
            keep = (tau > 0) & (y >= 0)
            ax.plot(tau[keep], y[keep], ".-", ms=3, color=colour, label=point_label(group))
        drawn += 1
    if drawn == 0:
        plt.close(fig)
        return ""
    for ax, title in zip(axes, ("mean over the particles", "densest 10% of the particles", "largest contact cluster")):
        ax.set_xscale("log")
        ax.set_xlabel(r"$\tau$")
        ax.set_title(title)
    axes[0].set_ylabel("local packing fraction")
    axes[0].legend(fontsize=7)
    return save(fig, os.path.join(figure_dir, "sweep_cluster_density.png"))


def observable_sections(sweep, out_dir, figure_dir):
    """HTML of the kurtosis collapse, the energy overlays and the bump against the width."""
    sections = collapse_table(sweep)
    density = cluster_density_overlay(sweep, out_dir, figure_dir)
    if density:
        sections += ("<h2>Cluster density of every point</h2>%s<p>Local packing fraction of a particle: the fraction of the shell "
                     "1.5-3.5 d around it covered by the others (comparisons/cluster_shape.hpp); a homogeneous gas reads its &nu;.</p>" % density)
    energy = energy_overlays(sweep, out_dir, figure_dir)
    if energy:
        sections += "<h2>Energies and pressure of every point</h2>%s" % energy
    bump, notes = bump_against_width(sweep, figure_dir)
    if bump:
        sections += ("<h2>Kinetic-energy bump against the well width</h2>%s<p>Height: the largest E<sub>kin</sub>(peak)/E<sub>kin</sub>(smallest "
                     "sample before it) after the transient (comparisons/energy_bump.hpp); &omega;<sub>p</sub>: height - 1 interpolated to "
                     "the threshold between the last width without and the first with a bump. %s</p>" % (bump, notes))
    return sections


def points_table(sweep):
    points = sweep["points"]
    temperatures = np.asarray(sweep["lines/temperatures"])
    head = "".join("<th>T<sub>g</sub> &lt; %.3g</th>" % t for t in temperatures)
    hydro = strings(points["hydro_state_sequence"]) if has_hydro(sweep) else None
    rows = []
    for index, (name, r, p, final, sequence) in enumerate(zip(strings(points["name"]), points["restitution"], points["phi"],
                                                              strings(points["final_state"]), strings(points["state_sequence"]))):
        group = points.groups.get(name)
        at = ["none"] * len(temperatures)
        if group is not None and "temperature_lines" in group:
            at = strings(group["temperature_lines/state"])
        rows.append("<tr><td>%s</td><td>%.4g</td><td>%.4g</td><td>%s</td><td>%s</td>%s%s</tr>"
                    % (html.escape(name), r, p, final, html.escape(sequence), "".join("<td>%s</td>" % s for s in at),
                       "<td>%s</td>" % html.escape(hydro[index]) if hydro else ""))
    return ("<table><tr><th>point</th><th>r</th><th>phi</th><th>final state</th><th>sequence</th>%s%s</tr>%s</table>"
            % (head, "<th>hydro sequence</th>" if hydro else "", "".join(rows)))


def main(out_dir, sweep_file=None, compare_with=None):
    sweep_file = sweep_file or os.path.join(out_dir, "sweep.h5")
    figure_dir = os.path.dirname(os.path.abspath(sweep_file))
    sweep = freecool.read_result(sweep_file)
    first = at_lines = second = third = ""
    if has_particles(sweep):
        first = r_phi_diagram(sweep, figure_dir)
        at_lines = temperature_diagrams(sweep, figure_dir)
        second = r_gamma_diagram(sweep, figure_dir)
        third = overlays(sweep, out_dir, figure_dir) + observable_sections(sweep, out_dir, figure_dir)
    first = hydro_section(sweep, figure_dir, compare_with) + first
    criteria = sweep["points"].attrs
    text = sweep.case_text
    page = ("<!DOCTYPE html><html><head><meta charset='utf-8'><title>freecool phase diagram</title><style>"
            "body{font-family:sans-serif;max-width:1000px;margin:auto}table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:2px 6px}"
            "img{max-width:100%%}</style></head><body><h1>Phase diagrams</h1>"
            "<p>State of a point: its final persistent state, a state counting once it holds over consecutive samples spanning "
            "&ge; %.3g decade of &tau; (comparisons/state_history.hpp); ringed: its sequence of persistent states went through a "
            "structure it left again (a transient). Criteria: cluster threshold %.3g, shear threshold %.3g, band threshold %.3g, "
            "modes |n| &le; %d. r_c of the r-phi lines: %s.</p>"
            "%s<h2>The state at each temperature line</h2>%s%s<h2>Cooling and kurtosis of every point</h2>%s<h2>Points</h2>%s"
            "<h2>Sweep file</h2><pre>%s</pre></body></html>"
            % (criteria["persistence_decades"], criteria["cluster_threshold"], criteria["shear_threshold"], criteria["band_threshold"],
               criteria["modes"], html.escape(str(sweep["lines/r_phi"].attrs.get("critical_restitution_source", ""))),
               first, at_lines, second, third, points_table(sweep), html.escape(text)))
    write_page(os.path.join(figure_dir, "phase_diagram.html"), page)


def parse_arguments(arguments):
    """(OUT, SWEEP_FILE or None, PARTICLE_SWEEP_FILE or None) of the command line."""
    compare_with = None
    if "--compare-with" in arguments:
        at = arguments.index("--compare-with")
        if at + 1 >= len(arguments):
            sys.exit("--compare-with needs the sweep.h5 of a particle sweep\n" + __doc__)
        compare_with = arguments[at + 1]
        if not os.path.exists(compare_with):
            sys.exit("--compare-with %s: no such file (allowed: the sweep.h5 of a particle sweep)" % compare_with)
        arguments = arguments[:at] + arguments[at + 2:]
    if len(arguments) not in (1, 2):
        sys.exit(__doc__)
    return arguments[0], (arguments[1] if len(arguments) == 2 else None), compare_with


if __name__ == "__main__":
    main(*parse_arguments(sys.argv[1:]))
