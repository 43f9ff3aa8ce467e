"""Plots of RAO Datasets (matplotlib, imported lazily; the Agg backend is used when no display is set)."""
from __future__ import annotations

import numpy as np

from ..files import atomic_output


def plot_rao(ds, path=None, *, speed_index=0, cut=0.0, written=()):
    """Heave/ζ, pitch/(kζ) and the bending moment near ``cut`` [m] against λ/L, one line per heading.

    Parameters
    ----------
    ds : xarray.Dataset
        Result of :func:`stripcore.rao`.
    path : str, optional
        Write the plot there, in the format of its suffix (PNG without one), atomically (:func:`stripcore.io.netcdf.atomic_output`: a temporary file, then a
        rename; nothing is left behind on a failure).
    speed_index : int
        Which forward speed to plot.
    cut : float
        Position of the moment plotted [m], midship axes (nearest output x).
    written : sequence of str
        Files the same command wrote before (the netCDF of ``stripcore rao``): a failed write of the plot
        says that they were written.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    stripcore.errors.OutputError
        If ``path`` cannot be written (missing or read-only directory, a directory, a full disk); the
        message begins ``wrote <written>;`` when ``written`` is given.
    """
    import os

    import matplotlib
    if not os.environ.get("DISPLAY"):
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..strip.rao import nondimensional

    nd = nondimensional(ds)
    L = float(ds.attrs["length"])
    lam = (ds.wavelength / L).values
    ix = int(np.argmin(np.abs(ds.x.values - cut)))
    fig, axes = plt.subplots(1, 3, figsize=(13, 4), constrained_layout=True)
    for j, mu in enumerate(ds.wave_direction.values):
        lab = f"{np.degrees(mu):.0f}°"
        axes[0].plot(lam, nd.heave.values[speed_index, j], label=lab)
        axes[1].plot(lam, nd.pitch.values[speed_index, j], label=lab)
        axes[2].plot(lam, nd.vertical_bending_moment.values[speed_index, j, :, ix], label=lab)
    fn = float(ds.froude_number.values[speed_index])
    titles = ["heave |z|/ζa", "pitch |θ|/(k ζa)", f"|VBM|/(ρ g B L² ζa) at x = {ds.x.values[ix]:.3g} m (hogging +)"]
    for ax, t in zip(axes, titles):
        ax.set_xlabel("λ/L")
        ax.set_title(t, fontsize=10)
        ax.grid(True, alpha=0.3)
    axes[0].legend(title="heading μ (180° head)", fontsize=8)
    fig.suptitle(f"{ds.attrs.get('hull_name', '')}, Fn = {fn:.3g}, {ds.attrs.get('theory', '')} strip theory, "
                 f"{ds.attrs.get('section_method', '')} sections", fontsize=11)
    if path is not None:
        suffix = os.path.splitext(os.fspath(path))[1]     # the format follows the suffix (PNG without one)
        try:
            with atomic_output(path, suffix=suffix or ".png", written=written) as tmp:
                fig.savefig(tmp, dpi=110, format=suffix[1:].lower() or "png")
        finally:
            plt.close(fig)
    return fig


__all__ = ["plot_rao"]
