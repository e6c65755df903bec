"""Forward and inverse kinematics of the arm, on Pinocchio where it installs, else on NumPy."""
