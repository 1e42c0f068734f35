"""Local T_eff(t) = (f/2) dMSD/dAD on successive lag segments of one run's mean curves (switch-on
AD, unperturbed MSD); chi(t) = dAD/dt / f with the difference-estimator error (independent
increments assumed)."""
import os
import sys, h5py, numpy as np
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import *
F = 0.01
path = sys.argv[1]; f = h5py.File(path, 'r'); rate = rate_of(f)
t = f['/curves/all/lag_time'][:]; m = f['/curves/all/msd_z'][:]; a = f['/curves/all/ad_z_switch_on'][:]; ae = f['/curves/all/ad_z_switch_on_err'][:]
edges = [float(x) for x in sys.argv[2].split(',')]
for lo, hi in zip(edges[:-1], edges[1:]):
    i1, i2 = np.searchsorted(t * rate, lo), min(np.searchsorted(t * rate, hi), len(t) - 1)
    dt = t[i2] - t[i1]
    D = 0.5 * (m[i2] - m[i1]) / dt
    chi = (a[i2] - a[i1]) / dt / F; chie = np.sqrt(max(ae[i2]**2 - ae[i1]**2, 0)) / dt / F
    print('lag strain %.3f-%.3f: D %.4g  chi %.4g +- %.2g  T %.4g +- %.2g J' % (t[i1] * rate, t[i2] * rate, D, chi, chie, D / chi, D / chi * chie / abs(chi)))
