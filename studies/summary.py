"""The terminal summary: table 2 next to the report's values, the characteristic speeds."""

from __future__ import annotations


def terminal_summary(ctx):
    lines = ["Simulation 4 through vehicle.fmu — summary", ""]
    t2 = ctx.shared.get("table2")
    if t2 is not None:
        lines.append("Table 2 (3-DoF, linear tires): FMU (SI defaults) | report")
        lines.append(f"{'cfg':>3} {'ε1':>6} {'ε2':>6} | {'K_us s²/ft':>11} {'report':>9} | "
                     f"{'mean r/δ':>9} {'report':>8} | {'u_char mph':>10} {'report':>6}")
        for _, r in t2.iterrows():
            lines.append(f"{r['config']:>3} {r['eps1']:>6.2f} {r['eps2']:>6.2f} | {r['K_us (s²/ft)']:>11.5e} "
                         f"{r['report K_u']:>9} | {r['mean r/δ (1/s)']:>9.4f} {r['report mean']:>8.4f} | "
                         f"{r['u_char (mph)']:>10.3f} {r['report u_char']:>6.1f}")
        lines.append("")
    for line in ctx.shared.get("summary", []):
        lines.append(line)
    return lines
