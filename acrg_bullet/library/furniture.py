"""Asset builders (furniture); registered on import."""
