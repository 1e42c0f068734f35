"""Shared helpers for the T_eff drift / rate study (read shear_md HDF5 output)."""
import os
import h5py, numpy as np

DL = 1e-4  # d_L [m]

def series(f, name):
    g = f['/observables/' + name]
    return g['time'][:], g['value'][:]

def scalar(f, path):
    return float(f[path][()])

def res(f, name):
    return scalar(f, '/results/' + name), scalar(f, '/results/' + name + '_err')

def rate_of(f):
    return scalar(f, '/results/shear_rate')

def block_means(x, y, edges):
    """Means of y over x-blocks [edges[k], edges[k+1])."""
    xs, ms = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        m = (x >= a) & (x < b)
        if m.sum() > 0:
            xs.append(0.5 * (a + b)); ms.append(y[m].mean())
    return np.array(xs), np.array(ms)

def ols(x, y):
    """Slope, its standard error (from the residual scatter), intercept."""
    A = np.vstack([x, np.ones_like(x)]).T
    coef, resid, *_ = np.linalg.lstsq(A, y, rcond=None)
    r = y - A @ coef
    dof = len(x) - 2
    s2 = (r @ r) / dof
    cov = s2 * np.linalg.inv(A.T @ A)
    return coef[0], np.sqrt(cov[0, 0]), coef[1]

def mean_err_blocks(y, nblocks):
    """Mean and standard error from nblocks contiguous block means."""
    n = len(y) // nblocks
    b = y[: n * nblocks].reshape(nblocks, n).mean(axis=1)
    return b.mean(), b.std(ddof=1) / np.sqrt(nblocks)

def integrated_autocorr(y, cmax=None):
    """Integrated autocorrelation time in samples (Sokal window)."""
    y = y - y.mean(); n = len(y)
    f = np.fft.rfft(y, 2 * n); acf = np.fft.irfft(f * np.conj(f))[:n]; acf /= acf[0]
    tau = 1.0
    for w in range(1, n):
        tau = 1 + 2 * acf[1:w + 1].sum()
        if w >= 5 * tau: break
    return tau

def unwrapped_z(f):
    """Unwrapped z of every snapshot [frames, N], the snapshot times and strains, species."""
    pos = f['/particles/all/position/value']
    img = f['/particles/all/image/value']
    box = f['/particles/all/box/edges/value'][:]
    lz = box[:, 2, 2]
    z = pos[:, :, 2] + img[:, :, 2] * lz[:, None]
    t = f['/particles/all/position/time'][:]
    return z, t, f['/particles/all/species'][:]

def msd_from_frames(z, lags, origins=None, species_mask=None):
    """MSD(lag in frames) over all origins (or the given origins), COM displacement removed."""
    nf = z.shape[0]
    sel = slice(None) if species_mask is None else species_mask
    out = []
    for L in lags:
        o = np.arange(nf - L) if origins is None else origins[origins + L < nf]
        if len(o) == 0: out.append(np.nan); continue
        d = z[o + L] - z[o]
        d = d - d.mean(axis=1, keepdims=True)
        out.append((d[:, sel] ** 2).mean())
    return np.array(out)
