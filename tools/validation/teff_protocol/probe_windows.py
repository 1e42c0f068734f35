"""Permanent probe: D_z, chi_z, T_eff on windows between prefixes (time-weighted differences of
the prefix fits: approximate, the fits are weighted) and the per-block error scaled."""
import os
import sys, h5py, numpy as np
path = sys.argv[1]
f = h5py.File(path, 'r'); ev = f['/results/error_vs_time']
fr, st, D, chi = ev['fraction'][:], ev['strain'][:], ev['D_z'][:], ev['chi_z'][:]
chie = ev['chi_z_err'][:]
pa, sa, Da, ca = 0, 0, 0, 0
for k in range(len(fr)):
    Dw = (fr[k] * D[k] - pa * Da) / (fr[k] - pa); cw = (fr[k] * chi[k] - pa * ca) / (fr[k] - pa)
    print('strain %5.2f-%5.2f  D %.4g  chi %.4g  T %.4g   (prefix chi %.4g +- %.2g, T %.4g)' % (sa, st[k], Dw, cw, Dw / cw, chi[k], chie[k], D[k] / chi[k]))
    pa, sa, Da, ca = fr[k], st[k], D[k], chi[k]
