"""One row per run: I, rate, P, sigma_xy, D_z, chi_z, T_eff (program, whole run; and after a
discard, from the prefix windows), T_eff/(P d^3), f/(P d^2), <E_IS>, fit window, wall time."""
import os
import sys, re, json, h5py, numpy as np
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import *
from prefix_windows import windows
F = 0.01

def row(path, R, discard_rows, log):
    f = h5py.File(path, 'r')
    rate = rate_of(f); I = scalar(f, '/results/inertial_number')
    P, Pe = res(f, 'pressure'); sxy, sxye = res(f, 'sigma_xy')
    D, De = res(f, 'all/D_z')
    chi, chie = res(f, 'all/chi_z_switch_on'); T, Te = res(f, 'all/T_eff_switch_on')
    Tl, Tle = res(f, 'large/T_eff_switch_on'); Ts, Tse = res(f, 'small/T_eff_switch_on')
    try:
        E, Ee = res(f, 'inherent_energy')
    except KeyError:
        E, Ee = np.nan, np.nan
    lo, hi = f['/curves'].attrs['fit_from'], f['/curves'].attrs['fit_to']
    wall = float(re.search(r'([0-9.]+) s wall', open(log.replace('.log', '.err')).read()).group(1))
    # after the discard: windows from the prefix row discard_rows on (pooled realisations)
    rows, counts = windows(path, R, use=(discard_rows, 6))
    w = rows[1]
    ev = f['/results/error_vs_time']
    Dlate = (ev['fraction'][6] * ev['D_z'][6] - ev['fraction'][discard_rows] * ev['D_z'][discard_rows]) / (ev['fraction'][6] - ev['fraction'][discard_rows])
    Tw = Dlate / w['chi']; Twe = Tw * w['chi_err'] / w['chi']
    d3 = DL ** 3
    return dict(path=path, I=I, rate=rate, P=P, P_err=Pe, sxy=sxy, sxy_err=sxye, D=D, D_err=De, chi=chi, chi_err=chie,
                T=T, T_err=Te, T_large=Tl, T_large_err=Tle, T_small=Ts, T_small_err=Tse,
                TPd3=T / (P * d3), TPd3_err=Te / (P * d3), fPd2=F / (P * DL ** 2), E_IS=E, E_IS_err=Ee,
                fit_s=(lo, hi), fit_strain=(lo * rate, hi * rate), wall=wall,
                discard_strain=w['strain_from'], n_after=w['n'], chi_after=w['chi'], chi_after_err=w['chi_err'],
                D_after=Dlate, T_after=Tw, T_after_err=Twe, D_over_rate_d2=D / (rate * DL ** 2))

if __name__ == '__main__':
    runs = json.loads(sys.argv[1])
    out = [row(*r) for r in runs]
    for o in out:
        print(json.dumps({k: (float('%.5g' % float(v)) if isinstance(v, (float, np.floating, np.integer)) else (list(map(lambda x: float('%.5g' % x), v)) if isinstance(v, tuple) else v)) for k, v in o.items()}))
