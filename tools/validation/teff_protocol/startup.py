"""Start-up transient: block means of E_IS, P, sigma_xy over the first strains, against the
steady mean of strain 5-end (in units of its per-block standard deviation)."""
import os
import sys, h5py, numpy as np
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import *
path = sys.argv[1]; bl = float(sys.argv[2]) if len(sys.argv) > 2 else 0.5
f = h5py.File(path, 'r'); rate = rate_of(f)
t0 = f['/observables/pressure/time'][0] - (f['/observables/pressure/time'][1] - f['/observables/pressure/time'][0])
for name in ['inherent_energy', 'pressure', 'shear_stress']:
    t, v = series(f, name); s = (t - t0) * rate
    edges = np.arange(0, s.max() + 1e-9, bl)
    xb, yb = block_means(s, v, edges)
    ref = yb[xb > 5]; mu, sd = ref.mean(), ref.std(ddof=1)
    print('%-16s steady (strain>5) %.4g, block sd %.3g; first blocks (z-scores):' % (name, mu, sd),
          ' '.join('%.1f:%+.1f' % (x, (y - mu) / sd) for x, y in zip(xb[:10], yb[:10])))
