"""RobotAnno Studio: desktop tool for the RobotAnno 6-axis robot-arm controller."""

__version__ = "0.1.0"
