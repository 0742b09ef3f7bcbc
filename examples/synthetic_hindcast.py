"""Write a SYNTHETIC hourly hindcast in the NDBC standard-meteorological text format.

This is made-up data to show ``hcctrl window --hindcast``, not a measurement and not a site:

* H_s: log-normal about a seasonal median, 2.3 m in mid-January to 0.9 m in mid-July
  (m(t) = 1.6 + 0.7 cos(2 pi (day - 15) / 365.25)), with ln H_s - ln m(t) an AR(1) process of
  standard deviation 0.45 and correlation time 30 h (storms last a day or two);
* T_p = 5.5 s + 1.3 s/m H_s plus an AR(1) deviation of 0.8 s (6 h), between 3.5 and 18 s;
* hourly records at minute 50, as NDBC buoys report; 1.5 % of them with the missing-value
  sentinel 99.00 in WVHT and DPD, and a buoy outage of 5 days (rows absent) from 2022-10-10;
* every other column holds NDBC's missing-value sentinel (999, 99.0, 9999.0, ...).

Usage: ``python examples/synthetic_hindcast.py OUT.txt [--years 2021 2023] [--seed 7]``.
Deterministic: the same seed writes the same file.
"""

from __future__ import annotations

import argparse
from datetime import datetime, timedelta, timezone

import numpy as np

HEADER = ("#YY  MM DD hh mm WDIR WSPD GST  WVHT   DPD   APD MWD   PRES  ATMP  WTMP  DEWP  VIS  TIDE\n"
          "#yr  mo dy hr mn degT m/s  m/s     m   sec   sec degT   hPa  degC  degC  degC  nmi    ft\n")
ROW = ("{t:%Y %m %d %H %M} 999 99.0 99.0 {hs:5.2f} {tp:5.2f} 99.00 999 9999.0 999.0 999.0 "
       "999.0 99.0 99.00\n")
MISSING_SHARE = 0.015
OUTAGE = (datetime(2022, 10, 10, tzinfo=timezone.utc), timedelta(days=5))


def ar1(rng: np.random.Generator, n: int, tau_steps: float) -> np.ndarray:
    """A unit-variance AR(1) series of correlation time ``tau_steps``."""
    phi = np.exp(-1.0 / tau_steps)
    noise = rng.standard_normal(n) * np.sqrt(1.0 - phi ** 2)
    x = np.empty(n)
    x[0] = rng.standard_normal()
    for k in range(1, n):
        x[k] = phi * x[k - 1] + noise[k]
    return x


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out")
    parser.add_argument("--years", type=int, nargs=2, default=(2021, 2023), metavar=("FIRST", "LAST"))
    parser.add_argument("--seed", type=int, default=7)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    start = datetime(args.years[0], 1, 1, 0, 50, tzinfo=timezone.utc)
    end = datetime(args.years[1] + 1, 1, 1, tzinfo=timezone.utc)
    times = [start + timedelta(hours=k) for k in range(int((end - start) / timedelta(hours=1)))]
    n = len(times)
    day = np.array([t.timetuple().tm_yday for t in times], dtype=float)
    median = 1.6 + 0.7 * np.cos(2.0 * np.pi * (day - 15.0) / 365.25)
    hs = median * np.exp(0.45 * ar1(rng, n, 30.0))
    tp = np.clip(5.5 + 1.3 * hs + 0.8 * ar1(rng, n, 6.0), 3.5, 18.0)
    missing = rng.random(n) < MISSING_SHARE
    with open(args.out, "w", encoding="utf-8") as fh:
        fh.write(HEADER)
        for t, h, p, gone in zip(times, hs, tp, missing):
            if OUTAGE[0] <= t < OUTAGE[0] + OUTAGE[1]:
                continue
            fh.write(ROW.format(t=t, hs=99.0 if gone else h, tp=99.0 if gone else p))
    print(f"wrote {args.out}: {n} hours, SYNTHETIC (see the docstring)")


if __name__ == "__main__":
    main()
