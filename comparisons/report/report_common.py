"""Pieces shared by the report scripts (make_report.py, phase_diagram.py): reading HDF5
strings, embedding a matplotlib figure as a base64 PNG, writing a page atomically, and the
compressibility of the particles' pressure series."""
import base64
import io
import os

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def strings(values):
    return [v.decode() if isinstance(v, bytes) else str(v) for v in values]


def embed(figure, alt="figure", also_save=None):
    """<img> with the figure inlined (the page must read offline); optionally also a PNG file."""
    if also_save:
        figure.savefig(also_save, dpi=100, bbox_inches="tight")
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=90, bbox_inches="tight")
    plt.close(figure)
    return '<img alt="%s" src="data:image/png;base64,%s"/>' % (alt, base64.b64encode(buffer.getvalue()).decode())


def write_page(path, page):
    """Writes under path.partial and renames, so a half-written page never has the final name."""
    temporary = path + ".partial"
    with open(temporary, "w", encoding="utf-8") as handle:
        handle.write(page)
    os.replace(temporary, path)
    print("wrote", path)


def compressibility(energy):
    """(tau, p/(n T_g)) of a comparison.h5 /energy group from its second sample on. The
    pressure is averaged over the time since the previous sample, so T_g is too: the
    geometric mean of T_g at the window's ends, exact for Haff's T ~ (1 + tau)^-2 (whose
    time average over [a, b] is 1/((1 + a)(1 + b)))."""
    tau = np.asarray(energy["tau"])
    temperature = np.asarray(energy["granular_temperature"])
    pressure = np.asarray(energy["pressure"])
    window = np.sqrt(temperature[1:] * temperature[:-1])
    keep = (window > 0) & (tau[1:] > 0)
    return tau[1:][keep], pressure[1:][keep] / (energy.attrs["number_density"] * window[keep])
