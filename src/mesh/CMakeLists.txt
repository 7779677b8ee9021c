# Mesh readers and diagnostics.
