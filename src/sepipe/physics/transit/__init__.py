"""Climbers moving along the ribbon: speed profile, equations, integration, compiled kernels, stress."""
