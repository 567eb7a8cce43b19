"""The discretizations of the energy model: the mass-point model, the bases, assumed modes, FEM."""
