"""The radial (thesis) model: statics, linear modes, initial states, time integration and its compiled kernel, the shooting cross-check."""
