"""A study read into pandas and a quadratic response surface fitted to it.

    python3 study_response_surface.py [FIGURE.png]

Runs studies/tw-isp-grid.json (liftoff T/W x orbiter vacuum Isp, 16 cases)
into a scratch database, reads it as a DataFrame, fits
GLOW = b0 + b1 x + b2 y + b3 x^2 + b4 x y + b5 y^2 by least squares, and draws
the fitted surface's contours over the stored cases.
"""

import pathlib
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import sssp  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[3]
figure = sys.argv[1] if len(sys.argv) > 1 else "python-study_response_surface.png"

with tempfile.TemporaryDirectory() as scratch:
    db = pathlib.Path(scratch) / "results.sqlite"
    sssp.run_study(ROOT / "studies/tw-isp-grid.json", db=db, progress=False)
    study = sssp.open(db)["tw_isp_grid"]
    frame = study.frame()
units = study.units

ok = frame[frame["status"] == "converged"]
x, y, glow = ok["liftoff_tw"].to_numpy(), ok["orbiter_isp_vac_s"].to_numpy(), ok["glow_lb"]


def terms(x, y):
    return np.column_stack([np.ones_like(x), x, y, x * x, x * y, y * y])


coefficients, *_ = np.linalg.lstsq(terms(x, y), glow.to_numpy(), rcond=None)
fitted = terms(x, y) @ coefficients
r2 = 1 - np.sum((glow - fitted) ** 2) / np.sum((glow - glow.mean()) ** 2)
print(f"{len(ok)} of {len(frame)} cases converged; quadratic fit R^2 = {r2:.5f}, "
      f"largest residual {np.max(np.abs(glow - fitted)):,.0f} {units['glow_lb']}")

# The fit drawn a little past the grid, so that its edge cases show whole.
pad_x, pad_y = 0.04 * np.ptp(x), 0.04 * np.ptp(y)
gx, gy = np.meshgrid(np.linspace(x.min() - pad_x, x.max() + pad_x, 60),
                     np.linspace(y.min() - pad_y, y.max() + pad_y, 60))
surface = (terms(gx.ravel(), gy.ravel()) @ coefficients).reshape(gx.shape)
fig, ax = plt.subplots(figsize=(6.4, 5.0), dpi=120)
contours = ax.contourf(gx, gy, surface / 1e6, levels=14, cmap="viridis")
fig.colorbar(contours, ax=ax, label="fitted GLOW (million lb)")
ax.scatter(x, y, c="white", edgecolors="black", zorder=3, label="stored cases (converged)")
failed = frame[frame["status"] != "converged"]
if len(failed):
    ax.scatter(failed["liftoff_tw"], failed["orbiter_isp_vac_s"], marker="x", color="red",
               zorder=3, label="failed")
ax.set_xlabel(f"liftoff T/W, booster CTHRST ({units['liftoff_tw']})")
ax.set_ylabel(f"orbiter vacuum Isp ({units['orbiter_isp_vac_s']})")
ax.set_title(f"GLOW response surface, quadratic fit (R² = {r2:.4f})")
ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, frameon=False)
fig.tight_layout()
fig.savefig(figure)
print(f"figure: {figure}")
