"""A channel-width study from Python: the flow of 25 m ships against the
fairway's width (in units of their blocking area's `s`), with its 95 %
confidence interval over replicates, beside Fujii's eq. 10 and the strip
packing, plotted with matplotlib from the sweep's summary DataFrame.

    pip install ./python matplotlib
    python docs/width_study.py            # writes width_study.png

It runs `scenarios/width-study.toml` cut to one length and one entry
policy (five widths, four replicates: a few seconds).
"""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import fairway

here = Path(__file__).resolve().parent
out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path("width_study.png")

study = (
    fairway.Scenario.load(here.parent / "scenarios" / "width-study.toml")
    .set("sweep.replicates", 4)
    .set_toml("sweep.axes", '{"fairway.width_over_s" = [1.0, 2.0, 3.0, 5.0, 8.0]}')
)
result = fairway.sweep(study, progress=False)
s = result.summary.sort_values("width_over_s")

fig, ax = plt.subplots(figsize=(7, 4.5))
ax.fill_between(
    s["width_over_s"],
    s["flow_ships_per_h_ci95_low"],
    s["flow_ships_per_h_ci95_high"],
    alpha=0.3,
    label="simulated, 95 % CI",
)
ax.plot(s["width_over_s"], s["flow_ships_per_h_mean"], "o-", label="simulated, mean")
ax.plot(s["width_over_s"], s["eq10_ships_per_h"], "--", label="Fujii eq. 10")
ax.plot(s["width_over_s"], s["strip_ships_per_h"], ":", label="strip packing")
ax.set_xlabel("fairway width W / s")
ax.set_ylabel("flow, ships/h")
ax.set_title("25 m ships, saturated: capacity against width")
ax.legend()
fig.tight_layout()
fig.savefig(out, dpi=120)
print(s[["width_over_s", "flow_ships_per_h_mean", "eq10_ships_per_h", "strip_ships_per_h"]])
print(f"written {out}")
