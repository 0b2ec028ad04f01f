"""Signal-source estimation: the received-signal-strength model and particle filters."""
