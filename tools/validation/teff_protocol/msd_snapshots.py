"""MSD along z against lag from the particle snapshots (own analysis, independent of the
program's correlator): local log-slope, where it becomes linear, the fraction of d_L^2."""
import os
import sys, h5py, numpy as np
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import *
path = sys.argv[1]; discard = float(sys.argv[2]) if len(sys.argv) > 2 else 1.0
f = h5py.File(path, 'r'); rate = rate_of(f)
z, t, sp = unwrapped_z(f)
t = t - t[0]
ds = np.median(np.diff(t)) * rate
keep = t * rate >= discard
z = z[keep]; nf = z.shape[0]
print('frames %d, strain per frame %.4g, rate %.5g 1/s' % (nf, ds, rate))
lags = np.unique(np.rint(np.logspace(0, np.log10(nf // 3), 40)).astype(int))
# error of the MSD from 6 independent time blocks of the frames
nb = 6; bl = nf // nb
msd = msd_from_frames(z, lags)
blocks = np.array([msd_from_frames(z[k * bl:(k + 1) * bl], lags) for k in range(nb)])
err = blocks.std(axis=0, ddof=1) / np.sqrt(nb)
lag_t = lags * ds / rate
print('%10s %9s %12s %9s %8s %8s' % ('lag [s]', 'strain', 'MSD [m^2]', 'MSD/dL^2', 'slope', 'D/(rate dL^2)'))
ls = np.gradient(np.log(msd), np.log(lag_t))
for i, L in enumerate(lags):
    print('%10.4g %9.4g %12.4g %9.4g %8.3f %8.4f' % (lag_t[i], L * ds, msd[i], msd[i] / DL**2, ls[i], msd[i] / (2 * lag_t[i]) / (rate * DL**2)))
np.savez(path.replace('.h5', '_msd_snap.npz'), lag_t=lag_t, strain=lags * ds, msd=msd, err=err, slope=ls, blocks=blocks)
