"""pyserial URL handlers of the application (a package listed in serial.protocol_handler_packages)."""
