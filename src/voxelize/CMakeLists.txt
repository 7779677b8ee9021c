# Meshes and CSG solids to volumes.
