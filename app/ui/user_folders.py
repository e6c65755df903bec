"""Where the application keeps the user's files: names for QSettings and platformdirs, in one place."""

from __future__ import annotations

import os
from pathlib import Path

import platformdirs

APP_NAME = "RobotAnno Studio"
ORGANISATION = "RobotAnno"
# A folder of its own for the data and the log (tests, a second setup on one account); XDG_DATA_HOME alone
# would not do on Windows.
DATA_FOLDER_VARIABLE = "ROBOTANNO_DATA_DIR"


def data_folder() -> Path:
    """The simulator's state, the single-instance lock: the platform's user data folder, or the folder
    that ROBOTANNO_DATA_DIR names."""
    override = os.environ.get(DATA_FOLDER_VARIABLE)
    if override:
        return Path(override)
    return Path(platformdirs.user_data_dir(APP_NAME, ORGANISATION))


def log_folder() -> Path:
    """The support log: the platform's user log folder, or `log` in the folder ROBOTANNO_DATA_DIR names."""
    override = os.environ.get(DATA_FOLDER_VARIABLE)
    if override:
        return Path(override) / "log"
    return Path(platformdirs.user_log_dir(APP_NAME, ORGANISATION))
