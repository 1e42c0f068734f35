"""Ageing test: slopes of E_IS, P, sigma_xy against strain, and window means."""
import os
import sys, h5py, numpy as np
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import *

def trend(path, discard=1.0, block=1.0, windows=None):
    f = h5py.File(path, 'r')
    rate = rate_of(f)
    out = {}
    for name in ['inherent_energy', 'pressure', 'shear_stress', 'elastic_energy']:
        t, v = series(f, name)
        t = t - f['/observables/pressure/time'][0] + (f['/observables/pressure/time'][1] - f['/observables/pressure/time'][0])
        s = t * rate
        m = s >= discard
        smax = s.max()
        edges = np.arange(discard, smax + 1e-9, block)
        xb, yb = block_means(s[m], v[m], edges)
        slope, slope_err, icpt = ols(xb, yb)
        tau = integrated_autocorr(v[m])
        d = dict(n=int(m.sum()), mean=v[m].mean(), slope=slope, slope_err=slope_err, nblocks=len(xb),
                 tau_samples=tau, sample_strain=np.median(np.diff(s)),
                 mean_err=yb.std(ddof=1) / np.sqrt(len(yb)))
        if windows:
            d['windows'] = []
            for a, b in windows:
                mm = (s >= a) & (s < b)
                nb = 8
                mu, e = mean_err_blocks(v[mm], nb)
                d['windows'].append((a, b, int(mm.sum()), mu, e))
        out[name] = d
    return out

if __name__ == '__main__':
    path = sys.argv[1]
    discard = float(sys.argv[2]) if len(sys.argv) > 2 else 1.0
    block = float(sys.argv[3]) if len(sys.argv) > 3 else 1.0
    f = h5py.File(path, 'r'); smax = scalar(f, '/parameters/configuration/shear.strain') if False else None
    out = trend(path, discard, block, windows=[(0, 10), (10, 20), (20, 30), (0.5, 7.5), (7.5, 15), (15, 22.5), (22.5, 30)])
    for k, d in out.items():
        print('%-16s n=%6d mean=%.5g +- %.2g  slope=%.3g +- %.2g per unit strain (%.2f sigma; relative %.2g +- %.2g per strain)  tau_int=%.3g samples = %.3g strain  blocks=%d' % (
            k, d['n'], d['mean'], d['mean_err'], d['slope'], d['slope_err'], d['slope'] / d['slope_err'], d['slope'] / d['mean'], d['slope_err'] / d['mean'],
            d['tau_samples'], d['tau_samples'] * d['sample_strain'], d['nblocks']))
        for w in d['windows']:
            print('    strain %5.1f-%5.1f  n=%6d  %.5g +- %.2g' % w)
