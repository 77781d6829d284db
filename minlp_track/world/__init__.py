"""The world (layer 3): scenarios, buildings and line of sight, UAV and target motion, the
radar, the importance map."""
