"""The arm: the Parameter.ini document and the kinematics built from it. No Qt."""
