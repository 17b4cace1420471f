"""The thesis's simulation tables (chapters 5–6) as arrays, read from ``tests/data/thesis``.

The CSV files are transcriptions of the printed tables (see the README in that folder for how
to read them). This module turns them into what the closures compare with and are built
from, with the conversions written once:

* row labels: BD tables (6.1–6.3) print −6Pe, ASD tables (6.4–6.8) print −6Pe/(1 − φ), with
  Pe = (1/3)⟨e⟩b²/(2D) negative in compression (:func:`pe_from_row`);
* errors the thesis does not print: κᴾ of Table 6.3 has none, but it is
  (3/4)φ(Π − Π₀)/Pe (eq. 6.7) with Π from Table 6.1 (error Table 6.2) and Π₀ from Table 5.1,
  so its standard error is (3/4)φ √(σ_Π² + σ_Π₀²)/|Pe| (:func:`bd_compression_kappa_p`);
  κᴮ of Table 6.6 likewise follows from Table 6.4 (error 6.5) with the Carnahan–Starling Π₀
  (eq. 6.8), which is what reproduces the printed 6.6 (:func:`asd_compression_kappa_b`);
* Table 6.7 (κᴴ) includes the single-particle (4/3)ηφ and Table 5.11 (κ′∞) does not
  (thesis §6.5.1: κᴴ₀ = κ′∞ − (4/3)ηφ); :func:`asd_compression_kappa_h` returns both forms.

``tests/closures/test_thesis_data.py`` checks these readings against the printed numbers.
Nothing here is used when the closures are evaluated; the build scripts and the tests use it.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from closures.errors import ClosureInputError
from closures.models import osmotic_pressure

#: Folder of the CSV transcriptions in a source checkout.
THESIS_DIR = Path(__file__).resolve().parents[1] / "tests" / "data" / "thesis"

#: thesis table number -> CSV file stem
FILES = {
    "5.1": "table5_1_bd_osmotic_pressure",
    "5.2": "table5_2_asdbnf_osmotic_pressure",
    "5.3": "table5_3_bd_shear_relaxation_time",
    "5.4": "table5_4_bd_pressure_relaxation_time",
    "5.5": "table5_5_asdbnf_pressure_relaxation_time",
    "5.6": "table5_6_bd_greenkubo_bulk_viscosity",
    "5.7": "table5_7_asdbnf_greenkubo_bulk_viscosity",
    "5.8": "table5_8_sd_greenkubo_bulk_viscosity",
    "5.9": "table5_9_asdbnf_highfreq_bulk_modulus",
    "5.10": "table5_10_sd_highfreq_bulk_modulus",
    "5.11": "table5_11_asdbnf_highfreq_bulk_viscosity",
    "5.12": "table5_12_bd_greenkubo_shear_viscosity",
    "5.13": "table5_13_asdbnf_greenkubo_shear_viscosity",
    "6.1": "table6_1_bd_compression_Pi",
    "6.2": "table6_2_bd_compression_Pi_err",
    "6.3": "table6_3_bd_compression_kappaP",
    "6.4": "table6_4_asd_compression_Pi_minus_1",
    "6.5": "table6_5_asd_compression_Pi_minus_1_err",
    "6.6": "table6_6_asd_compression_kappaB",
    "6.7": "table6_7_asd_compression_kappaH",
    "6.8": "table6_8_asd_compression_kappaH_err",
}

#: the value column of each equilibrium table
_EQUILIBRIUM_COLUMNS = {"5.1": "Pi0_over_nkT", "5.2": "Pi0_over_nkT",
                        "5.6": "kappaB_over_eta", "5.7": "kappaB_over_eta",
                        "5.8": "kappaB_over_eta", "5.9": "Kinf_b3_over_kT",
                        "5.10": "Kinf_b3_over_kT", "5.11": "kappa_inf_over_eta",
                        "5.12": "etaB_over_eta", "5.13": "etaB_over_eta"}


@dataclass
class Points:
    """Scattered thesis data: φ, Pe (``None`` for equilibrium tables), value, standard error."""

    table: str
    quantity: str
    phi: np.ndarray
    value: np.ndarray
    error: np.ndarray
    pe: np.ndarray | None = None
    row: np.ndarray | None = None
    notes: list[str] = field(default_factory=list)

    def at(self, phi: float, pe: float | None = None) -> tuple[float, float]:
        """(value, error) at one node (exact match of φ, and of Pe when given)."""
        sel = np.isclose(self.phi, phi, rtol=0, atol=1e-9)
        if pe is not None and self.pe is not None:
            sel &= np.isclose(self.pe, pe, rtol=1e-9, atol=0)
        if not np.any(sel):
            raise ClosureInputError(f"Table {self.table} has no node phi={phi}, pe={pe}")
        i = int(np.flatnonzero(sel)[0])
        return float(self.value[i]), float(self.error[i])


def path_of(number: str, folder: str | Path | None = None) -> Path:
    """The CSV file of thesis table ``number`` (e.g. ``"5.6"``)."""
    if number not in FILES:
        raise ClosureInputError(f"no thesis table {number!r}; known: {sorted(FILES)}")
    path = Path(folder or THESIS_DIR) / f"{FILES[number]}.csv"
    if not path.is_file():
        raise ClosureInputError(f"thesis table file {path} is missing (the CSV copies live in "
                                "tests/data/thesis of a source checkout)")
    return path


def read_columns(number: str, folder: str | Path | None = None) -> dict[str, np.ndarray]:
    """The columns of a thesis CSV (the ``# source`` line skipped) as float arrays."""
    with open(path_of(number, folder), newline="") as fh:
        rows = [r for r in csv.reader(fh) if r and not r[0].startswith("#")]
    header, body = rows[0], rows[1:]
    return {name: np.array([float(r[k]) for r in body]) for k, name in enumerate(header)}


def pe_from_row(row: np.ndarray, phi: np.ndarray, kind: str) -> np.ndarray:
    """Pe from a chapter-6 row label: ``bd`` rows are −6Pe, ``asd`` rows −6Pe/(1 − φ)."""
    row, phi = np.asarray(row, float), np.asarray(phi, float)
    if kind == "bd":
        return -row / 6.0
    if kind == "asd":
        return -row * (1.0 - phi) / 6.0
    raise ClosureInputError(f"kind={kind!r}; choose 'bd' or 'asd'")


def equilibrium(number: str, folder: str | Path | None = None) -> Points:
    """An equilibrium table (5.1, 5.2, 5.6–5.11, 5.12, 5.13 but not the relaxation times of
    5.3–5.5): value and error vs φ."""
    if number not in _EQUILIBRIUM_COLUMNS:
        raise ClosureInputError(f"Table {number} is not an equilibrium (value, err) table; "
                                f"those are {sorted(_EQUILIBRIUM_COLUMNS)}")
    c = read_columns(number, folder)
    col = _EQUILIBRIUM_COLUMNS[number]
    return Points(number, col, c["phi"], c[col], c["err"])


def _merge(values: dict[str, np.ndarray], errors: dict[str, np.ndarray], value_col: str,
           error_col: str, row_col: str) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                  np.ndarray]:
    key = {(r, p): e for r, p, e in zip(errors[row_col], errors["phi"], errors[error_col])}
    err = np.array([key[(r, p)] for r, p in zip(values[row_col], values["phi"])])
    return values[row_col], values["phi"], values[value_col], err


def bd_compression_pi(folder: str | Path | None = None) -> Points:
    """Table 6.1 Π/nkT (values include the 1) with the errors of Table 6.2 (BD, no HI)."""
    row, phi, val, err = _merge(read_columns("6.1", folder), read_columns("6.2", folder),
                                "Pi_over_nkT", "Pi_over_nkT_err", "minus6Pe")
    return Points("6.1", "Pi_over_nkT", phi, val, err, pe_from_row(row, phi, "bd"), row)


def bd_compression_kappa_p(folder: str | Path | None = None) -> Points:
    """Table 6.3 κᴾ/η with standard errors derived from Tables 6.1, 6.2 and 5.1.

    σ(κᴾ) = (3/4)φ √(σ_Π² + σ_Π₀²)/|Pe| (eq. 6.7): the table's κᴾ is (3/4)φ(Π − Π₀)/Pe with
    the BD Π₀ of Table 5.1 (that reproduces the printed values).
    """
    c = read_columns("6.3", folder)
    pi = bd_compression_pi(folder)
    pi0 = equilibrium("5.1", folder)
    row, phi, val = c["minus6Pe"], c["phi"], c["kappaP_over_eta"]
    pe = pe_from_row(row, phi, "bd")
    err = np.empty_like(val)
    for k in range(val.size):
        _, s_pi = pi.at(phi[k], pe[k])
        _, s_pi0 = pi0.at(phi[k])
        err[k] = 0.75 * phi[k] * np.hypot(s_pi, s_pi0) / abs(pe[k])
    return Points("6.3", "kappaP_over_eta", phi, val, err, pe, row,
                  ["errors derived from Tables 6.1/6.2 (Pi) and 5.1 (Pi0) through eq. 6.7"])


def asd_compression_pi_minus_1(folder: str | Path | None = None) -> Points:
    """Table 6.4 Πᴮ/nkT − 1 (ASD, with HI) with the errors of Table 6.5."""
    row, phi, val, err = _merge(read_columns("6.4", folder), read_columns("6.5", folder),
                                "Pi_minus_1", "Pi_minus_1_err", "minus6Pe_over_1mphi")
    return Points("6.4", "Pi_minus_1", phi, val, err, pe_from_row(row, phi, "asd"), row)


def asd_compression_kappa_b(folder: str | Path | None = None) -> Points:
    """Table 6.6 κᴮ/η (ASD) with standard errors derived from Table 6.5.

    κᴮ = (3/4)φ(Πᴮ − Π₀)/Pe with Πᴮ = 1 + Table 6.4 and the Carnahan–Starling Π₀ (eq. 6.8)
    reproduces the printed 6.6, so σ(κᴮ) = (3/4)φ σ(6.4)/|Pe| with σ(6.4) from Table 6.5.
    """
    c = read_columns("6.6", folder)
    pim1 = asd_compression_pi_minus_1(folder)
    row, phi, val = c["minus6Pe_over_1mphi"], c["phi"], c["kappaB_over_eta"]
    pe = pe_from_row(row, phi, "asd")
    err = np.array([0.75 * p * pim1.at(p, q)[1] / abs(q) for p, q in zip(phi, pe)])
    return Points("6.6", "kappaB_over_eta", phi, val, err, pe, row,
                  ["errors derived from Table 6.5 through eq. 6.15 (Pi0 of eq. 6.8 exact)"])


def asd_compression_kappa_h(folder: str | Path | None = None, *,
                            interparticle: bool = True) -> Points:
    """Table 6.7 κᴴ/η (ASD) with the errors of Table 6.8.

    ``interparticle=True`` subtracts the single-particle (4/3)φ included in the printed values
    (κᴴ₀ = κ′∞ − (4/3)ηφ, thesis §6.5.1), giving the part comparable with Table 5.11 and with
    the bundle's interparticle κ.
    """
    row, phi, val, err = _merge(read_columns("6.7", folder), read_columns("6.8", folder),
                                "kappaH_over_eta", "kappaH_over_eta_err",
                                "minus6Pe_over_1mphi")
    notes = []
    if interparticle:
        val = val - 4.0 / 3.0 * phi
        notes.append("single-particle (4/3) phi subtracted")
    return Points("6.7", "kappaH_over_eta", phi, val, err, pe_from_row(row, phi, "asd"), row,
                  notes)


def recompute_kappa_p_from_pi(folder: str | Path | None = None) -> Points:
    """κᴾ recomputed from Tables 6.1 and 5.1 by eq. 6.7 (a check of the reading)."""
    pi = bd_compression_pi(folder)
    pi0 = equilibrium("5.1", folder)
    base = np.array([pi0.at(p)[0] for p in pi.phi])
    val = 0.75 * pi.phi * (pi.value - base) / -pi.pe
    return Points("6.1/5.1", "kappaP_over_eta", pi.phi, val, np.full_like(val, np.nan), pi.pe,
                  pi.row)


def recompute_kappa_b_from_pi(folder: str | Path | None = None) -> Points:
    """κᴮ recomputed from Table 6.4 and the CS Π₀ by eq. 6.15 (a check of the reading)."""
    pim1 = asd_compression_pi_minus_1(folder)
    val = 0.75 * pim1.phi * (1.0 + pim1.value - osmotic_pressure(pim1.phi)) / -pim1.pe
    return Points("6.4/CS", "kappaB_over_eta", pim1.phi, val, np.full_like(val, np.nan),
                  pim1.pe, pim1.row)
