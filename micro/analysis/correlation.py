"""Time-correlation functions over all time origins (FFT) and the mean-square displacement.

For a series x_m (m = 0..M−1, sampled every Δτ) the autocorrelation at lag k is the
average over all M − k origins (thesis eq. 5.13),

    C_k = (1/(M − k)) Σ_{m=0}^{M−k−1} δx_m δx_{m+k},     δx = x − mean,

computed in O(M log M) with a zero-padded FFT.  Several columns (e.g. the three off-diagonal
stress components xy, xz, yz) are averaged.
"""

from __future__ import annotations

import numpy as np


def _next_fast_len(n: int) -> int:
    from scipy.fft import next_fast_len

    return next_fast_len(n)


def autocorrelation(x: np.ndarray, max_lag: int | None = None, mean=None,
                    subtract_mean: bool = True) -> np.ndarray:
    """All-origins autocorrelation C_k, k = 0..max_lag (FFT; eq. 5.13).

    Parameters
    ----------
    x : (M,) or (M, c) array; columns are averaged after correlation.
    max_lag : largest lag returned (default M − 1).
    mean : value(s) subtracted (default: the sample mean of each column).
    subtract_mean : set False to correlate x itself.

    Returns
    -------
    (max_lag + 1,) array, unbiased normalisation 1/(M − k).
    """
    x = np.asarray(x, dtype=float)
    if x.ndim == 1:
        x = x[:, None]
    if x.ndim != 2:
        raise ValueError(f"x must be 1-D or 2-D, got shape {x.shape}")
    m = x.shape[0]
    if m < 2:
        raise ValueError(f"need at least 2 samples, got {m}")
    if max_lag is None:
        max_lag = m - 1
    if not 0 <= max_lag < m:
        raise ValueError(f"max_lag = {max_lag} must be in [0, {m - 1}]")
    if subtract_mean:
        mu = x.mean(axis=0) if mean is None else np.broadcast_to(np.asarray(mean, float),
                                                                 (x.shape[1],))
        x = x - mu
    nfft = _next_fast_len(2 * m)
    f = np.fft.rfft(x, n=nfft, axis=0)
    acf = np.fft.irfft(f * np.conj(f), n=nfft, axis=0)[: max_lag + 1]
    acf = acf.mean(axis=1)
    return acf / (m - np.arange(max_lag + 1))


def cross_correlation(x: np.ndarray, y: np.ndarray, max_lag: int | None = None) -> np.ndarray:
    """All-origins cross-correlation ⟨δx(0)δy(k)⟩ for k = 0..max_lag (FFT)."""
    x = np.asarray(x, float) - np.mean(x)
    y = np.asarray(y, float) - np.mean(y)
    m = x.shape[0]
    if y.shape[0] != m:
        raise ValueError("x and y must have the same length")
    max_lag = m - 1 if max_lag is None else max_lag
    nfft = _next_fast_len(2 * m)
    c = np.fft.irfft(np.conj(np.fft.rfft(x, nfft)) * np.fft.rfft(y, nfft), nfft)[: max_lag + 1]
    return c / (m - np.arange(max_lag + 1))


def block_autocorrelations(x: np.ndarray, blocks: int, max_lag: int, mean=None) -> np.ndarray:
    """Autocorrelations of ``blocks`` consecutive blocks of x (global mean subtracted).

    Returns (blocks, max_lag + 1).  Their spread gives the statistical error of C_k.
    """
    x = np.asarray(x, float)
    mu = x.mean(axis=0) if mean is None else mean
    parts = np.array_split(x, blocks, axis=0)
    if min(len(p) for p in parts) <= max_lag:
        raise ValueError(f"blocks of {min(len(p) for p in parts)} samples are too short for "
                         f"max_lag = {max_lag}")
    return np.array([autocorrelation(p, max_lag, mean=mu) for p in parts])


def mean_square_displacement(traj: np.ndarray, max_lag: int | None = None) -> np.ndarray:
    """MSD over all time origins of an unwrapped trajectory (T, N, 3) (FFT algorithm).

    MSD_k = ⟨|r(t + k) − r(t)|²⟩ averaged over origins t and particles; units of traj².
    Uses MSD_k = S1_k − 2 S2_k with S2 the positional autocorrelation (Calandrini et al.).
    """
    r = np.asarray(traj, float)
    if r.ndim != 3 or r.shape[2] != 3:
        raise ValueError(f"traj must have shape (T, N, 3), got {r.shape}")
    t = r.shape[0]
    max_lag = t - 1 if max_lag is None else max_lag
    d2 = np.sum(r * r, axis=2)  # (T, N)
    d2pad = np.concatenate([d2, np.zeros((1, d2.shape[1]))])
    q = 2.0 * d2.sum(axis=0)
    s1 = np.empty((t, d2.shape[1]))
    for k in range(t):
        q = q - d2pad[k - 1] - d2pad[t - k]
        s1[k] = q / (t - k)
    nfft = _next_fast_len(2 * t)
    s2 = np.zeros((t, d2.shape[1]))
    for a in range(3):
        f = np.fft.rfft(r[:, :, a], n=nfft, axis=0)
        s2 += np.fft.irfft(f * np.conj(f), n=nfft, axis=0)[:t]
    s2 /= (t - np.arange(t))[:, None]
    return (s1 - 2.0 * s2).mean(axis=1)[: max_lag + 1]
