"""Talking to a controller: protocol, link, session, and the simulated controller. No Qt."""
