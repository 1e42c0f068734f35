"""Per-realisation switch-on slopes from a copy of a running job's checkpoint (the only place
they are stored): chi_r = slope of <eps dz>_r on [fit-from*L, L] / f; their distribution."""
import os
import sys, h5py, numpy as np
ck, sample_time = sys.argv[1], float(sys.argv[2]); F = 0.01; fit_from = 0.5
g = h5py.File(ck, 'r')['/measurements/switch_on']
a = g['finished0'][:]  # [lags+1, completed], slot 0 = all particles
L = a.shape[0] - 1; t = np.arange(L + 1) * sample_time
m = t >= fit_from * t[-1]
chi = np.array([np.polyfit(t[m], a[m, r], 1)[0] / F for r in range(a.shape[1])])
z = (chi - chi.mean()) / chi.std(ddof=1)
print('realisations %d  chi mean %.4g +- %.2g  sd %.3g  median %.4g  skew %.2f  excess kurtosis %.2f  min %.3g max %.3g' % (
    len(chi), chi.mean(), chi.std(ddof=1) / np.sqrt(len(chi)), chi.std(ddof=1), np.median(chi), (z**3).mean(), (z**4).mean() - 3, chi.min(), chi.max()))
print('in order:', ' '.join('%.2f' % c for c in chi))
