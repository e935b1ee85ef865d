"""The liftoff thrust/weight that minimizes GLOW: scipy.optimize over the synthesis.

    python3 glow_vs_thrust.py [FIGURE.png]

The baseline fixes liftoff T/W (BOOTW = 1) at the booster's CTHRST. Each
evaluation of the objective is one sssp.synthesize; a case that does not
converge is infeasible and gets a penalty above every GLOW seen (the solver
must never see NaN). The synthesis is smooth where it converges, with noise
at the level of its tolerances, so a bounded scalar search with a tolerance
well above that noise fits.
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.optimize import minimize_scalar  # noqa: E402

import sssp  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[3]
figure = sys.argv[1] if len(sys.argv) > 1 else "python-glow_vs_thrust.png"

base = sssp.read_case(ROOT / "studies/decks/baseline-25klb.deck")
bounds = (1.15, 1.6)
evaluations = []  # (T/W, GLOW or None)


def glow_lb(tw: float) -> float:
    case = base.copy()
    case["booster.CTHRST"] = tw
    result = sssp.synthesize(case)
    evaluations.append((tw, result["glow_lb"] if result.converged else None))
    if not result.converged:
        seen = [g for _, g in evaluations if g is not None]
        return (max(seen) if seen else 1e7) * 1.1
    return result["glow_lb"]


best = minimize_scalar(glow_lb, bounds=bounds, method="bounded", options={"xatol": 1e-3})
print(f"minimum GLOW {best.fun:,.0f} lb at liftoff T/W {best.x:.4f} "
      f"({best.nfev} syntheses; {sum(g is None for _, g in evaluations)} did not converge)")

# The curve the search walked on, sampled on every core.
grid = np.linspace(*bounds, 19)
cases = []
for tw in grid:
    case = base.copy()
    case["booster.CTHRST"] = float(tw)
    cases.append(case)
curve = sssp.evaluate_many(cases)

fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=120)
ax.plot([t for t, r in zip(grid, curve) if r.converged],
        [r["glow_lb"] / 1e6 for r in curve if r.converged], color="0.6", marker=".",
        label="synthesis, sampled")
ax.scatter([t for t, g in evaluations if g is not None],
           [g / 1e6 for _, g in evaluations if g is not None], color="tab:blue", zorder=3,
           label="scipy.optimize evaluations")
ax.scatter([best.x], [best.fun / 1e6], color="tab:red", marker="*", s=160, zorder=4,
           label=f"minimum: T/W {best.x:.3f}, GLOW {best.fun / 1e6:.3f} M lb")
ax.set_xlabel("liftoff thrust/weight, booster CTHRST (-)")
ax.set_ylabel("GLOW (million lb)")
ax.set_title("Baseline vehicle: GLOW against liftoff T/W")
ax.grid(True, alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(figure)
print(f"figure: {figure}")
