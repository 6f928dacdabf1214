"""Model Exchange: fmpy's CVode integrates the states; the FMU announces its kinks as time events."""
import os

from fmpy import simulate_fmu

fmu = os.environ.get("VEHICLE_FMU", "target/fmu/vehicle.fmu")
me = simulate_fmu(fmu, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-8,
                  stop_time=10, output_interval=0.001, start_values={"maneuver": 4},
                  output=["r", "phi", "a_y", "delta_applied"])
print(f"sine with dwell through Model Exchange: peak |r| = {abs(me['r']).max():.6f} rad/s")
