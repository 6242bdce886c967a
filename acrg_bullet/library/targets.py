"""Asset builders (targets); registered on import."""
