"""The windows: main window, docks, dialogs; the composition root that wires everything (Qt)."""
