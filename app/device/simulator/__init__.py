"""A RobotAnno controller in software, reachable exactly like hardware (sim://, TCP, pty). No Qt."""
