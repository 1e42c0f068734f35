"""Blocking analysis: standard error of the mean against block length (in strain), and the
ageing slope with errors from block means of several lengths."""
import os
import sys, h5py, numpy as np
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import *
path = sys.argv[1]; discard = float(sys.argv[2]) if len(sys.argv) > 2 else 1.0
f = h5py.File(path, 'r'); rate = rate_of(f)
t0 = f['/observables/pressure/time'][0] - (f['/observables/pressure/time'][1] - f['/observables/pressure/time'][0])
for name in ['inherent_energy', 'pressure', 'shear_stress']:
    t, v = series(f, name); s = (t - t0) * rate; m = s >= discard; s, v = s[m], v[m]
    smax = s.max()
    print(name, 'mean %.5g' % v.mean())
    for bl in [0.25, 0.5, 1, 2, 2.9, 4.83, 7.25]:
        edges = np.arange(discard, smax + 1e-9, bl)
        xb, yb = block_means(s, v, edges)
        if len(xb) < 4: continue
        sl, se, _ = ols(xb, yb)
        # lag-1 autocorrelation of the block means
        r1 = np.corrcoef(yb[:-1], yb[1:])[0, 1]
        print('  block %5.2f strain: %3d blocks  SEM %.3g (rel %.3g)  slope %.3g +- %.2g per strain (%.2f sigma)  r1(blocks)=%.2f' % (
            bl, len(xb), yb.std(ddof=1) / np.sqrt(len(yb)), yb.std(ddof=1) / np.sqrt(len(yb)) / v.mean(), sl, se, sl / se, r1))
    edges = np.arange(0, smax + 1e-9, 1.0)
    xb, yb = block_means((t - t0) * rate, series(f, name)[1], np.arange(0, 30.01, 1.0))
    print('  strain-1 block means / mean:', ' '.join('%.3f' % (y / v.mean()) for y in yb))
