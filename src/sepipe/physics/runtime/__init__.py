"""The solver runtime: CyRK's C solver with numba C callbacks, and the progress clock."""
