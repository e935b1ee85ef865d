"""A payload sweep of the baseline vehicle, plotted with matplotlib.

    python3 payload_sweep.py [FIGURE.png]

Seven payloads from 15,000 to 45,000 lb on every core (sssp.evaluate_many),
then the liftoff weight and the two stages' gross weights against payload.
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import sssp  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[3]
figure = sys.argv[1] if len(sys.argv) > 1 else "python-payload_sweep.png"

base = sssp.read_case(ROOT / "studies/decks/baseline-25klb.deck")
payloads = [15000, 20000, 25000, 30000, 35000, 40000, 45000]
cases = []
for payload in payloads:
    case = base.copy()
    case["orbiter.C(103)"] = payload
    cases.append(case)
results = sssp.evaluate_many(cases)

converged = [(p, r) for p, r in zip(payloads, results) if r.converged]
for p, r in zip(payloads, results):
    state = f"GLOW {r['glow_lb']:12,.0f} lb" if r.converged else f"failed ({r.failure_code})"
    print(f"payload {p:6,d} lb: {state}")

fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=120)
x = [p / 1000 for p, _ in converged]
for metric, label in [("glow_lb", "liftoff (GLOW)"), ("booster_gross_lb", "booster gross"),
                      ("orbiter_gross_lb", "orbiter gross")]:
    ax.plot(x, [r[metric] / 1e6 for _, r in converged], marker="o", label=label)
ax.set_xlabel("orbiter payload C(103) (1,000 lb)")
ax.set_ylabel(f"weight (million {results[0].units['glow_lb']})")
ax.set_title("Baseline two-stage vehicle: weight against payload")
ax.grid(True, alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(figure)
print(f"figure: {figure}")
