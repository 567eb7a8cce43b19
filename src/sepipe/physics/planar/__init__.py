"""The ribbon in the equatorial plane and out of it: model, modes, transit, integration, kernels, compiled integrals."""
