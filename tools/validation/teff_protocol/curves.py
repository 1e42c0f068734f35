"""The program's MSD and switch-on AD curves of one run: local log-slope of the MSD, and D_z,
chi_z, T_eff refitted on sub-windows of the lag range (errors: fit of the mean curve with the
per-lag standard errors as weights, a lower bound since lags are correlated; the difference
estimator (AD(t2)-AD(t1))/(t2-t1) with error sqrt(SE2^2-SE1^2)/(t2-t1) assumes independent
increments)."""
import os
import sys, h5py, numpy as np
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import *
path = sys.argv[1]
f = h5py.File(path, 'r'); rate = rate_of(f)
F = 0.01
for sp in ['all', 'large', 'small']:
    t = f['/curves/%s/lag_time' % sp][:]; m = f['/curves/%s/msd_z' % sp][:]; me = f['/curves/%s/msd_z_err' % sp][:]
    a = f['/curves/%s/ad_z_switch_on' % sp][:]; ae = f['/curves/%s/ad_z_switch_on_err' % sp][:]
    L = len(t) - 1
    if sp == 'all':
        print('lags %d, max-lag %.4g s = strain %.4g; MSD(max-lag) = %.4g d_L^2' % (L, t[-1], t[-1] * rate, m[-1] / DL**2))
        ls = np.gradient(np.log(m[1:]), np.log(t[1:]))
        for frac in [0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0]:
            i = max(1, int(round(frac * L)))
            print('   lag %.3g s (strain %.3g): MSD/dL^2 %.4g  log-slope %.3f' % (t[i], t[i] * rate, m[i] / DL**2, ls[i - 1]))
    print(sp)
    for lo, hi in [(0.25, 0.5), (0.5, 1.0), (0.25, 1.0), (0.75, 1.0)]:
        i1, i2 = int(round(lo * L)), int(round(hi * L))
        D = 0.5 * (m[i2] - m[i1]) / (t[i2] - t[i1])
        chi = (a[i2] - a[i1]) / (t[i2] - t[i1]) / F
        chie = np.sqrt(max(ae[i2]**2 - ae[i1]**2, 0)) / (t[i2] - t[i1]) / F
        print('   window [%.2f,%.2f] of max-lag: D %.4g  chi %.4g +- %.2g  T_eff %.4g +- %.2g J' % (lo, hi, D, chi, chie, D / chi, D / chi * chie / chi))
