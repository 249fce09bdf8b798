"""The pybullet twin of the TIAGo++, scenes, the synthetic operator and replay metrics."""
