"""Tools for people: doctor, contact sheets, show-scene, show-episode and the simulator demo."""
