"""The model: plain data that says what is simulated (settings, robots and their parts, controllers,
lights and obstacles, scenes, the predefined structures)."""
