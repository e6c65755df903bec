"""Where the application keeps the user's files: names for QSettings and platformdirs, in one place."""

from __future__ import annotations

from pathlib import Path

import platformdirs

APP_NAME = "RobotAnno Studio"
ORGANISATION = "RobotAnno"


def data_folder() -> Path:
    return Path(platformdirs.user_data_dir(APP_NAME, ORGANISATION))


def log_folder() -> Path:
    return Path(platformdirs.user_log_dir(APP_NAME, ORGANISATION))
