"""The simulator: load a room into PyBullet, render, the walkable grid, the state graph, visibility, shortest paths."""
