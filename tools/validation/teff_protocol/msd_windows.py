"""D_z on strain windows from the snapshots: slope of the MSD on [L/2, L] for L = 0.063 (the
original window, 1x), 0.25 (4x) and on strain [1, 3] (the long-lag, linear regime)."""
import os
import sys, h5py, numpy as np
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import *
path = sys.argv[1]
f = h5py.File(path, 'r'); rate = rate_of(f)
z, t, sp = unwrapped_z(f); t = t - t[0]; s = t * rate; ds = np.median(np.diff(s))
def D_window(zw, s_lo, s_hi):
    l1, l2 = int(round(s_lo / ds)), int(round(s_hi / ds))
    m = msd_from_frames(zw, [l1, l2])
    return 0.5 * (m[1] - m[0]) / ((l2 - l1) * ds / rate)
for a, b in [(0, 10), (10, 20), (20, 30), (0, 7.5), (7.5, 15), (15, 22.5), (22.5, 30), (1, 30)]:
    sel = (s >= a) & (s <= b); zw = z[sel]
    vals = [D_window(zw, 0.0315, 0.063), D_window(zw, 0.125, 0.25), D_window(zw, 1.0, 3.0)]
    # errors: 5 sub-blocks of the window
    nb = 5; bl = zw.shape[0] // nb
    sub = np.array([[D_window(zw[k*bl:(k+1)*bl], 0.0315, 0.063), D_window(zw[k*bl:(k+1)*bl], 0.125, 0.25)] for k in range(nb)])
    e = sub.std(axis=0, ddof=1) / np.sqrt(nb)
    print('strain %5.1f-%5.1f  D[0.031,0.063] %.4g +- %.2g  D[0.125,0.25] %.4g +- %.2g  D[1,3] %.4g m^2/s' % (a, b, vals[0], e[0], vals[1], e[1], vals[2]))
