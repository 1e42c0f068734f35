"""chi_z (switch-on) and D_z on independent windows from the prefix table of one run.

The switch-on chi_z of a prefix is the mean of the per-realisation slopes of the realisations
completed by then, with error sd/sqrt(n) (core/observe/linear_fit.cpp, slopeOverRealisations):
the window between two prefixes is recovered exactly from (n, mean, error) of both. D_z of a
prefix is a fit to the multiple-origin MSD of the prefix: the window value is approximated by the
origin-count-weighted difference (n_b D_b - n_a D_a)/(n_b - n_a) (the weighted fit is not exactly
linear in the data; cross-checked against the snapshot MSD)."""
import os
import sys, h5py, numpy as np
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import *

def realisation_counts(f, R):
    lag_time = f['/curves/all/lag_time'][:]
    lags = len(lag_time) - 1
    dt_s = lag_time[1]
    nsamples = len(f['/observables/pressure/value'][:])
    total = nsamples  # samples of the shear stage
    spacing = max(1, (total - lags) // R)
    ev = f['/results/error_vs_time']
    t = ev['time'][:]
    idx = np.rint(t / dt_s).astype(int) - 1  # 0-based sample index of the prefix
    starts = np.arange(R) * spacing
    counts = np.array([np.sum(starts + lags <= i) for i in idx])
    return counts, lags, spacing, total

def windows(path, R, use=(2, 4, 5, 6)):
    """Windows between the prefixes at the given row indices (default 1/4, 1/2, 3/4, 1): returns rows."""
    f = h5py.File(path, 'r')
    ev = f['/results/error_vs_time']
    frac, strain = ev['fraction'][:], ev['strain'][:]
    chi, chie = ev['chi_z'][:], ev['chi_z_err'][:]
    D = ev['D_z'][:]
    counts, lags, spacing, total = realisation_counts(f, R)
    rows = []
    prev = None
    for k in use:
        n = counts[k]
        S1 = n * chi[k]; S2 = (n - 1) * n * chie[k] ** 2 + n * chi[k] ** 2
        if prev is None:
            na, S1a, S2a, Da, fa, sa = 0, 0.0, 0.0, 0.0, 0.0, 0.0
        else:
            na, S1a, S2a, Da, fa, sa = prev
        nw = n - na
        mw = (S1 - S1a) / nw
        vw = ((S2 - S2a) - nw * mw ** 2) / (nw - 1)
        ew = np.sqrt(vw / nw)
        Dw = (frac[k] * D[k] - fa * Da) / (frac[k] - fa)
        rows.append(dict(strain_from=sa, strain_to=strain[k], n=nw, chi=mw, chi_err=ew, D=Dw))
        prev = (n, S1, S2, D[k], frac[k], strain[k])
    return rows, counts

if __name__ == '__main__':
    path, R = sys.argv[1], int(sys.argv[2])
    rows, counts = windows(path, R)
    print('completed realisations at the prefixes:', counts)
    for r in rows:
        print('strain %5.2f-%5.2f  n=%4d  chi=%.4g +- %.2g s/kg  D~%.4g  T~%.3g +- %.2g' % (
            r['strain_from'], r['strain_to'], r['n'], r['chi'], r['chi_err'], r['D'], r['D'] / r['chi'], r['D'] / r['chi'] * r['chi_err'] / r['chi']))
