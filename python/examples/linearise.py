"""Linearisation: exact A and B of the 2-DoF model at 30 mph through fmi2GetDirectionalDerivative."""
import os

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model

fmu = os.environ.get("VEHICLE_FMU", "target/fmu/vehicle.fmu")
md, unzipdir = read_model_description(fmu), extract(fmu)
vr = {v.name: v.valueReference for v in md.modelVariables}
m = FMU2Model(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="vehicle", instanceName="lin")
m.instantiate()
m.setupExperiment(startTime=0.0)
m.setBoolean([vr["roll_dof"]], [False])
m.setInteger([vr["maneuver"]], [0])
m.setReal([vr["u"]], [30 * 0.44704])
m.enterInitializationMode()
m.exitInitializationMode()
m.newDiscreteStates()
m.enterContinuousTimeMode()
ders = [vr["der(v)"], vr["der(r)"]]
A = np.column_stack([m.getDirectionalDerivative(ders, [vr[x]], [1.0]) for x in ("v", "r")])
B = np.array(m.getDirectionalDerivative(ders, [vr["delta"]], [1.0]))
m.terminate()
m.freeInstance()
print("A =", A.tolist())
print("B =", B.tolist())
print("eigenvalues:", np.linalg.eigvals(A))  # -8.676025 ± 3.320480j, the report's 30 mph eigenvalues
