"""Tables and fits of REPORT.md: the rate study (lag window strain 1) and the rate trend."""
import os
import sys, json, numpy as np
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rate_table import row
from trends import trend
runs = [("runs/shear_I1e-3_lag1strain.h5", 50, 2, "logs/shear_I1e-3_lag1strain.log"),
        ("runs/shear_I3e-4.h5", 50, 2, "logs/shear_I3e-4.log"),
        ("runs/shear_I1e-4.h5", 25, 2, "logs/shear_I1e-4.log")]
rows = []
for r in runs:
    try:
        o = row(*r)
    except Exception as e:
        print('skip', r[0], e); continue
    tr = trend(r[0], discard=0.0, block=1.0)
    o['trend'] = {k: (v['slope'] / v['mean'], v['slope_err'] / v['mean']) for k, v in tr.items()}
    o['E_IS_mean_blocks'] = (tr['inherent_energy']['mean'], tr['inherent_energy']['mean_err'])
    rows.append(o)
    print('%s I=%.4g rate=%.5g P=%.4g+-%.2g sxy=%.4g+-%.2g D=%.4g+-%.2g chi=%.4g+-%.2g T=%.4g+-%.2g (L %.3g+-%.2g, S %.3g+-%.2g) T/Pd3=%.4f+-%.4f f/Pd2=%.4f E_IS=%.4g+-%.2g fit %s s = %s strain wall %.0f s; after discard %.1f: n=%d T=%.4g+-%.2g; D/(rate d^2)=%.4f' % (
        r[0], o['I'], o['rate'], o['P'], o['P_err'], o['sxy'], o['sxy_err'], o['D'], o['D_err'], o['chi'], o['chi_err'], o['T'], o['T_err'],
        o['T_large'], o['T_large_err'], o['T_small'], o['T_small_err'], o['TPd3'], o['TPd3_err'], o['fPd2'], o['E_IS'], o['E_IS_err'],
        ['%.4g' % x for x in o['fit_s']], ['%.3g' % x for x in o['fit_strain']], o['wall'], o['discard_strain'], o['n_after'], o['T_after'], o['T_after_err'], o['D_over_rate_d2']))
    print('   relative slopes per unit strain:', {k: '%.2g +- %.2g' % v for k, v in o['trend'].items()})
if len(rows) >= 2:
    for key, label in [('T', 'T_eff'), ('TPd3', 'T_eff/(P d^3)')]:
        x = np.log([o['rate'] for o in rows]); y = np.log([o[key] for o in rows]); s = np.array([o[key + '_err'] / o[key] for o in rows])
        w = 1 / s**2; A = np.vstack([x, np.ones_like(x)]).T
        cov = np.linalg.inv(A.T @ (A * w[:, None])); c = cov @ (A.T @ (w * y))
        chi2 = np.sum(w * (y - A @ c) ** 2)
        print('%s: d ln T / d ln rate = %.3f +- %.3f  (chi2 %.2f, dof %d)' % (label, c[0], np.sqrt(cov[0, 0]), chi2, len(x) - 2))
        # weighted mean (rate-independent model) and linear-in-rate extrapolation to rate -> 0
        T = np.array([o[key] for o in rows]); Te = np.array([o[key + '_err'] for o in rows]); r = np.array([o['rate'] for o in rows])
        wm = np.sum(T / Te**2) / np.sum(1 / Te**2); wme = 1 / np.sqrt(np.sum(1 / Te**2)); chi2m = np.sum((T - wm)**2 / Te**2)
        A = np.vstack([r, np.ones_like(r)]).T; W = 1 / Te**2
        cov = np.linalg.inv(A.T @ (A * W[:, None])); c = cov @ (A.T @ (W * T))
        print('   weighted mean %.4g +- %.2g (chi2 %.2f, dof %d); linear in rate: T(0) = %.4g +- %.2g, slope %.3g +- %.2g per 1/s' % (
            wm, wme, chi2m, len(T) - 1, c[1], np.sqrt(cov[1, 1]), c[0], np.sqrt(cov[0, 0])))
json.dump(rows, open(os.path.join(os.path.dirname(os.path.abspath(__file__)), 'final_rows.json'), 'w'), indent=1, default=lambda v: float(v) if hasattr(v, '__float__') else str(v))
