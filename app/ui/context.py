"""What every panel is built with: the session, its Qt bridge, the settings and the robot model."""

from __future__ import annotations

from dataclasses import dataclass

from app.device.session import Session
from app.ui.robot_model import RobotModel
from app.ui.session_bridge import SessionBridge
from app.ui.settings import Settings


@dataclass(frozen=True)
class StudioContext:
    session: Session
    bridge: SessionBridge
    settings: Settings
    robot: RobotModel
