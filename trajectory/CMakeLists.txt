# Trajectory library (Control issue).
