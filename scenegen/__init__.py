"""Scene model, procedural generator families, exporters (map_server, URDF, JSON) and suites."""
