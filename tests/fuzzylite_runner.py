"""Run by the Python of an environment with pyfuzzylite (it pins numpy < 2), not by pytest:
evaluate an FLL engine on the inputs of an .npz file and write its outputs to another.

    python fuzzylite_runner.py ENGINE.fll INPUTS.npz OUTPUTS.npz
"""
import sys

import fuzzylite as fl
import numpy as np

engine = fl.FllImporter().from_file(sys.argv[1])
with np.load(sys.argv[2]) as data:
    for variable in engine.input_variables:
        variable.value = data[variable.name]
engine.process()
np.savez(sys.argv[3], **{v.name: np.asarray(v.value, dtype=np.float64) for v in engine.output_variables})
