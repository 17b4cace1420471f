"""Closures for the continuum model: analytic models and tabulated (HDF5) closures.

Public API
----------
:class:`ClosureTable`
    Tabulated closure with axes (φ[, Pe]) or (b̂, Pe), errors, validity mask and provenance;
    monotone interpolation.
:class:`Closures`, :func:`default_closures`
    The bundle Π(φ), κ(φ, Pe), η_p(φ), K(φ) used by :mod:`macro`.
:mod:`closures.models`, :mod:`closures.scaled`
    The analytic models (Carnahan–Starling, diffusivities, hindrance, viscosities, the
    thesis's scaled bulk-viscosity closures).

Dimensionless throughout: pressures per nkT, viscosities per solvent viscosity η,
Pe = (1/3)⟨e⟩b²/(2D) negative in compression. ``closures`` imports neither ``micro`` nor
``macro``.
"""

from closures.bundle import DEFAULT_SPEC, Closures, default_closures, shipped_tables
from closures.registry import MODELS, get_model
from closures.table import FORMAT_VERSION, ClosureTable

__version__ = "0.1.0"

__all__ = ["ClosureTable", "Closures", "DEFAULT_SPEC", "FORMAT_VERSION", "MODELS",
           "default_closures", "get_model", "shipped_tables", "__version__"]
