"""Hosts that drive the controller: the fast dyad simulator, and the shared world and partner."""
