"""Save / restore: three what-if steer inputs from the same state at t = 1.5 s."""
import os

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

fmu = os.environ.get("VEHICLE_FMU", "target/fmu/vehicle.fmu")
md, unzipdir = read_model_description(fmu), extract(fmu)
vr = {v.name: v.valueReference for v in md.modelVariables}
s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="vehicle", instanceName="mpc")
s.instantiate()
s.setupExperiment(startTime=0.0)
s.enterInitializationMode()
s.exitInitializationMode()
t, h = 0.0, 0.01
for _ in range(150):
    s.doStep(t, h)
    t += h
branch = s.getFMUstate()  # time, states, inputs, every parameter, the mode
lateral = {}
for delta in (-0.01, 0.0, 0.01):
    s.setFMUstate(branch)
    tb = t
    s.setReal([vr["delta"]], [delta])
    for _ in range(100):
        s.doStep(tb, h)
        tb += h
    lateral[delta] = s.getReal([vr["y"]])[0]
data = s.serializeFMUstate(branch)  # bytes: restore later with deSerializeFMUstate + setFMUstate
s.freeFMUstate(branch)
s.terminate()
s.freeInstance()
print("lateral position at t = 2.5 s for delta = -0.01, 0, 0.01 rad:", [round(lateral[d], 6) for d in sorted(lateral)])
print(f"serialized FMU state: {len(data)} bytes")
