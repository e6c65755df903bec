"""Reusable views: mode buttons, jog pad, arm view, pulse plot (Qt)."""
