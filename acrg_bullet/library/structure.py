"""Asset builders (structure); registered on import."""
