#!/usr/bin/env python3
"""`cargo xtask demo`: simulate vehicle.fmu with fmpy and show what it computes.

* the report's handwheel maneuver (maneuver 1: +A for 3 s, -A for 3 s, rate limited) at
  60 mph for 10 s, written to <out>/demo.csv and plotted to <out>/demo.png
  (steer, yaw rate, sideslip and roll angle against time);
* a steady-state yaw-rate gain table, 10 ... 120 mph, 2-DoF and 3-DoF, read from the FMU's
  yaw_gain_ss, K_us and u_char / u_crit outputs.

Builds nothing: the FMU is taken from $VEHICLE_FMU or <repo>/target/fmu/vehicle.fmu.
"""

import argparse
import atexit
import math
import os
import shutil
import sys
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import extract, read_model_description, simulate_fmu  # noqa: E402
from fmpy.util import write_csv  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
MPH = 0.44704                       # m/s per mph
DEG = 180.0 / math.pi


def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--fmu", type=Path,
                    default=Path(os.environ.get("VEHICLE_FMU", REPO / "target" / "fmu" / "vehicle.fmu")),
                    help="the FMU (default: $VEHICLE_FMU or target/fmu/vehicle.fmu)")
    ap.add_argument("--out", type=Path, default=REPO / "target" / "demo",
                    help="output directory for demo.png and demo.csv (default: target/demo)")
    ap.add_argument("--speed-mph", type=float, default=60.0, help="forward speed (default 60 mph)")
    ap.add_argument("--maneuver", type=int, default=1, choices=range(5),
                    help="built-in maneuver (default 1, the report's handwheel sequence)")
    ap.add_argument("--stop-time", type=float, default=10.0, help="s (default 10)")
    ap.add_argument("--output-interval", type=float, default=0.001,
                    help="communication step, s (default 0.001)")
    ap.add_argument("--two-dof", action="store_true", help="simulate the 2-DoF model (roll locked)")
    return ap.parse_args(argv)


class Fmu:
    def __init__(self, path):
        self.path = Path(path)
        self.md = read_model_description(str(self.path))
        self.dir = tempfile.mkdtemp(prefix="vehicle_demo_")
        atexit.register(shutil.rmtree, self.dir, ignore_errors=True)
        extract(str(self.path), unzipdir=self.dir)
        self.outputs = [v.name for v in self.md.modelVariables
                        if v.causality in ("output", "calculatedParameter")]
        self.start = {v.name: v.start for v in self.md.modelVariables}

    def simulate(self, start_values, stop_time, output_interval):
        return simulate_fmu(self.dir, model_description=self.md, fmi_type="CoSimulation",
                            start_time=0.0, stop_time=stop_time, output_interval=output_interval,
                            start_values=start_values, output=self.outputs)


def plot(res, title, path):
    t = res["time"]
    rows = [
        ("delta_applied", DEG, "road-wheel steer δ [deg]"),
        ("r", DEG, "yaw rate r [deg/s]"),
        ("beta", DEG, "sideslip β [deg]"),
        ("phi", DEG, "roll angle φ [deg]"),
    ]
    fig, axes = plt.subplots(len(rows), 1, sharex=True, figsize=(9, 10), constrained_layout=True)
    for ax, (name, scale, label) in zip(axes, rows):
        ax.plot(t, res[name] * scale, lw=1.4)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.4)
        ax.axhline(0.0, color="k", lw=0.6)
    axes[-1].set_xlabel("time t [s]")
    axes[-1].set_xlim(t[0], t[-1])
    fig.suptitle(title)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def gain_table(fmu):
    speeds = [10 * k for k in range(1, 13)]
    cols = {}
    for label, roll in (("2-DoF", False), ("3-DoF", True)):
        gains = []
        for mph in speeds:
            res = fmu.simulate({"maneuver": 0, "delta": 0.0, "u": mph * MPH, "roll_dof": roll},
                               stop_time=0.01, output_interval=0.01)
            gains.append(float(res["yaw_gain_ss"][-1]))
        g = float(fmu.start.get("g") or 9.80665)
        cols[label] = dict(gains=gains, K_us=float(res["K_us"][-1]), u_char=float(res["u_char"][-1]),
                           u_crit=float(res["u_crit"][-1]), g=g)
    lines = ["Steady-state yaw-rate gain r/δ (yaw_gain_ss), default vehicle, linear tires",
             f"{'speed [mph]':>12} {'2-DoF [1/s]':>12} {'3-DoF [1/s]':>12}"]
    for i, mph in enumerate(speeds):
        lines.append(f"{mph:>12d} {cols['2-DoF']['gains'][i]:>12.4f} {cols['3-DoF']['gains'][i]:>12.4f}")
    lines.append(f"{'mean':>12} {np.mean(cols['2-DoF']['gains']):>12.4f} {np.mean(cols['3-DoF']['gains']):>12.4f}")
    for label, c in cols.items():
        k_deg_g = c["K_us"] * c["g"] * DEG
        speed = (f"u_char = {c['u_char'] / MPH:.2f} mph" if c["u_char"] > 0 else
                 f"u_crit = {c['u_crit'] / MPH:.2f} mph" if c["u_crit"] > 0 else "neutral steer")
        lines.append(f"{label}: K_us = {c['K_us']:.6e} rad·s²/m = {k_deg_g:.4f} deg/g, {speed}")
    return "\n".join(lines)


def main(argv=None):
    args = parse_args(argv)
    if not args.fmu.is_file():
        sys.exit(f"demo: no FMU at {args.fmu} (build it first, or set VEHICLE_FMU)")
    args.out.mkdir(parents=True, exist_ok=True)
    fmu = Fmu(args.fmu)

    u = args.speed_mph * MPH
    sv = {"maneuver": args.maneuver, "u": u}
    if args.two_dof:
        sv["roll_dof"] = False
    res = fmu.simulate(sv, stop_time=args.stop_time, output_interval=args.output_interval)
    csv_path, png_path = args.out / "demo.csv", args.out / "demo.png"
    write_csv(csv_path, res)
    names = {0: "constant steer", 1: "report handwheel sequence", 2: "step steer",
             3: "steady circle", 4: "sine with dwell"}
    model = "2-DoF" if args.two_dof else "3-DoF (roll)"
    title = (f"vehicle.fmu, {model}: {names[args.maneuver]} (maneuver {args.maneuver}) "
             f"at {args.speed_mph:g} mph")
    plot(res, title, png_path)

    r = res["r"]
    print(f"{title}: peak |r| = {np.abs(r).max() * DEG:.2f} deg/s, "
          f"peak |β| = {np.abs(res['beta']).max() * DEG:.2f} deg, "
          f"peak |φ| = {np.abs(res['phi']).max() * DEG:.2f} deg")
    print(f"wrote {csv_path} ({len(res)} rows) and {png_path}")
    print()
    print(gain_table(fmu))
    return 0


if __name__ == "__main__":
    sys.exit(main())
